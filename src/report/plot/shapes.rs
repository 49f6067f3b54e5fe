//! What the shape figures draw, taken from a sweep's analyses (the report record has no
//! node positions or eigenvectors): the tether's trim shape at every analysed speed, and
//! the modal displacement of the named modes at a few speeds.
//!
//! Trim shape (inertial frame, z up, wind toward −x, anchor at the origin) [m]: the anchor,
//! the free nodes 1 … n−1 of the trim state, and the attachment point; the aerostat's c.m.
//!
//! Mode shape, from the block eigenvector put into the full state
//! ([`crate::modes::energy::modal_displacement`]): the amplitude |δr_i| of each node's
//! displacement, i = 0 (the anchor, 0) … n (the attachment point, translation plus
//! rotation × r₁), and the aerostat's c.m. translation amplitudes |δx|, |δy|, |δz| and
//! rotation amplitudes |δφ|, |δθ|, |δψ| times the attachment lever ℓ = |r₁| (the
//! displacement the rotation gives the attachment point). Everything is divided by the
//! largest of these, so the largest is 1; an eigenvector's scale is arbitrary.

use nalgebra::{Complex, DVector};

use crate::linearize::BlockKind;
use crate::model::state::{EULER, POSITION};
use crate::model::{Model, StateLayout};
use crate::modes::energy::modal_displacement;
use crate::modes::geometry::TrimGeometry;
use crate::modes::groups::Groups;
use crate::sweep::Sweep;

/// The named modes a mode-shape figure shows, in this order (each in the blocks it has).
pub const SHAPE_MODES: [&str; 8] = [
    "pendulum",
    "pitch",
    "roll",
    "yaw",
    "axial_spring",
    "tether_harmonic_1",
    "tether_harmonic_2",
    "tether_harmonic_3",
];

/// The tether at one trim.
#[derive(Debug, Clone, PartialEq)]
pub struct TetherShape {
    pub wind_speed: f64,
    /// (x, z) of the anchor, nodes 1 … n−1 and the attachment point [m].
    pub nodes: Vec<(f64, f64)>,
    /// (x, z) of the aerostat's c.m. [m].
    pub aerostat: (f64, f64),
}

/// One named mode at one speed, normalized (largest entry 1).
#[derive(Debug, Clone, PartialEq)]
pub struct ModeShape {
    pub block: BlockKind,
    /// The tracked mode's name and stable key, and whether the chain resolves it there.
    pub name: String,
    pub key: String,
    pub resolved: bool,
    pub wind_speed: f64,
    /// Displacement amplitude at nodes 0 … n, against s/L = i/n.
    pub envelope: Vec<(f64, f64)>,
    /// |δx|, |δy|, |δz| of the c.m. and ℓ|δφ|, ℓ|δθ|, ℓ|δψ|.
    pub aerostat: [f64; 6],
}

/// A network (more than one line) at one trim, inertial [m]: every line's points from its
/// bottom end (winch, or P for the leash) to its top end, each node the previous plus the
/// element's tangent × length; P's and the aerostat's c.m.
#[derive(Debug, Clone, PartialEq)]
pub struct NetworkShape {
    pub wind_speed: f64,
    /// (line name, its points bottom → top).
    pub lines: Vec<(String, Vec<[f64; 3]>)>,
    /// Every body's (name, c.m.).
    pub bodies: Vec<(String, [f64; 3])>,
}

impl NetworkShape {
    fn of(model: &Model, a: &crate::analysis::Analysis) -> Self {
        use crate::model::topology::End;
        let l = crate::model::loads::loads(
            model,
            &crate::model::ElementDamping::none(model.total_elements()),
            a.wind_speed,
            &a.trim.state,
        );
        let lines = model
            .lines()
            .iter()
            .zip(&l.lines)
            .map(|(line, loads)| {
                let mut p = match &line.bottom {
                    End::Anchor(p) => *p,
                    End::Body { body, point } => l.bodies[*body].pose.point(point).0,
                };
                let mut points = vec![<[f64; 3]>::from(p)];
                for e in &loads.elements {
                    p += e.tangent * e.length;
                    points.push(p.into());
                }
                (line.name.clone(), points)
            })
            .collect();
        Self {
            wind_speed: a.wind_speed,
            lines,
            bodies: a.summary.bodies.iter().map(|b| (b.name.clone(), b.position)).collect(),
        }
    }
}

#[derive(Debug, Clone, Default, PartialEq)]
pub struct SweepShapes {
    pub tethers: Vec<TetherShape>,
    /// A network's shape at the lowest, middle and highest analysed speed (empty for the
    /// single tether).
    pub network: Vec<NetworkShape>,
    /// The speeds the mode shapes are drawn at (lowest, middle and highest analysed).
    pub mode_speeds: Vec<f64>,
    pub modes: Vec<ModeShape>,
}

/// The lowest, middle and highest of `speeds` (fewer when there are fewer).
pub fn chosen_speeds(speeds: &[f64]) -> Vec<f64> {
    let Some(&last) = speeds.last() else {
        return vec![];
    };
    let mut out = vec![speeds[0], speeds[speeds.len() / 2], last];
    out.dedup();
    out
}

impl SweepShapes {
    pub fn of(model: &Model, sweep: &Sweep) -> Self {
        let layout = model.layout();
        let tethers: Vec<TetherShape> = sweep
            .points
            .iter()
            .filter_map(|p| p.analysis())
            .map(|a| {
                let mut nodes = vec![(0.0, 0.0)];
                nodes.extend((1..layout.elements()).map(|i| {
                    let k = layout.node(i);
                    (a.trim.state[k], a.trim.state[k + 2])
                }));
                let top = a.summary.attachment_position;
                nodes.push((top[0], top[2]));
                let c = a.summary.aerostat_position;
                TetherShape {
                    wind_speed: a.wind_speed,
                    nodes,
                    aerostat: (c[0], c[2]),
                }
            })
            .collect();
        let analysed: Vec<f64> = tethers.iter().map(|t| t.wind_speed).collect();
        let mode_speeds = chosen_speeds(&analysed);
        let network = if model.lines().len() > 1 {
            sweep
                .points
                .iter()
                .filter_map(|p| p.analysis())
                .filter(|a| mode_speeds.contains(&a.wind_speed))
                .map(|a| NetworkShape::of(model, a))
                .collect()
        } else {
            vec![]
        };
        let mut modes = vec![];
        for block in sweep.blocks() {
            for name in SHAPE_MODES {
                for &u in &mode_speeds {
                    // The track of that name with a point at this speed: the main one
                    // (key `<block>.<name>`) first, then the longest (a name can label
                    // several pieces of split branches).
                    let main_key = format!("{}.{name}", block.as_str());
                    let mut candidates: Vec<&crate::sweep::TrackedMode> = sweep
                        .tracks
                        .iter()
                        .filter(|t| t.block == block && t.name == name)
                        .collect();
                    candidates.sort_by(|a, b| {
                        (b.key == main_key)
                            .cmp(&(a.key == main_key))
                            .then(b.points.len().cmp(&a.points.len()))
                            .then(a.key.cmp(&b.key))
                    });
                    let Some((track, tp)) = candidates
                        .into_iter()
                        .find_map(|t| t.points.iter().find(|p| p.wind_speed == u).map(|p| (t, p)))
                    else {
                        continue;
                    };
                    let Some(a) = sweep.points[tp.point].analysis() else {
                        continue;
                    };
                    let b = a.block(block);
                    let mode = &b.modes[tp.mode];
                    let full = b.basis.to_full(&mode.vector, layout.len());
                    if let Some(shape) = mode_shape(model, layout, a, &full) {
                        modes.push(ModeShape {
                            block,
                            name: name.to_string(),
                            key: track.key.clone(),
                            resolved: mode.resolved,
                            wind_speed: u,
                            envelope: shape.0,
                            aerostat: shape.1,
                        });
                    }
                }
            }
        }
        Self {
            tethers,
            network,
            mode_speeds,
            modes,
        }
    }
}

type Shape = (Vec<(f64, f64)>, [f64; 6]);

/// The normalized envelope and aerostat amplitudes; `None` for a zero or non-finite vector.
fn mode_shape(
    model: &Model,
    layout: &StateLayout,
    a: &crate::analysis::Analysis,
    full: &DVector<Complex<f64>>,
) -> Option<Shape> {
    let geometry = TrimGeometry::of(model, &a.trim);
    let d = modal_displacement(model, &Groups::of(model), &geometry, full);
    let n = layout.elements();
    let mut envelope = vec![(0.0, 0.0)];
    envelope.extend(d.lines[0][1..].iter().enumerate().map(|(k, c)| {
        (
            (k + 1) as f64 / n as f64,
            c.iter().map(|v| v.norm_sqr()).sum::<f64>().sqrt(),
        )
    }));
    let s = layout.aerostat();
    let lever = model.aerostat().attachment.norm();
    let mut aerostat = [0.0; 6];
    for k in 0..3 {
        aerostat[k] = full[s + POSITION + k].norm();
        aerostat[3 + k] = lever * full[s + EULER + k].norm();
    }
    let scale = envelope
        .iter()
        .map(|p| p.1)
        .chain(aerostat.iter().copied())
        .fold(0.0_f64, f64::max);
    if !(scale.is_finite() && scale > 0.0) {
        return None;
    }
    envelope.iter_mut().for_each(|p| p.1 /= scale);
    aerostat.iter_mut().for_each(|v| *v /= scale);
    Some((envelope, aerostat))
}

#[cfg(test)]
mod tests {
    use super::chosen_speeds;

    #[test]
    fn lowest_middle_and_highest() {
        assert_eq!(chosen_speeds(&[0.0, 1.0, 2.0, 3.0, 4.0]), vec![0.0, 2.0, 4.0]);
        assert_eq!(chosen_speeds(&[3.0, 5.0]), vec![3.0, 5.0]);
        assert_eq!(chosen_speeds(&[7.0]), vec![7.0]);
        assert!(chosen_speeds(&[]).is_empty());
    }
}
