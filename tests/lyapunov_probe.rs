//! The modal route without P (`modal_covariance`): its probe residual against the exact
//! relative residual of the formed P (within the factor 8 its module docs state, on good and
//! on deliberately wrong eigenvectors), and its output covariance and shares against C P Cᵀ.

mod lyapunov_support;

use aerostab::response::lyapunov::{modal_covariance, modal_lyapunov, ModalProblem};
use lyapunov_support::{augmented, eigen, random_hurwitz, relative, Rng};
use nalgebra::DMatrix;

struct System {
    a_aug: DMatrix<f64>,
    blocks: Vec<std::ops::Range<usize>>,
    noise: DMatrix<f64>,
    n: usize,
}

fn system(seed: u64, n: usize) -> System {
    let mut rng = Rng::new(seed);
    let a = random_hurwitz(&mut rng, n, 0.3);
    let blocks: Vec<DMatrix<f64>> = (0..3)
        .map(|i| DMatrix::from_row_slice(2, 2, &[-0.4 - 0.2 * i as f64, 1.0, 0.0, -0.4 - 0.2 * i as f64]))
        .collect();
    let m = rng.matrix(n, 6);
    let (a_aug, blocks) = augmented(&a, &m, &blocks);
    let noise = rng.matrix(n + 6, 3);
    System {
        a_aug,
        blocks,
        noise,
        n,
    }
}

/// (probe estimate, exact residual) with the eigen-decomposition of `basis_of` (A's own, or a
/// perturbed one that is not A_a's).
fn residuals(s: &System, basis_of: &DMatrix<f64>) -> (f64, f64) {
    let (values, vectors) = eigen(basis_of);
    let problem = ModalProblem {
        a_aug: &s.a_aug,
        mechanical: s.n,
        filter_blocks: &s.blocks,
        eigenvalues: &values,
        eigenvectors: &vectors,
        noise: &s.noise,
    };
    let factored = modal_covariance(&problem).unwrap();
    let formed = modal_lyapunov(&problem).unwrap();
    assert_eq!(factored, formed.modal);
    assert!(factored.imaginary <= 1e-12, "imaginary {:e}", factored.imaginary);
    (factored.residual, formed.residual)
}

#[test]
fn the_probe_residual_is_within_a_factor_8_of_the_exact_one() {
    for seed in 0..6 {
        let s = system(40 + seed, 20 + 5 * seed as usize);
        let a = s.a_aug.view((0, 0), (s.n, s.n)).clone_owned();
        let (probe, exact) = residuals(&s, &a);
        assert!(exact <= 1e-13 && probe <= 1e-13, "seed {seed}: {probe:e} / {exact:e}");
        // Wrong eigenvectors (a coupling left out of the decomposition): the residual is
        // large and the probes see it.
        for size in [1e-9, 1e-6, 1e-3] {
            let mut wrong = a.clone();
            wrong[(0, s.n - 1)] += size * a.norm();
            let (probe, exact) = residuals(&s, &wrong);
            assert!(exact > 1e-12, "seed {seed}, {size:e}: exact {exact:e}");
            assert!(
                probe <= 8.0 * exact && exact <= 8.0 * probe,
                "seed {seed}, {size:e}: probe {probe:e} against exact {exact:e}"
            );
        }
    }
}

#[test]
fn output_shares_give_c_p_ct_and_each_row_shares() {
    let s = system(7, 30);
    let a = s.a_aug.view((0, 0), (s.n, s.n)).clone_owned();
    let (values, vectors) = eigen(&a);
    let solution = modal_lyapunov(&ModalProblem {
        a_aug: &s.a_aug,
        mechanical: s.n,
        filter_blocks: &s.blocks,
        eigenvalues: &values,
        eigenvectors: &vectors,
        noise: &s.noise,
    })
    .unwrap();
    let c = Rng::new(3).matrix(4, s.n + 6);
    let out = solution.modal.output_shares(&c).unwrap();
    assert!(relative(&out.covariance, &(&c * &solution.p * c.transpose())) <= 1e-12);
    for (k, shares) in out.shares.iter().enumerate() {
        let row: Vec<f64> = c.row(k).iter().copied().collect();
        let one = solution.shares(&row).unwrap();
        let d = shares.iter().zip(&one).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
        assert!(d <= 1e-12 * out.covariance[(k, k)], "row {k}: {d:e}");
        let sum: f64 = shares.iter().sum();
        assert!((sum - out.covariance[(k, k)]).abs() <= 1e-12 * out.covariance[(k, k)]);
    }
}
