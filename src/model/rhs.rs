//! Right-hand side `Ẋ = f(X)` (MODEL.md sections 5.1 and 6).
//!
//! Over the topology's lines and bodies (state offsets from the model's layout):
//! - free node i of every line: `ṙ_i = v_i`, `v̇_i = F_i / (μ ℓ₀)` (inertial);
//! - a point mass: `ṙ = v`, `v̇ = F / (m_lumped + m_added)` (inertial);
//! - auxiliary states (after the mechanics): their linear law ([`super::auxiliary`]);
//!   a winch controller's states: its law ([`super::control`]);
//! - a rigid aerostat's translation, body components of the c.m.'s inertial acceleration:
//!   `inertial` form `M_e (Rᵀ r̈) = F_B`;
//!   `relative` form `M_e (Rᵀ r̈) = F_B + M_A (ω × v_r) − ω × (M_A v_r) + M_A Rᵀ (dw/dz) ż`,
//!   `v_r = V_a`; the last term (zero in uniform wind) comes from `v̇_r` in a wind that
//!   changes with height, which MODEL.md 5.1 leaves out;
//!   then `r̈ = R (Rᵀ r̈)`;
//! - rotation: `J ω̇ = M_B − ω × (J ω)`; Euler rates from [`euler_rates`];
//! - `freeze_rotation`: ω̇ = 0 and the Euler angles do not change (point-mass limit).
//!
//! - gust inertia (RESPONSE.md section 2, linear only: [`gust_acceleration_input`]): the
//!   Froude–Krylov force and the added mass on the relative acceleration,
//!   `F = (ρV I + M_A) ġ` at a body's c.m.; not part of `f(X)` (the gust state has no
//!   derivative there), a column of the augmented system.
//!
//! [`state_derivative_into`] allocates nothing once its `loads` buffer has been used for
//! the same model (tested with a counting allocator in `tests/allocation_free.rs`).

use nalgebra::Vector3;

use super::case::AddedMassForm;
use super::frames::euler_rates;
use super::loads::BodyLoads;
use super::loads::{loads_into, Loads};
use super::params::Aerostat;
use super::params::Model;
use super::state::{EULER, POSITION, RATES, VELOCITY};
use super::tether::ElementDamping;
use super::topology::BodyDynamics;

/// `f(X)` written into `xdot`; `loads` is overwritten with the loads it was computed from
/// (pass the same buffer to every call: then nothing is allocated).
pub fn state_derivative_into(
    model: &Model,
    damping: &ElementDamping,
    wind_speed: f64,
    x: &[f64],
    xdot: &mut [f64],
    loads: &mut Loads,
) {
    let layout = model.layout();
    loads_into(model, damping, wind_speed, x, loads);
    let l = &*loads;
    for (line, (spec, line_loads)) in model.lines().iter().zip(&l.lines).enumerate() {
        let node_mass = spec.tether.node_mass;
        let base = layout.line_offset(line);
        for (i, force) in line_loads.node_forces.iter().enumerate() {
            let k = base + 6 * i;
            let acc = force / node_mass;
            for c in 0..3 {
                xdot[k + c] = x[k + 3 + c];
                xdot[k + 3 + c] = acc[c];
            }
        }
    }
    for (b, (body, body_loads)) in model.bodies().iter().zip(&l.bodies).enumerate() {
        let k = layout.body(b);
        match &body.dynamics {
            BodyDynamics::Rigid(a) => rigid_derivative(model, a, wind_speed, body_loads, &mut xdot[k..k + 12]),
            BodyDynamics::Point(p) => {
                let pose = &body_loads.pose;
                let acc = body_loads.force / p.inertial_mass();
                for c in 0..3 {
                    xdot[k + POSITION + c] = pose.velocity[c];
                    xdot[k + VELOCITY + c] = acc[c];
                }
            }
        }
    }
    for group in model.auxiliary() {
        group.derivative_into(x, xdot);
    }
    if let Some(control) = model.control() {
        control.derivative_into(x, xdot);
    }
}

/// The 12 derivatives of a rigid aerostat from its loads.
fn rigid_derivative(model: &Model, a: &Aerostat, wind_speed: f64, l: &BodyLoads, xdot: &mut [f64]) {
    let pose = &l.pose;
    let mut force = l.force;
    if a.added_mass_form == AddedMassForm::Relative {
        let v_r = l.own.v_air;
        let m_a = a.added_mass;
        let shear = pose.rotation.transpose() * model.wind.gradient(wind_speed, pose.position.z) * pose.velocity.z;
        force += m_a.component_mul(&pose.omega.cross(&v_r)) - pose.omega.cross(&m_a.component_mul(&v_r))
            + m_a.component_mul(&shear);
    }
    let acc = pose.rotation * force.component_div(&a.effective_mass);
    let (omega_dot, euler_dot) = if a.freeze_rotation {
        (Vector3::zeros(), Vector3::zeros())
    } else {
        let w = pose.omega;
        (
            a.inertia_inverse * (l.moment - w.cross(&(a.inertia * w))),
            euler_rates(pose.euler.x, pose.euler.y, &w),
        )
    };
    for c in 0..3 {
        xdot[POSITION + c] = pose.velocity[c];
        xdot[VELOCITY + c] = acc[c];
        xdot[EULER + c] = euler_dot[c];
        xdot[RATES + c] = omega_dot[c];
    }
}

/// The state derivative of a unit force [N] along the inertial unit vector `direction` on
/// the point mass `body` (at its c.m.): `v̇ = F/(m_lumped + m_added)`, the law of
/// [`state_derivative_into`] — its velocity rows, zero elsewhere. None for a rigid body
/// (its added mass is anisotropic: a force is not one column without its attitude).
pub fn point_force_input(model: &Model, body: usize, direction: &Vector3<f64>) -> Option<Vec<f64>> {
    let BodyDynamics::Point(p) = &model.bodies().get(body)?.dynamics else {
        return None;
    };
    let k = model.layout().body(body);
    let mut column = vec![0.0; model.layout().len()];
    for c in 0..3 {
        column[k + VELOCITY + c] = direction[c] / p.inertial_mass();
    }
    Some(column)
}

/// The state derivative of a unit inertial gust acceleration ġ [m/s²] along the inertial
/// unit vector `direction` at the c.m. of body `body`, at the state `x` (RESPONSE.md
/// section 2, gust inertia: Froude–Krylov plus added mass, `F = (ρV I + M_A) ġ`):
///
/// - a point mass: `v̇ = (ρV + m_added)/(m_lumped + m_added) ġ` (its `displaced_mass` and
///   `added_mass`: zero for a point without a fluid volume);
/// - a rigid aerostat (attitude R from `x`): `v̇ = R ((ρV + M_A) ⊙ (Rᵀ ġ) ⊘ M_e)`, the
///   translation law of [`state_derivative_into`] with the force in body axes; no moment
///   (the gust is uniform and taken at the c.m., section 2's choice).
///
/// Only the body's velocity rows are non-zero. None when there is no body `body`.
pub fn gust_acceleration_input(model: &Model, body: usize, x: &[f64], direction: &Vector3<f64>) -> Option<Vec<f64>> {
    let dynamics = &model.bodies().get(body)?.dynamics;
    let k = model.layout().body(body);
    let acc = match dynamics {
        BodyDynamics::Point(p) => direction * (p.gust_inertia_mass() / p.inertial_mass()),
        BodyDynamics::Rigid(a) => {
            let rotation = super::loads::Pose::of_rigid(k, x).rotation;
            let body_axes = rotation.transpose() * direction;
            let pushing = a.added_mass.add_scalar(a.displaced_mass);
            rotation * pushing.component_mul(&body_axes).component_div(&a.effective_mass)
        }
    };
    let mut column = vec![0.0; model.layout().len()];
    for c in 0..3 {
        column[k + VELOCITY + c] = acc[c];
    }
    Some(column)
}

/// `f(X)` as a new vector.
pub fn state_derivative(model: &Model, damping: &ElementDamping, wind_speed: f64, x: &[f64]) -> Vec<f64> {
    let mut xdot = vec![0.0; x.len()];
    state_derivative_into(model, damping, wind_speed, x, &mut xdot, &mut Loads::default());
    xdot
}

#[cfg(test)]
mod tests {
    use nalgebra::Vector3;

    use super::gust_acceleration_input;
    use crate::model::frames::body_to_inertial;
    use crate::model::network::sets::{set_b, set_c};
    use crate::model::network::streamlined::set_c_aerostat;
    use crate::model::network::{Network, NetworkSpec, Pointing};
    use crate::model::state::{EULER, VELOCITY};
    use crate::model::topology::BodyDynamics;

    const LENGTHS: [f64; 3] = [400.0, 400.0, 400.0];

    /// The column's rows other than the body's velocity rows are exactly zero.
    fn only_velocity_rows(column: &[f64], k: usize) {
        for (i, v) in column.iter().enumerate() {
            if !(k + VELOCITY..k + VELOCITY + 3).contains(&i) {
                assert_eq!(*v, 0.0, "row {i}");
            }
        }
    }

    /// A point mass (set B's sphere; P with and without its added-mass option): the
    /// velocity rows are `(ρV + 0.5ρV)/(m_lumped + 0.5ρV)` along the direction (the formula
    /// from the parameter set's own numbers, to round-off), zero for P without the option.
    #[test]
    fn the_point_mass_column_is_the_froude_krylov_and_added_mass_over_its_inertia() {
        let set = set_b();
        let mut spec = NetworkSpec::of_set(&set, Pointing::zenith(), 0.0, LENGTHS).unwrap();
        let direction = Vector3::new(0.6, -0.8, 0.0);
        for payload_added_mass in [false, true] {
            spec.payload.added_mass = payload_added_mass;
            let network = Network::build(&spec).unwrap();
            let model = &network.model;
            let rho = set.environment.air_density;
            let x = vec![0.0; model.layout().len()];
            for (b, body) in model.bodies().iter().enumerate() {
                let BodyDynamics::Point(p) = &body.dynamics else {
                    panic!("set B has point masses only")
                };
                let (volume, fluid) = if body.name == "aerostat" {
                    let s = set.sphere.as_ref().unwrap();
                    (s.volume(), true)
                } else {
                    (
                        std::f64::consts::PI * set.payload.diameter.powi(3) / 6.0,
                        payload_added_mass,
                    )
                };
                let expected = if fluid {
                    1.5 * rho * volume / (p.lumped_mass + 0.5 * rho * volume)
                } else {
                    0.0
                };
                let column = gust_acceleration_input(model, b, &x, &direction).unwrap();
                let k = model.layout().body(b);
                only_velocity_rows(&column, k);
                for c in 0..3 {
                    let want = expected * direction[c];
                    assert!(
                        (column[k + VELOCITY + c] - want).abs() <= 1e-14 * expected.max(1.0),
                        "{} {c}: {} vs {want}",
                        body.name,
                        column[k + VELOCITY + c]
                    );
                }
                if body.name == "aerostat" {
                    assert!(expected > 0.9, "the sphere is nearly all displaced air: {expected}");
                }
            }
        }
        assert!(gust_acceleration_input(&Network::build(&spec).unwrap().model, 7, &[], &direction).is_none());
    }

    /// The rigid hull at a rotated attitude (φ, θ, ψ) = (10°, −7°, 200°): the column is
    /// `R ((ρV + M_A) ⊙ (Rᵀ d) ⊘ M_e)`, computed here from V, k₁, k₃ and m_a; a gust along
    /// the body x axis gives `(ρV + k₁ρV)/M_e,x` along it, and the attitude is the state's
    /// (the identity attitude gives a different column).
    #[test]
    fn the_rigid_hull_column_follows_its_attitude() {
        let set = set_c();
        let aerostat = set_c_aerostat();
        let spec = NetworkSpec::streamlined(&set, aerostat.clone(), Pointing::zenith(), 0.0, LENGTHS);
        let network = Network::build(&spec).unwrap();
        let model = &network.model;
        let (b, a) = model
            .bodies()
            .iter()
            .enumerate()
            .find_map(|(b, body)| match &body.dynamics {
                BodyDynamics::Rigid(a) => Some((b, a.clone())),
                BodyDynamics::Point(_) => None,
            })
            .expect("set C's aerostat is rigid");
        let rho = set.environment.air_density;
        let rho_v = rho * aerostat.volume;
        let (k1, k3) = (aerostat.added_mass.k1, aerostat.added_mass.k3);
        let m_e = Vector3::new(k1, k3, k3) * rho_v + Vector3::repeat(a.lumped_mass);
        let pushing = Vector3::new(1.0 + k1, 1.0 + k3, 1.0 + k3) * rho_v;
        let k = model.layout().body(b);
        let mut x = vec![0.0; model.layout().len()];
        let euler = Vector3::new(10.0_f64, -7.0, 200.0).map(f64::to_radians);
        x[k + EULER..k + EULER + 3].copy_from_slice(euler.as_slice());
        let r = body_to_inertial(euler.x, euler.y, euler.z);
        for direction in [Vector3::x(), Vector3::new(0.0, 0.6, 0.8), r * Vector3::x()] {
            let column = gust_acceleration_input(model, b, &x, &direction).unwrap();
            only_velocity_rows(&column, k);
            let got = Vector3::new(column[k + VELOCITY], column[k + VELOCITY + 1], column[k + VELOCITY + 2]);
            let want = r * pushing.component_mul(&(r.transpose() * direction)).component_div(&m_e);
            assert!((got - want).norm() <= 1e-14 * want.norm(), "{got} vs {want}");
        }
        // Along the body x axis: the axial ratio, along that axis only.
        let axial = r * Vector3::x();
        let column = gust_acceleration_input(model, b, &x, &axial).unwrap();
        let got = Vector3::new(column[k + VELOCITY], column[k + VELOCITY + 1], column[k + VELOCITY + 2]);
        let ratio = (rho_v + k1 * rho_v) / m_e.x;
        assert!((got - axial * ratio).norm() <= 1e-14, "{got} vs {}", axial * ratio);
        // Anisotropic: at the identity attitude the inertial x column differs.
        let at_rest = gust_acceleration_input(model, b, &vec![0.0; x.len()], &Vector3::x()).unwrap();
        let rotated = gust_acceleration_input(model, b, &x, &Vector3::x()).unwrap();
        assert!((at_rest[k + VELOCITY] - rotated[k + VELOCITY]).abs() > 1e-3);
    }
}
