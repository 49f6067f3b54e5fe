//! Shared builders for the `lyapunov_*` tests: small mechanical systems, seeded random stable
//! systems, and the eigen-decomposition the modal route takes (the analysis's own).

#![allow(dead_code)]

use std::ops::Range;

use aerostab::modes::eigen::eigen_decomposition;
use nalgebra::{Complex, DMatrix};

/// SDOF `m ẍ + c ẋ + k x = F`, state [x, ẋ]: (A, B) with B the force input.
pub fn sdof(m: f64, c: f64, k: f64) -> (DMatrix<f64>, DMatrix<f64>) {
    let a = DMatrix::from_row_slice(2, 2, &[0.0, 1.0, -k / m, -c / m]);
    let b = DMatrix::from_row_slice(2, 1, &[0.0, 1.0 / m]);
    (a, b)
}

/// A's eigenvalues and unit eigenvectors (columns), from the analysis's eigen-decomposition.
pub fn eigen(a: &DMatrix<f64>) -> (Vec<Complex<f64>>, DMatrix<Complex<f64>>) {
    let triples = eigen_decomposition(a).expect("eigen-decomposition");
    let values = triples.iter().map(|t| t.value).collect();
    let n = a.nrows();
    let vectors = DMatrix::from_fn(n, n, |i, j| triples[j].vector[i]);
    (values, vectors)
}

/// ‖x − y‖_F / ‖y‖_F.
pub fn relative(x: &DMatrix<f64>, y: &DMatrix<f64>) -> f64 {
    (x - y).norm() / y.norm()
}

/// xorshift64*: a seeded generator, uniform in [−1, 1).
pub struct Rng(u64);

impl Rng {
    pub fn new(seed: u64) -> Self {
        Self(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1)
    }
    pub fn uniform(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        let bits = self.0.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11;
        2.0 * (bits as f64 / (1u64 << 53) as f64) - 1.0
    }
    pub fn matrix(&mut self, rows: usize, columns: usize) -> DMatrix<f64> {
        DMatrix::from_fn(rows, columns, |_, _| self.uniform())
    }
}

/// A random n×n Hurwitz matrix: R shifted left so that its rightmost eigenvalue sits at
/// −margin.
pub fn random_hurwitz(rng: &mut Rng, n: usize, margin: f64) -> DMatrix<f64> {
    let r = rng.matrix(n, n);
    let (values, _) = eigen(&r);
    let rightmost = values.iter().map(|l| l.re).fold(f64::NEG_INFINITY, f64::max);
    r - DMatrix::identity(n, n) * (rightmost + margin)
}

/// An augmented system `[[A, M], [0, F]]` from its parts, F block diagonal in `blocks`
/// (given as the blocks' matrices); returns A_a and the absolute block ranges.
pub fn augmented(a: &DMatrix<f64>, m: &DMatrix<f64>, blocks: &[DMatrix<f64>]) -> (DMatrix<f64>, Vec<Range<usize>>) {
    let n = a.nrows();
    let filter: usize = blocks.iter().map(|b| b.nrows()).sum();
    let total = n + filter;
    let mut a_aug = DMatrix::<f64>::zeros(total, total);
    a_aug.view_mut((0, 0), (n, n)).copy_from(a);
    a_aug.view_mut((0, n), (n, filter)).copy_from(m);
    let mut ranges = Vec::new();
    let mut start = n;
    for block in blocks {
        let len = block.nrows();
        a_aug.view_mut((start, start), (len, len)).copy_from(block);
        ranges.push(start..start + len);
        start += len;
    }
    (a_aug, ranges)
}
