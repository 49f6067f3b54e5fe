//! Assembly of every force and moment from a state (MODEL.md sections 4–5), as vectors.
//!
//! Tether node forces are inertial; the aerostat's force and moment (about its c.m.) are
//! in body components. The top element (node n−1 → attachment point) acts on the
//! aerostat at `r₁` with `−T t̂_n` plus half its drag; its moment is `r₁ × F` (body).
//!
//! [`loads_into`] writes into a [`Loads`] it is given and, once that has been used for the
//! same tether, allocates nothing: the state derivative in the finite-difference state
//! matrix and the RK4 integrator evaluate f through it.

use nalgebra::{Matrix3, Vector3};

use super::case::DragLumping;
use super::fins::{fin_load, FinLoad};
use super::frames::body_to_inertial;
use super::hull::hull_load;
use super::params::Model;
use super::state::{StateLayout, EULER, POSITION, RATES, VELOCITY};
use super::statics::gravity_buoyancy;
use super::tether::{element_load_in, ElementDamping, ElementLoad, ElementWind};

/// The aerostat's kinematic state, unpacked.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pose {
    /// c.m. position, inertial [m].
    pub position: Vector3<f64>,
    /// c.m. velocity, inertial [m/s].
    pub velocity: Vector3<f64>,
    /// (φ, θ, ψ) [rad].
    pub euler: Vector3<f64>,
    /// Body rates ω = (p, q, r) [rad/s].
    pub omega: Vector3<f64>,
    /// R, body → inertial.
    pub rotation: Matrix3<f64>,
}

impl Pose {
    pub fn from_state(layout: &StateLayout, x: &[f64]) -> Self {
        let a = layout.aerostat();
        let v3 = |k: usize| Vector3::new(x[a + k], x[a + k + 1], x[a + k + 2]);
        let euler = v3(EULER);
        Self {
            position: v3(POSITION),
            velocity: v3(VELOCITY),
            euler,
            omega: v3(RATES),
            rotation: body_to_inertial(euler.x, euler.y, euler.z),
        }
    }

    /// At rest at `position`, pitched by `theta` (φ = ψ = 0): a pose of a symmetric trim.
    pub fn at_rest(position: Vector3<f64>, theta: f64) -> Self {
        Self {
            position,
            velocity: Vector3::zeros(),
            euler: Vector3::new(0.0, theta, 0.0),
            omega: Vector3::zeros(),
            rotation: body_to_inertial(0.0, theta, 0.0),
        }
    }

    /// Inertial position and velocity of a body-fixed point `r` (body components).
    pub fn point(&self, r: &Vector3<f64>) -> (Vector3<f64>, Vector3<f64>) {
        (
            self.position + self.rotation * r,
            self.velocity + self.rotation * self.omega.cross(r),
        )
    }
}

/// Hull, fin, gravity and buoyancy loads on the aerostat: everything but the tether.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct AerostatLoads {
    /// Body-frame force [N].
    pub force: Vector3<f64>,
    /// Body-frame moment about the c.m. [N·m].
    pub moment: Vector3<f64>,
    /// Air-relative velocity of the c.m., body components [m/s].
    pub v_air: Vector3<f64>,
    pub fins: Vec<FinLoad>,
}

pub fn aerostat_loads(model: &Model, wind_speed: f64, pose: &Pose) -> AerostatLoads {
    let mut out = AerostatLoads::default();
    aerostat_loads_into(model, wind_speed, pose, &mut out);
    out
}

/// [`aerostat_loads`] into `out` (its fin list reused).
pub fn aerostat_loads_into(model: &Model, wind_speed: f64, pose: &Pose, out: &mut AerostatLoads) {
    let a = &model.aerostat;
    let wind = model.wind.velocity(wind_speed, pose.position.z);
    let v_air = pose.rotation.transpose() * (pose.velocity - wind);
    let (mut force, mut moment) = gravity_buoyancy(a, model.gravity, &pose.rotation);
    let (f_h, m_h) = hull_load(&a.hull, model.rho, &a.nose, &v_air);
    force += f_h;
    moment += m_h;
    out.fins.clear();
    out.fins
        .extend(a.fins.iter().map(|fin| fin_load(fin, model.rho, &v_air, &pose.omega)));
    for f in &out.fins {
        force += f.force;
        moment += f.moment;
    }
    out.force = force;
    out.moment = moment;
    out.v_air = v_air;
}

/// Every load of the system at one state.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Loads {
    /// Net force on free nodes 1 … n−1 (entry i−1 for node i), inertial [N].
    pub node_forces: Vec<Vector3<f64>>,
    /// Element loads, element e (1 … n) at entry e−1.
    pub elements: Vec<ElementLoad>,
    /// Aerostat without the tether.
    pub aerostat: AerostatLoads,
    /// Net body-frame force on the aerostat, tether included [N].
    pub aerostat_force: Vector3<f64>,
    /// Net body-frame moment about the c.m., tether included [N·m].
    pub aerostat_moment: Vector3<f64>,
    pub pose: Pose,
}

impl Default for Pose {
    fn default() -> Self {
        Self::at_rest(Vector3::zeros(), 0.0)
    }
}

pub fn loads(model: &Model, damping: &ElementDamping, wind_speed: f64, x: &[f64]) -> Loads {
    let mut out = Loads::default();
    loads_into(model, damping, wind_speed, x, &mut out);
    out
}

/// [`loads`] into `out`, reusing its storage: no allocation once `out` has held the loads
/// of a tether with as many elements.
pub fn loads_into(model: &Model, damping: &ElementDamping, wind_speed: f64, x: &[f64], out: &mut Loads) {
    let n = model.tether.elements;
    let layout = StateLayout::new(n);
    let pose = Pose::from_state(&layout, x);
    let (r_attach, v_attach) = pose.point(&model.aerostat.attachment);
    // Node 0 (anchor) .. node n (attachment point).
    let node = |i: usize| -> (Vector3<f64>, Vector3<f64>) {
        if i == 0 {
            (Vector3::zeros(), Vector3::zeros())
        } else if i == n {
            (r_attach, v_attach)
        } else {
            let k = layout.node(i);
            (
                Vector3::new(x[k], x[k + 1], x[k + 2]),
                Vector3::new(x[k + 3], x[k + 4], x[k + 5]),
            )
        }
    };

    let g = model.gravity;
    out.node_forces.clear();
    out.node_forces
        .resize(n.saturating_sub(1), Vector3::new(0.0, 0.0, -model.tether.node_mass * g));
    out.elements.clear();
    let mut bottom = node(0);
    let node_wind = model.tether.drag_lumping == DragLumping::Node;
    let mut wind_bottom = if node_wind {
        model.wind.velocity(wind_speed, 0.0)
    } else {
        Vector3::zeros()
    };
    for e in 1..=n {
        let top = node(e);
        let z_mid = (bottom.0.z + top.0.z) / 2.0;
        let mid = model.wind.velocity(wind_speed, z_mid);
        // The ends' wind only where the lumping uses it.
        let wind_top = if node_wind {
            model.wind.velocity(wind_speed, top.0.z)
        } else {
            mid
        };
        let wind = ElementWind {
            bottom: if node_wind { wind_bottom } else { mid },
            mid,
            top: wind_top,
        };
        let load = element_load_in(
            &model.tether,
            damping.0[e - 1],
            model.rho,
            (&bottom.0, &top.0),
            (&bottom.1, &top.1),
            &wind,
        );
        wind_bottom = wind_top;
        if e >= 2 {
            out.node_forces[e - 2] += load.force_on_bottom;
        }
        if e < n {
            out.node_forces[e - 1] += load.force_on_top;
        }
        out.elements.push(load);
        bottom = top;
    }
    aerostat_loads_into(model, wind_speed, &pose, &mut out.aerostat);
    let tether_on_aerostat = pose.rotation.transpose() * out.elements[n - 1].force_on_top;
    out.aerostat_force = out.aerostat.force + tether_on_aerostat;
    out.aerostat_moment = out.aerostat.moment + model.aerostat.attachment.cross(&tether_on_aerostat);
    out.pose = pose;
}
