//! A square banded matrix: entry (i, j) may be non-zero only for `j − ku ≤ i ≤ j + kl`
//! (lower bandwidth kl, upper bandwidth ku). Every other entry is a structural zero.
//!
//! Storage is LAPACK's band layout for `dgbtrf` (column-major, `2 kl + ku + 1` slots per
//! column): column j holds rows `j − ku − kl … j + kl`, entry (i, j) at slot
//! `kl + ku + i − j`. The top kl slots of each column are zero here and receive the fill-in
//! of the LU with partial pivoting ([`super::banded_lu`]), whose U has bandwidth kl + ku.
//! Memory is `(2 kl + ku + 1) · n` values, never n².

use nalgebra::DMatrix;

#[derive(Debug, Clone, PartialEq)]
pub struct Banded {
    pub(super) n: usize,
    pub(super) kl: usize,
    pub(super) ku: usize,
    /// Column-major band, `ld()` slots per column.
    pub(super) ab: Vec<f64>,
}

impl Banded {
    /// The n × n zero matrix with bandwidths kl, ku (each at most n − 1: wider is the same).
    pub fn zeros(n: usize, kl: usize, ku: usize) -> Self {
        let (kl, ku) = (kl.min(n.saturating_sub(1)), ku.min(n.saturating_sub(1)));
        Self {
            n,
            kl,
            ku,
            ab: vec![0.0; (2 * kl + ku + 1) * n],
        }
    }

    pub fn size(&self) -> usize {
        self.n
    }

    pub fn lower_bandwidth(&self) -> usize {
        self.kl
    }

    pub fn upper_bandwidth(&self) -> usize {
        self.ku
    }

    /// Slots per column.
    pub(super) fn ld(&self) -> usize {
        2 * self.kl + self.ku + 1
    }

    /// Slot of (i, j); valid for `j − kl − ku ≤ i ≤ j + kl` (the band and its fill-in room).
    pub(super) fn slot(&self, i: usize, j: usize) -> usize {
        j * self.ld() + self.kl + self.ku + i - j
    }

    /// Whether (i, j) is inside the band (may be non-zero).
    pub fn in_band(&self, i: usize, j: usize) -> bool {
        i < self.n && j < self.n && i <= j + self.kl && j <= i + self.ku
    }

    /// Entry (i, j); 0 outside the band.
    pub fn get(&self, i: usize, j: usize) -> f64 {
        if self.in_band(i, j) {
            self.ab[self.slot(i, j)]
        } else {
            0.0
        }
    }

    /// Set entry (i, j). Panics outside the band: a structural zero cannot hold a value
    /// (the caller's sparsity pattern and the bandwidths disagree — a programming error).
    pub fn set(&mut self, i: usize, j: usize, value: f64) {
        assert!(
            self.in_band(i, j),
            "entry ({i}, {j}) is outside the band (n = {}, kl = {}, ku = {})",
            self.n,
            self.kl,
            self.ku
        );
        let s = self.slot(i, j);
        self.ab[s] = value;
    }

    /// `A x`.
    pub fn mul_vec(&self, x: &[f64]) -> Vec<f64> {
        assert_eq!(x.len(), self.n, "vector length against matrix size");
        let mut y = vec![0.0; self.n];
        for (j, &xj) in x.iter().enumerate() {
            for (i, yi) in y
                .iter_mut()
                .enumerate()
                .take((j + self.kl + 1).min(self.n))
                .skip(j.saturating_sub(self.ku))
            {
                *yi += self.ab[self.slot(i, j)] * xj;
            }
        }
        y
    }

    /// The same matrix stored densely (for comparisons with dense algorithms; n² memory).
    pub fn to_dense(&self) -> DMatrix<f64> {
        DMatrix::from_fn(self.n, self.n, |i, j| self.get(i, j))
    }

    /// The band of a dense matrix (entries outside it are dropped).
    pub fn from_dense(a: &DMatrix<f64>, kl: usize, ku: usize) -> Self {
        assert!(a.is_square(), "a banded matrix is square");
        let mut b = Self::zeros(a.nrows(), kl, ku);
        for j in 0..b.n {
            for i in j.saturating_sub(b.ku)..(j + b.kl + 1).min(b.n) {
                b.set(i, j, a[(i, j)]);
            }
        }
        b
    }
}

impl crate::jacobian::JacobianSink for Banded {
    fn set(&mut self, row: usize, column: usize, value: f64) {
        Banded::set(self, row, column, value);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn entries_round_trip_and_outside_is_zero() {
        let mut b = Banded::zeros(5, 1, 2);
        for j in 0..5 {
            for i in 0..5 {
                if b.in_band(i, j) {
                    b.set(i, j, (10 * i + j) as f64 + 1.0);
                }
            }
        }
        let d = b.to_dense();
        for j in 0..5 {
            for i in 0..5 {
                let inside = i <= j + 1 && j <= i + 2;
                assert_eq!(b.in_band(i, j), inside, "({i}, {j})");
                let expected = if inside { (10 * i + j) as f64 + 1.0 } else { 0.0 };
                assert_eq!(d[(i, j)], expected, "({i}, {j})");
            }
        }
        assert_eq!(Banded::from_dense(&d, 1, 2), b);
    }

    #[test]
    fn product_matches_the_dense_one() {
        let mut b = Banded::zeros(7, 2, 1);
        for j in 0..7usize {
            for i in j.saturating_sub(1)..(j + 3).min(7) {
                b.set(i, j, ((i * 7 + j * 3) % 11) as f64 - 5.0);
            }
        }
        let x: Vec<f64> = (0..7).map(|k| k as f64 * 0.5 - 1.0).collect();
        let dense = b.to_dense() * nalgebra::DVector::from_column_slice(&x);
        assert_eq!(b.mul_vec(&x), dense.as_slice());
    }

    #[test]
    fn bandwidths_are_clamped_to_the_size() {
        let b = Banded::zeros(3, 10, 10);
        assert_eq!((b.lower_bandwidth(), b.upper_bandwidth()), (2, 2));
        assert!(b.in_band(2, 0) && b.in_band(0, 2));
        assert_eq!(Banded::zeros(0, 4, 4).size(), 0);
    }

    #[test]
    #[should_panic(expected = "outside the band")]
    fn a_structural_zero_cannot_be_set() {
        Banded::zeros(4, 1, 1).set(3, 0, 1.0);
    }
}
