//! The three Lyapunov routes agree with each other and with the Kronecker brute force on
//! augmented systems `[[A, M], [0, F]]`: a Dryden-like Jordan filter block driving a 2-DOF chain
//! with coherent and independent filters, and seeded random stable systems. The modal
//! solution's shares sum to the variance and its output covariance is `C P Cᵀ`.

mod lyapunov_support;

use aerostab::response::lyapunov::{
    frequency_covariance, kronecker_lyapunov, modal_lyapunov, resolvent_transfer, sign_lyapunov, LightPole,
    ModalProblem, ModalSolution, QuadratureSettings, SignSettings,
};
use lyapunov_support::{augmented, eigen, random_hurwitz, relative, Rng};
use nalgebra::{Complex, DMatrix};

/// Route against route on well-conditioned systems of ≤ 12 states: round-off times the
/// eigenvector condition (≤ 1e3 here) stays far below; the brief asks 1e-10.
const ROUTE_TOLERANCE: f64 = 1e-10;
/// Shares against the variance they split: one sum of n + m round-off-sized terms.
const SHARE_TOLERANCE: f64 = 1e-12;

/// Masses m1, m2 on springs k1 (ground–1), k2 (1–2) and dampers; state [x1, x2, v1, v2].
fn two_dof() -> DMatrix<f64> {
    let (m1, m2, k1, k2, c1, c2) = (2.0, 1.0, 8.0, 3.0, 0.2, 0.05);
    DMatrix::from_row_slice(
        4,
        4,
        &[
            0.0,
            0.0,
            1.0,
            0.0, //
            0.0,
            0.0,
            0.0,
            1.0, //
            -(k1 + k2) / m1,
            k2 / m1,
            -(c1 + c2) / m1,
            c2 / m1, //
            k2 / m2,
            -k2 / m2,
            c2 / m2,
            -c2 / m2,
        ],
    )
}

/// Dryden's v filter `σ sqrt(τ)(1 + √3τs)/(1 + τs)²` as the Jordan block `[[−1/τ, 1/τ], [0,
/// −1/τ]]` (never diagonalizable), with its output row, and the u filter `σ sqrt(2τ)/(1 + τs)`.
struct Case {
    a_aug: DMatrix<f64>,
    blocks: Vec<std::ops::Range<usize>>,
    noise: DMatrix<f64>,
}

fn dryden_case() -> Case {
    let a = two_dof();
    let (tv, tu, sigma) = (1.3, 0.8, 0.6);
    let jordan = DMatrix::from_row_slice(2, 2, &[-1.0 / tv, 1.0 / tv, 0.0, -1.0 / tv]);
    let first = DMatrix::from_element(1, 1, -1.0 / tu);
    let second = DMatrix::from_element(1, 1, -1.0 / (2.0 * tu));
    // Gusts act as forces on both masses: the v output (ξ1 + √3 ξ2 mixing) on mass 1, the
    // coherent u filter on mass 2, the independent one on both.
    let mut m = DMatrix::<f64>::zeros(4, 4);
    m[(2, 0)] = 0.7;
    m[(2, 1)] = 0.7 * 3f64.sqrt();
    m[(3, 2)] = 0.5;
    m[(2, 3)] = -0.2;
    m[(3, 3)] = 0.4;
    let (a_aug, blocks) = augmented(&a, &m, &[jordan, first, second]);
    // Noise 0 drives the Jordan block and (coherently) the first u filter; noise 1 the last
    // block alone (its pairs with the others have zero forcing and are skipped); noise 2 is
    // white forcing of the mechanics directly.
    let mut noise = DMatrix::<f64>::zeros(8, 3);
    noise[(5, 0)] = sigma * (tv).sqrt();
    noise[(6, 0)] = sigma * (2.0 * tu).sqrt();
    noise[(7, 1)] = sigma;
    noise[(3, 2)] = 0.1;
    Case { a_aug, blocks, noise }
}

fn modal(case: &Case, n: usize) -> ModalSolution {
    let a = case.a_aug.view((0, 0), (n, n)).clone_owned();
    let (values, vectors) = eigen(&a);
    modal_lyapunov(&ModalProblem {
        a_aug: &case.a_aug,
        mechanical: n,
        filter_blocks: &case.blocks,
        eigenvalues: &values,
        eigenvectors: &vectors,
        noise: &case.noise,
    })
    .unwrap()
}

fn all_routes_agree(case: &Case, n: usize, what: &str) -> ModalSolution {
    let q = &case.noise * case.noise.transpose();
    let brute = kronecker_lyapunov(&case.a_aug, &q).unwrap();
    let sign = sign_lyapunov(&case.a_aug, &q, &SignSettings::default()).unwrap();
    let modal = modal(case, n);
    for (route, p) in [("sign", &sign.p), ("modal", &modal.p)] {
        let error = relative(p, &brute.p);
        assert!(error <= ROUTE_TOLERANCE, "{what}: {route} against Kronecker: {error:e}");
    }
    for (route, residual) in [
        ("Kronecker", brute.residual),
        ("sign", sign.residual),
        ("modal", modal.residual),
    ] {
        assert!(residual <= 1e-13, "{what}: {route} residual {residual:e}");
    }
    assert!(modal.imaginary <= 1e-12, "{what}: imaginary part {:e}", modal.imaginary);
    modal
}

#[test]
fn a_jordan_filter_block_driving_a_two_dof_chain_agrees_on_every_route() {
    let case = dryden_case();
    let modal = all_routes_agree(&case, 4, "Dryden 2-DOF");
    // The filter covariance is its own Lyapunov solution (the F part alone).
    let f = case.a_aug.view((4, 4), (4, 4)).clone_owned();
    let bf = case.noise.rows(4, 4).clone_owned();
    let pf = kronecker_lyapunov(&f, &(&bf * bf.transpose())).unwrap().p;
    let error = relative(&modal.p.view((4, 4), (4, 4)).clone_owned(), &pf);
    assert!(error <= ROUTE_TOLERANCE, "filter block {error:e}");
    // The independent block is uncorrelated with the coherent ones.
    assert_eq!(modal.p[(7, 4)], 0.0);
    assert_eq!(modal.p[(7, 6)], 0.0);
}

#[test]
fn the_frequency_route_agrees_on_the_jordan_case() {
    let case = dryden_case();
    let modal = modal(&case, 4);
    let c = DMatrix::from_fn(3, 8, |i, j| match (i, j) {
        (0, 0) | (1, 1) | (2, 3) => 1.0,
        (2, 1) => -0.5,
        _ => 0.0,
    });
    let a = case.a_aug.view((0, 0), (4, 4)).clone_owned();
    let (values, _) = eigen(&a);
    let mut poles: Vec<LightPole> = values
        .iter()
        .filter(|l| l.im > 0.0)
        .map(|l| LightPole {
            omega_n: l.norm(),
            zeta: -l.re / l.norm(),
        })
        .collect();
    poles.extend([1.0 / 1.3, 1.0 / 0.8, 1.0 / 1.6].map(|w| LightPole { omega_n: w, zeta: 1.0 }));
    let result = frequency_covariance(
        |w| resolvent_transfer(&case.a_aug, &case.noise, &c, w).unwrap(),
        |_| DMatrix::from_diagonal_element(3, 3, Complex::new(1.0 / std::f64::consts::PI, 0.0)),
        &poles,
        &QuadratureSettings::default(),
    )
    .unwrap();
    let lyapunov = modal.output_covariance(&c).unwrap();
    let error = relative(&result.covariance, &lyapunov);
    // RESPONSE.md section 4: the routes agree to 1e-6 relative.
    assert!(error <= 1e-6, "frequency against modal {error:e}: {result:?}");
    assert!(
        (&result.covariance - &lyapunov).norm() <= result.error_estimate + 1e-12 * lyapunov.norm(),
        "the error exceeds its estimate {:e}",
        result.error_estimate
    );
}

/// A random augmented system: A n×n Hurwitz, F in blocks of the given sizes (upper triangular
/// with negative diagonal: some defective), M, B random.
fn random_case(seed: u64, n: usize, sizes: &[usize], inputs: usize) -> Case {
    let mut rng = Rng::new(seed);
    let margin = 0.05 + 0.5 * (rng.uniform() + 1.0);
    let a = random_hurwitz(&mut rng, n, margin);
    let blocks: Vec<DMatrix<f64>> = sizes
        .iter()
        .map(|&s| {
            let pole = -0.2 - (rng.uniform() + 1.0);
            let defective = rng.uniform() > 0.0;
            DMatrix::from_fn(s, s, |i, j| match i.cmp(&j) {
                std::cmp::Ordering::Equal if defective => pole,
                std::cmp::Ordering::Equal => pole - 0.3 * i as f64,
                std::cmp::Ordering::Less => 0.0,
                std::cmp::Ordering::Greater => 0.0,
            }) + DMatrix::from_fn(s, s, |i, j| if j == i + 1 { 1.0 } else { 0.0 })
        })
        .collect();
    let m_states: usize = sizes.iter().sum();
    let m = rng.matrix(n, m_states);
    let (a_aug, ranges) = augmented(&a, &m, &blocks);
    let noise = rng.matrix(n + m_states, inputs);
    Case {
        a_aug,
        blocks: ranges,
        noise,
    }
}

#[test]
fn seeded_random_stable_systems_agree_on_every_route() {
    let shapes: [(usize, &[usize], usize); 5] = [
        (6, &[2, 1, 3], 3),
        (8, &[4], 2),
        (10, &[1, 1], 1),
        (12, &[], 4),
        (5, &[2, 2, 3], 5),
    ];
    for (seed, (n, sizes, inputs)) in shapes.into_iter().enumerate() {
        let case = random_case(seed as u64 + 11, n, sizes, inputs);
        let modal = all_routes_agree(&case, n, &format!("seed {seed}"));
        assert!(modal.condition < 1e3, "seed {seed}: cond(V) ≈ {:e}", modal.condition);
    }
}

#[test]
fn shares_sum_to_the_variance_and_output_covariance_is_c_p_ct() {
    for case in [dryden_case(), random_case(5, 7, &[3, 1], 2)] {
        let n = case.a_aug.nrows() - case.blocks.iter().map(|b| b.len()).sum::<usize>();
        let modal = modal(&case, n);
        let total = case.a_aug.nrows();
        let mut rng = Rng::new(99);
        let c = rng.matrix(3, total);
        let direct = &c * &modal.p * c.transpose();
        let through_w = modal.output_covariance(&c).unwrap();
        assert!(relative(&through_w, &direct) <= SHARE_TOLERANCE, "C P Cᵀ");
        for row in 0..3 {
            let c_row: Vec<f64> = c.row(row).iter().copied().collect();
            let shares = modal.shares(&c_row).unwrap();
            assert_eq!(shares.len(), total);
            let sum: f64 = shares.iter().sum();
            let variance = direct[(row, row)];
            assert!(
                ((sum - variance) / variance).abs() <= SHARE_TOLERANCE,
                "row {row}: shares sum {sum:e}, variance {variance:e}"
            );
        }
        // A unit output on one filter state: the whole variance is that state's own share and
        // the mechanical modes' shares vanish (w's filter coordinates are ξ itself).
        let mut unit = vec![0.0; total];
        unit[total - 1] = 1.0;
        let shares = modal.shares(&unit).unwrap();
        assert!((shares[total - 1] - modal.p[(total - 1, total - 1)]).abs() <= 1e-15 * modal.p.norm());
        assert!(shares[..n].iter().all(|s| *s == 0.0));
    }
}

#[test]
fn a_conjugate_pair_has_equal_shares() {
    let case = dryden_case();
    let modal = modal(&case, 4);
    let a = case.a_aug.view((0, 0), (4, 4)).clone_owned();
    let (values, _) = eigen(&a);
    let c_row = [1.0, 0.5, -0.2, 0.3, 0.1, 0.0, 0.2, -0.4];
    let shares = modal.shares(&c_row).unwrap();
    let mut pairs = 0;
    for i in 0..4 {
        for j in i + 1..4 {
            if (values[i] - values[j].conj()).norm() <= 1e-12 * values[i].norm() && values[i].im != 0.0 {
                pairs += 1;
                let scale = shares.iter().map(|s| s.abs()).sum::<f64>();
                assert!((shares[i] - shares[j]).abs() <= 1e-12 * scale, "{shares:?}");
            }
        }
    }
    assert_eq!(pairs, 2, "the 2-DOF chain has two oscillatory modes: {values:?}");
}
