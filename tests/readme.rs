//! The README and the CLI agree, and every command the README shows is run — here or by
//! `.ci/run` — so that they cannot drift apart again.
//!
//! - **Synopsis ↔ `--help`**: for every command, the options in the README's synopsis block
//!   are exactly the long options `aerostab COMMAND --help` lists (apart from the options
//!   the README documents once for all commands, [`GLOBAL_OPTIONS`]), and a positional
//!   argument is optional in the synopsis (`[CASE]`) exactly when clap's usage line says so.
//! - **Every synopsis line runs**: each line is run as written, every option included,
//!   placeholders replaced by small concrete values ([`concrete`]), outputs in a temporary
//!   folder that is also the working directory; it must exit 0.
//! - **Every other command** in a code span or block of the README is either run by
//!   `.ci/run` (found there verbatim, `aerostab` written as `cargo run --release --quiet --`),
//!   a synopsis-form line covered above, a mention of a command by name, or on the short
//!   [`NOT_RUN`] list with the reason.
//! - `reports/README.md`'s commands are the ones `reports/regenerate.sh` runs.

mod common;

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

use common::{run_binary, TempDir};

/// Options the README documents once, below the synopsis, for every command that runs analyses.
const GLOBAL_OPTIONS: &[&str] = &["--allow-long"];

/// Commands the README shows that no test runs, each with the reason.
const NOT_RUN: &[(&str, &str)] = &[
    (
        "cargo +nightly fuzz",
        "needs a nightly toolchain and cargo-fuzz, which a fresh machine does not have",
    ),
    (
        "bash reports/regenerate.sh",
        "rewrites the committed reports; its commands are checked against reports/README.md below",
    ),
    ("cargo install --path .", "installs into the user's cargo bin folder"),
    (
        "cargo build --release",
        "the build `cargo test --release` (in .ci/run) does, binary included",
    ),
    (
        "cargo doc --open",
        "opens a browser; the docs build is not part of the checks",
    ),
];

fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn read(path: &str) -> String {
    std::fs::read_to_string(repo().join(path)).unwrap_or_else(|e| panic!("{path}: {e}"))
}

/// The README's synopsis: the code block whose lines all start with `aerostab `.
fn synopsis() -> Vec<String> {
    let readme = read("README.md");
    let blocks = code_blocks(&readme);
    let block = blocks
        .iter()
        .find(|b| b.len() > 3 && b.iter().all(|l| l.starts_with("aerostab ")))
        .expect("README has a synopsis block of `aerostab …` lines");
    block
        .iter()
        .map(|l| l.split("   #").next().unwrap().trim().to_string())
        .collect()
}

/// The lines of every fenced code block.
fn code_blocks(markdown: &str) -> Vec<Vec<String>> {
    let mut blocks = vec![];
    let mut current: Option<Vec<String>> = None;
    for line in markdown.lines() {
        if line.trim_start().starts_with("```") {
            match current.take() {
                Some(b) => blocks.push(b),
                None => current = Some(vec![]),
            }
        } else if let Some(b) = current.as_mut() {
            b.push(line.trim().to_string());
        }
    }
    blocks
}

/// Inline code spans (`…`) outside fenced blocks.
fn code_spans(markdown: &str) -> Vec<String> {
    let mut spans = vec![];
    let mut in_block = false;
    for line in markdown.lines() {
        if line.trim_start().starts_with("```") {
            in_block = !in_block;
            continue;
        }
        if in_block {
            continue;
        }
        let parts: Vec<&str> = line.split('`').collect();
        for (k, p) in parts.iter().enumerate() {
            if k % 2 == 1 && k + 1 < parts.len() {
                spans.push(p.trim().to_string());
            }
        }
    }
    spans
}

fn long_options(tokens: &str) -> BTreeSet<String> {
    tokens
        .split(|c: char| c.is_whitespace() || c == '[' || c == ']' || c == '=')
        .filter(|t| t.starts_with("--") && t.len() > 2)
        .map(|t| t.trim_end_matches('…').to_string())
        .collect()
}

/// The long options of `aerostab COMMAND --help` and its usage line.
fn help(command: &str) -> (BTreeSet<String>, String) {
    let (code, out, err) = run_binary(&[command, "--help"], None);
    assert_eq!(code, 0, "aerostab {command} --help: {err}");
    let usage = out
        .lines()
        .find(|l| l.starts_with("Usage:"))
        .unwrap_or_else(|| panic!("no usage line in `aerostab {command} --help`"))
        .to_string();
    let options = out
        .lines()
        .map(str::trim_start)
        .filter(|l| l.starts_with('-'))
        .flat_map(|l| long_options(l.split("  ").next().unwrap_or("")))
        .filter(|o| o != "--help" && o != "--version")
        .collect();
    (options, usage)
}

#[test]
fn synopsis_lists_every_option_of_every_command_and_no_other() {
    let lines = synopsis();
    let mut commands: BTreeSet<String> = BTreeSet::new();
    for line in &lines {
        commands.insert(line.split_whitespace().nth(1).unwrap().to_string());
    }
    let (_, top, _) = run_binary(&["--help"], None);
    let cli_commands: BTreeSet<String> = top
        .lines()
        .skip_while(|l| !l.starts_with("Commands:"))
        .skip(1)
        .take_while(|l| l.starts_with("  "))
        .filter_map(|l| l.split_whitespace().next().map(str::to_string))
        .filter(|c| c != "help")
        .collect();
    assert_eq!(commands, cli_commands, "README synopsis commands vs `aerostab --help`");
    for command in &commands {
        let readme: BTreeSet<String> = lines
            .iter()
            .filter(|l| l.split_whitespace().nth(1) == Some(command.as_str()))
            .flat_map(|l| long_options(l))
            .collect();
        let (cli, usage) = help(command);
        let cli: BTreeSet<String> = cli
            .into_iter()
            .filter(|o| !GLOBAL_OPTIONS.contains(&o.as_str()))
            .collect();
        let missing: Vec<_> = cli.difference(&readme).collect();
        let extra: Vec<_> = readme.difference(&cli).collect();
        assert!(
            missing.is_empty() && extra.is_empty(),
            "`aerostab {command}`: options the README synopsis lacks {missing:?}, options it lists that the CLI lacks {extra:?}"
        );
        // Positionals: `[CASE]` in the README is optional exactly when clap shows `[CASE…]`.
        for line in lines
            .iter()
            .filter(|l| l.split_whitespace().nth(1) == Some(command.as_str()))
        {
            let positional = line.split_whitespace().nth(2).unwrap_or("");
            if positional.starts_with("--") || positional.is_empty() {
                continue;
            }
            let readme_optional = positional.starts_with('[');
            let cli_optional = !usage.contains('<');
            assert_eq!(
                readme_optional, cli_optional,
                "`aerostab {command}`: README shows `{positional}`, the CLI's usage is `{usage}`"
            );
        }
    }
    let readme = read("README.md");
    assert!(
        readme.contains("takes `--allow-long`"),
        "the README documents --allow-long for every command that runs analyses"
    );
}

/// A synopsis line made concrete: `[`…`]` groups kept (every option is exercised), the
/// placeholders replaced by small values, file and folder outputs put in `tmp`.
fn concrete(line: &str, tmp: &TempDir, k: usize) -> Vec<String> {
    let cleaned = line.replace(['[', ']'], " ").replace('…', " ");
    let tokens: Vec<&str> = cleaned.split_whitespace().skip(1).collect();
    let command = tokens[0];
    // `margins` needs a winch loop: the network case with a controller (g_base: unstable,
    // so the report is the short one) instead of the single-tether baseline.
    let network = command == "margins";
    let baseline = match network {
        true => repo().join("cases/lar-b-symmetric.json"),
        false => repo().join("cases/baseline.json"),
    }
    .to_string_lossy()
    .into_owned();
    let mut args = vec![command.to_string()];
    let mut previous = "";
    for &t in &tokens[1..] {
        let value = match t {
            "CASE" | "CASE|DIR" => baseline.clone(),
            "U" => "5".into(),
            "FILE" => tmp.path(&format!("out-{k}.json")),
            "FILE.npy" => tmp.path(&format!("out-{k}.npy")),
            "DIR" => tmp.path(&format!("dir-{k}")),
            "N" => "2".into(),
            "KEY=VALUE" if network => "control.gains=g_base".into(),
            "KEY=VALUE" => "tether.elements=10".into(),
            "NAME:KEY=VALUE," => "relative:aerostat.added_mass.form=relative".into(),
            "PATH=START:STOP:STEP" => "aerostat.attachment.pitch_deg=-5:-3:1".into(),
            "PATH2=" => "tether.length=280:300:20".into(),
            // `--wind …` in compare: a short range.
            _ if previous == "--wind" && t.starts_with("--") => {
                args.push("0:20:1".into());
                t.to_string()
            }
            // bench: the smallest counts (the timings are not the point here).
            _ if command == "bench" && previous == "--elements" => "10".into(),
            _ => t.to_string(),
        };
        previous = t;
        args.push(value);
    }
    if previous == "--wind" {
        args.push("0:20:1".into());
    }
    args
}

#[test]
fn every_synopsis_line_runs_as_written() {
    let tmp = TempDir::new("readme-synopsis");
    for (k, line) in synopsis().iter().enumerate() {
        let args = concrete(line, &tmp, k);
        let argv: Vec<&str> = args.iter().map(String::as_str).collect();
        let (code, out, err) = run_binary(&argv, Some(&tmp.0));
        // `check --fail-on-unstable` of the baseline fails (it is unstable in light wind):
        // exit 1 with the failing checks named is the line working as documented.
        let check_verdict = args[0] == "check" && code == 1 && out.contains("failed:");
        assert!(
            code == 0 || check_verdict,
            "README line `{line}` run as `aerostab {}`: exit {code}\n{out}\n{err}",
            args.join(" ")
        );
    }
    // `aerostab COMMAND --help` for every command.
    for line in synopsis() {
        let command = line.split_whitespace().nth(1).unwrap().to_string();
        assert_eq!(run_binary(&[&command, "--help"], None).0, 0);
    }
}

/// A command as `.ci/run` writes it.
fn ci_form(command: &str) -> String {
    command.replacen("aerostab ", "cargo run --release --quiet -- ", 1)
}

#[test]
fn every_other_readme_command_is_run_by_ci_or_listed_with_a_reason() {
    let readme = read("README.md");
    let ci = read(".ci/run");
    let synopsis = synopsis();
    let starts = ["aerostab ", "cargo ", "bash ", "python3 ", "cd "];
    let mut commands: Vec<String> = code_spans(&readme);
    for b in code_blocks(&readme) {
        commands.extend(b);
    }
    let mut unaccounted = vec![];
    for c in commands.iter().filter(|c| starts.iter().any(|s| c.starts_with(s))) {
        let c = c.as_str();
        let words: Vec<&str> = c.split_whitespace().collect();
        let mention = words.len() <= 2 && words[0] == "aerostab";
        let on_ci = ci.contains(c) || ci.contains(&ci_form(c));
        let in_synopsis = synopsis.iter().any(|l| l == c.split("   #").next().unwrap().trim());
        let placeholder = c == "aerostab COMMAND --help" || c == "cargo run --release -- COMMAND …";
        let listed = NOT_RUN.iter().any(|(p, _)| c.contains(p));
        // The main job: the first command of the README, run by the next test.
        let main_job = c == "cargo run --release -- sweep cases/baseline.json";
        if !(mention || on_ci || in_synopsis || placeholder || listed || main_job) {
            unaccounted.push(c.to_string());
        }
    }
    assert!(
        unaccounted.is_empty(),
        "README commands no test or CI step runs: {unaccounted:#?}"
    );
}

#[test]
fn the_main_job_writes_the_full_report() {
    let readme = read("README.md");
    let first = code_blocks(&readme)
        .into_iter()
        .next()
        .expect("README starts with a code block");
    assert_eq!(
        first,
        [
            "cargo run --release -- sweep cases/baseline.json",
            "cargo test --release"
        ]
    );
    let tmp = TempDir::new("readme-main-job");
    let out = tmp.path("baseline");
    let case = repo().join("cases/baseline.json");
    let (code, _, err) = run_binary(&["sweep", case.to_str().unwrap(), "--out", &out], Some(&tmp.0));
    assert_eq!(code, 0, "{err}");
    for file in ["index.html", "report.json", "modes.csv"] {
        assert!(Path::new(&out).join(file).is_file(), "the main job writes {file}");
    }
}

/// `$bin …` lines of regenerate.sh (continuations joined) in `aerostab …` form, without the
/// redirection of stdout.
fn regenerate_commands() -> Vec<String> {
    let script = read("reports/regenerate.sh").replace("\\\n", " ");
    script
        .lines()
        .map(str::trim)
        .filter(|l| l.starts_with("$bin "))
        .map(|l| {
            let l = l.split(" > ").next().unwrap();
            l.replacen("$bin", "aerostab", 1)
                .split_whitespace()
                .collect::<Vec<_>>()
                .join(" ")
        })
        .collect()
}

#[test]
fn reports_readme_commands_are_the_ones_regenerate_runs() {
    let readme = read("reports/README.md");
    let regenerate = regenerate_commands();
    let mut missing = vec![];
    for c in code_spans(&readme).into_iter().filter(|c| c.starts_with("aerostab ")) {
        let c = c.split_whitespace().collect::<Vec<_>>().join(" ");
        if c.contains("NAME") {
            // `aerostab sweep cases/NAME.json --out reports/NAME`: one folder per case.
            for entry in std::fs::read_dir(repo().join("cases")).unwrap() {
                let path = entry.unwrap().path();
                let name = path.file_stem().unwrap().to_string_lossy().into_owned();
                assert!(
                    repo().join("reports").join(&name).join("index.html").is_file(),
                    "reports/{name}/ (the sweep of cases/{name}.json) is committed"
                );
            }
            continue;
        }
        if !regenerate.contains(&c) {
            missing.push(c);
        }
    }
    assert!(
        missing.is_empty(),
        "reports/README.md commands regenerate.sh does not run: {missing:#?}"
    );
}
