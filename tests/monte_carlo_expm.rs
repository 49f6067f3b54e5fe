//! The matrix exponential (Higham 2005 scaling and squaring, Padé 13) and Van Loan's
//! discrete noise integral against closed forms.

mod monte_carlo_support;

use aerostab::response::monte_carlo::{expm, van_loan, MonteCarloError};
use monte_carlo_support::{lyapunov, random_matrix, random_orthogonal, relative_error};
use nalgebra::DMatrix;

/// Diagonal and nilpotent inputs: ‖A‖₁ ≤ θ₁₃ (no squaring), so the Padé approximant's
/// backward error 2⁻⁵³ and a few roundings are all: a few ulp of entries of order 1–10.
const EXACT: f64 = 1e-14;
/// The rotation: the error of s squarings grows like 2^s u ‖A‖-ish; at ωt = 50, s = 4 and
/// the entries are O(1).
const ROTATION: f64 = 1e-13;
/// Well-conditioned 6×6 inputs: the exponential's condition number for ‖A‖ ≈ 3 is ~10,
/// times u and the eigen-decomposition's own round-off.
const DENSE: f64 = 1e-12;

#[test]
fn diagonal_matrix_gives_the_scalar_exponentials() {
    let d = [-3.0, -1.0, 0.0, 0.5, 2.0, 1e-9];
    let e = expm(&DMatrix::from_diagonal(&nalgebra::DVector::from_row_slice(&d))).unwrap();
    for i in 0..d.len() {
        for j in 0..d.len() {
            let expected = if i == j { d[i].exp() } else { 0.0 };
            assert!(
                (e[(i, j)] - expected).abs() <= EXACT * expected.abs().max(1.0),
                "({i}, {j}): {}",
                e[(i, j)]
            );
        }
    }
    // Small norms take the lower degrees (θ₃ … θ₉): the same values.
    for scale in [1e-3, 0.1, 0.5, 1.5] {
        let a = DMatrix::from_diagonal(&nalgebra::DVector::from_row_slice(&[-scale, scale]));
        let e = expm(&a).unwrap();
        assert!((e[(0, 0)] - (-scale).exp()).abs() < EXACT && (e[(1, 1)] - scale.exp()).abs() < EXACT);
    }
}

#[test]
fn nilpotent_matrix_gives_the_finite_series() {
    // Strictly upper triangular: e^N = I + N + N²/2 + N³/6 exactly.
    let n = DMatrix::from_row_slice(
        4,
        4,
        &[
            0.0, 1.0, 2.0, -1.0, 0.0, 0.0, 0.5, 3.0, 0.0, 0.0, 0.0, -2.0, 0.0, 0.0, 0.0, 0.0,
        ],
    );
    let n2 = &n * &n;
    let n3 = &n2 * &n;
    let expected = DMatrix::identity(4, 4) + &n + &n2 * 0.5 + &n3 * (1.0 / 6.0);
    let error = (expm(&n).unwrap() - &expected).abs().max();
    assert!(error <= EXACT * expected.abs().max(), "nilpotent: error {error:e}");
    // A scaled nilpotent (‖N‖₁ > θ₁₃, so it is squared): still the series.
    let big = &n * 4.0;
    let b2 = &big * &big;
    let expected = DMatrix::identity(4, 4) + &big + &b2 * 0.5 + &b2 * &big * (1.0 / 6.0);
    let error = relative_error(&expm(&big).unwrap(), &expected);
    assert!(error <= EXACT, "scaled nilpotent: relative error {error:e}");
}

#[test]
fn rotation_generator_gives_cos_and_sin_up_to_wt_50() {
    for wt in [0.01, 0.3, 1.0, 2.5, 5.0, 10.0, 25.0, 50.0] {
        let e = expm(&DMatrix::from_row_slice(2, 2, &[0.0, wt, -wt, 0.0])).unwrap();
        let expected = [wt.cos(), wt.sin(), -wt.sin(), wt.cos()];
        let got = [e[(0, 0)], e[(0, 1)], e[(1, 0)], e[(1, 1)]];
        for (g, x) in got.iter().zip(expected) {
            assert!((g - x).abs() <= ROTATION, "wt = {wt}: {got:?} against {expected:?}");
        }
    }
}

#[test]
fn symmetric_matrix_against_its_eigen_decomposition() {
    let b = random_matrix(6, 6, 11);
    let s = (&b + b.transpose()) * 0.5;
    let eigen = s.clone().symmetric_eigen();
    let v = &eigen.eigenvectors;
    let expected = v * DMatrix::from_diagonal(&eigen.eigenvalues.map(f64::exp)) * v.transpose();
    let error = relative_error(&expm(&s).unwrap(), &expected);
    assert!(
        error <= DENSE,
        "6×6 symmetric (‖S‖₁ = {}): relative error {error:e}",
        s.abs().column_sum().max()
    );
}

#[test]
fn exponential_of_minus_a_is_the_inverse() {
    let a = random_matrix(6, 6, 5) * 0.8;
    let product = expm(&a).unwrap() * expm(&-&a).unwrap();
    let error = (product - DMatrix::identity(6, 6)).abs().max();
    assert!(error <= DENSE, "e^A e^−A − I = {error:e}");
}

/// ‖A‖ = 1e3: ten squarings. A stable non-normal triangular matrix and a fast damped
/// rotation, against closed forms; the tolerance is 1e3 × u × the squarings' growth.
#[test]
fn large_norm_stable_matrices_are_finite_and_right() {
    const LARGE: f64 = 1e-10;
    let (a, b, c) = (-1.0_f64, -2.0_f64, 1000.0);
    let e = expm(&DMatrix::from_row_slice(2, 2, &[a, c, 0.0, b])).unwrap();
    let expected = DMatrix::from_row_slice(2, 2, &[a.exp(), c * (a.exp() - b.exp()) / (a - b), 0.0, b.exp()]);
    let error = relative_error(&e, &expected);
    assert!(error <= LARGE, "triangular, ‖A‖₁ = 1002: relative error {error:e}");

    let w = 1000.0_f64;
    let e = expm(&DMatrix::from_row_slice(2, 2, &[-1.0, w, -w, -1.0])).unwrap();
    let d = (-1.0_f64).exp();
    let expected = DMatrix::from_row_slice(2, 2, &[d * w.cos(), d * w.sin(), -d * w.sin(), d * w.cos()]);
    let error = relative_error(&e, &expected);
    assert!(error <= LARGE, "damped rotation, ω = 1000: relative error {error:e}");

    // A symmetric negative definite 8×8 with eigenvalues −1000 … −0.1.
    let q = random_orthogonal(8, 3);
    let lambda = [-1000.0, -300.0, -100.0, -30.0, -10.0, -3.0, -1.0, -0.1];
    let s = &q * DMatrix::from_diagonal(&nalgebra::DVector::from_row_slice(&lambda)) * q.transpose();
    let expected = &q
        * DMatrix::from_diagonal(&nalgebra::DVector::from_iterator(8, lambda.iter().map(|l| l.exp())))
        * q.transpose();
    let e = expm(&s).unwrap();
    assert!(e.iter().all(|v| v.is_finite()));
    let error = relative_error(&e, &expected);
    assert!(
        error <= LARGE,
        "symmetric, eigenvalues to −1000: relative error {error:e}"
    );
}

#[test]
fn non_finite_input_and_overflow_are_errors() {
    let mut a = DMatrix::<f64>::identity(3, 3);
    a[(1, 2)] = f64::NAN;
    assert!(matches!(
        expm(&a),
        Err(MonteCarloError::NonFiniteInput {
            what: "A",
            row: 1,
            column: 2,
            ..
        })
    ));
    // e^{1000} overflows.
    let big = DMatrix::from_row_slice(1, 1, &[1000.0]);
    assert!(matches!(expm(&big), Err(MonteCarloError::NonFiniteResult { .. })));
    assert!(matches!(
        expm(&DMatrix::zeros(2, 3)),
        Err(MonteCarloError::Shape {
            rows: 2,
            columns: 3,
            ..
        })
    ));
}

/// A scalar `ż = a z + w`: `Q_d = q (e^{2aΔt} − 1)/(2a)`, `Φ = e^{aΔt}`.
#[test]
fn van_loan_scalar_closed_form() {
    const SCALAR: f64 = 1e-13;
    for (a, q, dt) in [
        (-1.0_f64, 2.0, 0.05),
        (-0.01, 1.0, 0.1),
        (-20.0, 0.3, 0.5),
        (-3.0, 5.0, 2.0),
    ] {
        let (phi, q_d) = van_loan(&DMatrix::from_element(1, 1, a), &DMatrix::from_element(1, 1, q), dt).unwrap();
        let expected = q * ((2.0 * a * dt).exp() - 1.0) / (2.0 * a);
        assert!(
            (q_d[(0, 0)] - expected).abs() <= SCALAR * expected,
            "a = {a}, dt = {dt}: {} vs {expected}",
            q_d[(0, 0)]
        );
        assert!((phi[(0, 0)] - (a * dt).exp()).abs() <= SCALAR);
    }
}

/// For a stationary process, `Q_d = P − Φ P Φᵀ`: the identity the discrete system uses.
#[test]
fn van_loan_matches_the_stationary_identity() {
    const IDENTITY: f64 = 1e-12;
    let a = DMatrix::from_row_slice(2, 2, &[-0.3, 2.0, -1.5, -0.8]);
    let q = DMatrix::from_row_slice(2, 2, &[0.5, 0.1, 0.1, 2.0]);
    let p = lyapunov(&a, &q);
    for dt in [0.01, 0.1, 1.0] {
        let (phi, q_d) = van_loan(&a, &q, dt).unwrap();
        let identity = &p - &phi * &p * phi.transpose();
        let error = relative_error(&q_d, &identity);
        assert!(error <= IDENTITY, "dt = {dt}: relative difference {error:e}");
        assert!(
            relative_error(&phi, &expm(&(&a * dt)).unwrap()) <= 1e-14,
            "Φ is e^(AΔt)"
        );
    }
}

#[test]
fn van_loan_refuses_bad_input() {
    let a = DMatrix::<f64>::identity(2, 2) * -1.0;
    let asymmetric = DMatrix::from_row_slice(2, 2, &[1.0, 0.5, 0.0, 1.0]);
    assert!(matches!(
        van_loan(&a, &asymmetric, 0.1),
        Err(MonteCarloError::NotSymmetric { what: "Q", .. })
    ));
    let q = DMatrix::<f64>::identity(2, 2);
    for dt in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        assert!(matches!(van_loan(&a, &q, dt), Err(MonteCarloError::BadDt { .. })));
    }
    assert!(matches!(
        van_loan(&a, &DMatrix::identity(3, 3), 0.1),
        Err(MonteCarloError::Shape { what: "Q", .. })
    ));
}
