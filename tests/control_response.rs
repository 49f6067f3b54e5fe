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
