//! The closed-loop gust response (RESPONSE.md sections 6.2, 9 and 10.7): set B symmetric
//! (`cases/lar-b-symmetric.json`) at U = 6 m/s with k_p 0.5, k_i 0.1, k_d 0 by overrides.
//!
//! - the winch outputs (pay-out, speed, power) of every tether, finite, tethers 2 and 3
//!   equal (mirror symmetry);
//! - the linear power: rms of T̄ L̇ = T̄ × rms of L̇;
//! - the speed's variance (its row c_ΔL A_a) equals the pay-out's rate variance read by the
//!   covariance's own rate machinery ((C A_a) P (C A_a)ᵀ);
//! - all gains zero: the closed loop is the passive system, every mechanical ratio is 1;
//! - the integral control lowers payload.out_of_plane (ratio < 1).

use aerostab::analysis::analyze;
use aerostab::model::parse_case;
use aerostab::response::passive_ratio::PassiveOutcome;
use aerostab::response::{respond, OutputStatistics, Response, Status};
use aerostab::trim::system::model_of;

const WIND: f64 = 6.0;
const GAINS: [&str; 3] = ["control.kp=0.5", "control.ki=0.1", "control.kd=0"];

fn response(overrides: &[&str]) -> Response {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/cases/lar-b-symmetric.json");
    let text = std::fs::read_to_string(path).expect("case file");
    let mut o: Vec<String> = overrides.iter().map(|s| s.to_string()).collect();
    o.push("vortex_shedding.sensitivity=false".into());
    let case = parse_case(&text, "lar-b-symmetric.json", &o).expect("valid case");
    let model = model_of(&case).expect("model");
    let a = analyze(&model, WIND, &case.settings).expect("analysis");
    let r = respond(&case, &model, &a).expect("response");
    assert_eq!(r.status, Status::Stationary);
    r
}

fn output<'a>(r: &'a Response, name: &str) -> &'a OutputStatistics {
    r.outputs
        .iter()
        .find(|o| o.name == name)
        .unwrap_or_else(|| panic!("no output {name}"))
}

fn relative(a: f64, b: f64) -> f64 {
    (a - b).abs() / a.abs().max(b.abs())
}

#[test]
fn the_winch_outputs_are_finite_symmetric_and_linear() {
    let r = response(&GAINS);
    for j in 1..=3 {
        for (tail, unit) in [("payout", "m"), ("winch_speed", "m/s"), ("winch_power", "W")] {
            let o = output(&r, &format!("tether{j}.{tail}"));
            assert_eq!(o.unit, unit);
            assert!(o.rms.is_finite() && o.rms > 0.0, "{} rms {}", o.name, o.rms);
            assert!(o.mean.is_finite());
            let p = o.passive.expect("a controlled response compares every output");
            assert_eq!((p.passive_rms, p.ratio_to_passive), (None, None), "{}", o.name);
        }
        // The rates are 0 at the rest state.
        assert_eq!(output(&r, &format!("tether{j}.winch_speed")).mean, 0.0);
        assert_eq!(output(&r, &format!("tether{j}.winch_power")).mean, 0.0);
        // Linear power: T̄ σ(L̇), T̄ the winch tension at the trim.
        let tension = output(&r, &format!("tether{j}.tension")).mean;
        let speed = output(&r, &format!("tether{j}.winch_speed")).rms;
        let power = output(&r, &format!("tether{j}.winch_power")).rms;
        assert!(
            relative(power, tension * speed) < 1e-12,
            "tether{j}: P_rms {power} vs T̄ σ(L̇) {}",
            tension * speed
        );
        // The speed's variance is the pay-out's rate variance (C A_a) P (C A_a)ᵀ.
        let rate = output(&r, &format!("tether{j}.payout"))
            .rate_rms
            .expect("the ideal PID's pay-out rate is finite");
        assert!(
            relative(speed.powi(2), rate.powi(2)) < 1e-6,
            "tether{j}: σ²(L̇) {} vs the pay-out's rate variance {}",
            speed.powi(2),
            rate.powi(2)
        );
    }
    // The pay-out's mean is the static ΔL*.
    let passive = r.passive.as_ref().expect("the passive comparison");
    assert_eq!(passive.outcome, PassiveOutcome::Stationary);
    for j in 1..=3 {
        let mean = output(&r, &format!("tether{j}.payout")).mean;
        assert!((mean - passive.payouts[j - 1]).abs() < 1e-12, "tether{j}: {mean}");
    }
    for tail in ["payout", "winch_speed", "winch_power"] {
        let (a, b) = (
            output(&r, &format!("tether2.{tail}")),
            output(&r, &format!("tether3.{tail}")),
        );
        assert!(relative(a.rms, b.rms) < 1e-6, "{tail}: {} vs {}", a.rms, b.rms);
    }
    // Integral control lowers the out-of-plane error (measured 0.0276 m vs 0.0602 m).
    let e = output(&r, "payload.out_of_plane");
    let ratio = e.passive.and_then(|p| p.ratio_to_passive).expect("a ratio");
    assert!(ratio < 1.0, "payload.out_of_plane ratio {ratio}");
    assert!((ratio - e.rms / e.passive.unwrap().passive_rms.unwrap()).abs() < 1e-15);
}

#[test]
fn with_all_gains_zero_every_mechanical_ratio_is_one() {
    let r = response(&["control.kp=0", "control.ki=0", "control.kd=0"]);
    let passive = r.passive.as_ref().expect("the passive comparison");
    assert_eq!(passive.outcome, PassiveOutcome::Stationary);
    assert!(passive.payouts.iter().all(|p| *p == 0.0), "{:?}", passive.payouts);
    let mut compared = 0;
    for o in &r.outputs {
        let p = o.passive.expect("every output is compared");
        if o.name.contains("payout") || o.name.contains("winch_") {
            assert_eq!(p.passive_rms, None, "{}", o.name);
            continue;
        }
        let ratio = p.ratio_to_passive.unwrap_or_else(|| panic!("{}: no ratio", o.name));
        assert!((ratio - 1.0).abs() < 1e-9, "{}: ratio {ratio}", o.name);
        compared += 1;
    }
    assert!(compared >= 14, "{compared} mechanical outputs");
    // Gains zero: no pay-out moves.
    for j in 1..=3 {
        assert_eq!(output(&r, &format!("tether{j}.payout")).rms, 0.0);
    }
}

/// `linearize_outputs` no longer evaluates the nonlinear winch speed at the 2N + 1 points only
/// for `rate_rows` to overwrite its rows: the rows after `rate_rows` are bit for bit those of
/// the former route (the central difference of `evaluate` over every output, winch speeds and
/// powers included, then `rate_rows`), and the thrown-away rows of the former route were the
/// same derivative to finite-difference accuracy.
#[test]
fn the_output_rows_are_those_of_the_former_route() {
    use aerostab::response::outputs::{evaluate, outputs, rate_rows};
    let r = response(&GAINS);
    let system = r.system.as_ref().expect("the linear system");
    let aug = &system.augmented;
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/cases/lar-b-symmetric.json");
    let text = std::fs::read_to_string(path).expect("case file");
    let o: Vec<String> = GAINS.iter().map(|s| s.to_string()).collect();
    let case = parse_case(&text, "lar-b-symmetric.json", &o).expect("valid case");
    let model = model_of(&case).expect("model");
    let a = analyze(&model, WIND, &case.settings).expect("analysis");
    let focal = aerostab::analysis::payload::focal_frame(&case);
    let (list, _) = outputs(&aug.model, focal.as_ref());
    // The former route.
    let steps = aerostab::linearize::fd::steps(aug.model.layout(), &case.settings.linearize, 1.0);
    let mut loads = Default::default();
    let mut means = evaluate(&aug.model, &a.damping, WIND, &list, &aug.state, &mut loads);
    let n = aug.state.len();
    let mut c = nalgebra::DMatrix::zeros(list.len(), n);
    let mut z = aug.state.clone();
    for j in 0..n {
        z[j] = aug.state[j] + steps[j];
        let plus = evaluate(&aug.model, &a.damping, WIND, &list, &z, &mut loads);
        z[j] = aug.state[j] - steps[j];
        let minus = evaluate(&aug.model, &a.damping, WIND, &list, &z, &mut loads);
        z[j] = aug.state[j];
        for i in 0..list.len() {
            c[(i, j)] = (plus[i] - minus[i]) / (2.0 * steps[j]);
        }
    }
    let thrown_away = c.clone();
    rate_rows(&list, &mut means, &mut c, &aug.a, Some(&aug.noise), 1e-9);
    assert_eq!(c, system.c, "the rows after rate_rows are the same, bit for bit");
    for (k, o) in r.outputs.iter().enumerate() {
        assert_eq!(o.mean, means[k], "{}", o.name);
    }
    // What was thrown away: the same derivative (∇ΔL·A + ∇²ΔL·f(z*), f(z*) = 0) to the
    // differences' accuracy.
    let mut rates = 0;
    for (k, out) in list.iter().enumerate() {
        if !(out.name.ends_with("winch_speed") || out.name.ends_with("winch_power")) {
            continue;
        }
        rates += 1;
        let scale = system.c.row(k).abs().max();
        let diff = (thrown_away.row(k) - system.c.row(k)).abs().max();
        assert!(diff <= 1e-3 * scale, "{}: {diff} of {scale}", out.name);
    }
    assert_eq!(rates, 6);
}
