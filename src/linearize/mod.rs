//! Linearization at a trim: the state matrix by central differences ([`fd`]), its error
//! estimate, and the block split by mirror symmetry ([`split`]: the plane of the trim,
//! [`plane`]; the block coordinates, [`basis`]). MODEL.md sections 8–9, NETWORK.md
//! section 10.

pub mod basis;
pub mod error;
pub mod fd;
pub mod plane;
pub mod split;

pub use basis::Basis;
pub use error::LinearizeError;
pub use split::{Block, BlockKind, Coupling, Symmetry};

use nalgebra::DMatrix;
use serde::Serialize;

use crate::model::{ElementDamping, Model};
use crate::settings::LinearizeSettings;
use crate::trim::Trim;

/// How much the matrix changes when every step is halved.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct StepErrorEstimate {
    /// max |A(h) − A(h/2)|.
    pub max_change: f64,
    /// max_change / max |A|.
    pub relative: f64,
}

/// The state matrix at a trim with its companions.
#[derive(Debug, Clone)]
pub struct StateMatrix {
    pub wind_speed: f64,
    /// A at the configured steps h.
    pub a: DMatrix<f64>,
    /// A at steps h/2 (for the error estimate and per-mode uncertainties).
    pub a_half_step: DMatrix<f64>,
    pub names: Vec<String>,
    /// The unit of every state, from the model's layout.
    pub units: Vec<String>,
    pub step_error: StepErrorEstimate,
}

/// Linearize `f` at the trim. Refuses a trim that is not an equilibrium.
pub fn state_matrix(
    model: &Model,
    damping: &ElementDamping,
    trim: &Trim,
    settings: &LinearizeSettings,
) -> Result<StateMatrix, LinearizeError> {
    let u = trim.wind_speed;
    if !trim.converged() || trim.residual > settings.max_trim_residual {
        return Err(LinearizeError::NotAnEquilibrium {
            wind_speed: u,
            status: trim.status,
            residual: trim.residual,
            limit: settings.max_trim_residual,
        });
    }
    let layout = model.layout();
    let names = layout.names();
    let jacobian = if settings.coloured {
        fd::jacobian_coloured
    } else {
        fd::jacobian
    };
    let a = jacobian(model, damping, u, &trim.state, &fd::steps(layout, settings, 1.0));
    if let Some(k) = a.iter().position(|v| !v.is_finite()) {
        let (i, j) = (k % a.nrows(), k / a.nrows());
        return Err(LinearizeError::NonFinite {
            wind_speed: u,
            row: names[i].clone(),
            column: names[j].clone(),
            value: a[(i, j)],
        });
    }
    let a_half_step = jacobian(model, damping, u, &trim.state, &fd::steps(layout, settings, 0.5));
    let max_change = crate::numeric::max_abs((&a - &a_half_step).iter().copied());
    let a_max = crate::numeric::max_abs(a.iter().copied());
    Ok(StateMatrix {
        wind_speed: u,
        step_error: StepErrorEstimate {
            max_change,
            relative: max_change / a_max.max(f64::MIN_POSITIVE),
        },
        a,
        a_half_step,
        names,
        units: layout.entries().iter().map(|e| e.unit.clone()).collect(),
    })
}
