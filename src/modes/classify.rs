//! Mode names from the eigenvectors, never from the frequency order (MODEL.md section 11;
//! NETWORK.md section 11), with the groups read from the topology ([`super::groups`]).
//!
//! The energy shares are summed into motion families: per line, its in-plane swing
//! (normal to the line in its vertical plane), out-of-plane swing and axial motion, each
//! with the translation of the body the line carries; per body no line carries, its
//! translation along the wind frame; per rigid body, roll, pitch, yaw. The family holding
//! at least the dominance share names the mode:
//! - a line's swing is a pendulum when the straight line (carried body included) carries
//!   most of its shape energy, else harmonic k from the sine projection; an axial motion
//!   is the axial spring or an axial harmonic the same way; a straight line without a body
//!   of its own follows its moving end and takes that body's name;
//! - single tether (MODEL.md): `pendulum`, `tether_harmonic_<k>`, `axial_spring`,
//!   `axial_harmonic_<k>`, `roll`, `pitch`, `yaw`;
//! - any other topology: `<line>.pendulum.along|cross`, `<line>.axial`,
//!   `<line>.inplane|outofplane|axial.h<k>`, `<body>.along|cross|vertical`,
//!   `<body>.roll|pitch|yaw`.
//!
//! Without a dominant family the mode is `mixed:<a>+<b>`, the names of the two largest
//! families.
//!
//! A mirror pair of lines (tethers 2 and 3 when A is split on the plane φ = 0; groups.rs)
//! is one family per direction, its share the sum of both lines' (they are exactly equal
//! in a symmetric or antisymmetric mode), its shape that of the lower line, and its
//! harmonics `tethers2+3.<inplane|outofplane|axial>.h<k>.sym` in the symmetric block,
//! `.anti` in the antisymmetric one (NETWORK.md section 11).
//!
//! Confidence: the family's share × the shape's clarity (line fraction, or the dominant
//! sine's share of the sine power); for a mixed mode, the two families' combined share;
//! either divided by 1 + the shares' `split_excess` (energy.rs: how far a rigid body's
//! cross terms push shares outside [0, 1]), so such a split is never named with confidence 1.

use nalgebra::Complex;

use super::energy::{EnergyShares, ModalDisplacement, ModalEnergy, ROTATIONS, WIND_DIRECTIONS};
use super::groups::Groups;
use super::shape::analyze_shape;
pub use crate::model::mode_names::{
    FAMILY_NAMES, HARMONIC_PREFIXES, OVERDAMPED_FAST, OVERDAMPED_SLOW, OVERDAMPED_SUFFIXES,
};
use crate::model::state::BlockKind;

/// A motion family: energy of one group (or of a line with the body it carries) in one
/// direction.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Family {
    /// Line `line`'s motion along frame direction `component` (0 axial, 1 in-plane,
    /// 2 out-of-plane), with the translation of the body it carries.
    Line { line: usize, component: usize },
    /// Translation of a body held by several lines, along wind-frame axis `axis`.
    Translation { body: usize, axis: usize },
    /// Rotation of a rigid body about body axis `axis` (0 roll, 1 pitch, 2 yaw).
    Rotation { body: usize, axis: usize },
}

/// A mode's name and how sure the classifier is of it.
#[derive(Debug, Clone, PartialEq)]
pub struct Classification {
    pub name: String,
    pub confidence: f64,
    /// Harmonic number for `tether_harmonic_<k>` / `axial_harmonic_<k>` (`….h<k>`).
    pub harmonic: Option<usize>,
    /// The name the second-largest family would give (for resolving duplicate names).
    pub runner_up: String,
    /// Heading participation `|ψ_rot| L / |δy₁|`: the carried aerostat's yaw per radian
    /// of its line's lateral swing angle (large in the weathervane mode).
    pub heading_participation: f64,
    /// Complex eigenvalue (an oscillation), not a real (aperiodic) one.
    pub oscillatory: bool,
    /// |λ| [1/s]: orders the two real roots of an overdamped swing.
    pub rate: f64,
    /// The carried aerostat's yaw share of the kinetic energy: a mode named `yaw` must have
    /// some.
    pub yaw_share: f64,
    /// The name is a line's pendulum (a straight-line swing with the body it carries).
    pub pendulum: bool,
    /// That swing is out of the line's plane (lateral).
    pub out_of_plane: bool,
    /// The name a weathervane root of this swing takes: the carried rigid body's yaw.
    pub weathervane: Option<String>,
}

/// `|yaw| · L / |lateral displacement of the attachment point|` (∞ without lateral motion)
/// of the rigid body line `line` carries; 0 without one.
pub fn heading_participation(groups: &Groups, d: &ModalDisplacement, line: usize) -> f64 {
    let Some((b, _)) = groups.lines[line].carries else {
        return 0.0;
    };
    let Some(rotation) = d.bodies[b].rotation else {
        return 0.0;
    };
    let lateral = d.bodies[b].translation[2].norm();
    let yaw = rotation[2].norm() * groups.lines[line].length;
    if lateral > 0.0 {
        yaw / lateral
    } else if yaw > 0.0 {
        f64::INFINITY
    } else {
        0.0
    }
}

/// Every family of the topology with its share, in a fixed order: per line (in-plane,
/// out-of-plane, axial; a mirror pair once, at its lower line, with both lines' shares),
/// then per body (translation of a body no line carries, then a rigid body's roll, pitch,
/// yaw). For the single tether: MODEL.md's six.
fn families(groups: &Groups, e: &ModalEnergy) -> Vec<(Family, f64)> {
    let mut out = vec![];
    for (l, line) in groups.lines.iter().enumerate() {
        let partner = groups.partner(l);
        if partner.is_some_and(|p| p < l) {
            continue;
        }
        for component in [1, 2, 0] {
            let carried = line.carries.map_or(0.0, |(b, _)| e.body_share(b, component));
            let mirrored = partner.map_or(0.0, |p| e.line_share(p, component));
            out.push((
                Family::Line { line: l, component },
                e.line_share(l, component) + mirrored + carried,
            ));
        }
    }
    for (b, body) in groups.bodies.iter().enumerate() {
        if body.carried_by.is_none() {
            for axis in 0..3 {
                out.push((Family::Translation { body: b, axis }, e.body_share(b, axis)));
            }
        }
        if body.rigid {
            for axis in 0..3 {
                out.push((Family::Rotation { body: b, axis }, e.body_share(b, 3 + axis)));
            }
        }
    }
    out
}

/// A name of group `group`: bare for the single tether, else `<group>.<name>`.
fn named(groups: &Groups, group: &str, name: &str) -> String {
    if groups.single_tether {
        name.to_string()
    } else {
        format!("{group}.{name}")
    }
}

/// What a family's motion is called.
struct FamilyName {
    name: String,
    /// Shape clarity in [0, 1].
    clarity: f64,
    harmonic: Option<usize>,
    pendulum: bool,
}

/// The body at a moving end of line `l` that moves most, and its largest wind-frame axis:
/// the motion a straight line without a body of its own follows.
fn followed_end(groups: &Groups, d: &ModalDisplacement, l: usize) -> Option<(usize, usize)> {
    let magnitude = |b: usize| d.bodies[b].translation.iter().map(|c| c.norm_sqr()).sum::<f64>();
    let b = groups.lines[l]
        .end_bodies
        .iter()
        .flatten()
        .copied()
        .max_by(|&a, &b| magnitude(a).total_cmp(&magnitude(b)).then(b.cmp(&a)))?;
    let t = &d.bodies[b].translation;
    let axis = (0..3).max_by(|&i, &j| t[i].norm().total_cmp(&t[j].norm()).then(j.cmp(&i)))?;
    Some((b, axis))
}

fn family_name(groups: &Groups, family: Family, e: &ModeEvidence) -> FamilyName {
    let plain = |name: String| FamilyName {
        name,
        clarity: 1.0,
        harmonic: None,
        pendulum: false,
    };
    let (line, component) = match family {
        Family::Rotation { body, axis } => {
            let name = if groups.single_tether {
                FAMILY_NAMES[[2, 1, 3][axis]]
            } else {
                ROTATIONS[axis]
            };
            return plain(named(groups, &groups.bodies[body].name, name));
        }
        Family::Translation { body, axis } => {
            return plain(named(groups, &groups.bodies[body].name, WIND_DIRECTIONS[axis]));
        }
        Family::Line { line, component } => (line, component),
    };
    let g = &groups.lines[line];
    let carried_energy = g
        .carries
        .map_or(0.0, |(b, _)| e.energy.body_share(b, component) * e.energy.total);
    let u: Vec<Complex<f64>> = e.displacement.lines[line].iter().map(|node| node[component]).collect();
    let shape = analyze_shape(&u, g.node_mass, carried_energy, &g.basis);
    let fraction = shape.line_fraction();
    if let Some((k, clarity)) = shape.dominant_harmonic().filter(|_| fraction < 0.5) {
        let direction = super::energy::LINE_DIRECTIONS[component];
        let name = if groups.single_tether {
            format!("{}_{k}", HARMONIC_PREFIXES[usize::from(component == 0)])
        } else if groups.partner(line).is_some() {
            let parity = match e.block {
                BlockKind::Antisymmetric | BlockKind::Lateral => "anti",
                _ => "sym",
            };
            format!("{}.{direction}.h{k}.{parity}", groups.line_group_name(line))
        } else {
            format!("{}.{direction}.h{k}", g.name)
        };
        return FamilyName {
            name,
            clarity: (1.0 - fraction) * clarity,
            harmonic: Some(k),
            pendulum: false,
        };
    }
    let (name, pendulum) = match (g.carries, component) {
        _ if groups.single_tether => (
            FAMILY_NAMES[if component == 0 { 4 } else { 0 }].to_string(),
            component != 0,
        ),
        (Some(_), 0) => (format!("{}.axial", g.name), false),
        (Some(_), c) => (format!("{}.pendulum.{}", g.name, ["", "along", "cross"][c]), true),
        // A straight line without a body of its own follows its moving end.
        (None, c) => match followed_end(groups, e.displacement, line) {
            Some((b, axis)) => (format!("{}.{}", groups.bodies[b].name, WIND_DIRECTIONS[axis]), false),
            None => (
                format!(
                    "{}.{}.line",
                    groups.line_group_name(line),
                    super::energy::LINE_DIRECTIONS[c]
                ),
                false,
            ),
        },
    };
    FamilyName {
        name,
        clarity: fraction,
        harmonic: None,
        pendulum,
    }
}

/// Inputs of the classifier for one mode.
pub struct ModeEvidence<'a> {
    pub eigenvalue: Complex<f64>,
    pub shares: &'a EnergyShares,
    pub energy: &'a ModalEnergy,
    pub displacement: &'a ModalDisplacement,
    pub groups: &'a Groups,
    /// The block the mode is in (names a mirror pair's harmonic `.sym` or `.anti`).
    pub block: BlockKind,
}

pub fn classify(e: &ModeEvidence, dominance: f64) -> Classification {
    let groups = e.groups;
    let mut ranked = families(groups, e.energy);
    ranked.sort_by(|a, b| b.1.total_cmp(&a.1));
    let (first, first_share) = ranked[0];
    let (second, second_share) = ranked.get(1).copied().unwrap_or((first, 0.0));
    let named_first = family_name(groups, first, e);
    let runner_up = family_name(groups, second, e).name;
    // The swing's line, for the weathervane test: the first family's, else the first line.
    let swing_line = match first {
        Family::Line { line, .. } => line,
        _ => 0,
    };
    let carried = groups.lines.get(swing_line).and_then(|g| g.carries);
    let heading = if groups.lines.is_empty() {
        0.0
    } else {
        heading_participation(groups, e.displacement, swing_line)
    };
    let yaw_share = carried
        .filter(|&(b, _)| groups.bodies[b].rigid)
        .map_or(0.0, |(b, _)| e.energy.body_share(b, 5));
    let weathervane = carried
        .filter(|&(b, _)| groups.bodies[b].rigid)
        .map(|(b, _)| named(groups, &groups.bodies[b].name, FAMILY_NAMES[3]));
    let out_of_plane = matches!(first, Family::Line { component: 2, .. });
    let base = Classification {
        name: named_first.name.clone(),
        confidence: (first_share * named_first.clarity).clamp(0.0, 1.0) / (1.0 + e.shares.split_excess),
        harmonic: named_first.harmonic,
        runner_up: runner_up.clone(),
        heading_participation: heading,
        oscillatory: e.eigenvalue.im != 0.0,
        rate: e.eigenvalue.norm(),
        yaw_share,
        pendulum: named_first.pendulum,
        out_of_plane,
        weathervane,
    };
    if first_share >= dominance {
        return base;
    }
    Classification {
        name: format!("mixed:{}+{runner_up}", named_first.name),
        confidence: (first_share + second_share).clamp(0.0, 1.0) / (1.0 + e.shares.split_excess),
        harmonic: None,
        pendulum: false,
        ..base
    }
}

/// A swing mode whose heading participation is at least this multiple of the pendulum's
/// is the weathervane (yaw) branch of the same sway–heading pair.
pub const WEATHERVANE_HEADING_RATIO: f64 = 2.0;

/// A swing claimant renamed `yaw` must hold at least this share of its kinetic energy in
/// the aerostat's yaw. Yawing about the c.m. moves little mass, so the weathervane root's
/// share is small (baseline: 0.5 % at 5–10 m/s, 43 % at 1 m/s) but never zero; with the
/// rotation frozen it is exactly 0 and no root is a yaw.
pub const MIN_YAW_SHARE: f64 = 1e-3;

/// Make names unique within a block.
///
/// Lateral `pendulum` claimants (a lateral block's, or the out-of-plane pendulums of a
/// block without mirror split) are the roots of one sway–heading pair. The keeper is an
/// oscillatory one (the pendulum swings) with the smallest heading participation (in the
/// pendulum the heading moves least per metre of sway). Another claimant is the
/// directional (weathervane) root and is named `yaw` (the carried body's) when it is aperiodic (a real
/// eigenvalue) while the keeper oscillates, or when its heading participation is at least
/// [`WEATHERVANE_HEADING_RATIO`] times the keeper's — and, either way, only when its
/// eigenvector supports it: heading participation above 0 and a yaw energy share of at
/// least [`MIN_YAW_SHARE`]. Its energy is mostly sway, because yawing about the c.m. moves
/// little mass, but its heading swings far more.
///
/// Overdamped swing: when the keeper and another `pendulum` claimant (of either block) are
/// both real and the claimant is no supported yaw, they are the two real roots of one
/// swing whose damping exceeds critical (e.g. the lateral pendulum with the rotation
/// frozen, U = 5 m/s). Both keep the swing's name with a suffix: the smaller |λ| is
/// [`OVERDAMPED_SLOW`] (`pendulum.slow`, the root that lingers), the larger
/// [`OVERDAMPED_FAST`]; another topology's `<line>.pendulum.<dir>` becomes
/// `<line>.pendulum.<dir>.slow` / `.fast` (ties: the earlier claimant in the order below is slow). The
/// suffix depends only on the eigenvalues, so the same root has the same name at any n.
///
/// Every other name: the most confident claimant keeps it. A claimant that does not keep a
/// name becomes `mixed:<name>+<runner-up>`.
pub fn resolve_duplicates(classes: &mut [Classification], block: BlockKind) {
    // The sway–heading pair: a lateral block's pendulums, or a whole block's out-of-plane ones.
    let is_swing = |c: &Classification| {
        c.pendulum
            && match block {
                BlockKind::Lateral => true,
                BlockKind::Longitudinal => false,
                BlockKind::Full | BlockKind::Symmetric | BlockKind::Antisymmetric => c.out_of_plane,
            }
    };
    // Claimants of different names never interact, so the order is by name first; within
    // a name, swing claimants by (oscillatory first, smallest heading participation), the
    // others by decreasing confidence; the index breaks ties. Each key is a total order
    // (`total_cmp`), so the whole order is one.
    let mut order: Vec<usize> = (0..classes.len()).collect();
    order.sort_by(|&a, &b| {
        let (ca, cb) = (&classes[a], &classes[b]);
        let within = if is_swing(ca) {
            cb.oscillatory
                .cmp(&ca.oscillatory)
                .then(ca.heading_participation.total_cmp(&cb.heading_participation))
        } else {
            cb.confidence.total_cmp(&ca.confidence)
        };
        ca.name.cmp(&cb.name).then(within).then(a.cmp(&b))
    });
    struct Keeper {
        name: String,
        index: usize,
        heading: f64,
        oscillates: bool,
        paired: bool,
    }
    let mut kept: Vec<Keeper> = vec![];
    for i in order {
        let Some(k) = kept.iter_mut().find(|k| k.name == classes[i].name) else {
            let c = &classes[i];
            kept.push(Keeper {
                name: c.name.clone(),
                index: i,
                heading: c.heading_participation,
                oscillates: c.oscillatory,
                paired: false,
            });
            continue;
        };
        let c = &classes[i];
        let directional =
            (k.oscillates && !c.oscillatory) || c.heading_participation >= WEATHERVANE_HEADING_RATIO * k.heading;
        let yaw_supported = c.heading_participation > 0.0 && c.yaw_share >= MIN_YAW_SHARE;
        let overdamped = c.pendulum && !k.oscillates && !c.oscillatory && !k.paired;
        if let Some(yaw) = c
            .weathervane
            .clone()
            .filter(|_| is_swing(c) && directional && yaw_supported)
        {
            let c = &mut classes[i];
            c.name = yaw;
            c.harmonic = None;
            c.pendulum = false;
        } else if overdamped {
            k.paired = true;
            let keeper_slow = classes[k.index].rate.total_cmp(&c.rate).is_le();
            let (slow, fast) = if keeper_slow { (k.index, i) } else { (i, k.index) };
            let swing = k.name.clone();
            classes[slow].name = format!("{swing}.{}", OVERDAMPED_SUFFIXES[0]);
            classes[fast].name = format!("{swing}.{}", OVERDAMPED_SUFFIXES[1]);
        } else if !c.name.starts_with("mixed:") {
            let c = &mut classes[i];
            c.name = format!("mixed:{}+{}", c.name, c.runner_up);
            c.harmonic = None;
            c.pendulum = false;
        }
    }
}
