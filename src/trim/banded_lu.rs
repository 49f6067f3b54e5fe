//! LU factorization with partial pivoting of a [`Banded`] matrix, and its solve: LAPACK's
//! `dgbtf2` / `dgbtrs` (unblocked), written out in Rust.
//!
//! `P A = L U` with the row interchanges kept as LAPACK keeps them (pivot row of each
//! column, applied to the right-hand side as the forward substitution goes). The pivot of
//! column j is the largest |a_ij| among the kl rows below the diagonal and the diagonal
//! (the first such on ties), so the pivot rows and the arithmetic are those of dense
//! partial-pivoting LU on the same matrix (only the structural zeros are skipped). A row
//! interchange can move an entry up to kl + ku above the diagonal: U has bandwidth
//! kl + ku, held in the band's fill-in room. Work `O(n · kl · (kl + ku))`, no allocation
//! beyond the band and the pivot list.
//!
//! A zero pivot (the column has no non-zero at or below the diagonal) is an outcome, not
//! an error: the factorization goes on like LAPACK's (`info > 0`), records the first such
//! column, and [`BandedLu::solve`] returns `None`.

use super::banded::Banded;

#[derive(Debug, Clone)]
pub struct BandedLu {
    /// L's multipliers below the diagonal, U on and above it (bandwidth kl + ku).
    lu: Banded,
    /// Row interchanged with row j at step j.
    pivots: Vec<usize>,
    /// The first column with a zero pivot (A singular).
    zero_pivot: Option<usize>,
}

impl BandedLu {
    /// Factorize `a`.
    pub fn new(a: Banded) -> Self {
        let mut lu = a;
        let (n, kl, ku) = (lu.n, lu.kl, lu.ku);
        let mut pivots = Vec::with_capacity(n);
        let mut zero_pivot = None;
        // The last column the interchanges so far have reached (U's fill-in).
        let mut reach = 0;
        for j in 0..n {
            let below = kl.min(n - 1 - j);
            let diagonal = lu.slot(j, j);
            let mut p = 0;
            let mut largest = lu.ab[diagonal].abs();
            for k in 1..=below {
                let v = lu.ab[diagonal + k].abs();
                if v > largest {
                    (p, largest) = (k, v);
                }
            }
            pivots.push(j + p);
            let pivot = lu.ab[diagonal + p];
            if pivot == 0.0 {
                zero_pivot.get_or_insert(j);
                continue;
            }
            reach = reach.max((j + ku + p).min(n - 1));
            if p != 0 {
                for c in j..=reach {
                    let (top, bottom) = (lu.slot(j, c), lu.slot(j + p, c));
                    lu.ab.swap(top, bottom);
                }
            }
            let inverse = 1.0 / pivot;
            for k in 1..=below {
                lu.ab[diagonal + k] *= inverse;
            }
            for c in j + 1..=reach {
                let row = lu.slot(j, c);
                let u = lu.ab[row];
                for k in 1..=below {
                    let l = lu.ab[diagonal + k];
                    lu.ab[row + k] -= u * l;
                }
            }
        }
        Self { lu, pivots, zero_pivot }
    }

    pub fn size(&self) -> usize {
        self.lu.n
    }

    /// The first column whose pivot was zero: `Some` when the matrix is singular.
    pub fn zero_pivot(&self) -> Option<usize> {
        self.zero_pivot
    }

    /// `x` with `A x = b`; `None` when A is singular. (A non-finite entry of A or b gives
    /// non-finite values: the caller checks what it needs.)
    pub fn solve(&self, b: &[f64]) -> Option<Vec<f64>> {
        assert_eq!(b.len(), self.size(), "right-hand side length against matrix size");
        if self.zero_pivot.is_some() {
            return None;
        }
        let lu = &self.lu;
        let (n, kl) = (lu.n, lu.kl);
        let mut x = b.to_vec();
        // L y = P b, the interchanges applied column by column.
        for j in 0..n {
            let p = self.pivots[j];
            if p != j {
                x.swap(j, p);
            }
            let (xj, diagonal) = (x[j], lu.slot(j, j));
            for k in 1..=kl.min(n - 1 - j) {
                x[j + k] -= lu.ab[diagonal + k] * xj;
            }
        }
        // U x = y, U with bandwidth kl + ku.
        for j in (0..n).rev() {
            let (above, rest) = x.split_at_mut(j);
            rest[0] /= lu.ab[lu.slot(j, j)];
            let xj = rest[0];
            for (i, xi) in above.iter_mut().enumerate().skip(j.saturating_sub(kl + lu.ku)) {
                *xi -= lu.ab[lu.slot(i, j)] * xj;
            }
        }
        Some(x)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{DMatrix, DVector};

    /// A small deterministic generator (xorshift64*), uniform in [−1, 1).
    struct Uniform(u64);

    impl Uniform {
        fn next(&mut self) -> f64 {
            self.0 ^= self.0 >> 12;
            self.0 ^= self.0 << 25;
            self.0 ^= self.0 >> 27;
            let bits = self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11;
            bits as f64 / (1u64 << 52) as f64 - 1.0
        }
    }

    /// A random banded matrix; `weak_diagonal` scales the diagonal by 0.05 so that partial
    /// pivoting must interchange rows.
    fn random(n: usize, kl: usize, ku: usize, weak_diagonal: bool, g: &mut Uniform) -> Banded {
        let mut a = Banded::zeros(n, kl, ku);
        for j in 0..n {
            for i in j.saturating_sub(a.ku)..(j + a.kl + 1).min(n) {
                let scale = if weak_diagonal && i == j { 0.05 } else { 1.0 };
                a.set(i, j, scale * g.next());
            }
        }
        a
    }

    fn max_abs(v: impl IntoIterator<Item = f64>) -> f64 {
        crate::numeric::max_abs(v)
    }

    /// Against nalgebra's dense partial-pivoting LU: the same solution to 1e-12 relative
    /// and a residual ‖A x − b‖∞ at round-off, for diagonals that need no interchange and
    /// weak ones that need many, at bandwidths from diagonal to full. (The pivots and the
    /// operations are dense LU's, so the agreement is far better than the bound.)
    #[test]
    fn agrees_with_dense_lu_on_random_banded_matrices() {
        let mut g = Uniform(0x9e37_79b9_7f4a_7c15);
        let mut interchanged = 0;
        for n in [1, 2, 3, 5, 17, 60, 301] {
            for (kl, ku) in [(0, 0), (1, 1), (4, 4), (1, 3), (3, 1), (2, 0), (0, 2), (n, n)] {
                // A weak diagonal in a triangular matrix is only ill-conditioning.
                for weak in [false, true].into_iter().filter(|w| !w || kl.min(ku) > 0) {
                    let a = random(n, kl, ku, weak, &mut g);
                    let b: Vec<f64> = (0..n).map(|_| g.next()).collect();
                    let dense = a.to_dense();
                    let expected = dense
                        .clone()
                        .lu()
                        .solve(&DVector::from_column_slice(&b))
                        .unwrap_or_else(|| panic!("n = {n} kl = {kl} ku = {ku}: {dense}"));
                    let lu = BandedLu::new(a.clone());
                    interchanged += lu.pivots.iter().enumerate().filter(|(j, p)| j != *p).count();
                    let x = lu.solve(&b).expect("a random matrix is regular");
                    let scale = max_abs(expected.iter().copied());
                    let difference = max_abs(x.iter().zip(expected.iter()).map(|(a, b)| a - b));
                    assert!(
                        difference <= 1e-12 * scale,
                        "n = {n} kl = {kl} ku = {ku} weak = {weak}: ‖x − x_dense‖∞ = {difference:e} of {scale:e}"
                    );
                    let ax = a.mul_vec(&x);
                    let residual = max_abs(ax.iter().zip(&b).map(|(p, q)| p - q));
                    let norm_a = max_abs(dense.iter().copied());
                    assert!(
                        residual <= 1e-13 * (n as f64) * norm_a * scale.max(1.0),
                        "n = {n} kl = {kl} ku = {ku} weak = {weak}: ‖Ax − b‖∞ = {residual:e}"
                    );
                }
            }
        }
        assert!(
            interchanged > 100,
            "the weak diagonals needed only {interchanged} interchanges"
        );
    }

    /// A weak diagonal with a large sub-diagonal entry must be interchanged: without
    /// pivoting the 1e-18 pivot would lose every digit of the solution.
    #[test]
    fn pivots_where_elimination_without_interchange_fails() {
        let mut a = Banded::zeros(3, 1, 1);
        for (i, j, v) in [
            (0, 0, 1e-18),
            (1, 0, 1.0),
            (0, 1, 1.0),
            (1, 1, 1.0),
            (2, 1, 1.0),
            (1, 2, 2.0),
            (2, 2, 3.0),
        ] {
            a.set(i, j, v);
        }
        let x_true = [1.0, 2.0, 3.0];
        let b = a.mul_vec(&x_true);
        let lu = BandedLu::new(a);
        assert_eq!(lu.pivots[0], 1);
        let x = lu.solve(&b).unwrap();
        for (x, t) in x.iter().zip(x_true) {
            assert!((x - t).abs() < 1e-14, "{x} vs {t}");
        }
    }

    /// Singular matrices are reported, not solved: a zero column, and two equal rows whose
    /// elimination leaves an exact zero pivot.
    #[test]
    fn singular_matrices_have_no_solution() {
        let mut zero_column = Banded::zeros(4, 1, 1);
        for (i, j, v) in [
            (0, 0, 1.0),
            (1, 0, 0.5),
            (2, 2, 1.0),
            (3, 3, 1.0),
            (2, 3, 1.0),
            (3, 2, 2.0),
        ] {
            zero_column.set(i, j, v);
        }
        let lu = BandedLu::new(zero_column);
        assert_eq!(lu.zero_pivot(), Some(1));
        assert_eq!(lu.solve(&[1.0; 4]), None);
        let mut equal_rows = Banded::zeros(3, 1, 1);
        for (i, j, v) in [
            (0, 0, 1.0),
            (0, 1, 2.0),
            (1, 0, 1.0),
            (1, 1, 2.0),
            (1, 2, 0.0),
            (2, 1, 5.0),
            (2, 2, 1.0),
        ] {
            equal_rows.set(i, j, v);
        }
        let lu = BandedLu::new(equal_rows);
        // Row 1 eliminates to zero; it is interchanged with row 2, and column 2's pivot is 0.
        assert_eq!(lu.zero_pivot(), Some(2));
        assert_eq!(lu.solve(&[1.0, 1.0, 1.0]), None);
        let dense = DMatrix::from_row_slice(3, 3, &[1.0, 2.0, 0.0, 1.0, 2.0, 0.0, 0.0, 5.0, 1.0]);
        assert!(
            dense.lu().solve(&DVector::from_element(3, 1.0)).is_none(),
            "the oracle agrees"
        );
    }

    #[test]
    fn the_empty_system_is_solved_by_the_empty_vector() {
        assert_eq!(BandedLu::new(Banded::zeros(0, 2, 2)).solve(&[]), Some(vec![]));
    }
}
