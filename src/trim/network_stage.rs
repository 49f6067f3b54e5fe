//! The convex first stage of the trim for any topology (NETWORK.md section 8; MODEL.md
//! section 7 generalised), in 3-D.
//!
//! 1. Points: every line's free nodes (layout order), then one point per body: a point
//!    mass's c.m., a rigid body's attachment point (all of its lines must end there).
//! 2. Loads, fixed for one cone program: node weights `μℓ₀ g`; each element's drag
//!    halves (the current shape, zero velocity); each body's own load (gravity, buoyancy,
//!    drag; a rigid body's hull and fins at its attitude of step 3). The first program has
//!    no drag (no shape yet) and a rigid body's net static lift at its attachment point.
//! 3. Solve the tension-only network of every element as one cone program
//!    ([`super::static_network`], three dimensions). Then each rigid body's attitude
//!    ([`body_attitude`]): with its attachment point where the program put it, the line's
//!    force on it is minus its own loads, so its moment balance about the attachment,
//!    `R [M(e) + r₁ × (−F(e))] = 0` (inertial), is a small system in the Euler angles e
//!    alone — MODEL.md section 7's pitch alternation in 3-D: pitch and roll for a fixed
//!    heading, and the heading too in wind (at U = 0 the yaw is neutral: the heading stays
//!    θ_w + π, into the wind's azimuth). Re-evaluate the loads on the new shape and
//!    attitudes; repeat until no point moves more than `alternation_tolerance` (an angle
//!    counts as its arc at the attachment's arm).
//!
//! A slack element, a node or body below the ground (z < 0; the anchors are at z ≥ 0) or a
//! program that does not solve means no equilibrium: the stage says which, with numbers.
//! Newton on the full residual then polishes the shape (and a rigid body's attitude).

use nalgebra::Vector3;

use super::conic::{ConicBackend, ConicStatus};
use super::convex_stage::StageFailure;
use super::outcome::{ConvexStageRecord, TrimStatus};
use super::static_network::{solve_network, NetworkElement, NetworkEnd};
use crate::format::fmt_num;
use crate::model::frames::body_to_inertial;
use crate::model::loads::{aerostat_loads_into, loads, AerostatLoads, Pose};
use crate::model::params::Aerostat;
use crate::model::state::{EULER, POSITION};
use crate::model::topology::{BodyDynamics, End};
use crate::model::{ElementDamping, Model};
use crate::settings::TrimSettings;

/// The stage's result: a full state at rest, and its record.
pub struct NetworkStage {
    pub state: Vec<f64>,
    pub record: ConvexStageRecord,
}

fn failure(status: TrimStatus, message: String) -> StageFailure {
    StageFailure { status, message }
}

/// The attachment point of every body (body frame), checked to be one per body.
fn attachment_points(model: &Model) -> Result<Vec<Vector3<f64>>, StageFailure> {
    let mut points: Vec<Option<Vector3<f64>>> = vec![None; model.bodies().len()];
    for line in model.lines() {
        for end in line.ends() {
            if let End::Body { body, point } = end {
                match points[*body] {
                    Some(p) if p != *point => {
                        return Err(failure(
                            TrimStatus::ConvexStageFailed,
                            format!(
                                "body `{}` has lines at two points; the static stage needs them at one",
                                model.bodies()[*body].name
                            ),
                        ))
                    }
                    _ => points[*body] = Some(*point),
                }
            }
        }
    }
    Ok(points.into_iter().map(|p| p.unwrap_or_else(Vector3::zeros)).collect())
}

/// The heading into the wind: the nose points where the wind comes from.
fn heading(model: &Model) -> f64 {
    let d = model.wind.direction();
    (-d.y).atan2(-d.x)
}

/// Newton iterations of the attitude balance at most (it converges quadratically from the
/// previous alternation's attitude in 3–6).
const ATTITUDE_ITERATIONS: usize = 50;

/// The attitude balance has converged when the Euler step is below this [rad]: the
/// alternation's own tolerance (1e-6 m) at an arm of 10 m is 1e-7 rad; 1e-12 leaves it
/// at round-off so the alternation's change measures the shape, not this solve.
const ATTITUDE_STEP: f64 = 1e-12;

/// Largest Euler step of one iteration [rad] (0.2, ~11°): a damped start far from the
/// balance, say at the level attitude of the first alternation, cannot jump to the
/// unstable (tail-into-wind or inverted) roots.
const ATTITUDE_MAX_STEP: f64 = 0.2;

/// Forward-difference step of the attitude Jacobian [rad]: the moment is smooth in the
/// angles (fin stall aside) and of size F_b |r| ~ 1e4 N·m, so 1e-7 rad keeps both the
/// truncation and the cancellation near 1e-7 relative, ample for a Newton seed.
const ATTITUDE_FD: f64 = 1e-7;

/// The moment of body `a`'s own loads about its attachment point `r_att` (inertial) at
/// Euler angles `e`, in the inertial frame [N·m]: the c.m. at `r_att − R(e) r₁`, at rest.
fn moment_about_attachment(
    model: &Model,
    a: &Aerostat,
    wind_speed: f64,
    r_att: &Vector3<f64>,
    e: &Vector3<f64>,
    scratch: &mut AerostatLoads,
) -> Vector3<f64> {
    let rotation = body_to_inertial(e.x, e.y, e.z);
    let pose = Pose {
        position: r_att - rotation * a.attachment,
        velocity: Vector3::zeros(),
        euler: *e,
        omega: Vector3::zeros(),
        rotation,
    };
    aerostat_loads_into(model, a, wind_speed, &pose, scratch);
    rotation * (scratch.moment + a.attachment.cross(&(-scratch.force)))
}

/// The attitude `e` (φ, θ, ψ) of rigid body `a`, its attachment point at `r_att`, whose
/// own loads have no moment about the attachment (MODEL.md section 7 in 3-D): damped
/// Newton from `start` on the inertial moment's x, y components in (φ, θ), and with
/// `yaw` also its z component in ψ. `None` when the Newton system is singular, a value
/// is not finite or it does not converge in [`ATTITUDE_ITERATIONS`]: the caller keeps
/// `start` and Newton on the full residual takes over.
pub fn body_attitude(
    model: &Model,
    a: &Aerostat,
    wind_speed: f64,
    r_att: &Vector3<f64>,
    start: &Vector3<f64>,
    yaw: bool,
) -> Option<Vector3<f64>> {
    let mut scratch = AerostatLoads::default();
    let m = if yaw { 3 } else { 2 };
    let mut e = *start;
    for _ in 0..ATTITUDE_ITERATIONS {
        let g0 = moment_about_attachment(model, a, wind_speed, r_att, &e, &mut scratch);
        let mut j = nalgebra::DMatrix::zeros(m, m);
        for c in 0..m {
            let mut e1 = e;
            e1[c] += ATTITUDE_FD;
            let g1 = moment_about_attachment(model, a, wind_speed, r_att, &e1, &mut scratch);
            for r in 0..m {
                j[(r, c)] = (g1[r] - g0[r]) / ATTITUDE_FD;
            }
        }
        let rhs = nalgebra::DVector::from_fn(m, |r, _| -g0[r]);
        let step = j.lu().solve(&rhs)?;
        let size = step.amax();
        if !size.is_finite() {
            return None;
        }
        let damp = (ATTITUDE_MAX_STEP / size).min(1.0);
        for c in 0..m {
            e[c] += damp * step[c];
        }
        if size < ATTITUDE_STEP {
            return Some(e);
        }
    }
    None
}

pub fn network_stage(
    model: &Model,
    wind_speed: f64,
    settings: &TrimSettings,
    backend: &dyn ConicBackend,
) -> Result<NetworkStage, StageFailure> {
    let layout = model.layout();
    let g = model.gravity;
    let attach = attachment_points(model)?;
    let psi = heading(model);
    // Each body's Euler angles: level, heading into the wind, until step 3 balances them.
    let mut attitude = vec![Vector3::new(0.0, 0.0, psi); model.bodies().len()];
    let yaw = wind_speed > 0.0;
    let arm = attach.iter().map(|p| p.norm()).fold(0.0, f64::max);
    // Points: free nodes of every line, then the bodies.
    let mut node_point = vec![];
    let mut count = 0;
    for line in model.lines() {
        node_point.push((count..count + line.elements() - 1).collect::<Vec<usize>>());
        count += line.elements() - 1;
    }
    let body_point: Vec<usize> = (count..count + model.bodies().len()).collect();
    let points = count + model.bodies().len();
    let end_of = |end: &End| match end {
        End::Anchor(p) => NetworkEnd::Fixed(p.as_slice().to_vec()),
        End::Body { body, .. } => NetworkEnd::Point(body_point[*body]),
    };
    let mut elements = vec![];
    for (l, line) in model.lines().iter().enumerate() {
        let n = line.elements();
        let node = |i: usize| match i {
            0 => end_of(&line.bottom),
            i if i == n => end_of(&line.top),
            i => NetworkEnd::Point(node_point[l][i - 1]),
        };
        for e in 1..=n {
            elements.push(NetworkElement {
                bottom: node(e - 1),
                top: node(e),
                stiffness: line.tether.stiffness(e),
                length: line.tether.rest_length(e),
            });
        }
    }
    // The state of a set of points, at rest.
    let state_of = |r: &[Vector3<f64>], attitude: &[Vector3<f64>]| {
        let mut x = vec![0.0; layout.len()];
        for (l, line) in model.lines().iter().enumerate() {
            for i in 1..line.elements() {
                let k = layout.line_node(l, i);
                x[k..k + 3].copy_from_slice(r[node_point[l][i - 1]].as_slice());
            }
        }
        for (b, body) in model.bodies().iter().enumerate() {
            let k = layout.body(b);
            let e = attitude[b];
            let centre = r[body_point[b]]
                - if body.is_rigid() {
                    body_to_inertial(e.x, e.y, e.z) * attach[b]
                } else {
                    Vector3::zeros()
                };
            x[k + POSITION..k + POSITION + 3].copy_from_slice(centre.as_slice());
            if body.is_rigid() {
                x[k + EULER..k + EULER + 3].copy_from_slice(e.as_slice());
            }
        }
        x
    };
    // First loads: weights and static lifts, no drag.
    let mut point_loads = vec![Vector3::new(0.0, 0.0, 0.0); points];
    for (l, line) in model.lines().iter().enumerate() {
        for &p in &node_point[l] {
            point_loads[p].z -= line.tether.node_mass * g;
        }
    }
    for (b, body) in model.bodies().iter().enumerate() {
        point_loads[body_point[b]].z += body.buoyancy() - body.lumped_mass() * g;
    }
    let mut record = ConvexStageRecord {
        alternations: 0,
        qp_iterations: 0,
        qp_status: ConicStatus::Solved,
        last_change: f64::INFINITY,
    };
    let mut shape: Option<(Vec<Vector3<f64>>, Vec<f64>)> = None;
    let damping = ElementDamping::none(model.total_elements());
    for alternation in 1..=settings.max_alternations {
        let flat: Vec<Vec<f64>> = point_loads.iter().map(|f| f.as_slice().to_vec()).collect();
        let solution =
            solve_network(backend, 3, &flat, &elements).map_err(|e| failure(TrimStatus::ConvexStageFailed, e))?;
        record.alternations = alternation;
        record.qp_iterations += solution.iterations;
        record.qp_status = solution.status;
        if !matches!(solution.status, ConicStatus::Solved | ConicStatus::AlmostSolved) {
            return Err(failure(
                TrimStatus::NoEquilibrium,
                format!(
                    "at U = {} m/s the static network program ended {:?} (alternation {alternation}): no shape of taut elements holds the loads",
                    fmt_num(wind_speed),
                    solution.status
                ),
            ));
        }
        let r: Vec<Vector3<f64>> = solution.points.iter().map(|p| Vector3::new(p[0], p[1], p[2])).collect();
        let mut turned: f64 = 0.0;
        for (b, body) in model.bodies().iter().enumerate() {
            if let BodyDynamics::Rigid(a) = &body.dynamics {
                if let Some(e) = body_attitude(model, a, wind_speed, &r[body_point[b]], &attitude[b], yaw) {
                    turned = turned.max((e - attitude[b]).amax());
                    attitude[b] = e;
                }
            }
        }
        record.last_change = match &shape {
            Some((old, _)) => {
                crate::numeric::max_abs(old.iter().zip(&r).map(|(a, b)| (a - b).norm())).max(turned * arm)
            }
            None => f64::INFINITY,
        };
        let converged = record.last_change < settings.alternation_tolerance;
        shape = Some((r, solution.stretch));
        if converged {
            break;
        }
        // Loads on the new shape: weights, drag halves, the bodies' own loads.
        let (r, _) = shape.as_ref().expect("just set");
        let l = loads(model, &damping, wind_speed, &state_of(r, &attitude));
        point_loads = vec![Vector3::zeros(); points];
        for (li, (line, line_loads)) in model.lines().iter().zip(&l.lines).enumerate() {
            let n = line.elements();
            let at = |i: usize| match i {
                0 => end_of(&line.bottom),
                i if i == n => end_of(&line.top),
                i => NetworkEnd::Point(node_point[li][i - 1]),
            };
            for &p in &node_point[li] {
                point_loads[p].z -= line.tether.node_mass * g;
            }
            for (e, load) in line_loads.elements.iter().enumerate() {
                if let NetworkEnd::Point(p) = at(e) {
                    point_loads[p] += load.drag_on_bottom;
                }
                if let NetworkEnd::Point(p) = at(e + 1) {
                    point_loads[p] += load.drag_on_top;
                }
            }
        }
        for (b, body) in l.bodies.iter().enumerate() {
            point_loads[body_point[b]] += body.pose.rotation * body.own.force;
        }
        if let Some(bad) = point_loads.iter().position(|f| !f.iter().all(|v| v.is_finite())) {
            return Err(failure(
                TrimStatus::ConvexStageFailed,
                format!(
                    "the load on static point {bad} is not finite at U = {}",
                    fmt_num(wind_speed)
                ),
            ));
        }
    }
    let (r, stretch) = shape.expect("at least one alternation");
    check_shape(model, wind_speed, &elements, &stretch, &r, &node_point, &body_point)?;
    Ok(NetworkStage {
        state: state_of(&r, &attitude),
        record,
    })
}

/// Every element taut, every node and body above the ground.
fn check_shape(
    model: &Model,
    wind_speed: f64,
    elements: &[NetworkElement],
    stretch: &[f64],
    r: &[Vector3<f64>],
    node_point: &[Vec<usize>],
    body_point: &[usize],
) -> Result<(), StageFailure> {
    let lift = model.net_lift();
    let mut first = 0;
    for line in model.lines() {
        let n = line.elements();
        for e in 0..n {
            let tension = stretch[first + e] * elements[first + e].stiffness;
            if tension <= 1e-9 * lift.abs().max(1.0) {
                return Err(failure(
                    TrimStatus::NoEquilibrium,
                    format!(
                        "at U = {} m/s element {} of line `{}` would be slack (tension {} N; the net lift of the bodies is {} N)",
                        fmt_num(wind_speed),
                        e + 1,
                        line.name,
                        fmt_num(tension),
                        fmt_num(lift)
                    ),
                ));
            }
        }
        first += n;
    }
    for (b, body) in model.bodies().iter().enumerate() {
        let z = r[body_point[b]].z;
        if z < 0.0 {
            return Err(failure(
                TrimStatus::NoEquilibrium,
                format!(
                    "at U = {} m/s body `{}` would be {} m below the ground (the net lift of the bodies is {} N)",
                    fmt_num(wind_speed),
                    body.name,
                    fmt_num(-z),
                    fmt_num(lift)
                ),
            ));
        }
    }
    for (l, line) in model.lines().iter().enumerate() {
        if let Some((i, p)) = node_point[l].iter().enumerate().find(|(_, &p)| r[p].z < 0.0) {
            return Err(failure(
                TrimStatus::NoEquilibrium,
                format!(
                    "at U = {} m/s node {} of line `{}` would be {} m below the ground: the line would lie on the ground (the net lift of the bodies is {} N)",
                    fmt_num(wind_speed),
                    i + 1,
                    line.name,
                    fmt_num(-r[*p].z),
                    fmt_num(lift)
                ),
            ));
        }
    }
    Ok(())
}
