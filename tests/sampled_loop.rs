//! The exact sampled-data model of the winch loop (issue 15, RESPONSE.md section 7(b), check
//! 10.8), set B symmetric (`cases/lar-b-symmetric.json`) at U = 6 m/s with the stable gains
//! k_p 0.5, k_i 0.1, k_d 0:
//! - every gain zero: the discrete plant eigenvalues are exp(λ T_s) of the passive A_p's,
//!   and the rest are the controller's exact zeros;
//! - τ_L = 0, T_s → 0: the sampled loop's s → the continuous loop's eigenvalue, the error
//!   falling linearly in T_s;
//! - Padé order 1 → 2 converges toward the sampled eigenvalues at the effective delay
//!   τ_L + T_s (and the loop without delay is farther than both);
//! - Φ_cl's propagation agrees with the nonlinear run of the sampled controller at the
//!   sample instants;
//! - the CLI: `analyze --json` has the `sampled_loop` section and its verdict; `simulate`
//!   says it runs the sampled controller.

mod common;

use aerostab::analysis::{analyze, Analysis};
use aerostab::margins::plant::Plant;
use aerostab::margins::sampled::{at, loop_at, SampledAnalysis};
use aerostab::model::{parse_case, Case, Model};
use aerostab::simulate::{sampled::simulate_sampled, Perturbation};
use aerostab::trim::system::model_of;
use common::{run_binary, TempDir};
use nalgebra::Complex;

const WIND: f64 = 6.0;
const CASE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/cases/lar-b-symmetric.json");

fn build(overrides: &[&str]) -> (Case, Model, Analysis) {
    let text = std::fs::read_to_string(CASE).expect("case file");
    let mut o: Vec<String> = ["control.kp=0.5", "control.ki=0.1", "control.kd=0"]
        .iter()
        .map(|s| s.to_string())
        .collect();
    o.extend(overrides.iter().map(|s| s.to_string()));
    let case = parse_case(&text, "lar-b-symmetric.json", &o).expect("valid case");
    let model = model_of(&case).expect("model");
    let a = analyze(&model, WIND, &case.settings).expect("analysis");
    (case, model, a)
}

fn sampled(overrides: &[&str]) -> (SampledAnalysis, Analysis) {
    let mut o = vec!["control.delay_model=sampled"];
    o.extend_from_slice(overrides);
    let (case, model, a) = build(&o);
    let s = at(&model, &a, &case.settings)
        .expect("a controller")
        .expect("sampled loop");
    (s, a)
}

/// Every eigenvalue of a continuous analysis.
fn continuous(a: &Analysis) -> Vec<Complex<f64>> {
    a.blocks.iter().flat_map(|b| b.eigenvalues.iter().copied()).collect()
}

/// The `count` dominant sampled s (the least-damped oscillatory ones, ζ smallest; resolved,
/// below half the Nyquist frequency) and their largest distance to the nearest of `to`.
fn distance(s: &SampledAnalysis, to: &[Complex<f64>], count: usize) -> f64 {
    let mut dominant: Vec<(f64, Complex<f64>)> = s
        .modes
        .iter()
        .filter(|m| m.resolved && !m.aliased)
        .filter_map(|m| Some((m.zeta?, m.s()?)))
        .filter(|(_, z)| z.im > 0.0 && z.im < 0.5 * s.nyquist)
        .collect();
    dominant.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.im.total_cmp(&b.1.im)));
    let dominant: Vec<Complex<f64>> = dominant.into_iter().map(|(_, z)| z).collect();
    dominant
        .iter()
        .take(count)
        .map(|z| to.iter().map(|l| (z - l).norm()).fold(f64::INFINITY, f64::min))
        .fold(0.0, f64::max)
}

#[test]
fn zero_gains_give_the_passive_plant_exponentials_and_exact_zeros() {
    let (case, model, a) = build(&["control.delay_model=sampled", "control.kp=0", "control.ki=0"]);
    let plant = Plant::at(&model, &a, &case.settings).expect("plant");
    let l = loop_at(&model, &a, &case.settings).expect("loop");
    let s = SampledAnalysis::of(&l, case.settings.modes.neutral_rate, &[]).expect("eigenvalues");
    let t = l.period;
    let lambda = aerostab::modes::eigen::eigenvalues(&plant.a).expect("A_p eigenvalues");
    assert_eq!(s.eigenvalues.len(), lambda.len() + 3 + 3 * l.shift());
    let mut used = vec![false; s.eigenvalues.len()];
    let mut worst = 0.0_f64;
    for lam in &lambda {
        let z = (lam * t).exp();
        let (k, d) = s
            .eigenvalues
            .iter()
            .enumerate()
            .filter(|(k, _)| !used[*k])
            .map(|(k, w)| (k, (w - z).norm()))
            .min_by(|x, y| x.1.total_cmp(&y.1).then(x.0.cmp(&y.0)))
            .expect("one left");
        used[k] = true;
        worst = worst.max(d / z.norm().max(1.0));
    }
    assert!(
        worst <= 1e-9,
        "exp(λ T_s) against the discrete eigenvalues: worst {worst:e}"
    );
    // The rest: the pay-outs' deadbeat ΔL_{k+1} = 0 and the register's shift, exact zeros
    // (defective: round-off ~√ε).
    let rest: Vec<f64> = s
        .eigenvalues
        .iter()
        .zip(&used)
        .filter(|(_, u)| !**u)
        .map(|(z, _)| z.norm())
        .collect();
    assert_eq!(rest.len(), 3 + 3 * l.shift());
    assert!(rest.iter().all(|z| *z <= 1e-6), "the controller's zeros: {rest:?}");
}

#[test]
fn the_sampled_loop_tends_to_the_continuous_loop_as_the_period_shrinks() {
    let (_, _, none) = build(&["control.delay_model=none"]);
    let target = none
        .blocks
        .iter()
        .filter_map(|b| b.least_damped())
        .min_by(|a, b| a.metrics.zeta.unwrap().total_cmp(&b.metrics.zeta.unwrap()))
        .expect("a least-damped mode");
    let lambda = Complex::new(target.eigenvalue[0], target.eigenvalue[1]);
    let mut rows = vec![];
    for rate in ["10", "33.333333333333336", "100", "333.3333333333333"] {
        let (s, _) = sampled(&["control.latency=0", &format!("control.update_rate_hz={rate}")]);
        assert_eq!(s.shift, 0);
        let nearest = s
            .modes
            .iter()
            .filter_map(|m| m.s())
            .map(|z| (z - lambda).norm())
            .fold(f64::INFINITY, f64::min);
        rows.push((s.period, nearest));
    }
    let shown = format!("{} λ = {lambda}: (T_s, |s − λ|) = {rows:?}", target.name);
    println!("{shown}");
    assert!(rows.windows(2).all(|w| w[1].1 < w[0].1), "{shown}");
    // Linear in T_s: the error per period is about constant (within a factor 2 over 30×).
    let slopes: Vec<f64> = rows.iter().map(|(t, e)| e / t).collect();
    let (lo, hi) = slopes
        .iter()
        .fold((f64::INFINITY, 0.0_f64), |(l, h), s| (l.min(*s), h.max(*s)));
    assert!(hi / lo < 2.0, "{shown}; error/T_s = {slopes:?}");
    assert!(rows[3].1 < 0.01 * lambda.norm(), "{shown}");
}

#[test]
fn pade_orders_converge_toward_the_sampled_loop_at_its_effective_delay() {
    // τ_L = 0.1 s, T_s = 0.1 s: the speed command's effective delay is τ_L + T_s = 0.2 s,
    // the Padé loops' τ = latency + T_s/2, so latency 0.15 s gives τ = 0.2 s.
    let (s, _) = sampled(&[]);
    let count = 4;
    let pade = |order: &str, latency: &str| {
        let (_, _, a) = build(&[
            "control.delay_model=pade",
            &format!("control.pade_order={order}"),
            &format!("control.latency={latency}"),
        ]);
        distance(&s, &continuous(&a), count)
    };
    let first = pade("1", "0.15");
    let second = pade("2", "0.15");
    let half_period = pade("2", "0.1");
    let (_, _, none) = build(&["control.delay_model=none"]);
    let without = distance(&s, &continuous(&none), count);
    let shown = format!(
        "distance of the {count} dominant sampled s [1/s]: pade(1) τ = 0.2 s {first:.4}, pade(2) τ = 0.2 s {second:.4}, pade(2) τ = τ_L + T_s/2 = 0.15 s {half_period:.4}, no delay {without:.4}"
    );
    println!("{shown}");
    assert!(second < first, "{shown}");
    assert!(without > first && without > second, "{shown}");
    assert!(second < half_period, "τ_L + T_s is the better comparator: {shown}");
}

#[test]
fn the_discrete_propagation_matches_the_nonlinear_sampled_run() {
    let (case, model, a) = build(&["control.delay_model=sampled"]);
    // 1 cm and 1 mrad on the aerostat: nonlinear terms ~1e-4 of the linear ones.
    let p = Perturbation {
        phi: 0.0,
        theta: 0.0,
        psi: 0.0,
        ..Perturbation::THESIS.scaled(0.1)
    };
    let run = simulate_sampled(&model, &a, &case.settings, p, 20.0).expect("run");
    assert_eq!(run.times.len(), 201);
    assert_eq!(run.shift, 1);
    let peak = run
        .payload_linear
        .iter()
        .map(|r| r.iter().map(|v| v * v).sum::<f64>().sqrt())
        .fold(0.0, f64::max);
    assert!(peak > 1e-4, "P moves: peak {peak:e} m");
    // 2 %: the nonlinear terms (1e-4 here), RK4 (h|λ|max ≤ 1) and the plant's finite
    // differences (~1e-6) are far below it; a wrong hold, delay or sign is O(1).
    assert!(
        run.payload_agreement < 0.02,
        "P's position: relative RMS difference {:.3e}",
        run.payload_agreement
    );
    let payouts = run.payout_agreement.expect("the winches move");
    assert!(payouts < 0.02, "pay-outs: relative RMS difference {payouts:.3e}");
    println!(
        "sampled run: P {:.3e}, pay-outs {payouts:.3e} (h = {:.3e} s, {} steps per period)",
        run.payload_agreement, run.step, run.substeps
    );
}

#[test]
fn cli_reports_the_sampled_loop() {
    let dir = TempDir::new("sampled-loop-cli");
    let json = dir.path("a.json");
    let sets = [
        "--set",
        "control.kp=0.5",
        "--set",
        "control.ki=0.1",
        "--set",
        "control.kd=0",
        "--set",
        "control.delay_model=sampled",
    ];
    let mut args = vec!["analyze", CASE, "--wind", "6", "--json", &json];
    args.extend(sets);
    let (code, text, err) = run_binary(&args, None);
    assert_eq!(code, 0, "{err}");
    assert!(
        text.contains("Sampled-data loop") && text.contains("verdict: stable"),
        "{text}"
    );
    let v: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&json).expect("json")).expect("parses");
    let s = &v["sampled_loop"];
    assert_eq!(s["shift"], 1);
    assert_eq!(s["stable"], true);
    assert_eq!(v["stable"], s["stable"]);
    assert_eq!(v["closed_loop"]["delay_model"], "sampled");
    assert!(s["modes"].as_array().is_some_and(|m| !m.is_empty()));

    let out = dir.path("sim");
    let mut args = vec![
        "simulate",
        CASE,
        "--wind",
        "6",
        "--duration",
        "5",
        "--perturb",
        "x=0.01,y=0.01,z=0.01",
    ];
    args.extend(sets);
    let (code, text, err) = run_binary(&args, None);
    assert_eq!(code, 0, "{err}");
    assert!(text.contains("sampled controller"), "{text}");
    // Text only: a report folder is refused before the work, naming the field.
    args.extend(["--out", &out]);
    let (code, _, err) = run_binary(&args, None);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("control.delay_model") && err.contains("--out"), "{err}");
    assert!(!std::path::Path::new(&out).exists());
    // The commands without a sampled route refuse it rather than use the companion.
    let mut response = vec!["response", CASE, "--wind", "6"];
    response.extend(sets);
    let (code, _, err) = run_binary(&response, None);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("control.delay_model") && err.contains("response"), "{err}");
}

/// The latency enters as d = round(τ_L/T_s) whole samples: 0.14 s and 0.1 s are the same
/// loop (d = 1, stable), 0.16 s is d = 2, unstable (the margins' sampled delay margin on
/// this case is d·T_s = 0.1 s), in the payload's swing near 5 rad/s.
#[test]
fn latency_counts_in_whole_samples() {
    let (one, _) = sampled(&[]);
    let (rounded, _) = sampled(&["control.latency=0.14"]);
    assert_eq!((one.shift, rounded.shift), (1, 1));
    assert!(one.stable && rounded.stable);
    assert!((one.spectral_radius - rounded.spectral_radius).abs() < 1e-12);
    let (two, _) = sampled(&["control.latency=0.16"]);
    assert_eq!(two.shift, 2);
    assert!(!two.stable, "d = 2: {:?}", two.least_damped);
    let failing: Vec<&str> = two
        .modes
        .iter()
        .filter(|m| m.stability == aerostab::modes::Stability::Unstable)
        .map(|m| m.name.as_str())
        .collect();
    // The payload's two swings lie 0.1 rad/s apart: which name the nearest companion mode
    // gives each is not asserted, only that the payload fails.
    assert!(
        !failing.is_empty() && failing.iter().all(|n| n.starts_with("payload.")),
        "{failing:?}"
    );
}
