//! The groups a mode's kinetic energy is split into, read from the topology (MODEL.md
//! section 11; NETWORK.md section 11).
//!
//! - **Lines**: each line's free nodes 1 … n−1, by direction of the line's local frame
//!   (axial, in-plane, out-of-plane; [`super::geometry`]).
//! - **Bodies**: each body's translation and, for a rigid body, its rotation (roll, pitch,
//!   yaw about the body axes).
//!
//! A body is **carried** by a line when that line is the only one attached to it (the
//! aerostat on its tether, or on the leash): its translation is then measured at the
//! attachment point along the line's end frame, and joins the line's motion families, so
//! the straight line with the body on it is one pendulum (or axial spring). A body held by
//! several lines (a payload at a confluence point) is a group of its own, its translation
//! measured at its c.m. along the wind frame W (along, cross, vertical).
//!
//! The **single tether** (one line, one rigid body carried at the line's top, MODEL.md)
//! keeps MODEL.md's names without a prefix (`pendulum`, `tether_harmonic_2`, `pitch`);
//! every other topology prefixes each name with its group (`leash.pendulum.cross`,
//! `tether2.inplane.h1`, `payload.along`, `aerostat.pitch`; [`super::classify`]).

use nalgebra::Vector3;

use super::shape::SineBasis;
use crate::model::case::DragLumping;
use crate::model::topology::{BodyDynamics, End};
use crate::model::Model;

/// Which end of a line.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LineEnd {
    Bottom,
    Top,
}

/// One line as the classifier sees it.
pub struct LineGroup {
    pub name: String,
    pub elements: usize,
    /// Free-node mass μℓ₀ [kg].
    pub node_mass: f64,
    /// Unstretched length L [m].
    pub length: f64,
    pub drag_lumping: DragLumping,
    /// The body at each end (None at an anchor), as (bottom, top).
    pub end_bodies: [Option<usize>; 2],
    /// The body this line carries, and at which end.
    pub carries: Option<(usize, LineEnd)>,
    /// The discrete sine modes of its chain.
    pub basis: SineBasis,
}

/// One body as the classifier sees it.
pub struct BodyGroup {
    pub name: String,
    pub rigid: bool,
    /// The line carrying it, the end it is at and the attachment point (body frame [m]).
    pub carried_by: Option<(usize, LineEnd, Vector3<f64>)>,
}

/// The classifier's view of the topology.
pub struct Groups {
    pub lines: Vec<LineGroup>,
    pub bodies: Vec<BodyGroup>,
    /// One line carrying one rigid body at its top: MODEL.md's names, without prefixes.
    pub single_tether: bool,
}

impl Groups {
    pub fn of(model: &Model) -> Self {
        let body_of = |end: &End| match end {
            End::Anchor(_) => None,
            End::Body { body, point } => Some((*body, *point)),
        };
        let mut attached = vec![vec![]; model.bodies().len()];
        for (l, line) in model.lines().iter().enumerate() {
            for (end, which) in [(&line.bottom, LineEnd::Bottom), (&line.top, LineEnd::Top)] {
                if let Some((b, point)) = body_of(end) {
                    attached[b].push((l, which, point));
                }
            }
        }
        let bodies: Vec<BodyGroup> = model
            .bodies()
            .iter()
            .zip(&attached)
            .map(|(body, ends)| BodyGroup {
                name: body.name.clone(),
                rigid: matches!(body.dynamics, BodyDynamics::Rigid(_)),
                carried_by: match ends.as_slice() {
                    [only] => Some(*only),
                    _ => None,
                },
            })
            .collect();
        let lines: Vec<LineGroup> = model
            .lines()
            .iter()
            .enumerate()
            .map(|(l, line)| LineGroup {
                name: line.name.clone(),
                elements: line.elements(),
                node_mass: line.tether.node_mass,
                length: line.tether.length,
                drag_lumping: line.tether.drag_lumping,
                end_bodies: [body_of(&line.bottom).map(|b| b.0), body_of(&line.top).map(|b| b.0)],
                carries: bodies
                    .iter()
                    .enumerate()
                    .find_map(|(b, g)| g.carried_by.filter(|c| c.0 == l).map(|c| (b, c.1))),
                basis: SineBasis::new(line.elements()),
            })
            .collect();
        let single_tether = lines.len() == 1
            && bodies.len() == 1
            && bodies[0].rigid
            && lines[0].end_bodies == [None, Some(0)]
            && lines[0].carries == Some((0, LineEnd::Top));
        Self {
            lines,
            bodies,
            single_tether,
        }
    }

    /// The line carrying body `b`, if one does.
    pub fn carrier(&self, b: usize) -> Option<usize> {
        self.bodies[b].carried_by.map(|c| c.0)
    }

    /// A line's harmonic by name part: `(line, transverse?, k)` for the parts the classifier
    /// gives (`tether_harmonic_<k>` / `axial_harmonic_<k>` for the single tether;
    /// `<line>.<inplane|outofplane|axial>.h<k>` otherwise), k ≥ 1.
    pub fn harmonic(&self, part: &str) -> Option<(usize, bool, usize)> {
        let number = |rest: &str| rest.parse::<usize>().ok().filter(|&k| k >= 1);
        if self.single_tether {
            if let Some(k) = part.strip_prefix("tether_harmonic_").and_then(number) {
                return Some((0, true, k));
            }
            return part
                .strip_prefix("axial_harmonic_")
                .and_then(number)
                .map(|k| (0, false, k));
        }
        let (line, rest) = part.split_once('.')?;
        let l = self.lines.iter().position(|g| g.name == line)?;
        let (direction, h) = rest.split_once('.')?;
        let k = h.strip_prefix('h').and_then(number)?;
        match direction {
            "inplane" | "outofplane" => Some((l, true, k)),
            "axial" => Some((l, false, k)),
            _ => None,
        }
    }
}
