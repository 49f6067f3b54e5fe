//! The globally convergent first stage of the trim (MODEL.md section 7).
//!
//! 1. Pitch: solve the aerostat's pitch balance G(θ) = 0 ([`super::pitch`]), which gives
//!    its non-tether load F (inertial) — the pull on the tether's top.
//! 2. Tether: with nodal loads fixed (weight, the drag of the current shape; the top node
//!    carries F plus half the top element's drag), solve the tension-only network of every
//!    element of the topology as one cone program ([`super::static_network`]; its points
//!    are the lines' free nodes and one point per body, the aerostat's attachment point,
//!    in the x–z plane: [`network_of`]).
//! 3. Re-evaluate the drag (and, for a height-dependent wind, the pitch at the new
//!    aerostat height); repeat until no node moves more than the tolerance.
//!
//! A chain that would need compressed or slack elements, or that passes below the anchor,
//! means no equilibrium: the stage says so with the numbers.

use nalgebra::{Vector2, Vector3};

use super::attachment_pitch_seed;
use super::conic::{ConicBackend, ConicStatus};
use super::outcome::{listing, ConvexStageRecord, TrimStatus};
use super::pitch::trim_pitch;
use super::static_network::{solve_network, NetworkElement, NetworkEnd};
use crate::format::fmt_num;
use crate::model::frames::body_to_inertial;
use crate::model::loads::{aerostat_loads, Pose};
use crate::model::tether::element_load;
use crate::model::topology::End;
use crate::model::Model;
use crate::settings::TrimSettings;

/// Result of the stage: symmetric-plane unknowns `[x₁, z₁, …, X_cm, Z_cm, θ]`.
pub struct ConvexStage {
    pub unknowns: Vec<f64>,
    pub record: ConvexStageRecord,
}

/// A stage that could not produce a shape: the status and why.
pub struct StageFailure {
    pub status: TrimStatus,
    pub message: String,
}

fn to3(v: &Vector2<f64>) -> Vector3<f64> {
    Vector3::new(v.x, 0.0, v.y)
}

/// The static network of the topology in the x–z plane: free points are every line's free
/// nodes (in layout order), then one point per body (where its lines end; the stage needs
/// all of a body's lines at one point, as the single tether's attachment point).
#[derive(Debug, Clone)]
pub struct PlaneNetwork {
    pub points: usize,
    pub elements: Vec<NetworkElement>,
    /// Point of free node i (1 … n−1) of line l: `node_points[l][i − 1]`.
    pub node_points: Vec<Vec<usize>>,
    /// Point of each body.
    pub body_points: Vec<usize>,
}

/// [`PlaneNetwork`] of a model; `Err` names what the stage cannot represent.
pub fn network_of(model: &Model) -> Result<PlaneNetwork, String> {
    let mut points = 0;
    let mut node_points = vec![];
    for line in model.lines() {
        node_points.push((points..points + line.elements() - 1).collect::<Vec<_>>());
        points += line.elements() - 1;
    }
    let body_points: Vec<usize> = (points..points + model.bodies().len()).collect();
    points += model.bodies().len();
    let mut body_at: Vec<Option<Vector3<f64>>> = vec![None; model.bodies().len()];
    let mut end = |end: &End| -> Result<NetworkEnd, String> {
        match end {
            End::Anchor(r) if r.y == 0.0 => Ok(NetworkEnd::Fixed(vec![r.x, r.z])),
            End::Anchor(r) => Err(format!("an anchor off the x–z plane (y = {} m)", fmt_num(r.y))),
            End::Body { body, point } => match body_at[*body] {
                Some(p) if p != *point => Err(format!(
                    "body `{}` holds lines at two points",
                    model.bodies()[*body].name
                )),
                _ => {
                    body_at[*body] = Some(*point);
                    Ok(NetworkEnd::Point(body_points[*body]))
                }
            },
        }
    };
    let mut elements = vec![];
    for (l, line) in model.lines().iter().enumerate() {
        let n = line.elements();
        let bottom = end(&line.bottom)?;
        let top = end(&line.top)?;
        for e in 1..=n {
            elements.push(NetworkElement {
                bottom: if e == 1 {
                    bottom.clone()
                } else {
                    NetworkEnd::Point(node_points[l][e - 2])
                },
                top: if e == n {
                    top.clone()
                } else {
                    NetworkEnd::Point(node_points[l][e - 1])
                },
                stiffness: line.tether.stiffness(e),
                length: line.tether.rest_length(e),
            });
        }
    }
    Ok(PlaneNetwork {
        points,
        elements,
        node_points,
        body_points,
    })
}

/// Pitch and inertial non-tether load at a c.m. position: the stable pitch balance nearest
/// `seed` at which the aerostat is still pulled up.
fn aerostat_pull(
    model: &Model,
    wind_speed: f64,
    position: &Vector3<f64>,
    seed: f64,
) -> Result<(f64, Vector3<f64>), StageFailure> {
    let lift_at = |theta: f64| {
        let pose = Pose::at_rest(*position, theta);
        (pose.rotation * aerostat_loads(model, wind_speed, &pose).force).z
    };
    let Some(theta) = trim_pitch(model, wind_speed, position, seed, &|t| lift_at(t) > 0.0) else {
        // A load that is not finite is no balance at all: say so, instead of listing the
        // "roots" a NaN produces.
        if let Some(theta) = [0.0, seed].into_iter().find(|t| !lift_at(*t).is_finite()) {
            return Err(StageFailure {
                status: TrimStatus::NoEquilibrium,
                message: format!(
                    "the aerostat's vertical force is not finite ({} N at pitch {}°) at U = {} m/s: the wind speed or the case values overflow the load model",
                    fmt_num(lift_at(theta)),
                    fmt_num((theta.to_degrees() * 10.0).round() / 10.0),
                    fmt_num(wind_speed)
                ),
            });
        }
        let roots = super::pitch::pitch_roots(model, wind_speed, position);
        let listed: Vec<String> = roots
            .iter()
            .map(|(t, stable)| {
                format!(
                    "{}° ({}, vertical force {} N)",
                    fmt_num((t.to_degrees() * 10.0).round() / 10.0),
                    if *stable { "stable" } else { "unstable" },
                    fmt_num(lift_at(*t).round())
                )
            })
            .collect();
        return Err(StageFailure {
            status: TrimStatus::NoEquilibrium,
            message: format!(
                "no statically stable pitch balance with the aerostat pulled up at U = {} m/s (balances within ±80°: {}); if the fins cannot hold the hull's destabilizing (Munk) moment the aerostat diverges in pitch: larger fins or lift slope, or an attachment point further forward",
                fmt_num(wind_speed),
                listing(listed)
            ),
        });
    };
    let pose = Pose::at_rest(*position, theta);
    let force = pose.rotation * aerostat_loads(model, wind_speed, &pose).force;
    Ok((theta, force))
}

pub fn convex_stage(
    model: &Model,
    wind_speed: f64,
    settings: &TrimSettings,
    backend: &dyn ConicBackend,
) -> Result<ConvexStage, StageFailure> {
    if model.lines().len() != 1 || model.bodies().len() != 1 || !model.bodies()[0].is_rigid() {
        return Err(StageFailure {
            status: TrimStatus::ConvexStageFailed,
            message: format!(
                "the convex stage's pitch and drag alternation is written for one tether holding one rigid aerostat; this system has {} lines and {} bodies (use trim_from_state with a guess)",
                model.lines().len(),
                model.bodies().len()
            ),
        });
    }
    let t = &model.tether();
    let n = t.elements;
    let g = model.gravity;
    let r1 = model.aerostat().attachment;
    let network = network_of(model).map_err(|message| StageFailure {
        status: TrimStatus::ConvexStageFailed,
        message: format!("the convex stage cannot represent this topology: {message}"),
    })?;
    let top_point = network.body_points[0];
    let mut position = Vector3::new(0.0, 0.0, t.length);
    let (mut theta, mut pull) = aerostat_pull(model, wind_speed, &position, attachment_pitch_seed(model))?;
    // Start: a straight chain along the pull, stretched by it.
    let direction = Vector2::new(pull.x, pull.z).normalize();
    let stretched = t.element_length * (1.0 + pull.norm() / t.axial_stiffness);
    let mut nodes: Vec<Vector2<f64>> = (1..=n).map(|j| direction * stretched * j as f64).collect();
    let mut record = ConvexStageRecord {
        alternations: 0,
        qp_iterations: 0,
        qp_status: ConicStatus::Solved,
        last_change: f64::INFINITY,
    };
    let mut stretch = vec![0.0; n];
    let at = |end: &NetworkEnd, nodes: &[Vector2<f64>]| match end {
        NetworkEnd::Fixed(r) => Vector3::new(r[0], 0.0, r[1]),
        NetworkEnd::Point(j) => to3(&nodes[*j]),
    };
    for alternation in 1..=settings.max_alternations {
        let mut loads = vec![Vector2::new(0.0, -t.node_mass * g); network.points];
        loads[top_point] = Vector2::new(pull.x, pull.z);
        let zero = Vector3::zeros();
        for element in &network.elements {
            let bottom = at(&element.bottom, &nodes);
            let top = at(&element.top, &nodes);
            let wind = model.wind.velocity(wind_speed, (bottom.z + top.z) / 2.0);
            let drag = element_load(t, 0.0, model.rho, (&bottom, &top), (&zero, &zero), &wind).drag;
            let half = Vector2::new(drag.x, drag.z) / 2.0;
            for end in [&element.top, &element.bottom] {
                if let NetworkEnd::Point(j) = end {
                    loads[*j] += half;
                }
            }
        }
        let plane_loads: Vec<Vec<f64>> = loads.iter().map(|f| vec![f.x, f.y]).collect();
        let solution = solve_network(backend, 2, &plane_loads, &network.elements).map_err(|e| StageFailure {
            status: TrimStatus::ConvexStageFailed,
            message: e,
        })?;
        let chain_nodes: Vec<Vector2<f64>> = solution.points.iter().map(|p| Vector2::new(p[0], p[1])).collect();
        record.alternations = alternation;
        record.qp_iterations += solution.iterations;
        record.qp_status = solution.status;
        if !matches!(solution.status, ConicStatus::Solved | ConicStatus::AlmostSolved) {
            return Err(StageFailure {
                status: TrimStatus::ConvexStageFailed,
                message: format!(
                    "static tether QP ended {:?} at alternation {alternation}",
                    solution.status
                ),
            });
        }
        record.last_change = crate::numeric::max_abs(nodes.iter().zip(&chain_nodes).map(|(a, b)| (a - b).norm()));
        nodes = chain_nodes;
        stretch = solution.stretch;
        let rotation = body_to_inertial(0.0, theta, 0.0);
        position = to3(&nodes[top_point]) - rotation * r1;
        if model.wind.varies_with_height() {
            (theta, pull) = aerostat_pull(model, wind_speed, &position, theta)?;
        }
        if record.last_change < settings.alternation_tolerance {
            break;
        }
    }
    check_shape(model, wind_speed, &nodes, &stretch)?;
    let mut unknowns = Vec::with_capacity(2 * n + 1);
    for node in &nodes[..n - 1] {
        unknowns.extend([node.x, node.y]);
    }
    unknowns.extend([position.x, position.z, theta]);
    Ok(ConvexStage { unknowns, record })
}

/// An equilibrium needs every element taut and the chain above the ground.
fn check_shape(model: &Model, wind_speed: f64, nodes: &[Vector2<f64>], stretch: &[f64]) -> Result<(), StageFailure> {
    let k = model.tether().element_stiffness;
    if let Some((e, s)) = stretch
        .iter()
        .enumerate()
        .find(|(_, s)| **s * k <= 1e-9 * model.net_lift())
    {
        let weight = model.tether().linear_density * model.tether().length * model.gravity;
        return Err(StageFailure {
            status: TrimStatus::NoEquilibrium,
            message: format!(
                "at U = {} m/s element {} would be slack (tension {} N): the aerostat's net lift {} N against the tether's weight {} N cannot keep the chain taut",
                fmt_num(wind_speed),
                e + 1,
                fmt_num(s * k),
                fmt_num(model.net_lift()),
                fmt_num(weight)
            ),
        });
    }
    if let Some((j, node)) = nodes.iter().enumerate().find(|(_, r)| r.y < 0.0) {
        return Err(StageFailure {
            status: TrimStatus::NoEquilibrium,
            message: format!(
                "at U = {} m/s node {} would be {} m below the anchor: the tether would lie on the ground",
                fmt_num(wind_speed),
                j + 1,
                fmt_num(-node.y)
            ),
        });
    }
    Ok(())
}
