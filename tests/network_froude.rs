//! Froude similarity between the full-scale system and its exact λ = 1/3 model (NETWORK.md
//! section 13, check 4; section 5: the thesis' Table 2.4 rounds its scaled values, so the
//! exact check scales set A itself).
//!
//! The shipped set-A case (`cases/lar-a-symmetric.json`: sphere, passive lengths, constant
//! b = 10000 kg/s, uniform wind) is scaled field by field: lengths and diameters × λ,
//! masses and forces × λ³, E × λ, b × λ^2.5, U × λ^½; ρ, g, the drag coefficients and the
//! element counts unchanged. Every term of the equations of motion then scales exactly:
//! weights and buoyancy λ³, drag `½ρC_D A U²` λ²·λ = λ³, `EA ε` λ·λ² = λ³, `b l̇` λ^2.5·λ^½ =
//! λ³, masses λ³ with accelerations λ⁰. So positions scale by λ, tensions by λ³ and
//! eigenvalues by λ^−½ — up to the solvers' tolerances and the finite differences (their
//! steps are not scaled with the model).

use aerostab::analysis::{analyze, Analysis};
use aerostab::model::{parse_case, Case};
use aerostab::modes::groups::split_mixed;
use aerostab::trim::system::model_of;
use nalgebra::Vector3;

const LAMBDA: f64 = 1.0 / 3.0;

/// Positions and tensions: the passive lengths are solved to 1e-8 m and the trims to a
/// residual of 1e-10 of the load scale, so the scaled trim agrees with the full-scale one
/// to ~1e-9 relative; 1e-7 leaves two decades for the nonlinear solvers' stopping points.
const STATIC_RELATIVE: f64 = 1e-7;

/// Eigenvalues, relative to |λ| (at least 1e-3 1/s): the finite-difference steps do not
/// scale with the model, so the two state matrices carry different truncation and round-off
/// errors. Measured worst: 1.4e-7 at U = 0, where the sphere system has the full D3
/// symmetry and the splitting of its degenerate pairs is finite-difference noise (NETWORK.md
/// check 2 allows 1e-7 for them), and 3e-9 in wind; 1e-6 is the zero-wind figure with a
/// margin of seven, far below any modelling change (a 1 % change of one mass moves a mode by
/// ~5e-3).
const EIGEN_RELATIVE: f64 = 1e-6;

fn set_a() -> Case {
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/cases/lar-a-symmetric.json")).unwrap();
    parse_case(&text, "cases/lar-a-symmetric.json", &[]).expect("the set-A preset parses")
}

/// Set A scaled by λ (module doc): the case's own fields, so the scaled model goes through
/// the same validation, passive-length solve and trim.
fn scaled(case: &Case) -> Case {
    let mut c = case.clone();
    c.name = "lar-a-froude-third".into();
    let n = c.network.as_mut().expect("a network case");
    n.focal_length *= LAMBDA;
    n.winch_radius *= LAMBDA;
    n.leash.length *= LAMBDA;
    n.rope.diameter *= LAMBDA;
    n.rope.elastic_modulus *= LAMBDA;
    n.rope.break_strength *= LAMBDA.powi(3);
    let b = n.rope.damping_coefficient.expect("set A has a constant b");
    n.rope.damping_coefficient = Some(b * LAMBDA.powf(2.5));
    n.payload.mass *= LAMBDA.powi(3);
    n.payload.diameter *= LAMBDA;
    let sphere = n.sphere.as_mut().expect("set A flies a sphere");
    sphere.diameter *= LAMBDA;
    sphere.mass *= LAMBDA.powi(3);
    sphere.buoyancy *= LAMBDA.powi(3);
    c
}

fn analysis(case: &Case, wind_speed: f64) -> Analysis {
    let model = model_of(case).expect("builds");
    analyze(&model, wind_speed, &case.settings).expect("analyses")
}

fn body(a: &Analysis, name: &str) -> Vector3<f64> {
    let b = a
        .summary
        .bodies
        .iter()
        .find(|b| b.name == name)
        .expect("the body is summarised");
    Vector3::from(b.position)
}

/// A name's parts, order-free: a mode mixed between two mirror-image tethers (an exactly
/// degenerate pair at zero wind) lists the larger share first, and which one that is is
/// round-off.
fn parts(name: &str) -> Vec<&str> {
    let mut p = split_mixed(name.trim_start_matches("mixed:"));
    p.sort_unstable();
    p
}

fn relative(got: f64, want: f64) -> f64 {
    (got - want).abs() / want.abs()
}

#[test]
fn froude_scaling_maps_trims_tensions_and_eigenvalues_exactly() {
    let full = set_a();
    let model = scaled(&full);
    for u_full in [0.0, 4.0, 10.0] {
        let a = analysis(&full, u_full);
        let m = analysis(&model, u_full * LAMBDA.sqrt());
        for name in ["payload", "aerostat"] {
            let (p, q) = (body(&a, name), body(&m, name));
            let err = (q - LAMBDA * p).norm() / (LAMBDA * p.norm());
            assert!(
                err < STATIC_RELATIVE,
                "U = {u_full}: {name} at {q:?}, λ × full = {:?} ({err:.1e})",
                LAMBDA * p
            );
        }
        assert_eq!(a.summary.lines.len(), m.summary.lines.len());
        for (l, k) in a.summary.lines.iter().zip(&m.summary.lines) {
            for (what, full_t, model_t) in [
                ("top", l.top_tension, k.top_tension),
                ("bottom", l.bottom_tension, k.bottom_tension),
            ] {
                let err = relative(model_t, LAMBDA.powi(3) * full_t);
                assert!(
                    err < STATIC_RELATIVE,
                    "U = {u_full}: {} {what} tension {model_t} vs λ³ × {full_t} ({err:.1e})",
                    l.name
                );
            }
        }
        let kinds = |a: &Analysis| a.blocks.iter().map(|b| b.kind).collect::<Vec<_>>();
        assert_eq!(kinds(&a), kinds(&m), "the same symmetry split");
        let mut worst = 0.0_f64;
        for (bf, bm) in a.blocks.iter().zip(&m.blocks) {
            assert_eq!(bf.modes.len(), bm.modes.len());
            // Modes are sorted by ω_n, which scales by λ^−½ for all at once: pair them by order,
            // and confirm the pairing by the eigenvalue itself.
            for (f, s) in bf.modes.iter().zip(&bm.modes) {
                let want = [f.eigenvalue[0] / LAMBDA.sqrt(), f.eigenvalue[1] / LAMBDA.sqrt()];
                let size = want[0].hypot(want[1]);
                let err = (s.eigenvalue[0] - want[0]).hypot(s.eigenvalue[1] - want[1]) / size.max(1e-3);
                worst = worst.max(err);
                assert!(
                    err < EIGEN_RELATIVE,
                    "U = {u_full}: {} {}: model λ = {:?}, λ^-1/2 × full = {want:?} ({err:.1e})",
                    bf.kind.as_str(),
                    f.name,
                    s.eigenvalue
                );
                // At U = 0 the sphere system has the full D3 symmetry: its degenerate pairs'
                // eigenvectors (hence names) are any combination, so names are compared in wind.
                if u_full > 0.0 {
                    assert_eq!(
                        parts(&f.name),
                        parts(&s.name),
                        "U = {u_full}: the same mode name at both scales"
                    );
                }
            }
        }
        eprintln!("U = {u_full} m/s: worst relative eigenvalue mismatch {worst:.2e}");
    }
}
