//! Faults of the covariance routes are errors that name what failed, never NaN results: an
//! unstable A, shape mismatches (with the shapes), non-finite input, broken block structure,
//! a singular eigenvector matrix, a spectrum whose tail is not integrable.

mod lyapunov_support;

use aerostab::response::lyapunov::{
    frequency_covariance, kronecker_lyapunov, modal_lyapunov, resolvent_transfer, sign_lyapunov, LightPole,
    LyapunovError, ModalProblem, QuadratureSettings, SignScaling, SignSettings,
};
use lyapunov_support::{augmented, eigen, sdof};
use nalgebra::{Complex, DMatrix};

fn unstable() -> DMatrix<f64> {
    // Eigenvalues −1, −2 and +0.1.
    DMatrix::from_row_slice(3, 3, &[-1.0, 0.3, 0.0, 0.0, -2.0, 0.5, 0.0, 0.0, 0.1])
}

#[test]
fn an_unstable_matrix_is_an_error_from_the_sign_route_with_every_scaling() {
    let q = DMatrix::identity(3, 3);
    for scaling in [SignScaling::Determinant, SignScaling::Norm, SignScaling::None] {
        let settings = SignSettings {
            scaling,
            ..SignSettings::default()
        };
        match sign_lyapunov(&unstable(), &q, &settings) {
            Err(LyapunovError::NotStable { unstable, .. }) => assert_eq!(unstable, 1, "{scaling:?}"),
            other => panic!("{scaling:?}: expected NotStable, got {other:?}"),
        }
    }
    let message = sign_lyapunov(&unstable(), &q, &SignSettings::default())
        .unwrap_err()
        .to_string();
    assert!(message.contains("not Hurwitz"), "{message}");
}

#[test]
fn an_eigenvalue_on_the_imaginary_axis_is_an_error_not_a_nan() {
    // An undamped oscillator (±j) and a pure integrator (0).
    let q = DMatrix::identity(2, 2);
    for a in [
        DMatrix::from_row_slice(2, 2, &[0.0, 1.0, -1.0, 0.0]),
        DMatrix::from_row_slice(2, 2, &[0.0, 1.0, 0.0, -1.0]),
    ] {
        let result = sign_lyapunov(&a, &q, &SignSettings::default());
        assert!(
            matches!(
                result,
                Err(LyapunovError::Singular { .. } | LyapunovError::NoConvergence { .. })
            ),
            "{a}: {result:?}"
        );
    }
}

#[test]
fn the_iteration_cap_is_a_no_convergence_error_with_its_count() {
    let (a, b) = sdof(1.0, 1e-3, 1e4);
    let settings = SignSettings {
        scaling: SignScaling::None,
        max_iterations: 3,
        ..SignSettings::default()
    };
    match sign_lyapunov(&a, &(&b * b.transpose()), &settings) {
        Err(LyapunovError::NoConvergence {
            iterations,
            last_change,
            distance,
        }) => {
            assert_eq!(iterations, 3);
            assert!(last_change.is_finite() && distance > settings.tolerance);
        }
        other => panic!("expected NoConvergence, got {other:?}"),
    }
}

#[test]
fn shape_mismatches_name_the_shapes() {
    let a = DMatrix::<f64>::identity(3, 3) * -1.0;
    let message = sign_lyapunov(&a, &DMatrix::identity(2, 2), &SignSettings::default())
        .unwrap_err()
        .to_string();
    assert_eq!(message, "Q is 2×2, expected 3×3");
    let message = kronecker_lyapunov(&DMatrix::zeros(3, 2), &DMatrix::identity(3, 3))
        .unwrap_err()
        .to_string();
    assert_eq!(message, "A must be square: it is 3×2");
    let message = resolvent_transfer(&a, &DMatrix::zeros(2, 1), &DMatrix::zeros(1, 3), 1.0)
        .unwrap_err()
        .to_string();
    assert_eq!(message, "B is 2×1, expected 3×1");
}

#[test]
fn non_finite_input_is_an_error_naming_the_entry() {
    let mut a = DMatrix::<f64>::identity(2, 2) * -1.0;
    a[(1, 0)] = f64::NAN;
    assert_eq!(
        sign_lyapunov(&a, &DMatrix::identity(2, 2), &SignSettings::default()).unwrap_err(),
        LyapunovError::NonFinite {
            name: "A",
            row: 1,
            column: 0
        }
    );
}

fn filtered() -> (DMatrix<f64>, Vec<std::ops::Range<usize>>, DMatrix<f64>) {
    let (a, b) = sdof(1.0, 0.2, 4.0);
    let m = DMatrix::from_row_slice(2, 2, &[0.0, 0.0, b[(1, 0)], 0.0]);
    let (a_aug, blocks) = augmented(
        &a,
        &m,
        &[DMatrix::from_element(1, 1, -1.0), DMatrix::from_element(1, 1, -2.0)],
    );
    let noise = DMatrix::from_column_slice(4, 1, &[0.0, 0.0, 1.0, 1.0]);
    (a_aug, blocks, noise)
}

#[test]
fn the_modal_route_checks_its_block_structure_and_inputs() {
    let (a_aug, blocks, noise) = filtered();
    let a = a_aug.view((0, 0), (2, 2)).clone_owned();
    let (values, vectors) = eigen(&a);
    let problem = ModalProblem {
        a_aug: &a_aug,
        mechanical: 2,
        filter_blocks: &blocks,
        eigenvalues: &values,
        eigenvectors: &vectors,
        noise: &noise,
    };
    assert!(modal_lyapunov(&problem).is_ok());

    // A coupling between the two filter blocks.
    let mut coupled = a_aug.clone();
    coupled[(3, 2)] = 0.5;
    let error = modal_lyapunov(&ModalProblem {
        a_aug: &coupled,
        ..problem
    })
    .unwrap_err();
    assert_eq!(
        error,
        LyapunovError::OutsideBlocks {
            row: 3,
            column: 2,
            value: 0.5
        }
    );
    // The mechanics feeding a filter (the lower-left block must be zero).
    let mut feedback = a_aug.clone();
    feedback[(2, 1)] = -0.1;
    assert!(matches!(
        modal_lyapunov(&ModalProblem {
            a_aug: &feedback,
            ..problem
        }),
        Err(LyapunovError::OutsideBlocks { row: 2, column: 1, .. })
    ));
    // Blocks that do not cover the filter states.
    let short = vec![std::ops::Range { start: 2, end: 3 }];
    let message = modal_lyapunov(&ModalProblem {
        filter_blocks: &short,
        ..problem
    })
    .unwrap_err()
    .to_string();
    assert_eq!(message, "filter_blocks: the blocks end at 3, they must cover 2..4");
    // Eigen-data of the wrong size, a singular V, a noise matrix with the wrong rows.
    assert!(matches!(
        modal_lyapunov(&ModalProblem {
            eigenvalues: &values[..1],
            ..problem
        }),
        Err(LyapunovError::LengthMismatch {
            len: 1,
            expected: 2,
            ..
        })
    ));
    let singular = DMatrix::from_element(2, 2, Complex::new(1.0, 0.0));
    assert!(matches!(
        modal_lyapunov(&ModalProblem {
            eigenvectors: &singular,
            ..problem
        }),
        Err(LyapunovError::Singular { .. })
    ));
    let short_noise = DMatrix::zeros(3, 1);
    let message = modal_lyapunov(&ModalProblem {
        noise: &short_noise,
        ..problem
    })
    .unwrap_err()
    .to_string();
    assert_eq!(message, "noise is 3×1, expected 4×1");
}

#[test]
fn the_modal_outputs_check_their_lengths() {
    let (a_aug, blocks, noise) = filtered();
    let a = a_aug.view((0, 0), (2, 2)).clone_owned();
    let (values, vectors) = eigen(&a);
    let solution = modal_lyapunov(&ModalProblem {
        a_aug: &a_aug,
        mechanical: 2,
        filter_blocks: &blocks,
        eigenvalues: &values,
        eigenvectors: &vectors,
        noise: &noise,
    })
    .unwrap();
    assert_eq!(
        solution.shares(&[1.0, 0.0]).unwrap_err().to_string(),
        "c_row has 2 entries, expected 4"
    );
    assert_eq!(
        solution
            .output_covariance(&DMatrix::zeros(1, 3))
            .unwrap_err()
            .to_string(),
        "c is 1×3, expected 1×4"
    );
}

#[test]
fn a_direct_feed_through_has_a_non_integrable_tail() {
    // H = 1 + 1/(1 + s): Φ → const at high frequency, an infinite variance.
    let result = frequency_covariance(
        |w| {
            DMatrix::from_element(
                1,
                1,
                Complex::new(1.0, 0.0) + Complex::new(1.0, 0.0) / Complex::new(1.0, w),
            )
        },
        |_| DMatrix::from_element(1, 1, Complex::new(1.0, 0.0)),
        &[LightPole {
            omega_n: 1.0,
            zeta: 1.0,
        }],
        &QuadratureSettings::default(),
    );
    assert!(
        matches!(result, Err(LyapunovError::TailNotIntegrable { end: "high", .. })),
        "{result:?}"
    );
}

#[test]
fn the_frequency_route_refuses_bad_poles_shapes_and_budgets() {
    let h = |_: f64| DMatrix::from_element(1, 1, Complex::new(1.0, 0.0));
    let phi = |_: f64| DMatrix::from_element(1, 1, Complex::new(1.0, 0.0));
    let settings = QuadratureSettings::default();
    let bad_pole = [LightPole {
        omega_n: 1.0,
        zeta: 0.0,
    }];
    assert!(matches!(
        frequency_covariance(h, phi, &bad_pole, &settings),
        Err(LyapunovError::InvalidInput {
            name: "breakpoints",
            ..
        })
    ));
    assert!(matches!(
        frequency_covariance(h, phi, &[], &settings),
        Err(LyapunovError::InvalidInput {
            name: "breakpoints",
            ..
        })
    ));
    let pole = [LightPole {
        omega_n: 1.0,
        zeta: 0.1,
    }];
    let wrong = |_: f64| DMatrix::from_element(2, 2, Complex::new(1.0, 0.0));
    assert!(matches!(
        frequency_covariance(h, wrong, &pole, &settings),
        Err(LyapunovError::IntegrandShape {
            what: "Φ_in(ω)",
            rows: 2,
            expected_rows: 1,
            ..
        })
    ));
    let nan = |w: f64| DMatrix::from_element(1, 1, Complex::new(if w > 1.0 { f64::NAN } else { 1.0 }, 0.0));
    assert!(matches!(
        frequency_covariance(nan, phi, &pole, &settings),
        Err(LyapunovError::NonFiniteIntegrand { what: "H(jω)", .. })
    ));
    let tiny = QuadratureSettings {
        max_evaluations: 10,
        ..settings
    };
    assert!(matches!(
        frequency_covariance(h, phi, &pole, &tiny),
        Err(LyapunovError::InvalidInput {
            name: "QuadratureSettings.max_evaluations",
            ..
        })
    ));
}

#[test]
fn an_unreachable_quadrature_tolerance_is_a_budget_error() {
    // A resonance much narrower than the declared pole (ζ = 1e-4 declared as ζ = 0.5) with a
    // budget too small for the refinement it needs.
    let (a, b) = sdof(1.0, 2e-4, 1.0);
    let c = DMatrix::from_row_slice(1, 2, &[1.0, 0.0]);
    let settings = QuadratureSettings {
        max_evaluations: 2_500,
        ..QuadratureSettings::default()
    };
    let result = frequency_covariance(
        |w| resolvent_transfer(&a, &b, &c, w).unwrap(),
        |_| DMatrix::from_element(1, 1, Complex::new(1.0, 0.0)),
        &[LightPole {
            omega_n: 1.0,
            zeta: 0.5,
        }],
        &settings,
    );
    match result {
        Err(LyapunovError::QuadratureBudget {
            evaluations,
            estimate,
            tolerance,
        }) => {
            assert!(evaluations <= 2_500);
            assert!(estimate > tolerance && tolerance > 0.0);
        }
        other => panic!("expected QuadratureBudget, got {other:?}"),
    }
}
