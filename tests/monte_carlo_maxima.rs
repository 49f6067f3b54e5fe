//! The linear Monte Carlo of maxima: the discrete system's factors, the records' covariance
//! against P, Davenport's expected maximum, exact scaling, reproducibility, refusals.

mod monte_carlo_support;

use std::f64::consts::PI;

use aerostab::response::monte_carlo::{
    discrete_system, expm, run, Magnitude, MonteCarloError, MonteCarloMaxima, MonteCarloProblem, WORK_CAP_FLOPS,
};
use monte_carlo_support::{oscillators, relative_error, rotated};
use nalgebra::DMatrix;

/// Two oscillators in rotated coordinates: a 4-state process whose P has off-diagonal terms.
fn four_states() -> (DMatrix<f64>, DMatrix<f64>) {
    let (a, p) = oscillators(&[1.0, 2.5], &[0.1, 0.3], 2.0);
    rotated(&a, &p, 21)
}

/// The states themselves and three sums, so that the variances of the outputs check every
/// entry of P (diagonal and off-diagonal).
fn four_state_outputs() -> DMatrix<f64> {
    let mut c = DMatrix::zeros(7, 4);
    c.view_mut((0, 0), (4, 4)).fill_with_identity();
    c[(4, 0)] = 1.0;
    c[(4, 1)] = 1.0;
    c[(5, 0)] = 1.0;
    c[(5, 2)] = -1.0;
    c[(6, 1)] = 1.0;
    c[(6, 3)] = 1.0;
    c
}

/// Φ, L and the factor of P reproduce their matrices; Q_d is positive semidefinite up to
/// round-off for a well-scaled process.
#[test]
fn discrete_system_factors_reproduce_q_d_and_p() {
    const FACTOR: f64 = 1e-12; // eigen-decomposition round-off of a well-conditioned 4×4
    let (a, p) = four_states();
    let system = discrete_system(&a, &p, 0.05).unwrap();
    let l = &system.noise_factor;
    let f = &system.initial_factor;
    assert!(relative_error(&(l * l.transpose()), &system.q_d) <= FACTOR);
    assert!(relative_error(&(f * f.transpose()), &p) <= FACTOR);
    assert!(
        relative_error(&system.phi, &expm(&(&a * 0.05)).unwrap()) == 0.0,
        "Φ is expm(AΔt)"
    );
    assert!(system.clipped_fraction < 1e-12, "clipped {}", system.clipped_fraction);
    assert_eq!(system.initial_clipped_fraction, 0.0);
    // A semidefinite P (a state with no variance, e.g. a deterministic one) still factors.
    let a1 = DMatrix::from_row_slice(2, 2, &[-1.0, 0.0, 0.0, -2.0]);
    let p1 = DMatrix::from_row_slice(2, 2, &[0.5, 0.0, 0.0, 0.0]);
    let system = discrete_system(&a1, &p1, 0.1).unwrap();
    assert_eq!(
        system.initial_factor.ncols(),
        1,
        "the zero eigenvalue's column is dropped"
    );
}

#[test]
fn an_unstable_or_marginal_a_is_not_hurwitz() {
    let p = DMatrix::<f64>::identity(2, 2);
    for a in [
        DMatrix::from_row_slice(2, 2, &[0.1, 0.0, 0.0, -1.0]),
        DMatrix::zeros(2, 2),
    ] {
        let result = discrete_system(&a, &p, 0.05);
        assert!(matches!(result, Err(MonteCarloError::NotHurwitz { .. })), "{result:?}");
    }
    // A stable A with a P that is not its stationary covariance: Q_d is negative definite.
    let a = DMatrix::<f64>::identity(2, 2) * -1.0;
    let result = discrete_system(&a, &(DMatrix::identity(2, 2) * -1.0), 0.05);
    assert!(
        matches!(result, Err(MonteCarloError::NotCovariance { what: "Q_d", .. })),
        "{result:?}"
    );
}

/// The exact autocovariance `γ(k) = c Φ^k P cᵀ` of an output, k = 0 … n − 1.
fn autocovariance(phi: &DMatrix<f64>, p: &DMatrix<f64>, c: &DMatrix<f64>, n: usize) -> Vec<f64> {
    let mut x = p * c.transpose(); // Φ^k P cᵀ
    (0..n)
        .map(|_| {
            let g = (c * &x)[(0, 0)];
            x = phi * &x;
            g
        })
        .collect()
}

/// The sample variance of every output over all records and samples equals `c P cᵀ` within
/// 4.5 standard errors. The standard error of a sample variance of a Gaussian process with
/// n correlated samples is `sqrt((2/n) Σ_{|k|<n} (1 − |k|/n) γ(k)²)` (Bartlett 1946); the
/// records are independent, so it divides by √records. Long records check the stepping
/// (`Q_d`, `L`); records of one step check the start `z₀ ~ N(0, P)`.
#[test]
fn records_have_the_stationary_covariance() {
    check_covariance(400.0, 50, 7);
    check_covariance(0.05, 20_000, 8);
}

fn check_covariance(duration: f64, records: usize, seed: u64) {
    let (a, p) = four_states();
    let c = four_state_outputs();
    let dt = 0.05;
    let problem = MonteCarloProblem {
        records,
        ..MonteCarloProblem::new(&a, &p, &c, dt, duration, seed)
    };
    let result = run(&problem).unwrap();
    let n = result.steps + 1;
    let phi = expm(&(&a * dt)).unwrap();
    println!(
        "N = {records} records × {n} samples = {} samples per output",
        records * n
    );
    for i in 0..c.nrows() {
        let ci = c.rows(i, 1).into_owned();
        let variance = (&ci * &p * ci.transpose())[(0, 0)];
        let gamma = autocovariance(&phi, &p, &ci, n);
        let sum: f64 = gamma[0] * gamma[0]
            + 2.0
                * gamma[1..]
                    .iter()
                    .enumerate()
                    .map(|(k, g)| (1.0 - (k + 1) as f64 / n as f64) * g * g)
                    .sum::<f64>();
        let standard_error = (2.0 * sum / n as f64 / records as f64).sqrt();
        let sample = result.output_std[i] * result.output_std[i];
        let bound = 4.5 * standard_error;
        println!(
            "output {i}: sample variance {sample:.5}, c P cᵀ {variance:.5}, difference {:.5}, standard error {standard_error:.5}, bound {bound:.5}",
            sample - variance
        );
        assert!(
            (sample - variance).abs() <= bound,
            "output {i}: {sample} against {variance} ± {bound}"
        );
    }
}

/// Davenport's expected maximum of |y| over T: `σ(√(2 ln 2ν₀T) + 0.5772/√(2 ln 2ν₀T))`.
fn davenport(sigma: f64, nu0: f64, t: f64) -> f64 {
    let x = (2.0 * (2.0 * nu0 * t).ln()).sqrt();
    sigma * (x + 0.5772 / x)
}

/// An oscillator with ω = 2π rad/s (ν₀ = σ_ẏ/(2πσ_y) = 1 Hz exactly), ζ = 0.2, over T = 200 s:
/// 2ν₀T = 400 crossings. The median and mean of the sampled maxima agree with Davenport within
/// 5 %: his asymptotic (Gumbel) formula with Poisson crossings is itself good to ~2–3 % at
/// 2ν₀T = 400 (its next term is O(1/ln ν₀T)), and a moderately damped oscillator's crossings
/// cluster slightly (envelope), lowering the maximum; the median of a Gumbel law lies below
/// its mean by (0.5772 − 0.3665)σ/√(2 ln 2ν₀T) ≈ 1.7 %; and sampling at Δt = 0.01 s (100
/// samples a period) misses at most 1 − cos(ωΔt/2) = 0.05 % of a peak. Measured (seed 3):
/// median 3.588σ, mean 3.603σ against 3.628σ (−1.1 %, −0.7 %).
#[test]
fn median_maximum_agrees_with_davenport_and_grows_with_duration() {
    const DAVENPORT: f64 = 0.05;
    let omega = 2.0 * PI;
    let (a, p) = oscillators(&[omega], &[0.2], 1.0);
    let c = DMatrix::from_row_slice(1, 2, &[1.0, 0.0]);
    let sigma = p[(0, 0)].sqrt();
    let nu0 = (p[(1, 1)] / p[(0, 0)]).sqrt() / (2.0 * PI);
    let mut previous: Option<MonteCarloMaxima> = None;
    for t in [25.0, 200.0] {
        let result = run(&MonteCarloProblem::new(&a, &p, &c, 0.01, t, 3)).unwrap();
        let band = result.outputs[0];
        let expected = davenport(sigma, nu0, t);
        println!(
            "T = {t} s, 2ν₀T = {:.0}: median {:.4}σ, mean {:.4}σ, 5–95 % {:.3}σ–{:.3}σ; Davenport {:.4}σ",
            2.0 * nu0 * t,
            band.median / sigma,
            band.mean / sigma,
            band.p5 / sigma,
            band.p95 / sigma,
            expected / sigma
        );
        if 2.0 * nu0 * t >= 200.0 {
            assert!(
                (band.median / expected - 1.0).abs() <= DAVENPORT,
                "median {} vs {expected}",
                band.median
            );
            assert!(
                (band.mean / expected - 1.0).abs() <= DAVENPORT,
                "mean {} vs {expected}",
                band.mean
            );
        }
        if let Some(shorter) = previous {
            let s = shorter.outputs[0];
            assert!(
                band.mean > s.mean && band.median > s.median,
                "longer records have larger maxima"
            );
            let grown = band.mean / s.mean;
            let expected_growth = davenport(sigma, nu0, t) / davenport(sigma, nu0, 25.0);
            assert!(
                (grown / expected_growth - 1.0).abs() <= DAVENPORT,
                "growth {grown} vs {expected_growth}"
            );
        }
        previous = Some(result);
    }
}

/// Four times P doubles every scalar band and standard deviation bit for bit (all
/// operations commute with scaling by a power of two), and a zero-mean magnitude with it.
/// (Doubling P multiplies them by √2, which is not exact in floating point.)
#[test]
fn scaling_p_by_four_doubles_every_band_exactly() {
    let (a, p) = four_states();
    let c = four_state_outputs();
    let magnitudes = [Magnitude {
        rows: vec![0, 1, 2],
        mean: vec![0.0; 3],
    }];
    let base = MonteCarloProblem {
        magnitudes: &magnitudes,
        records: 40,
        ..MonteCarloProblem::new(&a, &p, &c, 0.05, 30.0, 9)
    };
    let one = run(&base).unwrap();
    let p4 = &p * 4.0;
    let four = run(&MonteCarloProblem { p: &p4, ..base.clone() }).unwrap();
    for (x, y) in one
        .outputs
        .iter()
        .chain(&one.magnitudes)
        .zip(four.outputs.iter().chain(&four.magnitudes))
    {
        assert_eq!(
            (2.0 * x.median, 2.0 * x.p5, 2.0 * x.p95, 2.0 * x.mean),
            (y.median, y.p5, y.p95, y.mean)
        );
    }
    for (x, y) in one.output_std.iter().zip(&four.output_std) {
        assert_eq!(2.0 * x, *y);
    }
    let p2 = &p * 2.0;
    let two = run(&MonteCarloProblem { p: &p2, ..base }).unwrap();
    for (x, y) in one.outputs.iter().zip(&two.outputs) {
        assert!(
            (y.median / x.median - 2.0_f64.sqrt()).abs() < 1e-12,
            "2P scales by √2 to round-off"
        );
    }
}

#[test]
fn same_seed_same_bits_different_seed_different_numbers() {
    let (a, p) = four_states();
    let c = four_state_outputs();
    let magnitudes = [Magnitude {
        rows: vec![0, 4],
        mean: vec![0.3, -0.1],
    }];
    let problem = MonteCarloProblem {
        magnitudes: &magnitudes,
        records: 30,
        ..MonteCarloProblem::new(&a, &p, &c, 0.05, 20.0, 42)
    };
    let first = run(&problem).unwrap();
    assert_eq!(first, run(&problem).unwrap(), "the same seed gives the same bits");
    // One thread or several: records are combined in record order.
    let pool = rayon::ThreadPoolBuilder::new().num_threads(1).build().unwrap();
    assert_eq!(
        first,
        pool.install(|| run(&problem)).unwrap(),
        "the thread count does not matter"
    );
    let other = run(&MonteCarloProblem { seed: 43, ..problem }).unwrap();
    assert_ne!(
        first.outputs[0].median, other.outputs[0].median,
        "a different seed gives different records"
    );
}

/// Pinned bits of one small run: the same seed must give these numbers on every machine
/// (own generator and logarithm, products in a fixed order). A deliberate change of the
/// algorithm (generator, sampler, order of draws) changes them: then re-pin.
#[test]
fn pinned_numbers_for_a_fixed_seed() {
    let (a, p) = oscillators(&[2.0], &[0.1], 1.0);
    let c = DMatrix::from_row_slice(1, 2, &[1.0, 0.0]);
    let result = run(&MonteCarloProblem {
        records: 10,
        ..MonteCarloProblem::new(&a, &p, &c, 0.1, 10.0, 2024)
    })
    .unwrap();
    let band = result.outputs[0];
    let bits = [
        band.median.to_bits(),
        band.p5.to_bits(),
        band.p95.to_bits(),
        result.output_std[0].to_bits(),
    ];
    println!(
        "{bits:#x?} = {:?}",
        [band.median, band.p5, band.p95, result.output_std[0]]
    );
    assert_eq!(bits, PINNED);
}
/// median 1.1773104386224484, p5 0.5868256223882511, p95 1.9445183890458382, std 0.6058916700722993.
const PINNED: [u64; 4] = [
    0x3ff2d6437871f71e,
    0x3fe2c746871398a6,
    0x3fff1cbf5076c27a,
    0x3fe36376ed7c239d,
];

/// A magnitude of one zero-mean output is that output's |y| bit for bit (`√(y²) = |y|` in
/// IEEE arithmetic); of an output and its copy, √2 times it.
#[test]
fn magnitudes_against_scalar_outputs() {
    let (a, p) = four_states();
    let mut c = four_state_outputs();
    c = c.insert_row(7, 0.0);
    let row0 = c.row(0).into_owned();
    c.set_row(7, &row0);
    let magnitudes = [
        Magnitude {
            rows: vec![2],
            mean: vec![0.0],
        },
        Magnitude {
            rows: vec![0, 7],
            mean: vec![0.0, 0.0],
        },
        Magnitude {
            rows: vec![1],
            mean: vec![100.0],
        },
    ];
    let problem = MonteCarloProblem {
        magnitudes: &magnitudes,
        records: 40,
        ..MonteCarloProblem::new(&a, &p, &c, 0.05, 30.0, 5)
    };
    let result = run(&problem).unwrap();
    assert_eq!(result.magnitudes[0], result.outputs[2]);
    let (m, s) = (result.magnitudes[1], result.outputs[0]);
    for (x, y) in [(m.median, s.median), (m.p5, s.p5), (m.p95, s.p95), (m.mean, s.mean)] {
        assert!((x / y - 2.0_f64.sqrt()).abs() < 1e-15 * 4.0, "{x} vs √2 × {y}");
    }
    // A large mean: ‖100 + y‖ = 100 + y, whose maximum lies between 100 and 100 + max|y|.
    let big = result.magnitudes[2];
    assert!(big.p5 > 100.0 && big.p95 <= 100.0 + result.outputs[1].p95 + 1e-12);
}

#[test]
fn bad_magnitudes_and_inputs_are_refused() {
    let (a, p) = four_states();
    let c = four_state_outputs();
    let cases: [(Vec<usize>, Vec<f64>, &str); 4] = [
        (vec![], vec![], "no rows"),
        (vec![0, 1], vec![0.0], "2 rows but 1 mean"),
        (vec![7], vec![0.0], "row 7 is not an output"),
        (vec![0], vec![f64::NAN], "not finite"),
    ];
    for (rows, mean, text) in cases {
        let magnitudes = [Magnitude { rows, mean }];
        let result = run(&MonteCarloProblem {
            magnitudes: &magnitudes,
            ..MonteCarloProblem::new(&a, &p, &c, 0.05, 1.0, 1)
        });
        let message = result.expect_err("refused").to_string();
        assert!(
            message.starts_with("magnitude 0:") && message.contains(text),
            "{message}"
        );
    }
    let base = MonteCarloProblem::new(&a, &p, &c, 0.05, 1.0, 1);
    let mut nan_a = a.clone();
    nan_a[(3, 1)] = f64::NAN;
    let err = run(&MonteCarloProblem {
        a: &nan_a,
        ..base.clone()
    })
    .unwrap_err();
    assert!(
        matches!(
            err,
            MonteCarloError::NonFiniteInput {
                what: "A",
                row: 3,
                column: 1,
                ..
            }
        ),
        "{err}"
    );
    let mut nan_p = p.clone();
    nan_p[(0, 0)] = f64::INFINITY;
    let err = run(&MonteCarloProblem {
        p: &nan_p,
        ..base.clone()
    })
    .unwrap_err();
    assert!(
        matches!(err, MonteCarloError::NonFiniteInput { what: "P", .. }),
        "{err}"
    );
    let mut nan_c = c.clone();
    nan_c[(6, 3)] = f64::NAN;
    let err = run(&MonteCarloProblem {
        c: &nan_c,
        ..base.clone()
    })
    .unwrap_err();
    assert!(
        matches!(
            err,
            MonteCarloError::NonFiniteInput {
                what: "C",
                row: 6,
                column: 3,
                ..
            }
        ),
        "{err}"
    );
    for dt in [0.0, -0.1, f64::NAN] {
        assert!(matches!(
            run(&MonteCarloProblem { dt, ..base.clone() }),
            Err(MonteCarloError::BadDt { .. })
        ));
    }
    for duration in [0.0, f64::INFINITY] {
        let result = run(&MonteCarloProblem {
            duration,
            ..base.clone()
        });
        assert!(matches!(result, Err(MonteCarloError::BadDuration { .. })));
    }
    assert!(matches!(
        run(&MonteCarloProblem {
            records: 0,
            ..base.clone()
        }),
        Err(MonteCarloError::NoRecords)
    ));
    let wide = DMatrix::zeros(2, 5);
    assert!(matches!(
        run(&MonteCarloProblem {
            c: &wide,
            ..base.clone()
        }),
        Err(MonteCarloError::Shape { what: "C", .. })
    ));
    let empty = DMatrix::<f64>::zeros(0, 0);
    let none = DMatrix::<f64>::zeros(1, 0);
    let err = run(&MonteCarloProblem {
        a: &empty,
        p: &empty,
        c: &none,
        ..base.clone()
    })
    .unwrap_err();
    assert!(
        matches!(err, MonteCarloError::Shape { what: "A", rows: 0, .. }),
        "{err}"
    );
    let mut asymmetric = p.clone();
    asymmetric[(0, 1)] += 1e-3;
    let err = run(&MonteCarloProblem { p: &asymmetric, ..base }).unwrap_err();
    assert!(matches!(err, MonteCarloError::NotSymmetric { what: "P", .. }), "{err}");
}

#[test]
fn the_work_cap_names_the_numbers() {
    let r = 100;
    let a = DMatrix::<f64>::identity(r, r) * -1.0;
    let p = DMatrix::<f64>::identity(r, r) * 0.5;
    let c = DMatrix::<f64>::identity(1, r);
    let err = run(&MonteCarloProblem::new(&a, &p, &c, 0.01, 1e4, 1)).unwrap_err();
    assert_eq!(
        err,
        MonteCarloError::WorkCap {
            records: 200,
            steps: 1e6,
            states: 100,
            flops: 8e12,
            cap: WORK_CAP_FLOPS
        }
    );
    let message = err.to_string();
    for text in ["200 records", "1000000 steps", "r = 100", "8.000e12 flops", "2.0e10"] {
        assert!(message.contains(text), "{message} lacks {text}");
    }
}

/// ⌈duration/Δt⌉ steps, with 1.1/0.1 = 11.000000000000002 counted as 11.
#[test]
fn steps_are_the_ceiling_of_duration_over_dt() {
    let (a, p) = oscillators(&[1.0], &[0.2], 1.0);
    let c = DMatrix::from_row_slice(1, 2, &[1.0, 0.0]);
    for (dt, duration, steps) in [(0.1, 1.1, 11), (0.05, 80.0, 1600), (0.3, 1.0, 4), (2.0, 1.0, 1)] {
        let result = run(&MonteCarloProblem {
            records: 2,
            ..MonteCarloProblem::new(&a, &p, &c, dt, duration, 1)
        })
        .unwrap();
        assert_eq!(result.steps, steps, "dt = {dt}, duration = {duration}");
        assert_eq!((result.dt, result.records), (dt, 2));
    }
}

/// The time of the default run at r = 60 (30 oscillators in rotated coordinates), 200
/// records, 1600 steps (80 s at 0.05 s).
#[test]
#[ignore]
fn time_of_r60_200_records_1600_steps() {
    let omegas: Vec<f64> = (0..30).map(|j| 0.5 + 0.3 * j as f64).collect();
    let (a, p) = oscillators(&omegas, &[0.05; 30], 1.0);
    let (a, p) = rotated(&a, &p, 60);
    let c = DMatrix::<f64>::identity(6, 60);
    let problem = MonteCarloProblem::new(&a, &p, &c, 0.05, 80.0, 1);
    let single = rayon::ThreadPoolBuilder::new().num_threads(1).build().unwrap();
    for threads in [rayon::current_num_threads(), 1] {
        let start = std::time::Instant::now();
        let result = if threads == 1 {
            single.install(|| run(&problem))
        } else {
            run(&problem)
        }
        .unwrap();
        println!(
            "r = 60, {} records × {} steps: {:.2} s on {threads} thread(s), clipped fraction {:e}",
            result.records,
            result.steps,
            start.elapsed().as_secs_f64(),
            result.clipped_fraction
        );
    }
}

/// The mean gap between the maxima at Δt and at 2Δt over the median maximum, for output 0.
fn relative_gap(a: &DMatrix<f64>, p: &DMatrix<f64>, c: &DMatrix<f64>, dt: f64) -> f64 {
    let result = run(&MonteCarloProblem::new(a, p, c, dt, 200.0, 5)).unwrap();
    result.coarse_gap[0] / result.outputs[0].median
}

/// The maxima's change from 2Δt to Δt (`coarse_gap`) against the smooth-peak law of
/// `response::mc_step`: a sampled maximum misses `(ω_y Δt)²/24` of the continuous one when
/// the path is twice differentiable, so the gap, `ε(2Δt) − ε(Δt)`, is `3 (ω_y Δt)²/24`.
/// An oscillator (ω = 2π rad/s, ζ = 0.2) driven through a first-order filter (τ_f = 0.5 s:
/// its acceleration reads the filter state, so σ_ÿ is finite), T = 200 s, at ω_y Δt = 0.2 and
/// 0.05: within 35 % of the law (first order in Δt²; the next term, from the filter's white
/// input, grows as Δt^(5/2)), and the ratio of the two gaps within 35 % of 16.
///
/// The white-noise-driven oscillator alone has a rough acceleration (σ_ÿ infinite: the path is
/// once differentiable), and its peaks are `u − c|τ|^(3/2)` at small τ: the gap scales as
/// Δt^(3/2), a ratio of 4^(3/2) = 8 between ωΔt = 0.4 and 0.1 (within 25 %). Either way the
/// loss grows at least linearly with Δt, so the gap bounds the loss at Δt.
#[test]
fn the_gap_from_two_steps_follows_the_peaks_smoothness() {
    let omega = 2.0 * PI;
    let (zeta, tau) = (0.2, 0.5);
    // States (x, ẋ, g): ẍ + 2ζωẋ + ω²x = g, ġ = −g/τ + w.
    let a = DMatrix::from_row_slice(
        3,
        3,
        &[
            0.0,
            1.0,
            0.0,
            -omega * omega,
            -2.0 * zeta * omega,
            1.0,
            0.0,
            0.0,
            -1.0 / tau,
        ],
    );
    let mut q = DMatrix::zeros(3, 3);
    q[(2, 2)] = 1.0;
    let p = monte_carlo_support::lyapunov(&a, &q);
    let c = DMatrix::from_row_slice(1, 3, &[1.0, 0.0, 0.0]);
    let omega_y = (p[(1, 1)] / p[(0, 0)]).sqrt();
    let law = |omega_dt: f64| 3.0 * omega_dt * omega_dt / 24.0;
    let (coarse, fine) = (
        relative_gap(&a, &p, &c, 0.2 / omega_y),
        relative_gap(&a, &p, &c, 0.05 / omega_y),
    );
    println!(
        "smooth (ω_y = {omega_y:.4}): gap at ω_yΔt = 0.2: {coarse:.6} (law {:.6}); at 0.05: {fine:.7} (law {:.7}); ratio {:.2}",
        law(0.2),
        law(0.05),
        coarse / fine
    );
    assert!((coarse / law(0.2) - 1.0).abs() <= 0.35, "gap {coarse}");
    assert!((fine / law(0.05) - 1.0).abs() <= 0.35, "gap {fine}");
    assert!((coarse / fine / 16.0 - 1.0).abs() <= 0.35, "ratio {}", coarse / fine);

    let (a, p) = oscillators(&[omega], &[zeta], 1.0);
    let c = DMatrix::from_row_slice(1, 2, &[1.0, 0.0]);
    let (coarse, fine) = (
        relative_gap(&a, &p, &c, 0.4 / omega),
        relative_gap(&a, &p, &c, 0.1 / omega),
    );
    println!(
        "rough acceleration: gap at ωΔt = 0.4: {coarse:.5}; at 0.1: {fine:.6}; ratio {:.2}",
        coarse / fine
    );
    assert!((coarse / fine / 8.0 - 1.0).abs() <= 0.25, "ratio {}", coarse / fine);
}
