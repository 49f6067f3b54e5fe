//! Physical properties of the force laws that hold independently of any reference
//! numbers (MODEL.md section 5): no load without airflow, the hull's centres of pressure,
//! fin lift against the cross-flow, and the assembly of moments as r × F.

mod common;

use aerostab::model::fins::fin_load;
use aerostab::model::frames::fin_local;
use aerostab::model::hull::hull_load;
use aerostab::model::loads::loads;
use aerostab::model::ElementDamping;
use nalgebra::Vector3;

/// Munk centre of pressure at α = 1e-4 against −I₃/I₁, relative: the allowance is for the
/// small-α limit, but no α-dependence shows at α = 1e-4; measured 3.3e-16 (round-off).
const MUNK_CENTRE_RELATIVE: f64 = 1e-6;

/// Cross-flow centre of pressure against J₂/J₁, relative: a ratio of the same two integrals,
/// at any α, to round-off. Measured exactly 0 (α = 0.1).
const CROSS_FLOW_CENTRE_RELATIVE: f64 = 1e-12;

/// An identity of the load assembly evaluated in f64 (normal force ∥ ĉ, tether moment = r × F,
/// body force = Rᵀ × inertial force), relative to the vector's norm: a few ε of each term.
/// Measured ≤ 6.6e-17 (normal ∥ ĉ, 12 directions), 1.1e-16 (r × F), 1.2e-16 (R F) at U = 8 m/s.
const ASSEMBLY_RELATIVE: f64 = 1e-9;

/// A fin's moment against r × F [N·m], absolute: the fin law forms its moment as exactly that
/// product of the same numbers. Measured exactly 0 (every fin, w = ±0.5 m/s).
const FIN_MOMENT: f64 = 1e-12;

#[test]
fn no_airflow_no_load_and_no_nan() {
    let (_, model) = common::baseline(&[]);
    let a = &model.aerostat();
    let zero = Vector3::zeros();
    let (f, m) = hull_load(&a.hull, model.rho, &a.nose, &zero);
    assert_eq!((f, m), (zero, zero));
    for fin in &a.fins {
        let l = fin_load(fin, model.rho, &zero, &zero);
        assert_eq!((l.force, l.moment), (zero, zero), "{}", fin.name);
        assert!(l.alpha.is_finite());
    }
    // Pure axial flow: drag only, no normal force, no NaN from the undefined ĉ.
    let (f, m) = hull_load(&a.hull, model.rho, &a.nose, &Vector3::new(10.0, 0.0, 0.0));
    assert!(f.x < 0.0 && f.y == 0.0 && f.z == 0.0 && m.iter().all(|v| v.is_finite()));
}

/// Centre of pressure of the normal force, measured ahead of the nose: M_nose / N.
fn centre_of_pressure_ahead_of_nose(model: &aerostab::model::Model, alpha: f64) -> f64 {
    let a = &model.aerostat();
    let v = Vector3::new(alpha.cos(), 0.0, alpha.sin()) * 10.0;
    let (f, m) = hull_load(&a.hull, model.rho, &a.nose, &v);
    // Cross-flow ĉ = ẑ: M_h − r_nose × F_h = −M_nose (x̂ × ẑ) = M_nose ŷ, N = −F_z.
    let m_nose = (m - a.nose.cross(&f)).y;
    m_nose / -f.z
}

#[test]
fn hull_potential_term_is_destabilizing_and_cross_flow_term_stabilizing() {
    let (_, model) = common::baseline(&["aerostat.hull.cross_flow_drag=0"]);
    let h = &model.aerostat().hull;
    let x = centre_of_pressure_ahead_of_nose(&model, 1e-4);
    // Munk: ahead of the nose by −I₃/I₁ ≈ 5.3 m (small-α limit; 1e-6 relative at α = 1e-4).
    assert!(
        x > 0.0 && common::rel(x, -h.i3 / h.i1) < MUNK_CENTRE_RELATIVE,
        "x_cp = {x}"
    );
    let (_, model) = common::baseline(&["aerostat.hull.efficiency=0"]);
    let h = &model.aerostat().hull;
    let x = centre_of_pressure_ahead_of_nose(&model, 0.1);
    // Cross-flow drag alone: J₂/J₁ ≈ 8.6 m behind the nose, at any α.
    assert!(
        x < 0.0 && common::rel(-x, h.j2 / h.j1) < CROSS_FLOW_CENTRE_RELATIVE,
        "x_cp = {x}"
    );
}

#[test]
fn normal_force_opposes_the_cross_flow_in_every_direction() {
    let (_, model) = common::baseline(&[]);
    let a = &model.aerostat();
    for k in 0..12 {
        let phi = k as f64 * std::f64::consts::TAU / 12.0;
        let cross = Vector3::new(0.0, phi.cos(), phi.sin());
        let v = Vector3::new(10.0, 0.0, 0.0) + cross * 1.0;
        let (f, _) = hull_load(&a.hull, model.rho, &a.nose, &v);
        let normal = Vector3::new(0.0, f.y, f.z);
        assert!(normal.dot(&cross) < 0.0, "direction {k}");
        assert!(
            normal.cross(&cross).norm() < ASSEMBLY_RELATIVE * normal.norm(),
            "direction {k}: not along ĉ"
        );
    }
}

#[test]
fn fin_lift_opposes_the_local_cross_flow() {
    let (_, model) = common::baseline(&[]);
    for fin in &model.aerostat().fins {
        let local = fin_local(fin.roll);
        let normal = local.transpose() * Vector3::z(); // fin's local z in body axes
        for w in [-0.5, 0.5] {
            let v = Vector3::new(10.0, 0.0, 0.0) + normal * w;
            let l = fin_load(fin, model.rho, &v, &Vector3::zeros());
            assert!(l.force.dot(&normal) * w < 0.0, "{} w = {w}", fin.name);
            assert!((l.moment - fin.position.cross(&l.force)).norm() < FIN_MOMENT);
        }
    }
}

#[test]
fn tether_moment_on_the_aerostat_is_r_cross_f() {
    let (case, model) = common::baseline(&[]);
    let t = aerostab::trim::trim(&model, 8.0, &case.settings.trim).unwrap();
    let mut x = t.state.clone();
    // Perturb the attitude and rates so that every term is non-zero.
    let a = model.layout().aerostat();
    for (k, v) in [(6, 0.02), (7, 0.05), (8, -0.03), (9, 0.01), (10, -0.02), (11, 0.015)] {
        x[a + k] += v;
    }
    let l = loads(&model, &ElementDamping::none(model.tether().elements), 8.0, &x);
    let tether_force = l.aerostat().force - l.aerostat().own.force;
    let tether_moment = l.aerostat().moment - l.aerostat().own.moment;
    let expected = model.aerostat().attachment.cross(&tether_force);
    assert!((tether_moment - expected).norm() < ASSEMBLY_RELATIVE * expected.norm());
    // And the body force is the inertial top-element force in body components.
    let inertial = l.tether().elements.last().unwrap().force_on_top;
    assert!((l.aerostat().pose.rotation * tether_force - inertial).norm() < ASSEMBLY_RELATIVE * inertial.norm());
}
