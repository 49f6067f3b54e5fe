//! The nonlinear Monte Carlo in turbulence against the linear covariance (RESPONSE.md
//! check 12, `src/simulate/turbulence.rs`), on the baseline at 10 m/s with 5 elements
//! (41 augmented states, h = 4.5 ms, burn-in 5 × 95.5 s of the lateral pendulum).
//!
//! One run of 12 antithetic records × 300 s at I_u = 0.01 is shared by the statistical
//! tests; a short one at I_u = 0.01 and 0.08 (same seeds) by the growth, scaling and
//! reproducibility tests.

mod common;

use std::sync::OnceLock;

use aerostab::analysis::{analyze, Analysis};
use aerostab::model::{Case, Model};
use aerostab::simulate::turbulence::{monte_carlo, MonteCarlo, MonteCarloSettings};

/// The paired difference rms_nl/rms_lin − 1 at I_u = 0.01 stays below this: RESPONSE.md
/// check 12's "< 1 %" [choice]. Its expectation and (with the antithetic pairs) its
/// sampling error are O(I_u²): the nonlinear part is ≤ 5 % of the rms here, so ~0.1 %.
const PAIRED_LIMIT: f64 = 0.01;
/// ... and within this many standard errors of the second-order size nl_part² (the
/// nonlinear part's mean square over the linear one, `⟨q²⟩/⟨y²⟩`, what the antithetic
/// pair leaves of a quadratic part q). The pairs make the estimate precise enough to
/// resolve that true second-order difference (aerostat.x: +0.035 % ± 0.007 % against
/// nl_part² = 0.22 %; aerostat.z: −0.10 % ± 0.03 %), so "a few standard errors of zero"
/// alone would be wrong.
const PAIRED_SES: f64 = 3.0;
/// The linear simulation's rms agrees with the Lyapunov rms within this many standard
/// errors plus the discretization bias (the exact discrete covariance of the RK4 scheme
/// with zero-order-held noise, at most 3e-7 in rms here).
const LINEAR_SES: f64 = 3.0;
/// The nonlinear part sqrt(⟨(y_nl − y_lin)²⟩/⟨y_lin²⟩) is first order in I_u: 8× from
/// 0.01 to 0.08 if quadratic terms dominate. At least this factor (room for the higher
/// order terms and the stall of the fins at 0.08).
const GROWTH_FACTOR: f64 = 4.0;
/// Every linear rms scales exactly with I_u: Lyapunov, and the linear simulation on the
/// same noise (B_n ∝ σ exactly; round-off of the filter gains and the sums).
const SCALING_TOL: f64 = 1e-9;

fn setup() -> (Case, Model, Analysis) {
    let (case, model) = common::baseline(&["tether.elements=5"]);
    let a = analyze(&model, 10.0, &case.settings).expect("analysis");
    (case, model, a)
}

fn shared() -> &'static MonteCarlo {
    static RUN: OnceLock<MonteCarlo> = OnceLock::new();
    RUN.get_or_init(|| {
        let (case, model, a) = setup();
        let settings = MonteCarloSettings {
            records: 12,
            duration: 300.0,
            interval: 0.1,
            seed: 1,
            intensities: vec![0.01],
        };
        let t = std::time::Instant::now();
        let mc = monte_carlo(&case, &model, &a, &settings).expect("the Monte Carlo runs");
        eprintln!(
            "12 records × 300 s: {:.1} s wall, {:.3e} state-steps, h = {:.4e} s, burn-in {} s ({})",
            t.elapsed().as_secs_f64(),
            mc.work,
            mc.step,
            mc.burn_in.seconds,
            mc.burn_in.slowest
        );
        mc
    })
}

#[test]
fn at_one_percent_the_nonlinear_rms_matches_the_linear_one() {
    let mc = shared();
    let run = &mc.runs[0];
    assert_eq!(run.intensity, 0.01);
    for o in &run.outputs {
        let d = o.paired_difference.expect("every baseline output is excited");
        eprintln!(
            "{:<22} paired {:+.4} % ± {:.4} % (SE)   nl part {:.3} %",
            o.name,
            100.0 * d.value,
            100.0 * d.standard_error,
            100.0 * o.normalized_difference.unwrap().value
        );
        assert!(
            d.value.abs() < PAIRED_LIMIT,
            "{}: paired difference {:e}",
            o.name,
            d.value
        );
        assert!(
            d.value.abs() < PAIRED_SES * d.standard_error + o.normalized_difference.unwrap().value.powi(2),
            "{}: paired difference {:e} is {:.1} standard errors ({:e})",
            o.name,
            d.value,
            d.value.abs() / d.standard_error,
            d.standard_error
        );
    }
}

#[test]
fn the_linear_simulation_matches_the_lyapunov_covariance() {
    let mc = shared();
    for run in &mc.runs {
        for o in &run.outputs {
            let bias = o.discretization_bias.expect("excited");
            assert!(bias.abs() < 1e-6, "{}: bias {bias:e}", o.name);
            let l = o.linear_rms;
            let allowed = LINEAR_SES * l.standard_error + bias.abs() * o.lyapunov_rms;
            eprintln!(
                "I_u = {} {:<22} linear {:.5} ± {:.5} (SE) vs Lyapunov {:.5}: {:.2} SE",
                run.intensity,
                o.name,
                l.value,
                l.standard_error,
                o.lyapunov_rms,
                (l.value - o.lyapunov_rms).abs() / l.standard_error
            );
            assert!(
                (l.value - o.lyapunov_rms).abs() <= allowed,
                "{} at I_u = {}: linear rms {} ± {} (SE) vs Lyapunov {}",
                o.name,
                run.intensity,
                l.value,
                l.standard_error,
                o.lyapunov_rms
            );
        }
    }
}

#[test]
fn linear_rms_scale_exactly_and_the_nonlinear_part_grows_with_intensity() {
    let mc = two_intensities();
    let (low, high) = (&mc.runs[0], &mc.runs[1]);
    let ratio = high.intensity / low.intensity;
    for (k, (a, b)) in low.outputs.iter().zip(&high.outputs).enumerate() {
        assert!(
            (b.lyapunov_rms / a.lyapunov_rms / ratio - 1.0).abs() < SCALING_TOL,
            "{}",
            a.name
        );
        assert!(
            (b.linear_rms.value / a.linear_rms.value / ratio - 1.0).abs() < SCALING_TOL,
            "{}: the linear simulation on the same noise scales with I_u",
            a.name
        );
        let (na, nb) = (a.normalized_difference.unwrap(), b.normalized_difference.unwrap());
        eprintln!(
            "{:<22} nl part {:.3} % → {:.3} % (× {:.2}); mean diff {:.4e} → {:.4e}",
            a.name,
            100.0 * na.value,
            100.0 * nb.value,
            nb.value / na.value,
            a.mean_difference.value,
            b.mean_difference.value
        );
        assert!(
            nb.value > GROWTH_FACTOR * na.value,
            "{}: {} → {}",
            a.name,
            na.value,
            nb.value
        );
        assert_eq!(mc.grows(k), Some(true));
    }
}

fn small(seed: u64) -> MonteCarloSettings {
    MonteCarloSettings {
        records: 2,
        duration: 60.0,
        interval: 0.1,
        seed,
        intensities: vec![0.01, 0.08],
    }
}

fn on(threads: usize, seed: u64) -> MonteCarlo {
    let (case, model, a) = setup();
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap()
        .install(|| monte_carlo(&case, &model, &a, &small(seed)).unwrap())
}

/// Seed 7 on two threads.
fn two_intensities() -> &'static MonteCarlo {
    static RUN: OnceLock<MonteCarlo> = OnceLock::new();
    RUN.get_or_init(|| on(2, 7))
}

fn json(mc: &MonteCarlo) -> String {
    serde_json::to_string(mc).unwrap()
}

#[test]
fn same_seed_same_numbers_on_any_thread_count_other_seed_other_numbers() {
    let one = on(1, 7);
    let two = two_intensities();
    assert_eq!(json(&one), json(two), "seed 7 on 1 and 2 threads");
    let other = MonteCarlo {
        runs: vec![],
        ..one.clone()
    };
    assert_ne!(json(&one), json(&other), "the comparison sees the runs");
    let (case, model, a) = setup();
    let other = monte_carlo(
        &case,
        &model,
        &a,
        &MonteCarloSettings {
            seed: 8,
            duration: 5.0,
            intensities: vec![0.01],
            ..small(8)
        },
    )
    .unwrap();
    let one = monte_carlo(
        &case,
        &model,
        &a,
        &MonteCarloSettings {
            seed: 7,
            duration: 5.0,
            intensities: vec![0.01],
            ..small(7)
        },
    )
    .unwrap();
    assert_ne!(json(&one), json(&other), "seeds 7 and 8");
    let (x, y) = (&one.runs[0].outputs[0], &other.runs[0].outputs[0]);
    assert_ne!(x.linear_rms.value, y.linear_rms.value);
    assert_ne!(x.nonlinear_rms.value, y.nonlinear_rms.value);
}
