//! Assembly of every force and moment from a state (MODEL.md sections 4–5), as vectors.
//!
//! Assembled over the topology ([`super::topology`]): every line's elements (the local
//! element law of [`super::tether`]) load their two end nodes; an end on a body loads the
//! body at its point `r` (body frame) with the element's end force `F` and the moment
//! `r × F` about the c.m. Node forces are inertial; a rigid body's force and moment are in
//! body components (a point mass has no rotation: its body frame is the inertial one).
//! In the single-tether case the top element (node n−1 → attachment point) acts on the
//! aerostat at `r₁` with `−T t̂_n` plus half its drag.
//!
//! Element 1 of a line (its bottom, the winch end) takes the line's static pay-out and a
//! winch controller's ΔL(x) ([`super::control`], [`super::Model::element_rest`]).
//!
//! A gust station's gust velocity ([`super::gust`]) is added to the mean wind wherever
//! that station's relative velocities are evaluated (a body's c.m., an element's drag).
//!
//! [`loads_into`] writes into a [`Loads`] it is given and, once that has been used for the
//! same model, allocates nothing: the state derivative in the finite-difference state
//! matrix and the RK4 integrator evaluate f through it.

use nalgebra::{Matrix3, Vector3};

use super::case::DragLumping;
use super::fins::{fin_load, FinLoad};
use super::frames::body_to_inertial;
use super::hull::hull_load;
use super::params::{Aerostat, Model};
use super::state::{EULER, POSITION, RATES, VELOCITY};
use super::statics::gravity_buoyancy;
use super::tether::{element_load_rest, ElementDamping, ElementLoad, ElementWind};
use super::topology::{BodyDynamics, End, PointMass};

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
    /// The pose of the rigid body whose states start at `a`.
    pub fn of_rigid(a: usize, x: &[f64]) -> Self {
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

    /// A point mass whose position and velocity start at `a`: identity attitude, no rates.
    pub fn of_point(a: usize, x: &[f64]) -> Self {
        let v3 = |k: usize| Vector3::new(x[a + k], x[a + k + 1], x[a + k + 2]);
        Self {
            velocity: v3(VELOCITY),
            ..Self::at_rest(v3(POSITION), 0.0)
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

/// In the mean wind (no gust).
pub fn aerostat_loads(model: &Model, wind_speed: f64, pose: &Pose) -> AerostatLoads {
    let mut out = AerostatLoads::default();
    aerostat_loads_into(model, model.aerostat(), wind_speed, pose, &mut out);
    out
}

/// [`aerostat_loads`] of aerostat `a` into `out` (its fin list reused), in the mean wind.
pub fn aerostat_loads_into(model: &Model, a: &Aerostat, wind_speed: f64, pose: &Pose, out: &mut AerostatLoads) {
    aerostat_loads_in_gust(model, a, wind_speed, &Vector3::zeros(), pose, out);
}

/// [`aerostat_loads_into`] with the gust velocity `gust` (inertial [m/s], [`super::gust`])
/// added to the mean wind at the c.m.
pub fn aerostat_loads_in_gust(
    model: &Model,
    a: &Aerostat,
    wind_speed: f64,
    gust: &Vector3<f64>,
    pose: &Pose,
    out: &mut AerostatLoads,
) {
    let wind = model.wind.velocity(wind_speed, pose.position.z) + gust;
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

/// Loads of one line.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct LineLoads {
    /// Net force on free nodes 1 … n−1 (entry i−1 for node i), inertial [N].
    pub node_forces: Vec<Vector3<f64>>,
    /// Element loads, element e (1 … n) at entry e−1.
    pub elements: Vec<ElementLoad>,
}

/// Loads of one body.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct BodyLoads {
    pub pose: Pose,
    /// Everything but the lines: hull, fins, gravity and buoyancy of a rigid aerostat;
    /// gravity, buoyancy and drag of a point mass (body frame).
    pub own: AerostatLoads,
    /// Net body-frame force, lines included [N].
    pub force: Vector3<f64>,
    /// Net body-frame moment about the c.m., lines included [N·m] (zero for a point mass).
    pub moment: Vector3<f64>,
}

/// Every load of the system at one state.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Loads {
    /// Per line, in the model's line order.
    pub lines: Vec<LineLoads>,
    /// Per body, in the model's body order.
    pub bodies: Vec<BodyLoads>,
}

impl Loads {
    /// The first line's loads: the tether of the single-tether case.
    pub fn tether(&self) -> &LineLoads {
        &self.lines[0]
    }

    /// The first body's loads: the aerostat of the single-tether case.
    pub fn aerostat(&self) -> &BodyLoads {
        &self.bodies[0]
    }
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

/// Gravity, buoyancy and drag of a point mass, inertial [N]; its air-relative velocity
/// `v_r = ṗ − w(z) − g` at its own height, g its station's gust ([`super::gust`]).
fn point_loads(
    model: &Model,
    p: &PointMass,
    wind_speed: f64,
    gust: &Vector3<f64>,
    pose: &Pose,
    out: &mut AerostatLoads,
) {
    let v_air = pose.velocity - model.wind.velocity(wind_speed, pose.position.z) - gust;
    out.force = Vector3::new(0.0, 0.0, p.buoyancy - p.lumped_mass * model.gravity);
    if let Some(drag) = &p.drag {
        out.force += drag.force(model.rho, &v_air);
    }
    out.moment = Vector3::zeros();
    out.v_air = v_air;
    out.fins.clear();
}

/// The inertial position and velocity of a line end.
fn end_point(end: &End, bodies: &[BodyLoads]) -> (Vector3<f64>, Vector3<f64>) {
    match end {
        End::Anchor(r) => (*r, Vector3::zeros()),
        End::Body { body, point } => bodies[*body].pose.point(point),
    }
}

/// Add the force `f` (inertial) of a line end on body `body` at its point `point`.
fn load_body(out: &mut BodyLoads, point: &Vector3<f64>, f: &Vector3<f64>) {
    let f_body = out.pose.rotation.transpose() * f;
    out.force += f_body;
    out.moment += point.cross(&f_body);
}

/// [`loads`] into `out`, reusing its storage: no allocation once `out` has held the loads
/// of the same model. `damping` lists every element of every line, line after line.
pub fn loads_into(model: &Model, damping: &ElementDamping, wind_speed: f64, x: &[f64], out: &mut Loads) {
    let layout = model.layout();
    let g = model.gravity;
    out.bodies.resize_with(model.bodies().len(), BodyLoads::default);
    for (b, (body, slot)) in model.bodies().iter().zip(&mut out.bodies).enumerate() {
        let k = layout.body(b);
        match &body.dynamics {
            BodyDynamics::Rigid(a) => {
                slot.pose = Pose::of_rigid(k, x);
                let gust = model.gusts().at_body(b, x);
                aerostat_loads_in_gust(model, a, wind_speed, &gust, &slot.pose, &mut slot.own);
            }
            BodyDynamics::Point(p) => {
                slot.pose = Pose::of_point(k, x);
                let gust = model.gusts().at_body(b, x);
                point_loads(model, p, wind_speed, &gust, &slot.pose, &mut slot.own);
            }
        }
        slot.force = slot.own.force;
        slot.moment = slot.own.moment;
    }
    out.lines.resize_with(model.lines().len(), LineLoads::default);
    let mut first_element = 0;
    for (l, (line, slot)) in model.lines().iter().zip(&mut out.lines).enumerate() {
        let tether = &line.tether;
        let n = tether.elements;
        let bodies = &out.bodies;
        let base = layout.line_offset(l);
        // Node 0 (bottom end) .. node n (top end).
        let node = |i: usize| -> (Vector3<f64>, Vector3<f64>) {
            if i == 0 {
                end_point(&line.bottom, bodies)
            } else if i == n {
                end_point(&line.top, bodies)
            } else {
                let k = base + 6 * (i - 1);
                (
                    Vector3::new(x[k], x[k + 1], x[k + 2]),
                    Vector3::new(x[k + 3], x[k + 4], x[k + 5]),
                )
            }
        };
        slot.node_forces.clear();
        slot.node_forces
            .resize(n.saturating_sub(1), Vector3::new(0.0, 0.0, -tether.node_mass * g));
        slot.elements.clear();
        // Element 1's rest length and stiffness: the winch's pay-out ([`super::control`]).
        let rest_bottom = model.element_rest(l, 1, x);
        let mut bottom = node(0);
        let node_wind = tether.drag_lumping == DragLumping::Node;
        let mut wind_bottom = if node_wind {
            model.wind.velocity(wind_speed, bottom.0.z)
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
            let mut wind = ElementWind {
                bottom: if node_wind { wind_bottom } else { mid },
                mid,
                top: wind_top,
            };
            if let Some(gust) = model.gusts().at_element(l, e, x) {
                wind.bottom += gust;
                wind.mid += gust;
                wind.top += gust;
            }
            let load = element_load_rest(
                tether,
                if e == 1 { rest_bottom } else { tether.rest(e, 0.0) },
                damping.0[first_element + e - 1],
                model.rho,
                (&bottom.0, &top.0),
                (&bottom.1, &top.1),
                &wind,
            );
            wind_bottom = wind_top;
            if e >= 2 {
                slot.node_forces[e - 2] += load.force_on_bottom;
            }
            if e < n {
                slot.node_forces[e - 1] += load.force_on_top;
            }
            slot.elements.push(load);
            bottom = top;
        }
        first_element += n;
        if let End::Body { body, point } = &line.bottom {
            let f = slot.elements[0].force_on_bottom;
            load_body(&mut out.bodies[*body], point, &f);
        }
        if let End::Body { body, point } = &line.top {
            let f = slot.elements[n - 1].force_on_top;
            load_body(&mut out.bodies[*body], point, &f);
        }
    }
}
