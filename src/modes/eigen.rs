//! Eigenvalues and eigenvectors of a real state matrix with faer — the only file that
//! talks to faer.
//!
//! faer returns eigenvectors unnormalized, with a scale and phase that may change between
//! runs; here every eigenvector is scaled to unit 2-norm and rotated so that its largest
//! component is real and positive, so that the classification and the reports are
//! reproducible.

use faer::{Mat, Par};
use nalgebra::{Complex, DMatrix, DVector};

use super::error::ModesError;

#[derive(Debug, Clone)]
pub struct EigenPair {
    pub value: Complex<f64>,
    /// Unit 2-norm, largest component real positive.
    pub vector: DVector<Complex<f64>>,
}

fn to_faer(a: &DMatrix<f64>) -> Mat<f64> {
    Mat::from_fn(a.nrows(), a.ncols(), |i, j| a[(i, j)])
}

fn check(a: &DMatrix<f64>) -> Result<(), ModesError> {
    match a.iter().position(|v| !v.is_finite()) {
        Some(k) => Err(ModesError::NonFiniteMatrix {
            row: k % a.nrows(),
            column: k / a.nrows(),
        }),
        None => Ok(()),
    }
}

/// Normalize to unit norm and fix the phase (largest component real, positive).
pub fn normalize(v: &mut DVector<Complex<f64>>) {
    let norm = v.iter().map(|c| c.norm_sqr()).sum::<f64>().sqrt();
    if norm == 0.0 {
        return;
    }
    let largest = v
        .iter()
        .copied()
        .max_by(|a, b| a.norm_sqr().total_cmp(&b.norm_sqr()))
        .unwrap_or(Complex::new(1.0, 0.0));
    let phase = largest.conj() / largest.norm();
    for c in v.iter_mut() {
        *c = *c * phase / norm;
    }
}

/// All eigenpairs of `a`.
pub fn eigen_decomposition(a: &DMatrix<f64>) -> Result<Vec<EigenPair>, ModesError> {
    check(a)?;
    faer::set_global_parallelism(Par::Seq);
    let evd = to_faer(a)
        .eigen()
        .map_err(|_| ModesError::NoConvergence { size: a.nrows() })?;
    let s = evd.S().column_vector();
    let u = evd.U();
    let n = a.nrows();
    let pairs: Vec<EigenPair> = (0..n)
        .map(|k| {
            let value = s[k];
            let mut vector = DVector::from_fn(n, |i, _| u[(i, k)]);
            normalize(&mut vector);
            EigenPair { value, vector }
        })
        .collect();
    if pairs.iter().any(|p| !p.value.re.is_finite() || !p.value.im.is_finite()) {
        return Err(ModesError::NonFiniteEigenvalue { size: n });
    }
    Ok(pairs)
}

/// Eigenvalues only.
pub fn eigenvalues(a: &DMatrix<f64>) -> Result<Vec<Complex<f64>>, ModesError> {
    check(a)?;
    faer::set_global_parallelism(Par::Seq);
    to_faer(a)
        .eigenvalues()
        .map_err(|_| ModesError::NoConvergence { size: a.nrows() })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rotation_generator_has_conjugate_imaginary_pair() {
        let a = DMatrix::from_row_slice(2, 2, &[0.0, -2.0, 2.0, 0.0]);
        let pairs = eigen_decomposition(&a).unwrap();
        let mut ims: Vec<f64> = pairs.iter().map(|p| p.value.im).collect();
        ims.sort_by(f64::total_cmp);
        assert!((ims[0] + 2.0).abs() < 1e-12 && (ims[1] - 2.0).abs() < 1e-12);
        for p in &pairs {
            let av = a.map(|x| Complex::new(x, 0.0)) * &p.vector;
            assert!((av - &p.vector * p.value).norm() < 1e-12);
            assert!((p.vector.norm() - 1.0).abs() < 1e-12);
        }
    }
}
