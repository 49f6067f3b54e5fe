//! Gain and delay margins of the winch loop (issue 15, RESPONSE.md section 8), set B in the
//! symmetric configuration (`cases/lar-b-symmetric.json`) at U = 6 m/s:
//! - a stable gain set (k_p 0.5, k_i 0.1, k_d 0): an upper gain margin > 1 and a delay
//!   margin, each verified by fresh analyses of the case rebuilt from overrides (not the
//!   bisection's own retuned models) 1 % inside (stable) and outside (unstable);
//! - g_base (unstable nominal loop): the report says so, names the axial modes, gives the
//!   largest stable κ < 1 (verified the same way), and no delay margin;
//! - the margin is the crossing mode's σ = 0, which the loop transfer's eigenloci find to 1e-6;
//! - the CLI: a case without `control` exits 2 naming `control`; `--json` writes the
//!   contract's fields.

mod common;

use aerostab::analysis::analyze;
use aerostab::margins::margins;
use aerostab::model::parse_case;
use aerostab::trim::system::model_of;
use common::{run_binary, TempDir};

const WIND: f64 = 6.0;
const STABLE_GAINS: [&str; 3] = ["control.kp=0.5", "control.ki=0.1", "control.kd=0"];

fn case(overrides: &[String]) -> aerostab::model::Case {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/cases/lar-b-symmetric.json");
    let text = std::fs::read_to_string(path).expect("case file");
    parse_case(&text, "lar-b-symmetric.json", overrides).expect("valid case")
}

fn strings(overrides: &[&str]) -> Vec<String> {
    overrides.iter().map(|s| s.to_string()).collect()
}

/// The verdict of a fresh analysis of the case with `overrides`.
fn stable(overrides: &[String]) -> bool {
    let c = case(overrides);
    let model = model_of(&c).expect("model");
    analyze(&model, WIND, &c.settings).expect("analysis").stable()
}

/// The stable gain set with every gain scaled by κ, as overrides.
fn scaled(kappa: f64) -> Vec<String> {
    vec![
        format!("control.kp={}", 0.5 * kappa),
        format!("control.ki={}", 0.1 * kappa),
        "control.kd=0".into(),
    ]
}

#[test]
fn a_stable_loop_has_verified_gain_and_delay_margins() {
    let c = case(&strings(&STABLE_GAINS));
    let model = model_of(&c).expect("model");
    let m = margins(&model, WIND, &c.settings).expect("margins");
    assert!(m.nominal.stable && m.nominal.failing.is_empty());

    let up = m.gain_margin.upper.as_ref().expect("an upper gain margin");
    assert!(up.value > 1.0, "κ_up = {}", up.value);
    assert!(up.stable_side < up.unstable_side && up.unstable_side / up.stable_side - 1.0 <= 1e-3);
    assert!(up.inside.passed && up.outside.passed);
    let crossing = up.mode.as_ref().expect("the crossing mode");
    assert!(crossing.sigma > 0.0 && crossing.omega_d > 0.0, "{crossing:?}");
    assert!(
        stable(&scaled(0.99 * up.value)),
        "κ_up·0.99 = {} is stable",
        0.99 * up.value
    );
    assert!(
        !stable(&scaled(1.01 * up.value)),
        "κ_up·1.01 = {} is unstable",
        1.01 * up.value
    );

    // The σ = 0 refinement (RESPONSE.md §10 check 8): the eigenvalue margin and the loop
    // transfer's eigenloci crossing agree to 1e-6 (measured ~1e-9: both come from the same
    // central differences; the rest is the refinements' tolerances).
    assert!(
        matches!(up.refinement, aerostab::margins::refine::Refined::Root { .. }),
        "{:?}",
        up.refinement
    );
    let lt = m.loop_transfer.as_ref().expect("the loop transfer");
    let rel = lt.kappa_upper_relative_difference.expect("both κ_up");
    assert!(
        rel < 1e-6,
        "κ_up eigenvalues {} vs eigenloci {:?}: {rel}",
        up.value,
        lt.kappa_upper
    );
    assert_eq!(lt.kappa_upper_in_bracket, Some(true));

    // k_d = 0: scaling it alone changes nothing, so it has no margin and says why.
    assert!(m.per_gain.kd.upper.is_none() && m.per_gain.kd.lower.is_none());
    assert!(!m.per_gain.kd.notes.is_empty());
    // k_p alone: an upper margin of its own.
    assert!(m.per_gain.kp.upper.as_ref().is_some_and(|g| g.value > 1.0));

    let d = m.delay_margin.as_ref().expect("a delay margin");
    assert!(
        d.value > m.latency,
        "τ_L margin {} above the case's {}",
        d.value,
        m.latency
    );
    assert!(d.inside.passed && d.outside.passed);
    let with_latency = |t: f64| {
        let mut o = strings(&STABLE_GAINS);
        o.push(format!("control.latency={t}"));
        o
    };
    assert!(stable(&with_latency(0.99 * d.value)));
    assert!(!stable(&with_latency(1.01 * d.value)));
}

#[test]
fn an_unstable_nominal_loop_reports_its_modes_and_the_stable_gain_factor() {
    let c = case(&strings(&["control.gains=g_base"]));
    let model = model_of(&c).expect("model");
    let m = margins(&model, WIND, &c.settings).expect("margins");
    assert!(!m.nominal.stable);
    assert!(
        m.nominal
            .failing
            .iter()
            .any(|f| f.name.contains("axial") && f.omega_d > 5.0),
        "{:?}",
        m.nominal.failing
    );
    assert!(m.gain_margin.upper.is_none() && m.gain_margin.lower.is_none());
    let below = m.gain_margin.stable_below.as_ref().expect("a stable κ < 1");
    assert!(below.value < 1.0 && below.inside.passed && below.outside.passed);
    let g = |k: f64| {
        vec![
            format!("control.kp={}", 5.0 * k),
            format!("control.ki={}", 1.5 * k),
            format!("control.kd={}", 1.5 * k),
        ]
    };
    assert!(stable(&g(0.99 * below.value)));
    assert!(!stable(&g(1.01 * below.value)));
    assert!(m.delay_margin.is_none());
    assert!(m
        .delay_margin_note
        .as_deref()
        .is_some_and(|n| n.contains("stable nominal")));
}

#[test]
fn the_cli_refuses_a_case_without_control_and_writes_the_contract_json() {
    let tmp = TempDir::new("margins-cli");
    let case = concat!(env!("CARGO_MANIFEST_DIR"), "/cases/lar-b-symmetric.json");
    let (code, _, err) = run_binary(&["margins", case, "--wind", "6"], None);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("control"), "{err}");

    let json = tmp.path("margins.json");
    let mut args = vec!["margins", case, "--wind", "6", "--json", &json];
    for o in STABLE_GAINS {
        args.extend(["--set", o]);
    }
    let (code, out, err) = run_binary(&args, None);
    assert_eq!(code, 0, "{out}\n{err}");
    assert!(out.contains("nominal loop: STABLE"), "{out}");
    let v: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&json).expect("json")).expect("parses");
    let upper = &v["gain_margin"]["upper"];
    assert!(upper["value"].as_f64().is_some_and(|k| k > 1.0), "{upper}");
    assert!(upper["mode"]["name"].is_string() && upper["mode"]["omega_d"].is_number());
    assert!(upper["inside"]["stable"] == true && upper["outside"]["stable"] == false);
    assert!(v["gain_margin"]["lower"].is_null());
    assert!(v["delay_margin"]["value"].is_number() && v["delay_margin"]["mode"]["name"].is_string());
    for g in ["kp", "ki", "kd"] {
        assert!(v["per_gain"][g].get("upper").is_some() && v["per_gain"][g].get("lower").is_some());
    }
    assert_eq!(v["tolerance"].as_f64(), Some(1e-3));

    // An unstable nominal loop is still a report (exit 0), and says so.
    let (code, out, err) = run_binary(&["margins", case, "--wind", "6", "--set", "control.gains=g_base"], None);
    assert_eq!(code, 0, "{out}\n{err}");
    assert!(out.contains("UNSTABLE") && out.contains("axial"), "{out}");
}
