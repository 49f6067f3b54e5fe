//! The resolvent `(jωI − A)⁻¹ B` of a real state matrix A at many frequencies ω [rad/s]:
//! A is reduced once to upper-Hessenberg form `A = Q H Qᵀ` (Q orthogonal), then each ω is
//! one O(n²) elimination of the complex Hessenberg system `(jωI − H) Y = Qᵀ B` (partial
//! pivoting between adjacent rows) and `X = Q Y`. Exact linear algebra, no eigenvectors
//! (which a defective or ill-conditioned A would spoil).

use nalgebra::{Complex, DMatrix};

pub type C64 = Complex<f64>;

/// A state matrix prepared for its resolvent.
#[derive(Debug, Clone)]
pub struct Resolvent {
    q: DMatrix<f64>,
    h: DMatrix<f64>,
}

impl Resolvent {
    pub fn new(a: &DMatrix<f64>) -> Self {
        let hess = a.clone().hessenberg();
        let (q, h) = hess.unpack();
        Self { q, h }
    }

    /// The state count n.
    pub fn len(&self) -> usize {
        self.h.nrows()
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// `(jωI − A)⁻¹ b` (n × m) at ω [rad/s]; None at an eigenvalue (a zero pivot) or a
    /// non-finite result.
    pub fn solve(&self, omega: f64, b: &DMatrix<f64>) -> Option<DMatrix<C64>> {
        let n = self.len();
        let m = b.ncols();
        let s = C64::new(0.0, omega);
        let mut h: DMatrix<C64> = DMatrix::from_fn(n, n, |i, j| {
            let d = if i == j { s } else { C64::new(0.0, 0.0) };
            d - self.h[(i, j)]
        });
        let qb = self.q.transpose() * b;
        let mut y: DMatrix<C64> = qb.map(C64::from);
        for k in 0..n.saturating_sub(1) {
            if h[(k + 1, k)].norm() > h[(k, k)].norm() {
                h.swap_rows(k, k + 1);
                y.swap_rows(k, k + 1);
            }
            let pivot = h[(k, k)];
            if pivot.norm() == 0.0 {
                return None;
            }
            let f = h[(k + 1, k)] / pivot;
            if f.norm() != 0.0 {
                for j in k..n {
                    let v = h[(k, j)];
                    h[(k + 1, j)] -= f * v;
                }
                for j in 0..m {
                    let v = y[(k, j)];
                    y[(k + 1, j)] -= f * v;
                }
            }
        }
        for k in (0..n).rev() {
            let pivot = h[(k, k)];
            if pivot.norm() == 0.0 {
                return None;
            }
            for j in 0..m {
                let mut acc = y[(k, j)];
                for i in k + 1..n {
                    acc -= h[(k, i)] * y[(i, j)];
                }
                y[(k, j)] = acc / pivot;
            }
        }
        let q = self.q.map(C64::from);
        let x = q * y;
        x.iter().all(|v| v.re.is_finite() && v.im.is_finite()).then_some(x)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn matches_a_dense_complex_solve() {
        let n = 7;
        let a = DMatrix::from_fn(n, n, |i, j| {
            ((i * 3 + j * 5) % 7) as f64 - 3.0 + if i == j { -2.0 } else { 0.0 }
        });
        let b = DMatrix::from_fn(n, 2, |i, j| (i + 2 * j) as f64 * 0.3 - 1.0);
        let r = Resolvent::new(&a);
        for omega in [1e-3, 0.7, 5.0, 40.0] {
            let x = r.solve(omega, &b).expect("not an eigenvalue");
            let m: DMatrix<C64> = DMatrix::from_fn(n, n, |i, j| {
                let d = if i == j {
                    C64::new(0.0, omega)
                } else {
                    C64::new(0.0, 0.0)
                };
                d - a[(i, j)]
            });
            let residual = &m * &x - b.map(C64::from);
            assert!(residual.iter().all(|v| v.norm() < 1e-11), "ω {omega}: {residual}");
        }
    }
}
