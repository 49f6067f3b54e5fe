//! The matrix exponential `e^A` by scaling and squaring with Padé approximants (Higham 2005,
//! "The scaling and squaring method for the matrix exponential revisited", Algorithm 2.3):
//! the lowest degree m ∈ {3, 5, 7, 9} with `‖A‖₁ ≤ θ_m` gives `r_m(A)` directly; otherwise
//! `A/2^s` with the least s such that `‖A‖₁/2^s ≤ θ₁₃`, the [13/13] approximant, then s
//! squarings. The θ_m bound the backward error of `r_m` by the unit round-off 2⁻⁵³.
//!
//! Also Van Loan's block exponential (Van Loan 1978, "Computing integrals involving the
//! matrix exponential"): `Φ = e^{AΔt}` and `Q_d = ∫₀^Δt e^{As} Q e^{Aᵀs} ds`, the
//! discrete-time noise covariance of `ż = A z + w`, `E[w(t)w(t')ᵀ] = Q δ(t − t')`.
//!
//! Products go through [`super::dense`] (one summation order on every machine), the
//! Padé solve through nalgebra's LU with partial pivoting. A non-finite input or result is an
//! error; the exponential of a matrix with a large positive eigenvalue overflows to one.

use nalgebra::DMatrix;

use super::dense::{check_finite, check_finite_result, check_shape, check_symmetric, mul, one_norm, symmetric_part};
use super::error::MonteCarloError;

/// Higham 2005, Table 2.3: the largest ‖A‖₁ for which `r_m(A)` has backward error ≤ 2⁻⁵³.
const THETA: [(usize, f64); 5] = [
    (3, 1.495585217958292e-2),
    (5, 2.53939833006323e-1),
    (7, 9.504178996162932e-1),
    (9, 2.097847961257068e0),
    (13, 5.371920351148152e0),
];

/// Coefficients `b_0 … b_m` of the [m/m] Padé numerator `p_m(x) = Σ b_j x^j` (the
/// denominator is `p_m(−x)`), m = 3, 5, 7, 9 (Higham 2005, eq. 2.11 scaled to integers).
const PADE_3: [f64; 4] = [120.0, 60.0, 12.0, 1.0];
const PADE_5: [f64; 6] = [30240.0, 15120.0, 3360.0, 420.0, 30.0, 1.0];
const PADE_7: [f64; 8] = [17297280.0, 8648640.0, 1995840.0, 277200.0, 25200.0, 1512.0, 56.0, 1.0];
const PADE_9: [f64; 10] = [
    17643225600.0,
    8821612800.0,
    2075673600.0,
    302702400.0,
    30270240.0,
    2162160.0,
    110880.0,
    3960.0,
    90.0,
    1.0,
];
const PADE_13: [f64; 14] = [
    64764752532480000.0,
    32382376266240000.0,
    7771770303897600.0,
    1187353796428800.0,
    129060195264000.0,
    10559470521600.0,
    670442572800.0,
    33522128640.0,
    1323241920.0,
    40840800.0,
    960960.0,
    16380.0,
    182.0,
    1.0,
];

/// A noise intensity handed to [`van_loan`] must be symmetric within this fraction of its
/// largest entry (round-off of an assembled `B W Bᵀ`; more is a wrong input).
const Q_SYMMETRY: f64 = 1e-10;

/// `e^A` for a square, finite `A`.
pub fn expm(a: &DMatrix<f64>) -> Result<DMatrix<f64>, MonteCarloError> {
    let n = a.nrows();
    check_shape("A", a, n, n, "a square matrix")?;
    check_finite("A", a)?;
    if n == 0 {
        return Ok(DMatrix::zeros(0, 0));
    }
    let norm = one_norm(a);
    if !norm.is_finite() {
        // Finite entries whose column sum overflows: e^A overflows too (and the halving
        // below would never end).
        return Err(MonteCarloError::NonFiniteResult {
            what: "‖A‖₁",
            row: 0,
            column: 0,
            value: norm,
        });
    }
    let ident = DMatrix::<f64>::identity(n, n);
    let a2 = mul(a, a);
    for &(m, theta) in &THETA[..4] {
        if norm <= theta {
            let (u, v) = match m {
                3 => low_degree(a, &ident, &[a2], &PADE_3),
                5 => low_degree(a, &ident, &[a2.clone(), mul(&a2, &a2)], &PADE_5),
                7 => {
                    let a4 = mul(&a2, &a2);
                    let a6 = mul(&a4, &a2);
                    low_degree(a, &ident, &[a2, a4, a6], &PADE_7)
                }
                _ => {
                    let a4 = mul(&a2, &a2);
                    let a6 = mul(&a4, &a2);
                    let a8 = mul(&a6, &a2);
                    low_degree(a, &ident, &[a2, a4, a6, a8], &PADE_9)
                }
            };
            let x = pade_solve(&u, &v)?;
            check_finite_result("e^A", &x)?;
            return Ok(x);
        }
    }
    // Scaling: the least s with ‖A‖₁/2^s ≤ θ₁₃ (halving is exact, so no log2 rounding).
    let theta13 = THETA[4].1;
    let mut s = 0_i32;
    let mut scaled_norm = norm;
    while scaled_norm > theta13 {
        scaled_norm *= 0.5;
        s += 1;
    }
    let factor = 0.5_f64.powi(s);
    let a1 = a * factor;
    let a2 = &a2 * (factor * factor);
    let a4 = mul(&a2, &a2);
    let a6 = mul(&a4, &a2);
    let b = &PADE_13;
    let inner_u = &a6 * b[13] + &a4 * b[11] + &a2 * b[9];
    let u = mul(
        &a1,
        &(mul(&a6, &inner_u) + &a6 * b[7] + &a4 * b[5] + &a2 * b[3] + &ident * b[1]),
    );
    let inner_v = &a6 * b[12] + &a4 * b[10] + &a2 * b[8];
    let v = mul(&a6, &inner_v) + &a6 * b[6] + &a4 * b[4] + &a2 * b[2] + &ident * b[0];
    let mut x = pade_solve(&u, &v)?;
    for _ in 0..s {
        x = mul(&x, &x);
    }
    check_finite_result("e^A", &x)?;
    Ok(x)
}

/// `U = A Σ_j b_{2j+1} A^{2j}`, `V = Σ_j b_{2j} A^{2j}` from the even powers `A², A⁴, …`.
fn low_degree(
    a: &DMatrix<f64>,
    ident: &DMatrix<f64>,
    even_powers: &[DMatrix<f64>],
    b: &[f64],
) -> (DMatrix<f64>, DMatrix<f64>) {
    let mut odd = ident * b[1];
    let mut v = ident * b[0];
    for (j, power) in even_powers.iter().enumerate() {
        odd += power * b[2 * j + 3];
        v += power * b[2 * j + 2];
    }
    (mul(a, &odd), v)
}

/// `r_m = (V − U)⁻¹ (V + U)`.
fn pade_solve(u: &DMatrix<f64>, v: &DMatrix<f64>) -> Result<DMatrix<f64>, MonteCarloError> {
    let size = u.nrows();
    let p = v + u;
    let q = v - u;
    q.lu().solve(&p).ok_or(MonteCarloError::SingularPade { size })
}

/// `(Φ, Q_d)`: `Φ = e^{AΔt}` and `Q_d = ∫₀^Δt e^{As} Q e^{Aᵀs} ds` (symmetrized) from
/// `E = expm([[−A, Q], [0, Aᵀ]] Δt)`: `Φ = E₂₂ᵀ`, `Q_d = E₂₂ᵀ E₁₂`. Q must be symmetric.
pub fn van_loan(a: &DMatrix<f64>, q: &DMatrix<f64>, dt: f64) -> Result<(DMatrix<f64>, DMatrix<f64>), MonteCarloError> {
    let n = a.nrows();
    check_shape("A", a, n, n, "a square matrix")?;
    check_shape("Q", q, n, n, &format!("{n}×{n}, the shape of A"))?;
    check_finite("A", a)?;
    check_finite("Q", q)?;
    if !(dt.is_finite() && dt > 0.0) {
        return Err(MonteCarloError::BadDt { dt });
    }
    check_symmetric("Q", q, Q_SYMMETRY)?;
    let mut block = DMatrix::zeros(2 * n, 2 * n);
    block.view_mut((0, 0), (n, n)).copy_from(&(a * -dt));
    block.view_mut((0, n), (n, n)).copy_from(&(q * dt));
    block.view_mut((n, n), (n, n)).copy_from(&(a.transpose() * dt));
    let e = expm(&block)?;
    let phi = e.view((n, n), (n, n)).transpose();
    let e12 = e.view((0, n), (n, n)).into_owned();
    let q_d = symmetric_part(&mul(&phi, &e12));
    check_finite_result("Q_d", &q_d)?;
    Ok((phi, q_d))
}
