//! Imports point one way along the pipeline of `src/lib.rs`: foundation (`numeric`,
//! `format`, `budget`, `settings`, `ranking`, `jacobian`) → `model` → `trim` → `linearize` → `modes` →
//! `analysis` → `response` → `sweep`/`check`/`simulate`/`converge` → `compare`/`scan` → `report` →
//! `bench` → `cli`.
//!
//! The test reads every `src/**/*.rs` (comments left out), finds each `crate::<module>`
//! path (also inside `use crate::{a, b}` groups) and each `super::` chain that climbs out
//! of its top-level module to the crate root, and fails, naming the file and the import,
//! when a module uses one of a later stage. Modules of one stage may use each other, but
//! not both ways (a cycle). A module the list does not know fails too, so a new module
//! must be given its stage here.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

/// The stages, earliest first.
const STAGES: [&[&str]; 12] = [
    &["numeric", "format", "budget", "settings", "ranking", "jacobian"],
    &["model"],
    &["trim"],
    &["linearize"],
    &["modes"],
    &["analysis"],
    &["response"],
    &["sweep", "check", "simulate", "converge", "margins"],
    &["compare", "scan"],
    &["report"],
    &["bench"],
    &["cli"],
];

fn stage(module: &str) -> Option<usize> {
    STAGES.iter().position(|s| s.contains(&module))
}

/// The source without comments (`//…` to the end of the line, `/* … */`); string
/// literals are kept as they are (a `//` inside one cuts the rest of its line, which can
/// only hide a path, never invent one).
fn strip_comments(source: &str) -> String {
    let mut out = String::new();
    let mut rest = source;
    while !rest.is_empty() {
        if let Some(after) = rest.strip_prefix("/*") {
            rest = after.find("*/").map_or("", |k| &after[k + 2..]);
        } else if rest.starts_with("//") {
            rest = rest.find('\n').map_or("", |k| &rest[k..]);
        } else {
            let c = rest.chars().next().expect("not empty");
            out.push(c);
            rest = &rest[c.len_utf8()..];
        }
    }
    out
}

fn ident_at(s: &str) -> &str {
    let end = s.find(|c: char| !(c.is_alphanumeric() || c == '_')).unwrap_or(s.len());
    &s[..end]
}

/// The first identifier of each top-level item of a `{ a::x, b, c::{d, e} }` group
/// (`s` starts after the `{`).
fn group_heads(s: &str) -> Vec<String> {
    let mut heads = vec![];
    let mut depth = 0;
    let mut at_item_start = true;
    for (k, c) in s.char_indices() {
        match c {
            '{' => depth += 1,
            '}' if depth == 0 => break,
            '}' => depth -= 1,
            ',' if depth == 0 => at_item_start = true,
            c if at_item_start && depth == 0 && !c.is_whitespace() => {
                heads.push(ident_at(&s[k..]).to_string());
                at_item_start = false;
            }
            _ => {}
        }
    }
    heads
}

/// The top-level modules the source (of a file whose module path is `path`, e.g.
/// `["report", "sweep_files"]`) names through `crate::` or through a `super::` chain that
/// reaches the crate root, with the text of each use.
fn imports(source: &str, path: &[String]) -> Vec<(String, String)> {
    let code = strip_comments(source);
    let mut found = vec![];
    let bytes = code.as_bytes();
    let starts_word = |k: usize| k == 0 || !(bytes[k - 1].is_ascii_alphanumeric() || b"_$:".contains(&bytes[k - 1]));
    for (k, _) in code.match_indices("crate::") {
        if !starts_word(k) {
            continue;
        }
        let after = &code[k + "crate::".len()..];
        if let Some(group) = after.strip_prefix('{') {
            for head in group_heads(group) {
                found.push((head.clone(), format!("crate::{{{head}…}}")));
            }
        } else {
            let head = ident_at(after);
            found.push((head.to_string(), format!("crate::{head}")));
        }
    }
    for (k, _) in code.match_indices("super::") {
        if !starts_word(k) {
            continue;
        }
        let mut after = &code[k..];
        let mut levels = 0;
        while let Some(rest) = after.strip_prefix("super::") {
            levels += 1;
            after = rest;
        }
        // From a file at depth d, d `super::`s reach the crate root (a chain inside an
        // inline `mod` is one longer, so this only ever over-reports, never hides).
        if levels >= path.len() {
            let head = ident_at(after);
            found.push((head.to_string(), format!("{}{head}", "super::".repeat(levels))));
        }
    }
    found
}

/// `src/a/b.rs` → `["a", "b"]`, `src/a/mod.rs` → `["a"]`.
fn module_path(src: &Path, file: &Path) -> Vec<String> {
    let rel = file.strip_prefix(src).expect("under src");
    let mut parts: Vec<String> = rel
        .iter()
        .map(|p| p.to_string_lossy().trim_end_matches(".rs").to_string())
        .collect();
    if parts.last().is_some_and(|p| p == "mod") {
        parts.pop();
    }
    parts
}

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    let mut entries: Vec<PathBuf> = std::fs::read_dir(dir)
        .unwrap_or_else(|e| panic!("cannot read {}: {e}", dir.display()))
        .map(|e| e.expect("a directory entry").path())
        .collect();
    entries.sort();
    for p in entries {
        if p.is_dir() {
            rust_files(&p, out);
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
}

/// Every rule broken by the sources given as (file name, module path, text).
fn violations(files: &[(String, Vec<String>, String)]) -> Vec<String> {
    let mut problems = vec![];
    let mut edges: BTreeSet<(String, String)> = BTreeSet::new();
    let mut uses: Vec<(String, String, String, String)> = vec![];
    for (name, path, text) in files {
        let Some(module) = path.first() else {
            continue;
        };
        // lib.rs declares the modules; main.rs uses the library by its name, `aerostab::`.
        if path.len() == 1 && (module == "lib" || module == "main") {
            continue;
        }
        let Some(from) = stage(module) else {
            problems.push(format!("{name}: module `{module}` has no stage in tests/layering.rs"));
            continue;
        };
        for (target, import) in imports(text, path) {
            if target == *module {
                continue;
            }
            let Some(to) = stage(&target) else {
                continue; // an item of the crate root, not a module
            };
            if to > from {
                problems.push(format!(
                    "{name}: `{import}` — `{module}` (stage {from}) imports `{target}`, a later stage ({to})"
                ));
            } else if to == from {
                edges.insert((module.clone(), target.clone()));
                uses.push((name.clone(), import, module.clone(), target));
            }
        }
    }
    for (name, import, from, to) in uses {
        if edges.contains(&(to.clone(), from.clone())) {
            problems.push(format!(
                "{name}: `{import}` — `{from}` and `{to}` (one stage) import each other"
            ));
        }
    }
    problems
}

#[test]
fn no_module_imports_a_later_stage() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut paths = vec![];
    rust_files(&src, &mut paths);
    assert!(
        paths.len() > 50,
        "found only {} files under {}",
        paths.len(),
        src.display()
    );
    let files: Vec<(String, Vec<String>, String)> = paths
        .iter()
        .map(|p| {
            let text = std::fs::read_to_string(p).unwrap_or_else(|e| panic!("cannot read {}: {e}", p.display()));
            (
                p.strip_prefix(env!("CARGO_MANIFEST_DIR"))
                    .unwrap()
                    .display()
                    .to_string(),
                module_path(&src, p),
                text,
            )
        })
        .collect();
    let problems = violations(&files);
    assert!(
        problems.is_empty(),
        "imports against the pipeline:\n{}",
        problems.join("\n")
    );
}

/// The checker itself finds each form of a backward import, and passes the forward ones
/// (else the test above could pass by finding nothing).
#[test]
fn the_checker_finds_backward_imports() {
    let file = |name: &str, path: &[&str], text: &str| {
        (
            name.to_string(),
            path.iter().map(|s| s.to_string()).collect::<Vec<_>>(),
            text.to_string(),
        )
    };
    let forward = [
        file(
            "src/report/a.rs",
            &["report", "a"],
            "use crate::sweep::Sweep;\nuse super::b;\n",
        ),
        file(
            "src/model/x.rs",
            &["model", "x"],
            "// use crate::cli::run;\n/* crate::report */ fn f() {}\n",
        ),
        file(
            "src/trim/y.rs",
            &["trim", "y"],
            "const S: &str = \"x\"; fn g() { crate::format::fmt_num(1.0); }\n",
        ),
    ];
    assert_eq!(violations(&forward), Vec::<String>::new());
    let cases = [
        ("use crate::report::sweep_json::SweepReport;", "crate::report"),
        ("fn f() { let _ = crate::cli::run; }", "crate::cli"),
        ("use crate::{format::fmt_num, report::text};", "crate::{report…}"),
        ("use super::super::report::text;", "super::super::report"),
    ];
    for (text, import) in cases {
        let problems = violations(&[file("src/scan/z.rs", &["scan", "z"], text)]);
        assert!(
            problems.len() == 1 && problems[0].contains(import) && problems[0].contains("src/scan/z.rs"),
            "{text}: {problems:?}"
        );
    }
    let cycle = [
        file("src/compare.rs", &["compare"], "use crate::scan::Scan;"),
        file("src/scan.rs", &["scan"], "use crate::compare::branch;"),
    ];
    assert_eq!(violations(&cycle).len(), 2, "{:?}", violations(&cycle));
    let unknown = [file("src/extra.rs", &["extra"], "")];
    assert_eq!(violations(&unknown).len(), 1);
}
