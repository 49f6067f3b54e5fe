//! Eigenvalues and eigenvectors of a real state matrix with faer — the only file that
//! talks to faer.
//!
//! The matrix is balanced first ([`super::balance`]: an exact diagonal similarity that faer
//! does not apply itself), and the eigenvectors are mapped back.
//!
//! faer returns eigenvectors unnormalized, with a scale and phase that may change between
//! runs; here every eigenvector is scaled to unit 2-norm and rotated so that its largest
//! component is real and positive, so that the classification and the reports are
//! reproducible. The decomposition also returns each eigenvalue's left eigenvector w
//! (`wᴴA = λwᴴ`, unit norm) and its condition number `κ = 1/|wᴴv|` (unit w and v; κ = 1
//! for a normal matrix, ∞ for a defective eigenvalue): a perturbation E of A moves λ by
//! `wᴴEv / wᴴv` to first order, at most κ‖E‖.
//!
//! [`nearest_eigenpair`] follows one mode cheaply (the bisection of a stability crossing):
//! inverse iteration `x ← (A − σI)⁻¹x`, one complex LU factorization for all solves, with
//! the eigenvalue from the Rayleigh quotient `λ = xᴴAx` (unit x). It converges to the
//! eigenvalue nearest σ; the caller checks by MAC that it is the mode it meant.

use faer::diag::Diag;
use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::evd::{self, ComputeEigenvectors, EvdParams};
use faer::linalg::solvers::Solve;
use faer::{Mat, MatRef, Par, Spec};
use nalgebra::{Complex, DMatrix, DVector};

use super::error::ModesError;

#[derive(Debug, Clone)]
pub struct EigenPair {
    pub value: Complex<f64>,
    /// Unit 2-norm, largest component real positive.
    pub vector: DVector<Complex<f64>>,
}

/// An eigenvalue with its right and left eigenvectors.
#[derive(Debug, Clone)]
pub struct EigenTriple {
    pub value: Complex<f64>,
    /// Right eigenvector v (`Av = λv`): unit 2-norm, largest component real positive.
    pub vector: DVector<Complex<f64>>,
    /// Left eigenvector w (`wᴴA = λwᴴ`): unit 2-norm, phase such that wᴴv is real ≥ 0.
    pub left: DVector<Complex<f64>>,
    /// κ = 1/|wᴴv| ≥ 1 (∞ when wᴴv = 0: a defective eigenvalue).
    pub condition: f64,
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

/// Column k of an eigenvector matrix in faer's real packed form: a real eigenvalue's
/// vector is its column; for a complex pair in columns (j, j + 1) with Im λ_j > 0,
/// `v_j = u_j + i u_{j+1}` and `v_{j+1} = conj(v_j)`.
fn unpack(u: MatRef<'_, f64>, im: &[f64], k: usize) -> DVector<Complex<f64>> {
    let n = u.nrows();
    if im[k] == 0.0 {
        DVector::from_fn(n, |i, _| Complex::new(u[(i, k)], 0.0))
    } else if im[k] > 0.0 {
        DVector::from_fn(n, |i, _| Complex::new(u[(i, k)], u[(i, k + 1)]))
    } else {
        DVector::from_fn(n, |i, _| Complex::new(u[(i, k - 1)], -u[(i, k)]))
    }
}

/// All eigenvalues of `a` with their right and left eigenvectors.
pub fn eigen_decomposition(a: &DMatrix<f64>) -> Result<Vec<EigenTriple>, ModesError> {
    Ok(decompose(a, false)?.1)
}

/// Every eigenvalue of `a`, and the eigen-triples of those with Im λ ≥ 0 only (one per
/// conjugate pair: the modes), which halves the vectors' memory.
pub fn modal_decomposition(a: &DMatrix<f64>) -> Result<(Vec<Complex<f64>>, Vec<EigenTriple>), ModesError> {
    decompose(a, true)
}

fn decompose(a: &DMatrix<f64>, upper_only: bool) -> Result<(Vec<Complex<f64>>, Vec<EigenTriple>), ModesError> {
    let owned = a.clone();
    let n = a.nrows();
    super::gate::run(move || super::deadline::within(n, move || decompose_here(&owned, upper_only)))
}

fn decompose_here(a: &DMatrix<f64>, upper_only: bool) -> Result<(Vec<Complex<f64>>, Vec<EigenTriple>), ModesError> {
    check(a)?;
    let n = a.nrows();
    // B = D⁻¹AD (super::balance): A's right eigenvectors are D v, its left ones D⁻¹ w.
    let (balanced, scale) = super::balance::balance(a);
    let a = &balanced;
    let params: Spec<EvdParams, f64> = Default::default();
    let (mut re, mut im) = (Diag::<f64>::zeros(n), Diag::<f64>::zeros(n));
    let (mut right, mut left) = (Mat::<f64>::zeros(n, n), Mat::<f64>::zeros(n, n));
    let yes = ComputeEigenvectors::Yes;
    let mut scratch = MemBuffer::new(evd::evd_scratch::<f64>(n, yes, yes, Par::Seq, params));
    evd::evd_real(
        to_faer(a).as_ref(),
        re.as_mut(),
        im.as_mut(),
        Some(left.as_mut()),
        Some(right.as_mut()),
        Par::Seq,
        MemStack::new(&mut scratch),
        params,
    )
    .map_err(|_| ModesError::NoConvergence { size: n })?;
    let re: Vec<f64> = re.column_vector().iter().copied().collect();
    let im: Vec<f64> = im.column_vector().iter().copied().collect();
    if re.iter().chain(&im).any(|v| !v.is_finite()) {
        return Err(ModesError::NonFiniteEigenvalue { size: n });
    }
    let values: Vec<Complex<f64>> = re.iter().zip(&im).map(|(&r, &i)| Complex::new(r, i)).collect();
    drop(scratch);
    let triples = (0..n)
        .filter(|&k| !upper_only || im[k] >= 0.0)
        .map(|k| {
            let mut vector = unpack(right.as_ref(), &im, k);
            let mut left = unpack(left.as_ref(), &im, k);
            for ((v, w), d) in vector.iter_mut().zip(left.iter_mut()).zip(&scale) {
                *v *= *d;
                *w /= *d;
            }
            normalize(&mut vector);
            let norm = left.norm();
            if norm > 0.0 {
                left /= Complex::new(norm, 0.0);
            }
            let wv = left.dotc(&vector);
            if wv.norm() > 0.0 {
                // Rotate w so that wᴴv = |wᴴv|: wᴴv picks up conj(phase).
                left *= wv / wv.norm();
            }
            let condition = 1.0 / left.dotc(&vector).norm();
            EigenTriple {
                value: Complex::new(re[k], im[k]),
                vector,
                left,
                condition,
            }
        })
        .collect();
    Ok((values, triples))
}

/// Eigenvalues only.
pub fn eigenvalues(a: &DMatrix<f64>) -> Result<Vec<Complex<f64>>, ModesError> {
    check(a)?;
    faer::set_global_parallelism(Par::Seq);
    let (balanced, _) = super::balance::balance(a);
    let n = a.nrows();
    super::gate::run(move || {
        super::deadline::within(n, move || {
            to_faer(&balanced)
                .eigenvalues()
                .map_err(|_| ModesError::NoConvergence { size: n })
        })
    })
}

/// All inner products `vᵢᴴwⱼ` of two sets of equally long vectors (the numerators of the
/// tracker's MAC matrix), as one complex matrix product `VᴴW`.
pub fn inner_products(vs: &[&DVector<Complex<f64>>], ws: &[&DVector<Complex<f64>>]) -> DMatrix<Complex<f64>> {
    let n = vs.first().or(ws.first()).map_or(0, |v| v.len());
    assert!(
        vs.iter().chain(ws).all(|v| v.len() == n),
        "vectors of different lengths"
    );
    let v = Mat::from_fn(n, vs.len(), |i, j| vs[j][i]);
    let w = Mat::from_fn(n, ws.len(), |i, j| ws[j][i]);
    let mut g = Mat::<Complex<f64>>::zeros(vs.len(), ws.len());
    super::gate::run(|| {
        faer::linalg::matmul::matmul(
            g.as_mut(),
            faer::Accum::Replace,
            v.as_ref().adjoint(),
            w.as_ref(),
            Complex::new(1.0, 0.0),
            Par::Seq,
        )
    });
    DMatrix::from_fn(vs.len(), ws.len(), |i, j| g[(i, j)])
}

/// Inverse iteration accepts an eigenpair whose residual `‖Ax − λx‖` (unit x) is below
/// this fraction of `‖A‖∞`, a backward error far below the finite-difference error of A
/// itself; it goes on while the residual still halves per solve, so that the pair ends
/// at round-off (`‖A‖∞` is set by the stiff tether rows, and a slow mode needs the
/// residual well below it).
pub const INVERSE_ITERATION_TOLERANCE: f64 = 1e-12;
/// At most this many solves.
pub const INVERSE_ITERATION_MAX_SOLVES: usize = 40;

/// The eigenpair of `a` nearest the shift `sigma`, by inverse iteration from `start`
/// (its length must be `a`'s size, not zero). `None` when the start is zero, or the iteration does not reach
/// [`INVERSE_ITERATION_TOLERANCE`] in [`INVERSE_ITERATION_MAX_SOLVES`] solves or the
/// shifted matrix is singular to working precision (σ on an eigenvalue).
pub fn nearest_eigenpair(
    a: &DMatrix<f64>,
    sigma: Complex<f64>,
    start: &DVector<Complex<f64>>,
) -> Result<Option<EigenPair>, ModesError> {
    super::gate::run(|| nearest_here(a, sigma, start))
}

fn nearest_here(
    a: &DMatrix<f64>,
    sigma: Complex<f64>,
    start: &DVector<Complex<f64>>,
) -> Result<Option<EigenPair>, ModesError> {
    check(a)?;
    let n = a.nrows();
    assert_eq!(start.len(), n, "start vector of the wrong length");
    faer::set_global_parallelism(Par::Seq);
    let shifted = Mat::from_fn(n, n, |i, j| {
        let d = if i == j { sigma } else { Complex::new(0.0, 0.0) };
        Complex::new(a[(i, j)], 0.0) - d
    });
    let lu = shifted.partial_piv_lu();
    let norm_inf = (0..n)
        .map(|i| a.row(i).iter().map(|v| v.abs()).sum::<f64>())
        .fold(0.0, f64::max);
    let tolerance = INVERSE_ITERATION_TOLERANCE * norm_inf.max(f64::MIN_POSITIVE);
    let apply = |x: &DVector<Complex<f64>>| -> DVector<Complex<f64>> {
        let re = a * x.map(|c| c.re);
        let im = a * x.map(|c| c.im);
        DVector::from_fn(n, |i, _| Complex::new(re[i], im[i]))
    };
    if start.norm() == 0.0 {
        return Ok(None);
    }
    let mut x = start.clone();
    normalize(&mut x);
    let mut best: Option<(f64, EigenPair)> = None;
    for _ in 0..INVERSE_ITERATION_MAX_SOLVES {
        let mut rhs = Mat::from_fn(n, 1, |i, _| x[i]);
        lu.solve_in_place(&mut rhs);
        let mut y = DVector::from_fn(n, |i, _| rhs[(i, 0)]);
        if y.iter().any(|c| !c.re.is_finite() || !c.im.is_finite()) {
            break;
        }
        normalize(&mut y);
        x = y;
        let ax = apply(&x);
        let value = x.dotc(&ax);
        let residual = (&ax - &x * value).norm();
        if !residual.is_finite() {
            break;
        }
        let previous = best.as_ref().map_or(f64::INFINITY, |b| b.0);
        if residual < previous {
            best = Some((
                residual,
                EigenPair {
                    value,
                    vector: x.clone(),
                },
            ));
        }
        if residual <= tolerance && residual > 0.5 * previous {
            break;
        }
    }
    Ok(best.filter(|b| b.0 <= tolerance).map(|b| b.1))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Inverse iteration finds the decomposition's eigenpair nearest the shift, from a
    /// start vector that is only roughly right, on a non-normal matrix.
    #[test]
    fn inverse_iteration_finds_the_nearest_eigenpair() {
        let n = 12;
        let a = DMatrix::from_fn(n, n, |i, j| {
            let (i, j) = (i as f64, j as f64);
            (0.3 * i - 0.7 * j).sin() + if i == j { 0.1 * i } else { 0.0 } + if j == i + 1.0 { 2.0 } else { 0.0 }
        });
        let pairs = eigen_decomposition(&a).unwrap();
        for p in &pairs {
            let sigma = p.value + Complex::new(1e-3, -2e-3);
            let start = p.vector.map(|c| c + Complex::new(0.05, 0.0));
            let found = nearest_eigenpair(&a, sigma, &start).unwrap().expect("converges");
            assert!(
                (found.value - p.value).norm() < 1e-9 * p.value.norm().max(1.0),
                "{found:?} vs {p:?}"
            );
            let mac = found.vector.dotc(&p.vector).norm_sqr();
            assert!(mac > 1.0 - 1e-9, "MAC {mac}");
        }
    }

    /// Left eigenvectors satisfy wᴴA = λwᴴ and give the first-order eigenvalue shift of a
    /// small perturbation; a normal matrix has κ = 1.
    #[test]
    fn left_eigenvectors_and_first_order_shifts() {
        let n = 9;
        let a = DMatrix::from_fn(n, n, |i, j| {
            ((i * 7 + j * 3) % 5) as f64 - 2.0 + if j == i + 1 { 1.5 } else { 0.0 }
        });
        let e = DMatrix::from_fn(n, n, |i, j| 1e-7 * (((i + 2 * j) % 3) as f64 - 1.0));
        let ca = a.map(|x| Complex::new(x, 0.0));
        let ce = e.map(|x| Complex::new(x, 0.0));
        let perturbed = eigen_decomposition(&(&a + &e)).unwrap();
        for t in eigen_decomposition(&a).unwrap() {
            let wa = t.left.adjoint() * &ca;
            let r = (wa - t.left.adjoint() * t.value).norm();
            assert!(r < 1e-12 * a.norm(), "‖wᴴA − λwᴴ‖ = {r:e}");
            assert!((t.left.norm() - 1.0).abs() < 1e-12 && t.condition >= 1.0 - 1e-12);
            let predicted = t.value + t.left.dotc(&(&ce * &t.vector)) / t.left.dotc(&t.vector);
            let actual = perturbed
                .iter()
                .map(|p| p.value)
                .min_by(|x, y| (x - predicted).norm().total_cmp(&(y - predicted).norm()))
                .unwrap();
            // The second-order remainder is ~ κ²‖E‖²/gap ≈ 1e-13 here.
            assert!(
                (actual - predicted).norm() < 1e-11,
                "{actual} vs {predicted} (κ {})",
                t.condition
            );
        }
        let symmetric = &a + a.transpose();
        for t in eigen_decomposition(&symmetric).unwrap() {
            assert!((t.condition - 1.0).abs() < 1e-9, "κ = {}", t.condition);
        }
    }

    #[test]
    fn inner_products_are_the_pairwise_dot_products() {
        let v: Vec<DVector<Complex<f64>>> = (0..3)
            .map(|k| DVector::from_fn(5, |i, _| Complex::new((i + k) as f64, (i * k) as f64 - 1.0)))
            .collect();
        let w: Vec<DVector<Complex<f64>>> = (0..4)
            .map(|k| DVector::from_fn(5, |i, _| Complex::new(1.0 - (i * k) as f64, (i + 2 * k) as f64)))
            .collect();
        let g = inner_products(&v.iter().collect::<Vec<_>>(), &w.iter().collect::<Vec<_>>());
        for (i, vi) in v.iter().enumerate() {
            for (j, wj) in w.iter().enumerate() {
                assert!((g[(i, j)] - vi.dotc(wj)).norm() < 1e-12);
            }
        }
    }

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
