//! Dense complex matrix products through faer's matrix multiply (nalgebra's generic complex
//! product does not vectorize: at n = 394 two products V P_qq Vᴴ took most of the modal
//! route's time), and real-by-complex products as two real products (nalgebra's real product
//! is vectorized). Same values to round-off; the order of summation is faer's or nalgebra's.

use faer::Mat;
use nalgebra::{Complex, DMatrix};

type C64 = Complex<f64>;

fn to_faer(m: &DMatrix<C64>) -> Mat<C64> {
    Mat::from_fn(m.nrows(), m.ncols(), |i, j| m[(i, j)])
}

/// `a · b`.
pub fn product(a: &DMatrix<C64>, b: &DMatrix<C64>) -> DMatrix<C64> {
    assert_eq!(a.ncols(), b.nrows(), "product: inner dimensions");
    let c = to_faer(a) * to_faer(b);
    DMatrix::from_fn(c.nrows(), c.ncols(), |i, j| c[(i, j)])
}

/// `a⁻¹` by faer's partially pivoted LU; None when a value is not finite (singular).
pub fn inverse(a: &DMatrix<C64>) -> Option<DMatrix<C64>> {
    use faer::linalg::solvers::DenseSolveCore;
    assert_eq!(a.nrows(), a.ncols(), "inverse: square");
    let inv = to_faer(a).partial_piv_lu().inverse();
    let out = DMatrix::from_fn(inv.nrows(), inv.ncols(), |i, j| inv[(i, j)]);
    out.iter().all(|z| z.re.is_finite() && z.im.is_finite()).then_some(out)
}

/// `a · b · aᴴ`.
pub fn congruence(a: &DMatrix<C64>, b: &DMatrix<C64>) -> DMatrix<C64> {
    assert_eq!(a.ncols(), b.nrows(), "congruence: inner dimensions");
    let fa = to_faer(a);
    let c = &fa * to_faer(b) * fa.adjoint();
    DMatrix::from_fn(c.nrows(), c.ncols(), |i, j| c[(i, j)])
}

/// `a · b` for a real `a` and a complex `b`: `a Re b + j a Im b`.
pub fn real_times_complex(a: &DMatrix<f64>, b: &DMatrix<C64>) -> DMatrix<C64> {
    assert_eq!(a.ncols(), b.nrows(), "real_times_complex: inner dimensions");
    let re = a * b.map(|z| z.re);
    let im = a * b.map(|z| z.im);
    re.zip_map(&im, C64::new)
}

/// `a · b` for a complex `a` and a real `b`: `Re a · b + j Im a · b`.
pub fn complex_times_real(a: &DMatrix<C64>, b: &DMatrix<f64>) -> DMatrix<C64> {
    assert_eq!(a.ncols(), b.nrows(), "complex_times_real: inner dimensions");
    let re = a.map(|z| z.re) * b;
    let im = a.map(|z| z.im) * b;
    re.zip_map(&im, C64::new)
}

/// `aᴴ · b` for a complex `a` and a real `b`: `(Re a)ᵀ b − j (Im a)ᵀ b`.
pub fn adjoint_times_real(a: &DMatrix<C64>, b: &DMatrix<f64>) -> DMatrix<C64> {
    assert_eq!(a.nrows(), b.nrows(), "adjoint_times_real: inner dimensions");
    let re = a.map(|z| z.re).tr_mul(b);
    let im = a.map(|z| z.im).tr_mul(b);
    re.zip_map(&im, |r, i| C64::new(r, -i))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Against nalgebra's product on a small random-like matrix, to 1e-13 relative.
    #[test]
    fn same_as_nalgebra() {
        let a = DMatrix::from_fn(7, 5, |i, j| {
            C64::new((i * 3 + j) as f64 * 0.1 - 1.0, (i as f64 - j as f64) * 0.2)
        });
        let b = DMatrix::from_fn(5, 5, |i, j| {
            C64::new((i + 2 * j) as f64 * 0.3, (i * j) as f64 * 0.05 - 0.4)
        });
        let d = (product(&a, &b) - &a * &b).norm() / (&a * &b).norm();
        assert!(d < 1e-13, "{d}");
        let e = (congruence(&a, &b) - &a * &b * a.adjoint()).norm() / (&a * &b * a.adjoint()).norm();
        assert!(e < 1e-13, "{e}");
        // A well-conditioned matrix (b is of rank 2 in its real part): b + 3I.
        let g = &b + DMatrix::<C64>::identity(5, 5) * C64::new(3.0, 0.0);
        let inv = inverse(&g).unwrap();
        let r = (&g * inv - DMatrix::<C64>::identity(5, 5)).norm();
        assert!(r < 1e-12, "{r}");
        let real = DMatrix::from_fn(5, 7, |i, j| (i as f64 - 2.0 * j as f64) * 0.3 + 0.1);
        let e = (real_times_complex(&real, &a) - real.map(|v| C64::new(v, 0.0)) * &a).norm() / a.norm();
        assert!(e < 1e-13, "{e}");
        let e = (complex_times_real(&a, &real) - &a * real.map(|v| C64::new(v, 0.0))).norm() / a.norm();
        assert!(e < 1e-13, "{e}");
        let e = (adjoint_times_real(&a, &real.transpose()) - a.adjoint() * real.transpose().map(|v| C64::new(v, 0.0)))
            .norm()
            / a.norm();
        assert!(e < 1e-13, "{e}");
    }
}
