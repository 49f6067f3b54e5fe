//! Performance sanity (not a timed test; `cargo test --release --test lyapunov_perf -- --ignored
//! --nocapture`): how long each route takes at n = 300 mechanical states with 20 filter states,
//! and that the routes still agree there.

mod lyapunov_support;

use std::time::Instant;

use aerostab::response::lyapunov::{
    frequency_covariance, modal_lyapunov, resolvent_transfer, sign_lyapunov, LightPole, ModalProblem,
    QuadratureSettings, SignSettings,
};
use lyapunov_support::{augmented, eigen, relative, Rng};
use nalgebra::{Complex, DMatrix};

/// A chain of `masses` unit masses on unit springs with light damping (ζ ≈ 1e-3–2e-2),
/// state [x; v]: a structure's spread of light poles.
fn chain(masses: usize) -> DMatrix<f64> {
    let n = 2 * masses;
    let mut a = DMatrix::<f64>::zeros(n, n);
    for i in 0..masses {
        a[(i, masses + i)] = 1.0;
        let (k, c) = (1.0 + i as f64 * 0.01, 0.01);
        a[(masses + i, i)] -= 2.0 * k;
        a[(masses + i, masses + i)] -= 2.0 * c;
        if i > 0 {
            a[(masses + i, i - 1)] += k;
            a[(masses + i, masses + i - 1)] += c;
        }
        if i + 1 < masses {
            a[(masses + i, i + 1)] += k;
            a[(masses + i, masses + i + 1)] += c;
        }
    }
    a
}

#[test]
#[ignore = "performance print, run on demand"]
fn routes_at_n_300() {
    let n = 300;
    let mut rng = Rng::new(7);
    let a = chain(n / 2);
    let blocks: Vec<DMatrix<f64>> = (0..10)
        .map(|i| DMatrix::from_row_slice(2, 2, &[-0.5 - 0.1 * i as f64, 0.5, 0.0, -0.5 - 0.1 * i as f64]))
        .collect();
    let m = rng.matrix(n, 20) * 0.1;
    let (a_aug, ranges) = augmented(&a, &m, &blocks);
    let mut noise = DMatrix::<f64>::zeros(n + 20, 3);
    for (j, block) in ranges.iter().enumerate() {
        noise[(block.end - 1, j % 3)] = 1.0;
    }
    let q = &noise * noise.transpose();

    let start = Instant::now();
    let (values, vectors) = eigen(&a);
    let t_eigen = start.elapsed();
    let start = Instant::now();
    let modal = modal_lyapunov(&ModalProblem {
        a_aug: &a_aug,
        mechanical: n,
        filter_blocks: &ranges,
        eigenvalues: &values,
        eigenvectors: &vectors,
        noise: &noise,
    })
    .unwrap();
    let t_modal = start.elapsed();
    let start = Instant::now();
    let sign = sign_lyapunov(&a_aug, &q, &SignSettings::default()).unwrap();
    let t_sign = start.elapsed();
    println!(
        "n = {n} + 20: eigen-decomposition {t_eigen:.2?}; modal {t_modal:.2?} (residual {:.1e}, cond(V) ≈ {:.1e}); \
         sign {t_sign:.2?} ({} iterations, residual {:.1e}); modal against sign {:.1e}",
        modal.residual,
        modal.condition,
        sign.iterations,
        sign.residual,
        relative(&modal.p, &sign.p)
    );
    assert!(relative(&modal.p, &sign.p) <= 1e-8);

    // The frequency route on the first mass's displacement. One direct resolvent costs an
    // (n+m)² complex LU, too slow for the ~10⁵ evaluations of 150 light poles; the quadrature
    // runs on the same transfer through the modal form instead, H = C T (jω − Ã)⁻¹ T⁻¹ B with
    // Ã = [[Λ, V⁻¹M], [0, F]] (a diagonal and a 20×20 solve an ω), checked against the direct
    // resolvent at one ω.
    let c = DMatrix::from_fn(1, n + 20, |_, j| if j == 0 { 1.0 } else { 0.0 });
    let complex = |m: &DMatrix<f64>| m.map(|v| Complex::new(v, 0.0));
    let v_inv = vectors.clone().lu().try_inverse().unwrap();
    let m_t = &v_inv * complex(&m);
    let bx_t = &v_inv * complex(&noise.rows(0, n).clone_owned());
    let b_xi = complex(&noise.rows(n, 20).clone_owned());
    let f = complex(&a_aug.view((n, n), (20, 20)).clone_owned());
    let cv = complex(&c.columns(0, n).clone_owned()) * &vectors;
    let c_xi = complex(&c.columns(n, 20).clone_owned());
    let modal_h = |w: f64| {
        let jw = Complex::new(0.0, w);
        let shifted = DMatrix::<Complex<f64>>::identity(20, 20) * jw - &f;
        let xi = shifted.lu().solve(&b_xi).unwrap();
        let mut q = &m_t * &xi + &bx_t;
        for (i, l) in values.iter().enumerate() {
            let scale = Complex::new(1.0, 0.0) / (jw - l);
            for z in q.row_mut(i).iter_mut() {
                *z *= scale;
            }
        }
        &cv * q + &c_xi * xi
    };
    let start = Instant::now();
    let direct = resolvent_transfer(&a_aug, &noise, &c, 1.3).unwrap();
    let t_resolvent = start.elapsed();
    assert!((&direct - modal_h(1.3)).norm() <= 1e-9 * direct.norm());
    let poles: Vec<LightPole> = values
        .iter()
        .filter(|l| l.im > 0.0)
        .map(|l| LightPole {
            omega_n: l.norm(),
            zeta: -l.re / l.norm(),
        })
        .chain([LightPole {
            omega_n: 0.5,
            zeta: 1.0,
        }])
        .collect();
    let start = Instant::now();
    let result = frequency_covariance(
        modal_h,
        |_| DMatrix::from_diagonal_element(3, 3, Complex::new(1.0 / std::f64::consts::PI, 0.0)),
        &poles,
        &QuadratureSettings::default(),
    )
    .unwrap();
    let t_frequency = start.elapsed();
    let lyapunov = modal.output_covariance(&c).unwrap();
    println!(
        "frequency route: {t_frequency:.2?} for {} evaluations over {} light poles (one direct resolvent \
         {t_resolvent:.2?}, so ≈ {:.0} s by the resolvent); error estimate {:.1e}, against modal {:.1e}",
        result.evaluations,
        poles.len(),
        result.evaluations as f64 * t_resolvent.as_secs_f64(),
        result.error_estimate / lyapunov.norm(),
        relative(&result.covariance, &lyapunov)
    );
    assert!(relative(&result.covariance, &lyapunov) <= 1e-6);
}
