//! The Monte Carlo of the maxima of a closed-loop response (RESPONSE.md section 9, issue 15):
//! set B symmetric (`cases/lar-b-symmetric.json`) at U = 6 m/s with k_p 0.5, k_i 0.1, k_d 0.
//!
//! - it runs (the work cap once refused it: Δt from the fastest retained mode, an overdamped
//!   tether axial mode at |λ| ≈ 29 1/s, gave 11666 steps of an 80-state subsystem), with Δt
//!   from the outputs' bandwidth (`response::mc_step`);
//! - the sampling loss it predicts, `(ω_y Δt)²/24`, and the gap it measures from 2Δt to Δt
//!   are small;
//! - where Rice's formula also applies with many crossings (the winch speeds and powers,
//!   2ν₀T ≈ 50), the Monte Carlo's E[max] agrees with it.

use aerostab::analysis::analyze;
use aerostab::model::parse_case;
use aerostab::response::mc_step::{MAX_STEP, STEP_RESOLUTION};
use aerostab::response::{respond, Response, Status};
use aerostab::trim::system::model_of;

fn closed_loop() -> Response {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/cases/lar-b-symmetric.json");
    let text = std::fs::read_to_string(path).expect("case file");
    let overrides: Vec<String> = [
        "control.kp=0.5",
        "control.ki=0.1",
        "control.kd=0",
        "vortex_shedding.sensitivity=false",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    let case = parse_case(&text, "lar-b-symmetric.json", &overrides).expect("valid case");
    let model = model_of(&case).expect("model");
    let a = analyze(&model, 6.0, &case.settings).expect("analysis");
    let r = respond(&case, &model, &a).expect("response");
    assert_eq!(r.status, Status::Stationary);
    r
}

#[test]
fn the_closed_loop_maxima_run_with_a_step_from_the_outputs_bandwidth() {
    let r = closed_loop();
    let m = r.maxima.as_ref().expect("a Monte Carlo of the maxima");
    assert_eq!(m.skipped, None, "the Monte Carlo ran");
    let step = m.step.as_ref().expect("its step");
    // Δt = min(0.05 s, 0.2/ω_y), ω_y the largest σ_ẏ/σ_y of an output with a finite rate.
    let fastest = r
        .outputs
        .iter()
        .filter_map(|o| match o.rate_rms {
            Some(rate) if o.rms.is_finite() && o.rms > 0.0 => Some(rate / o.rms),
            _ => None,
        })
        .fold(0.0, f64::max);
    assert!(fastest > 0.0);
    assert_eq!(step.bandwidth, Some(fastest));
    assert_eq!(m.dt, (STEP_RESOLUTION / fastest).min(MAX_STEP));
    assert_eq!(m.steps, (r.duration / m.dt).round() as usize);
    // At most (0.2)²/24 of a peak is missed, and the measured gap from 2Δt to Δt (a bound of
    // the loss for the outputs with a finite rate) is below 1 % (measured: 0.28 %, the winch
    // power, which rides on the overdamped axial modes).
    assert!(step.predicted_loss <= STEP_RESOLUTION.powi(2) / 24.0);
    let gap = m.gap_smooth.as_ref().expect("a smooth output's gap");
    assert!(gap.relative >= 0.0 && gap.relative < 0.01, "{gap:?}");
    // Every output that moves has a band, the winch outputs included.
    for o in r.outputs.iter().filter(|o| o.rms.is_finite() && o.rms > 0.0) {
        let band = o.monte_carlo.unwrap_or_else(|| panic!("{} has no band", o.name));
        assert!(band.p5 <= band.median && band.median <= band.p95, "{}", o.name);
        assert!(o.expected_max.is_some(), "{}", o.name);
    }
    for mag in &r.magnitudes {
        assert!(mag.expected_max.is_some(), "{}", mag.name);
    }
}

/// Rice/Davenport against the Monte Carlo where 2ν₀T ≥ 40 (the winch speeds and powers of
/// the three tethers, 2ν₀T = 48–56). Davenport's Gumbel law with Poisson crossings
/// overestimates by a few % at 2ν₀T ≈ 50 (its next term is O(1/ln ν₀T), and crossings of a
/// narrow-band process cluster), the Monte Carlo's mean of 200 records carries ≈ 1 %
/// sampling error and its median sits below the mean by ≈ 0.21σ/√(2 ln 2ν₀T) ≈ 2.5 % of the
/// maximum. Measured (seed 1): means 1.4–3.5 % below Rice, medians 3–4.5 %. Mean within 6 %,
/// median within 8 %.
#[test]
fn the_monte_carlo_agrees_with_rice_on_the_winch_outputs() {
    let r = closed_loop();
    let mut compared = 0;
    for o in &r.outputs {
        let (Some(nu0), Some("rice"), Some(rice), Some(band)) = (
            o.zero_crossing_rate,
            o.expected_max_method,
            o.expected_max,
            o.monte_carlo,
        ) else {
            continue;
        };
        if 2.0 * nu0 * r.duration < 40.0 {
            continue;
        }
        compared += 1;
        let (mean, median) = (band.mean / rice - 1.0, band.median / rice - 1.0);
        println!("{}: Rice {rice}, MC mean {:+.3}, median {:+.3}", o.name, mean, median);
        assert!(mean.abs() <= 0.06, "{}: mean {} vs Rice {rice}", o.name, band.mean);
        assert!(
            median.abs() <= 0.08,
            "{}: median {} vs Rice {rice}",
            o.name,
            band.median
        );
    }
    assert!(compared >= 6, "the winch speed and power of three tethers: {compared}");
}
