//! Mode names from the eigenvectors, never from the frequency order (MODEL.md section 11).
//!
//! The energy shares are summed into motion families: in-plane swing (tether and
//! attachment normal to the tether in the x-z plane), lateral swing (y), axial (along the
//! tether), roll, pitch, yaw. The family holding at least the dominance share names the
//! mode; a swing is a `pendulum` when the straight line (aerostat included) carries most
//! of its shape energy, else `tether_harmonic_<k>` with k from the sine projection; an
//! axial motion is `axial_spring` or `axial_harmonic_<k>` the same way. Without a
//! dominant family the mode is `mixed:<a>+<b>`, the names of the two largest families.
//!
//! Confidence: the family's share × the shape's clarity (line fraction, or the dominant
//! sine's share of the sine power); for a mixed mode, the two families' combined share;
//! either divided by 1 + the shares' `split_excess` (energy.rs: how far the aerostat's
//! cross terms push shares outside [0, 1]), so such a split is never named with confidence 1.

use nalgebra::Complex;

use super::energy::{EnergyShares, ModalDisplacement};
use super::shape::{analyze_shape, SineBasis};
pub use crate::model::mode_names::{FAMILY_NAMES, HARMONIC_PREFIXES, OVERDAMPED_FAST, OVERDAMPED_SLOW};

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Family {
    InPlaneSwing,
    LateralSwing,
    Axial,
    Roll,
    Pitch,
    Yaw,
}

/// A mode's name and how sure the classifier is of it.
#[derive(Debug, Clone, PartialEq)]
pub struct Classification {
    pub name: String,
    pub confidence: f64,
    /// Harmonic number for `tether_harmonic_<k>` / `axial_harmonic_<k>`.
    pub harmonic: Option<usize>,
    /// The name the second-largest family would give (for resolving duplicate names).
    pub runner_up: String,
    /// Heading participation `|ψ_rot| L / |δy₁|`: the aerostat's yaw per radian of the
    /// tether's lateral swing angle (large in the weathervane mode).
    pub heading_participation: f64,
    /// Complex eigenvalue (an oscillation), not a real (aperiodic) one.
    pub oscillatory: bool,
    /// |λ| [1/s]: orders the two real roots of an overdamped swing.
    pub rate: f64,
    /// The aerostat's yaw share of the kinetic energy: a mode named `yaw` must have some.
    pub yaw_share: f64,
}

/// `|yaw| · L / |lateral displacement of the attachment point|` (∞ without lateral motion).
pub fn heading_participation(d: &ModalDisplacement, tether_length: f64) -> f64 {
    let lateral = d.nodes.last().map(|n| n[2].norm()).unwrap_or(0.0);
    let yaw = d.rotation[2].norm() * tether_length;
    if lateral > 0.0 {
        yaw / lateral
    } else if yaw > 0.0 {
        f64::INFINITY
    } else {
        0.0
    }
}

fn families(s: &EnergyShares) -> [(Family, f64); 6] {
    [
        (Family::InPlaneSwing, s.tether_normal + s.aerostat_normal),
        (Family::LateralSwing, s.tether_lateral + s.aerostat_lateral),
        (Family::Axial, s.tether_axial + s.aerostat_axial),
        (Family::Roll, s.roll),
        (Family::Pitch, s.pitch),
        (Family::Yaw, s.yaw),
    ]
}

/// Name a family's motion: (name, shape clarity, harmonic number).
fn family_name(
    family: Family,
    shares: &EnergyShares,
    total: f64,
    d: &ModalDisplacement,
    node_mass: f64,
    basis: &SineBasis,
) -> (String, f64, Option<usize>) {
    let (component, aerostat_share, line_name, harmonic_prefix) = match family {
        Family::Roll => return (FAMILY_NAMES[2].into(), 1.0, None),
        Family::Pitch => return (FAMILY_NAMES[1].into(), 1.0, None),
        Family::Yaw => return (FAMILY_NAMES[3].into(), 1.0, None),
        Family::InPlaneSwing => (1, shares.aerostat_normal, FAMILY_NAMES[0], HARMONIC_PREFIXES[0]),
        Family::LateralSwing => (2, shares.aerostat_lateral, FAMILY_NAMES[0], HARMONIC_PREFIXES[0]),
        Family::Axial => (0, shares.aerostat_axial, FAMILY_NAMES[4], HARMONIC_PREFIXES[1]),
    };
    let u: Vec<Complex<f64>> = d.nodes.iter().map(|node| node[component]).collect();
    let shape = analyze_shape(&u, node_mass, aerostat_share * total, basis);
    let line = shape.line_fraction();
    match shape.dominant_harmonic() {
        Some((k, clarity)) if line < 0.5 => (format!("{harmonic_prefix}_{k}"), (1.0 - line) * clarity, Some(k)),
        _ => (line_name.to_string(), line, None),
    }
}

/// Inputs of the classifier for one mode.
pub struct ModeEvidence<'a> {
    pub eigenvalue: Complex<f64>,
    pub shares: &'a EnergyShares,
    /// The total the shares are fractions of.
    pub total: f64,
    pub displacement: &'a ModalDisplacement,
    pub node_mass: f64,
    /// [`SineBasis::new`] for the tether's element count.
    pub sine_basis: &'a SineBasis,
    pub tether_length: f64,
}

pub fn classify(e: &ModeEvidence, dominance: f64) -> Classification {
    let mut ranked = families(e.shares);
    ranked.sort_by(|a, b| b.1.total_cmp(&a.1));
    let (first, first_share) = ranked[0];
    let (second, second_share) = ranked[1];
    let name_of = |f| family_name(f, e.shares, e.total, e.displacement, e.node_mass, e.sine_basis);
    let (name, clarity, harmonic) = name_of(first);
    let (runner_up, _, _) = name_of(second);
    let heading = heading_participation(e.displacement, e.tether_length);
    if first_share >= dominance {
        return Classification {
            name,
            confidence: (first_share * clarity).clamp(0.0, 1.0) / (1.0 + e.shares.split_excess),
            harmonic,
            runner_up,
            heading_participation: heading,
            oscillatory: e.eigenvalue.im != 0.0,
            rate: e.eigenvalue.norm(),
            yaw_share: e.shares.yaw,
        };
    }
    Classification {
        name: format!("mixed:{name}+{runner_up}"),
        confidence: (first_share + second_share).clamp(0.0, 1.0) / (1.0 + e.shares.split_excess),
        harmonic: None,
        runner_up,
        heading_participation: heading,
        oscillatory: e.eigenvalue.im != 0.0,
        rate: e.eigenvalue.norm(),
        yaw_share: e.shares.yaw,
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
/// Lateral `pendulum` claimants are the roots of one sway–heading pair. The keeper is an
/// oscillatory one (the pendulum swings) with the smallest heading participation (in the
/// pendulum the heading moves least per metre of sway). Another claimant is the
/// directional (weathervane) root and is named `yaw` when it is aperiodic (a real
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
/// [`OVERDAMPED_FAST`] (ties: the earlier claimant in the order below is slow). The
/// suffix depends only on the eigenvalues, so the same root has the same name at any n.
///
/// Every other name: the most confident claimant keeps it. A claimant that does not keep a
/// name becomes `mixed:<name>+<runner-up>`.
pub fn resolve_duplicates(classes: &mut [Classification], lateral: bool) {
    let is_swing = |c: &Classification| lateral && c.name == "pendulum";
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
        let overdamped = c.name == "pendulum" && !k.oscillates && !c.oscillatory && !k.paired;
        if is_swing(c) && directional && yaw_supported {
            let c = &mut classes[i];
            c.name = "yaw".into();
            c.harmonic = None;
        } else if overdamped {
            k.paired = true;
            let keeper_slow = classes[k.index].rate.total_cmp(&c.rate).is_le();
            let (slow, fast) = if keeper_slow { (k.index, i) } else { (i, k.index) };
            classes[slow].name = OVERDAMPED_SLOW.into();
            classes[fast].name = OVERDAMPED_FAST.into();
        } else if !c.name.starts_with("mixed:") {
            let c = &mut classes[i];
            c.name = format!("mixed:{}+{}", c.name, c.runner_up);
            c.harmonic = None;
        }
    }
}
