//! Passive nominal tether lengths L_j⁰ of the tri-tethered network (NETWORK.md sections 4
//! and 8): the unstretched lengths that put the payload P at the desired position p_d in
//! zero wind, at the network's free trim.
//!
//! 1. Start from weightless straight tethers: with F_rest = P's other loads at zero wind
//!    (the bodies' net lifts less the leash's free-node weights, all vertical), solve
//!    `Σ_j t_j (p_wj − p_d)/d_j + F_rest ẑ = 0` (3×3) and set `L_j = d_j/(1 + t_j/EA)`.
//!    A t_j ≤ 0 (or a singular system) means no equilibrium: the error gives the numbers.
//! 2. Broyden on the L_j: the residual is `p*(L) − p_d`, p* P's position at the free
//!    zero-wind trim ([`super::trim_from_state`]: Newton on the full static residual, from
//!    straight lines at first, then from the previous trim). The first Jacobian ∂p*/∂L is
//!    the weightless straight tethers' one (no trim): P's chord stiffness
//!    `K = Σ_j (T_j/l_j)(I − ê_j ê_jᵀ) + (EA/L_j) ê_j ê_jᵀ` against the pull a longer tether
//!    loses, `∂F/∂L_j = (EA l_j/L_j²) ê_j`, so `J = K⁻¹ [EA l_j/L_j² ê_j]` (the leash adds
//!    no static stiffness at zero wind: the aerostat stays above P). Each step then updates
//!    J by Broyden's rank-one rule (one trim a step). Sag makes the first J off by a few
//!    tenths of a per cent (set B: 0.3 %), so the steps converge superlinearly; a step that does not reduce the offset
//!    replaces J by forward differences of step [`LENGTH_STEP`] (three trims) at the new
//!    point, the earlier Newton's Jacobian. Converged when `‖p* − p_d‖ ≤ tolerance`.
//!
//! The free trim with the lengths found is check 8 of NETWORK.md section 13; the spec's
//! constrained trim (P held at p_d, each chain solved separately) would reach the same
//! lengths, and the free trim is the one the analysis uses.

use nalgebra::{Matrix3, Vector3};

use super::{trim, trim_from_state, Trim, TrimError, TrimStatus};
use crate::model::network::builder::{LEASH, TETHERS};
use crate::model::network::{Network, NetworkError, NetworkSpec};
use crate::settings::TrimSettings;

/// Forward-difference step of ∂p*/∂L_j [m]: p* responds to L about one to one, its
/// curvature is O(1/L) (L ≈ 300–500 m), so the truncation is ~h/L ≈ 1e-6 relative in the
/// Jacobian, and the trim's position noise (~1e-10 m) over h is 1e-7: either only slows
/// Newton's last step, never moves its root.
pub const LENGTH_STEP: f64 = 1e-3;

/// Steps on the lengths at most.
pub const MAX_ITERATIONS: usize = 20;

/// The lengths and the trim they give.
#[derive(Debug, Clone)]
pub struct NominalLengths {
    /// L_j⁰ [m].
    pub lengths: [f64; 3],
    /// The weightless straight-tether start [m].
    pub weightless: [f64; 3],
    /// The free zero-wind trim with `lengths`.
    pub trim: Trim,
    /// ‖p* − p_d‖ at that trim [m].
    pub offset: f64,
    /// Steps on the lengths.
    pub iterations: usize,
    /// Zero-wind trims solved, the forward differences' included.
    pub trims: usize,
}

#[derive(Debug, Clone, thiserror::Error)]
pub enum NominalLengthsError {
    #[error("no equilibrium with P at p_d: the weightless straight tethers need tensions {tensions:?} N (every one must be positive; P's other loads sum to {rest} N upward)")]
    NoEquilibrium { tensions: [f64; 3], rest: f64 },
    #[error("the winch directions to p_d are linearly dependent: no 3×3 balance")]
    Singular,
    #[error(transparent)]
    Build(#[from] NetworkError),
    #[error(transparent)]
    Trim(#[from] TrimError),
    #[error("the zero-wind trim with lengths {lengths:?} m ended {status:?}: {message}")]
    TrimFailed {
        lengths: [f64; 3],
        status: TrimStatus,
        message: String,
    },
    #[error("the passive lengths: the offset ‖p* − p_d‖ = {offset} m after {iterations} iterations (tolerance {tolerance} m)")]
    NotConverged {
        offset: f64,
        iterations: usize,
        tolerance: f64,
    },
}

/// The spec with tether lengths `lengths`.
fn with_lengths(spec: &NetworkSpec, lengths: [f64; 3]) -> NetworkSpec {
    NetworkSpec {
        tether_lengths: lengths,
        ..spec.clone()
    }
}

/// The weightless straight tethers with P at p_d (step 1).
struct Weightless {
    /// Unstretched lengths L_j [m].
    lengths: [f64; 3],
    /// ∂p/∂L of the straight tethers (step 2's first Jacobian) [m/m].
    jacobian: Matrix3<f64>,
}

/// The weightless straight-tether lengths (step 1).
pub fn weightless_lengths(spec: &NetworkSpec) -> Result<[f64; 3], NominalLengthsError> {
    Ok(weightless(spec)?.lengths)
}

/// The weightless straight tethers: their lengths, from their tensions, and their ∂p/∂L.
fn weightless(spec: &NetworkSpec) -> Result<Weightless, NominalLengthsError> {
    let network = Network::build(spec)?;
    let model = &network.model;
    let g = model.gravity;
    let leash = &model.lines()[LEASH].tether;
    let leash_nodes = (leash.elements - 1) as f64 * leash.node_mass * g;
    let rest = model.net_lift() - leash_nodes;
    let p_d = spec.desired_position();
    let chords = spec.geometry.chords(&p_d);
    // Σ t_j ĉ_j = F_rest ẑ, ĉ_j = (p_d − p_wj)/d_j.
    let c = Matrix3::from_columns(&chords.map(|c| c.direction));
    let t = c
        .lu()
        .solve(&Vector3::new(0.0, 0.0, rest))
        .ok_or(NominalLengthsError::Singular)?;
    let tensions = [t[0], t[1], t[2]];
    if !tensions.iter().all(|&t| t.is_finite() && t > 0.0) {
        return Err(NominalLengthsError::NoEquilibrium { tensions, rest });
    }
    let ea = model.lines()[TETHERS[0]].tether.axial_stiffness;
    let lengths = [0, 1, 2].map(|j| chords[j].length / (1.0 + tensions[j] / ea));
    let mut stiffness = Matrix3::zeros();
    let mut pull = Matrix3::zeros();
    for j in 0..3 {
        let (e, l, big_l) = (chords[j].direction, chords[j].length, lengths[j]);
        let eet = e * e.transpose();
        stiffness += (Matrix3::identity() - eet) * (tensions[j] / l) + eet * (ea / big_l);
        pull.set_column(j, &(e * (ea * l / (big_l * big_l))));
    }
    let jacobian = stiffness.lu().solve(&pull).ok_or(NominalLengthsError::Singular)?;
    Ok(Weightless { lengths, jacobian })
}

/// The zero-wind trim of the spec with `lengths`, from `guess` (or straight lines to p_d),
/// and P's offset from p_d.
fn trim_at(
    spec: &NetworkSpec,
    lengths: [f64; 3],
    settings: &TrimSettings,
    guess: Option<&[f64]>,
) -> Result<(Trim, Vector3<f64>), NominalLengthsError> {
    let network = Network::build(&with_lengths(spec, lengths))?;
    let p_d = spec.desired_position();
    let trim = match guess {
        Some(g) => trim_from_state(&network.model, 0.0, settings, g)?,
        None => trim(&network.model, 0.0, settings)?,
    };
    if !trim.converged() {
        return Err(NominalLengthsError::TrimFailed {
            lengths,
            status: trim.status,
            message: trim.message.clone().unwrap_or_default(),
        });
    }
    let offset = network.payload_position(&trim.state) - p_d;
    Ok((trim, offset))
}

/// The forward-difference ∂p*/∂L at `lengths` (three trims from `trim`).
fn fd_jacobian(
    spec: &NetworkSpec,
    lengths: [f64; 3],
    settings: &TrimSettings,
    trim: &Trim,
    offset: &Vector3<f64>,
) -> Result<Matrix3<f64>, NominalLengthsError> {
    let mut jacobian = Matrix3::zeros();
    for j in 0..3 {
        let mut l = lengths;
        l[j] += LENGTH_STEP;
        let (_, o) = trim_at(spec, l, settings, Some(&trim.state))?;
        jacobian.set_column(j, &((o - offset) / LENGTH_STEP));
    }
    Ok(jacobian)
}

/// L_j⁰: P at p_d at the free zero-wind trim, to `tolerance` [m].
pub fn passive_lengths(
    spec: &NetworkSpec,
    settings: &TrimSettings,
    tolerance: f64,
) -> Result<NominalLengths, NominalLengthsError> {
    let Weightless {
        lengths: weightless,
        mut jacobian,
    } = weightless(spec)?;
    let mut lengths = weightless;
    let (mut trim, mut offset) = trim_at(spec, lengths, settings, None)?;
    let mut trims = 1;
    for iterations in 0..=MAX_ITERATIONS {
        if offset.norm() <= tolerance {
            return Ok(NominalLengths {
                lengths,
                weightless,
                offset: offset.norm(),
                trim,
                iterations,
                trims,
            });
        }
        if iterations == MAX_ITERATIONS {
            break;
        }
        let step = jacobian.lu().solve(&(-offset)).ok_or(NominalLengthsError::Singular)?;
        for j in 0..3 {
            lengths[j] += step[j];
        }
        let (new_trim, new_offset) = trim_at(spec, lengths, settings, Some(&trim.state))?;
        trims += 1;
        if new_offset.norm() < offset.norm() {
            // Broyden: J += (Δp − J Δl) Δlᵀ / (Δlᵀ Δl).
            let change = new_offset - offset;
            jacobian += (change - jacobian * step) * step.transpose() / step.norm_squared();
            (trim, offset) = (new_trim, new_offset);
        } else {
            (trim, offset) = (new_trim, new_offset);
            jacobian = fd_jacobian(spec, lengths, settings, &trim, &offset)?;
            trims += 3;
        }
    }
    Err(NominalLengthsError::NotConverged {
        offset: offset.norm(),
        iterations: MAX_ITERATIONS,
        tolerance,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::network::sets::set_b;
    use crate::model::network::Pointing;

    /// The first Jacobian (weightless straight tethers) against forward differences of the
    /// real trims at the weightless lengths of set B: within 2 % (measured 0.34 %: the sag
    /// of the ~430 m tethers softens them slightly), so the Broyden steps start close to
    /// Newton's.
    #[test]
    fn the_straight_tether_jacobian_is_close_to_the_trimmed_one() {
        let set = set_b();
        let pointing = Pointing::zenith();
        let p_d = set.geometry.desired_position(&pointing);
        let chords = set.geometry.chords(&p_d).map(|c| c.length);
        let spec = NetworkSpec::of_set(&set, pointing, 0.0, chords).expect("set B has a sphere");
        let settings = TrimSettings::default();
        let w = weightless(&spec).expect("weightless");
        let (trim, offset) = trim_at(&spec, w.lengths, &settings, None).expect("trims");
        let fd = fd_jacobian(&spec, w.lengths, &settings, &trim, &offset).expect("differences");
        let error = (w.jacobian - fd).norm() / fd.norm();
        println!("straight {:.6} fd {:.6} relative {error:.3e}", w.jacobian, fd);
        assert!(error < 0.02, "relative difference {error}");
    }
}
