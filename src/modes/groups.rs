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
//!
//! **Mirror pairs** (NETWORK.md sections 10 and 11): when A is split on a mirror plane that
//! swaps two lines (tethers 2 and 3 on the plane φ = 0), a symmetric or antisymmetric mode
//! moves both with exactly equal energy, so which of the two "dominates" is round-off. The
//! pair is then one group, named [`pair_name`] (`tethers2+3`), and its harmonics are
//! `tethers2+3.inplane.h1.sym` / `.anti` by the block ([`Groups::with_mirror`]).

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
    /// Lines swapped by the mirror plane A is split on, as (lower, higher) index; empty
    /// without a split.
    pub mirror_pairs: Vec<(usize, usize)>,
}

/// The name of a mirror pair of lines: `tethers2+3` for `tether2` and `tether3` (the common
/// prefix pluralised, then both suffixes), else `<a>+<b>`. A part after the `+` starts with
/// a digit only in a pair name, which is how [`split_mixed`] tells them apart.
pub fn pair_name(a: &str, b: &str) -> String {
    let common = a.bytes().zip(b.bytes()).take_while(|(x, y)| x == y).count();
    let (stem, ra, rb) = (&a[..common], &a[common..], &b[common..]);
    let digits = |r: &str| !r.is_empty() && r.bytes().all(|c| c.is_ascii_digit());
    if !stem.is_empty() && stem.is_char_boundary(common) && digits(ra) && digits(rb) {
        format!("{stem}s{ra}+{rb}")
    } else {
        format!("{a}+{b}")
    }
}

/// The two names of a `mixed:<a>+<b>` name's parts (without the prefix): split at the
/// first `+` followed by a letter, since every part starts with a letter and a pair name's
/// `+` is followed by a digit ([`pair_name`]).
pub fn split_mixed(parts: &str) -> Vec<&str> {
    let bytes = parts.as_bytes();
    let mut out = vec![];
    let mut start = 0;
    for i in 0..bytes.len() {
        if bytes[i] == b'+' && bytes.get(i + 1).is_some_and(|c| !c.is_ascii_digit()) {
            out.push(&parts[start..i]);
            start = i + 1;
        }
    }
    out.push(&parts[start..]);
    out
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
            mirror_pairs: vec![],
        }
    }

    /// These groups for blocks split on a mirror plane with line images `line_image`
    /// (σ: line → its image): every swapped pair becomes one group.
    pub fn with_mirror(mut self, line_image: &[usize]) -> Self {
        self.mirror_pairs = line_image
            .iter()
            .enumerate()
            .filter(|&(l, &image)| l < image && image < self.lines.len())
            .map(|(l, &image)| (l, image))
            .collect();
        self
    }

    /// Line `l`'s mirror partner, when it has one.
    pub fn partner(&self, l: usize) -> Option<usize> {
        self.mirror_pairs.iter().find_map(|&(a, b)| match l {
            _ if l == a => Some(b),
            _ if l == b => Some(a),
            _ => None,
        })
    }

    /// The group name of line `l`: its own, or its mirror pair's ([`pair_name`]).
    pub fn line_group_name(&self, l: usize) -> String {
        match self.partner(l) {
            Some(p) => {
                let (a, b) = (l.min(p), l.max(p));
                pair_name(&self.lines[a].name, &self.lines[b].name)
            }
            None => self.lines[l].name.clone(),
        }
    }

    /// The line a group name stands for: a line's own name, or a pair name of any two
    /// lines (its lower line; both have the same element count and rope by the mirror).
    fn line_named(&self, group: &str) -> Option<usize> {
        if let Some(l) = self.lines.iter().position(|g| g.name == group) {
            return Some(l);
        }
        let n = self.lines.len();
        (0..n)
            .flat_map(|a| (a + 1..n).map(move |b| (a, b)))
            .find_map(|(a, b)| (pair_name(&self.lines[a].name, &self.lines[b].name) == group).then_some(a))
    }

    /// The line carrying body `b`, if one does.
    pub fn carrier(&self, b: usize) -> Option<usize> {
        self.bodies[b].carried_by.map(|c| c.0)
    }

    /// A line's harmonic by name part: `(line, transverse?, k)` for the parts the classifier
    /// gives (`tether_harmonic_<k>` / `axial_harmonic_<k>` for the single tether;
    /// `<line>.<inplane|outofplane|axial>.h<k>` otherwise, `<pair>.<…>.h<k>.sym|anti` for a
    /// mirror pair), k ≥ 1.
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
        let l = self.line_named(line)?;
        let (direction, h) = rest.split_once('.')?;
        let h = h.strip_suffix(".sym").or_else(|| h.strip_suffix(".anti")).unwrap_or(h);
        let k = h.strip_prefix('h').and_then(number)?;
        match direction {
            "inplane" | "outofplane" => Some((l, true, k)),
            "axial" => Some((l, false, k)),
            _ => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pair_names_and_mixed_names_split_back() {
        assert_eq!(pair_name("tether2", "tether3"), "tethers2+3");
        assert_eq!(pair_name("left", "right"), "left+right");
        assert_eq!(pair_name("line", "line10"), "line+line10");
        assert_eq!(
            split_mixed("tethers2+3.inplane.h1.sym+tether1.inplane.h1"),
            ["tethers2+3.inplane.h1.sym", "tether1.inplane.h1"]
        );
        assert_eq!(
            split_mixed("leash.axial+tethers2+3.axial.h1.anti"),
            ["leash.axial", "tethers2+3.axial.h1.anti"]
        );
        assert_eq!(split_mixed("pitch+tether_harmonic_1"), ["pitch", "tether_harmonic_1"]);
    }
}
