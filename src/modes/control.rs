//! Controller participation of a mode (RESPONSE.md section 8, NETWORK.md section 11): a
//! winch controller's states (delay, integrator, filter, lag: [`crate::model::control`])
//! carry no kinetic energy, so a mode's kinetic-energy shares cannot say whether it is the
//! controller's. Its **control share** is the fraction of the eigenvector's squared norm
//! in the control states, the eigenvector over the full state in its natural units (m,
//! m/s, rad, rad/s; the control states m and m·s), normalised to unit length.
//!
//! A mode whose control share is at least [`CONTROL_DOMINANCE`] is named `control.<k>`,
//! k = 1, 2, … by increasing ω_n within its block (with the block's `.sym`/`.anti`
//! suffix on a mirror plane); the others keep their mechanical names.

use nalgebra::{Complex, DVector};

use crate::linearize::BlockKind;
use crate::model::Model;

/// The control share from which a mode is the controller's (the classifier's 60 % rule
/// of NETWORK.md section 11).
pub const CONTROL_DOMINANCE: f64 = 0.6;

/// The control share of the full-state eigenvector `full`; None without a controller.
pub fn control_share(model: &Model, full: &DVector<Complex<f64>>) -> Option<f64> {
    let c = model.control()?;
    let total: f64 = full.iter().map(|v| v.norm_sqr()).sum();
    let control: f64 = full.iter().skip(c.mechanical).map(|v| v.norm_sqr()).sum();
    if total > 0.0 {
        Some(control / total)
    } else {
        Some(0.0)
    }
}

/// The name of the k-th (1-based) control mode of block `block`.
pub fn control_name(k: usize, block: BlockKind) -> String {
    match block {
        BlockKind::Symmetric => format!("control.{k}.sym"),
        BlockKind::Antisymmetric => format!("control.{k}.anti"),
        _ => format!("control.{k}"),
    }
}
