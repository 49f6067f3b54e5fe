//! The resolvent `(jωI − A)⁻¹ B` of a real state matrix A at many frequencies ω [rad/s]:
//! A is reduced once to upper-Hessenberg form `A = Q H Qᵀ` (Q orthogonal), then each ω is
//! one O(n²) elimination of the complex Hessenberg system `(jωI − H) Y = Qᵀ B` (partial
//! pivoting between adjacent rows) and `X = Q Y`. Exact linear algebra, no eigenvectors
//! (which a defective or ill-conditioned A would spoil).
//!
//! A [`Transfer`] fixes B and an output matrix C once (`Qᵀ B` and `C Q` precomputed), so
//! that `C (jωI − A)⁻¹ B` costs one elimination in a reused row-major workspace per ω: no
//! allocation of n × n per frequency.

use std::cell::RefCell;

use nalgebra::{Complex, DMatrix};

pub type C64 = Complex<f64>;

/// A state matrix prepared for its resolvent.
#[derive(Debug, Clone)]
pub struct Resolvent {
    q: DMatrix<f64>,
    h: DMatrix<f64>,
}

/// `C (jωI − A)⁻¹ B` for fixed B (n × m) and C (p × n).
#[derive(Debug)]
pub struct Transfer {
    /// H row-major, n × n (only the Hessenberg part is read).
    h: Vec<f64>,
    n: usize,
    /// Qᵀ B, row-major n × m.
    qtb: Vec<f64>,
    m: usize,
    /// C Q (p × n).
    cq: DMatrix<f64>,
    /// The elimination's workspace: the shifted H (n × n) and Y (n × m), row-major.
    work: RefCell<(Vec<C64>, Vec<C64>)>,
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

    /// The transfer `C (jωI − A)⁻¹ B` with B (n × m) and C (p × n) fixed.
    pub fn transfer(&self, b: &DMatrix<f64>, c: &DMatrix<f64>) -> Transfer {
        let n = self.len();
        let m = b.ncols();
        let qtb = self.q.transpose() * b;
        Transfer {
            h: (0..n * n).map(|k| self.h[(k / n, k % n)]).collect(),
            n,
            qtb: (0..n * m).map(|k| qtb[(k / m, k % m)]).collect(),
            m,
            cq: c * &self.q,
            work: RefCell::new((vec![C64::default(); n * n], vec![C64::default(); n * m])),
        }
    }

    /// `(jωI − A)⁻¹ b` (n × m) at ω [rad/s]; None at an eigenvalue (a zero pivot) or a
    /// non-finite result.
    pub fn solve(&self, omega: f64, b: &DMatrix<f64>) -> Option<DMatrix<C64>> {
        self.transfer(b, &DMatrix::identity(self.len(), self.len())).at(omega)
    }
}

impl Transfer {
    /// `C (jωI − A)⁻¹ B` (p × m) at ω [rad/s]; None at an eigenvalue (a zero pivot) or a
    /// non-finite result.
    pub fn at(&self, omega: f64) -> Option<DMatrix<C64>> {
        let (n, m) = (self.n, self.m);
        let mut work = self.work.borrow_mut();
        let (h, y) = &mut *work;
        let s = C64::new(0.0, omega);
        for i in 0..n {
            for j in i.saturating_sub(1)..n {
                let d = if i == j { s } else { C64::default() };
                h[i * n + j] = d - self.h[i * n + j];
            }
        }
        for (yk, bk) in y.iter_mut().zip(&self.qtb) {
            *yk = C64::from(*bk);
        }
        for k in 0..n.saturating_sub(1) {
            if h[(k + 1) * n + k].norm() > h[k * n + k].norm() {
                for j in k..n {
                    h.swap(k * n + j, (k + 1) * n + j);
                }
                for j in 0..m {
                    y.swap(k * m + j, (k + 1) * m + j);
                }
            }
            let pivot = h[k * n + k];
            if pivot.norm() == 0.0 {
                return None;
            }
            let f = h[(k + 1) * n + k] / pivot;
            if f.norm() != 0.0 {
                let (upper, lower) = h.split_at_mut((k + 1) * n);
                let (row, next) = (&upper[k * n + k..k * n + n], &mut lower[k..n]);
                for (t, v) in next.iter_mut().zip(row) {
                    *t -= f * v;
                }
                for j in 0..m {
                    let v = y[k * m + j];
                    y[(k + 1) * m + j] -= f * v;
                }
            }
        }
        for k in (0..n).rev() {
            let pivot = h[k * n + k];
            if pivot.norm() == 0.0 {
                return None;
            }
            let row = &h[k * n + k + 1..k * n + n];
            for j in 0..m {
                let mut acc = y[k * m + j];
                for (i, hki) in row.iter().enumerate() {
                    acc -= hki * y[(k + 1 + i) * m + j];
                }
                y[k * m + j] = acc / pivot;
            }
        }
        let p = self.cq.nrows();
        let x = DMatrix::from_fn(p, m, |r, j| {
            (0..n).fold(C64::default(), |acc, i| acc + y[i * m + j] * self.cq[(r, i)])
        });
        x.iter().all(|v| v.re.is_finite() && v.im.is_finite()).then_some(x)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn shifted(a: &DMatrix<f64>, omega: f64) -> DMatrix<C64> {
        DMatrix::from_fn(a.nrows(), a.ncols(), |i, j| {
            let d = if i == j {
                C64::new(0.0, omega)
            } else {
                C64::new(0.0, 0.0)
            };
            d - a[(i, j)]
        })
    }

    fn example(n: usize) -> (DMatrix<f64>, DMatrix<f64>, DMatrix<f64>) {
        let a = DMatrix::from_fn(n, n, |i, j| {
            ((i * 3 + j * 5) % 7) as f64 - 3.0 + if i == j { -2.0 } else { 0.0 }
        });
        let b = DMatrix::from_fn(n, 2, |i, j| (i + 2 * j) as f64 * 0.3 - 1.0);
        let c = DMatrix::from_fn(3, n, |i, j| ((i + 1) * (j + 2) % 5) as f64 - 2.0);
        (a, b, c)
    }

    #[test]
    fn matches_a_dense_complex_solve() {
        let (a, b, _) = example(7);
        let r = Resolvent::new(&a);
        for omega in [1e-3, 0.7, 5.0, 40.0] {
            let x = r.solve(omega, &b).expect("not an eigenvalue");
            let residual = shifted(&a, omega) * &x - b.map(C64::from);
            assert!(residual.iter().all(|v| v.norm() < 1e-11), "ω {omega}: {residual}");
        }
    }

    #[test]
    fn the_transfer_reuses_its_workspace_and_matches_c_times_the_solve() {
        let (a, b, c) = example(9);
        let r = Resolvent::new(&a);
        let t = r.transfer(&b, &c);
        for omega in [40.0, 1e-3, 0.7, 5.0, 0.7] {
            let direct = c.map(C64::from) * shifted(&a, omega).lu().solve(&b.map(C64::from)).unwrap();
            let got = t.at(omega).expect("not an eigenvalue");
            let diff = (&got - &direct).norm() / direct.norm();
            assert!(diff < 1e-12, "ω {omega}: {diff}");
        }
    }
}
