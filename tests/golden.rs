//! Golden outputs (issue 12, "Done when", first bullet): the `analyze --json` output of every
//! shipped single-tether case (`cases/*.json` without `network`) at U = 0, 1, 5, 10, 20 m/s, frozen in `tests/golden/` by
//! `tests/golden/regenerate.sh` before the layout redesign, compared field by field with what
//! the binary writes today.
//!
//! Format change (issue 13): `blocks` became a list of `{ "name", …the block's fields… }` in
//! block order (it was an object keyed by block name). The files were converted mechanically
//! by a Python one-off (each `"<kind>": {…}` entry → `{ "name": "<kind>", … }`, same order,
//! every value and every other byte untouched, checked by reloading both); the results did
//! not change. Block eigenvalue paths are now `blocks[i].eigenvalues[j]`.
//!
//! Contract: object keys, array lengths, strings, booleans, nulls and integers must be equal
//! exactly (a block's `eigenvalues` list is compared as a set: its order is the solver's
//! internal order, see `nearest_order`); numbers are compared with the named tolerance of their field's class (below).
//! Ignored: `tool.version` and any other `tool.*` field except `tool.name` (it changes with a
//! release, not with the results). `provenance.case_file` is compared exactly: the script and
//! this test both pass the case relative to the repository root (`cases/<name>.json`).
//!
//! Tolerances, each `|got − golden| ≤ max(rel·|golden|, abs)`:
//! - [`EXACT`] — echoes of the input (`case`, `settings`, `wind_speed`): they are not computed.
//! - [`TRIM`] — trim quantities (`trim.*`, `element_damping`, the reference periods, which are
//!   formulas of the trim tension): relative 1e-9, absolute 1e-12 for round-off zeros such as a
//!   fin angle of 1e-16°. The trim converges to a scaled residual of 1e-10 and below, so a
//!   reordering of floating-point operations moves it far less than 1e-9.
//! - [`RESIDUAL`] — convergence residuals (`trim.residual`, `trim.state_residual`,
//!   `trim.lateral_residual`, `trim.convex_stage.last_change`): round-off by construction (1e-18
//!   to 1e-8 in these files); absolute 1e-8: noise moves them freely below it, a trim that stops
//!   converging (settings.linearize.max_trim_residual = 1e-7) exceeds it.
//! - [`FD`] — the state matrix and everything derived from its eigen-analysis: eigenvalues, σ,
//!   ω, ζ, periods, times, energy shares, confidence, condition, `fd_uncertainty`,
//!   `state_matrix.step_error`, `coupling`: relative 1e-6 or absolute 1e-9, whichever is larger.
//!   Reason: the FD step study in these files (`fd_uncertainty` per mode, the change of the
//!   eigenvalue when the steps are halved, which bounds truncation plus round-off) is, over the
//!   932 modes that are not neutral, 2.1e-10 of |λ| at the median, 6.4e-8 at the 99th
//!   percentile and 4.1e-7 at most (all below 1e-6); a change of operation order perturbs A by
//!   round-off only (max|A_long,lat| ≈ 3e-10 absolute on max|A| ≈ 1e5), far inside the step
//!   study, so 1e-6 relative admits it and nothing the FD cannot resolve is called a change,
//!   while every printed digit (5 significant) is held. The absolute 1e-9 covers the round-off zeros (energy shares of 1e-27, couplings).
//!   The times `time_to_half` / `time_to_double` (ln 2/|σ|) carry σ's tolerance through:
//!   relative max(1e-6, 1e-9/|σ|). A slow decay at zero wind (σ ≈ 2e-6 1/s on a 32 rad/s
//!   harmonic) moves its t½ by 1e-4 relative when σ moves by 5e-10 — round-off of A, far
//!   inside σ's own bound (balancing the matrix before the eigen-solver did exactly that).
//! - [`NEUTRAL`] — every number of a mode whose golden stability is `neutral` (and a block
//!   eigenvalue of modulus ≤ settings.modes.max_neutral_uncertainty): the zero-wind yaw is a
//!   defective double zero (rigid rotation about the vertical); its eigenvalues (1e-9 … 2e-6
//!   1/s) are finite-difference noise with `fd_uncertainty` up to 3 × |λ| and eigenvector
//!   condition ≈ 9e5, so a round-off change moves them by about √(noise of A) ≈ 1e-5.
//!   Absolute settings.modes.max_neutral_uncertainty (1e-4: a mode is neutral only when
//!   |σ| ≤ neutral_rate or |σ| ≤ 10 × fd_uncertainty ≤ this bound, `modes::metrics`), relative
//!   1e-3. The stability string and the name of a neutral mode are still compared exactly.

mod common;

use std::path::{Path, PathBuf};

use serde_json::Value;

/// The wind speeds of the golden files (must match `speeds` in `tests/golden/regenerate.sh`).
const SPEEDS: [&str; 5] = ["0", "1", "5", "10", "20"];

/// How many differing paths a failure lists.
const SHOWN: usize = 12;

#[derive(Clone, Copy, Debug)]
struct Tolerance {
    name: &'static str,
    rel: f64,
    abs: f64,
}

const EXACT: Tolerance = Tolerance {
    name: "EXACT",
    rel: 0.0,
    abs: 0.0,
};
const TRIM: Tolerance = Tolerance {
    name: "TRIM",
    rel: 1e-9,
    abs: 1e-12,
};
const RESIDUAL: Tolerance = Tolerance {
    name: "RESIDUAL",
    rel: 0.0,
    abs: 1e-8,
};
const FD: Tolerance = Tolerance {
    name: "FD",
    rel: 1e-6,
    abs: 1e-9,
};
/// `abs` is replaced by the golden file's settings.modes.max_neutral_uncertainty.
const NEUTRAL: Tolerance = Tolerance {
    name: "NEUTRAL",
    rel: 1e-3,
    abs: 1e-4,
};

const RESIDUAL_PATHS: [&str; 4] = [
    "trim.residual",
    "trim.state_residual",
    "trim.lateral_residual",
    "trim.convex_stage.last_change",
];

/// The tolerance class of a numeric field, from its path and the golden document.
fn tolerance(path: &str, golden: &Value, neutral_bound: f64, number: f64) -> Tolerance {
    let neutral = Tolerance {
        abs: neutral_bound,
        ..NEUTRAL
    };
    if RESIDUAL_PATHS.contains(&path) {
        return RESIDUAL;
    }
    if path.starts_with("trim.")
        || path.starts_with("element_damping")
        || path.starts_with("references")
        || path.contains(".reference.")
    {
        return TRIM;
    }
    if let Some(rest) = path.strip_prefix("modes[") {
        let index: usize = rest[..rest.find(']').expect("index closes")]
            .parse()
            .expect("mode index");
        let stability = golden["modes"][index]["stability"].as_str();
        if stability == Some("neutral") {
            return neutral;
        }
        // t½, t×2 = ln 2/|σ|: σ's own FD tolerance, max(1e-6 |σ|, 1e-9), carried through.
        let sigma = golden["modes"][index]["sigma"].as_f64().map(f64::abs);
        return match sigma {
            Some(sigma) if path.ends_with(".time_to_half") || path.ends_with(".time_to_double") => Tolerance {
                name: "FD (through σ)",
                rel: FD.rel.max(FD.abs / sigma),
                abs: FD.abs,
            },
            _ => FD,
        };
    }
    if path.starts_with("blocks[") && path.contains(".eigenvalues[") {
        // The golden pair's modulus decides; `number` is one of its parts.
        let pair_path = &path[..path.rfind('[').expect("pair index")];
        let modulus = lookup(golden, pair_path)
            .and_then(Value::as_array)
            .map(|p| p.iter().filter_map(Value::as_f64).map(|x| x * x).sum::<f64>().sqrt())
            .unwrap_or(number.abs());
        return if modulus <= neutral_bound { neutral } else { FD };
    }
    if path.starts_with("state_matrix.") || path.starts_with("coupling.") {
        return FD;
    }
    EXACT
}

/// The value at a dotted path with `[i]` indices (as built by [`compare`]).
fn lookup<'a>(root: &'a Value, path: &str) -> Option<&'a Value> {
    let mut v = root;
    for part in path.split('.') {
        let (key, indices) = match part.find('[') {
            Some(i) => (&part[..i], &part[i..]),
            None => (part, ""),
        };
        if !key.is_empty() {
            v = v.get(key)?;
        }
        for index in indices.split('[').filter(|s| !s.is_empty()) {
            v = v.get(index.trim_end_matches(']').parse::<usize>().ok()?)?;
        }
    }
    Some(v)
}

fn ignored(path: &str) -> bool {
    path.starts_with("tool.") && path != "tool.name"
}

struct Ctx<'a> {
    golden: &'a Value,
    neutral_bound: f64,
    diffs: Vec<String>,
}

fn join(path: &str, key: &str) -> String {
    if path.is_empty() {
        key.to_string()
    } else {
        format!("{path}.{key}")
    }
}

/// A block's eigenvalue list in the golden list's order: each golden [re, im] takes the
/// nearest unused one. The list's order is the eigen-solver's internal (Schur) order, which
/// carries no meaning and changes with any change of the solver's arithmetic (balancing the
/// matrix first reordered it); the values are compared after the pairing as before.
fn nearest_order(got: &[Value], want: &[Value]) -> Vec<Value> {
    let pair = |v: &Value| -> (f64, f64) {
        let a = v.as_array().expect("an eigenvalue is [re, im]");
        (a[0].as_f64().expect("re"), a[1].as_f64().expect("im"))
    };
    let mut unused: Vec<&Value> = got.iter().collect();
    want.iter()
        .map(|w| {
            let (wr, wi) = pair(w);
            let k = (0..unused.len())
                .min_by(|&a, &b| {
                    let d = |v: &Value| {
                        let (r, i) = pair(v);
                        (r - wr).hypot(i - wi)
                    };
                    d(unused[a]).total_cmp(&d(unused[b])).then(a.cmp(&b))
                })
                .expect("equal lengths");
            unused.swap_remove(k).clone()
        })
        .collect()
}

fn compare(ctx: &mut Ctx, path: &str, got: &Value, want: &Value) {
    if ignored(path) {
        return;
    }
    match (got, want) {
        (Value::Object(g), Value::Object(w)) => {
            let gk: Vec<&String> = g.keys().collect();
            let wk: Vec<&String> = w.keys().collect();
            if gk != wk {
                ctx.diffs.push(format!("{path}: keys {gk:?} != golden {wk:?}"));
                return;
            }
            for (k, wv) in w {
                compare(ctx, &join(path, k), &g[k], wv);
            }
        }
        (Value::Array(g), Value::Array(w)) => {
            if g.len() != w.len() {
                ctx.diffs
                    .push(format!("{path}: length {} != golden {}", g.len(), w.len()));
                return;
            }
            let matched;
            let g = if path.starts_with("blocks[") && path.ends_with(".eigenvalues") {
                matched = nearest_order(g, w);
                &matched
            } else {
                g
            };
            for (i, (gv, wv)) in g.iter().zip(w).enumerate() {
                compare(ctx, &format!("{path}[{i}]"), gv, wv);
            }
        }
        (Value::Number(g), Value::Number(w)) if w.is_f64() || g.is_f64() => {
            let (gf, wf) = (g.as_f64().expect("finite"), w.as_f64().expect("finite"));
            let tol = tolerance(path, ctx.golden, ctx.neutral_bound, wf);
            let bound = (tol.rel * wf.abs()).max(tol.abs);
            if (gf - wf).abs() > bound || !gf.is_finite() {
                ctx.diffs.push(format!(
                    "{path}: got {gf:e}, golden {wf:e} (|Δ| = {:.3e} > {bound:.3e}, tolerance {})",
                    (gf - wf).abs(),
                    tol.name
                ));
            }
        }
        _ => {
            if got != want {
                ctx.diffs.push(format!("{path}: got {got}, golden {want}"));
            }
        }
    }
}

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn read_json(path: &Path) -> Value {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("cannot read {}: {e}", path.display()));
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("{} is not JSON: {e}", path.display()))
}

fn shipped_cases() -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(root().join("cases"))
        .expect("cases/ lists")
        .map(|e| e.expect("entry").path())
        .filter(|p| p.extension().is_some_and(|x| x == "json"))
        // The single-tether cases: this file guards their results through the layout
        // redesign; network cases (with a `network` section) have their own tests
        // (tests/network_*.rs).
        .filter(|p| {
            let text = std::fs::read_to_string(p).expect("case reads");
            let case: serde_json::Value = serde_json::from_str(&text).expect("case is JSON");
            case.get("network").is_none()
        })
        .map(|p| p.file_stem().expect("stem").to_string_lossy().into_owned())
        .collect();
    names.sort();
    names
}

#[test]
fn every_shipped_case_matches_its_golden_outputs() {
    let cases = shipped_cases();
    assert!(cases.len() >= 6, "expected the shipped cases, found {cases:?}");
    let tmp = common::TempDir::new("golden");
    let mut failures = Vec::new();
    let mut compared = 0;
    for case in &cases {
        for u in SPEEDS {
            let file = format!("{case}_U{u}.json");
            let golden_path = root().join("tests/golden").join(&file);
            assert!(
                golden_path.exists(),
                "missing golden file {} (run tests/golden/regenerate.sh only if results are meant to change)",
                golden_path.display()
            );
            let out = tmp.path(&file);
            let case_arg = format!("cases/{case}.json");
            let (code, _, stderr) =
                common::run_binary(&["analyze", &case_arg, "--wind", u, "--json", &out], Some(&root()));
            assert_eq!(code, 0, "analyze {case_arg} --wind {u} failed: {stderr}");
            let golden = read_json(&golden_path);
            let got = read_json(Path::new(&out));
            let neutral_bound = golden["settings"]["modes"]["max_neutral_uncertainty"]
                .as_f64()
                .expect("golden settings carry max_neutral_uncertainty");
            let mut ctx = Ctx {
                golden: &golden,
                neutral_bound,
                diffs: Vec::new(),
            };
            compare(&mut ctx, "", &got, &golden);
            compared += 1;
            if !ctx.diffs.is_empty() {
                let n = ctx.diffs.len();
                let shown: Vec<String> = ctx.diffs.into_iter().take(SHOWN).collect();
                failures.push(format!(
                    "{file}: {n} differing fields, first:\n  {}",
                    shown.join("\n  ")
                ));
            }
        }
    }
    assert_eq!(compared, cases.len() * SPEEDS.len());
    assert!(failures.is_empty(), "golden outputs differ:\n{}", failures.join("\n"));
}

/// The comparison itself can fail: a number moved beyond its class's tolerance, a changed
/// string and a missing key are each reported with the path and both values.
#[test]
fn the_comparison_reports_differences_with_paths() {
    let golden = read_json(&root().join("tests/golden/baseline_U5.json"));
    let mut got = golden.clone();
    let sigma = golden["modes"][0]["sigma"].as_f64().unwrap();
    got["modes"][0]["sigma"] = Value::from(sigma * (1.0 + 1e-5));
    got["trim"]["top_tension"] = Value::from(golden["trim"]["top_tension"].as_f64().unwrap() * (1.0 + 1e-8));
    got["modes"][1]["name"] = Value::from("renamed");
    got["coupling"].as_object_mut().unwrap().remove("relative");
    got["tool"]["version"] = Value::from("9.9.9");
    let mut ctx = Ctx {
        golden: &golden,
        neutral_bound: 1e-4,
        diffs: Vec::new(),
    };
    compare(&mut ctx, "", &got, &golden);
    let all = ctx.diffs.join("\n");
    assert_eq!(ctx.diffs.len(), 4, "{all}");
    assert!(
        all.contains("modes[0].sigma: got") && all.contains("tolerance FD"),
        "{all}"
    );
    assert!(
        all.contains("trim.top_tension: got") && all.contains("tolerance TRIM"),
        "{all}"
    );
    assert!(all.contains("modes[1].name: got \"renamed\", golden"), "{all}");
    assert!(all.contains("coupling: keys"), "{all}");
    // Within tolerance passes.
    let mut close = golden.clone();
    close["modes"][0]["sigma"] = Value::from(sigma * (1.0 + 1e-7));
    let mut ctx = Ctx {
        golden: &golden,
        neutral_bound: 1e-4,
        diffs: Vec::new(),
    };
    compare(&mut ctx, "", &close, &golden);
    assert!(ctx.diffs.is_empty(), "{:?}", ctx.diffs);
}
