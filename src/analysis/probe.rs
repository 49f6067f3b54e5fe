//! One mode at a trim without the whole eigen-analysis. The bisection of a stability
//! crossing needs only whether one branch is unstable at a trial speed; the full analysis
//! (every eigenvector of both blocks, their left eigenvectors, the classification) costs
//! ~40 times more at n = 100 than following that one eigenpair by inverse iteration.
//!
//! The probe builds the same state matrices as [`super::analyze_trim`] (steps h and h/2),
//! takes the block of the mode, finds the eigenpair nearest a predicted eigenvalue from the
//! mode's previous eigenvector ([`eigen::nearest_eigenpair`]) and accepts it only when its
//! MAC with that eigenvector is at least the tracker's `low_mac`. Its finite-difference
//! uncertainty is the distance to the nearest eigenvalue of the h/2 block (the eigenpair
//! nearest λ, by inverse iteration from the same vector): the full analysis's first-order
//! value to within the FD noise (seen ≤ 15 %), so its neutral band — where the default
//! neutral rate 1e-6 1/s dominates anyway — and its [`Stability`](crate::modes::Stability)
//! are the full analysis's (tested in `tests/linearization.rs`; `tests/sweep.rs` checks
//! the crossings equal those of whole analyses). `None` means "not sure": the caller
//! falls back to the full analysis.

use nalgebra::{Complex, DVector};

use super::AnalysisError;
use crate::linearize::{self, split::split_at, BlockKind};
use crate::model::{ElementDamping, Model};
use crate::modes::track::{mac, Trackable};
use crate::modes::{eigen, Mode, ModeMetrics, StabilityRule};
use crate::settings::Settings;
use crate::trim::{Trim, TrimSummary};

/// The mode found by a probe.
#[derive(Debug, Clone)]
pub struct ProbedMode {
    pub eigenvalue: Complex<f64>,
    /// Over the block's states, unit norm, largest entry real positive.
    pub vector: DVector<Complex<f64>>,
    /// |λ(h) − λ(h/2)|.
    pub fd_uncertainty: f64,
    pub metrics: ModeMetrics,
    /// MAC with the vector the probe started from.
    pub mac: f64,
}

impl ProbedMode {
    /// A mode of a whole analysis, as a probe result (`mac` against the vector followed).
    pub fn of_mode(m: &Mode, mac: f64) -> Self {
        Self {
            eigenvalue: Complex::new(m.eigenvalue[0], m.eigenvalue[1]),
            vector: m.vector.clone(),
            fd_uncertainty: m.fd_uncertainty,
            metrics: m.metrics,
            mac,
        }
    }
}

impl Trackable for ProbedMode {
    fn eigenvalue(&self) -> Complex<f64> {
        self.eigenvalue
    }
    fn shape(&self) -> &DVector<Complex<f64>> {
        &self.vector
    }
}

/// The mode of block `kind` near eigenvalue `predicted` with an eigenvector like `previous`
/// (over the block's states), at `trim`.
pub fn probe_mode(
    model: &Model,
    trim: &Trim,
    settings: &Settings,
    kind: BlockKind,
    predicted: Complex<f64>,
    previous: &DVector<Complex<f64>>,
) -> Result<Option<ProbedMode>, AnalysisError> {
    if !trim.converged() {
        return Err(AnalysisError::NoTrim {
            trim: Box::new(trim.clone()),
        });
    }
    let modes_error = |source| AnalysisError::Modes {
        wind_speed: trim.wind_speed,
        source,
    };
    let summary = TrimSummary::of(model, trim);
    let damping = ElementDamping::at_trim_of_lines(model.lines(), model.gravity, &summary.element_tensions);
    let sm = linearize::state_matrix(model, &damping, trim, &settings.linearize)?;
    let frozen = model.frozen_rotation();
    let Some(block) = split_at(model, &trim.state, trim.wind_speed, &sm.a, frozen)
        .0
        .into_iter()
        .find(|b| b.kind == kind)
    else {
        return Ok(None);
    };
    let half = block.of(&sm.a_half_step);
    let (block, half) = (&block, &half);
    if previous.len() != block.matrix.nrows() {
        return Ok(None);
    }
    let Some(pair) = eigen::nearest_eigenpair(&block.matrix, predicted, previous).map_err(modes_error)? else {
        return Ok(None);
    };
    let mac = mac(previous, &pair.vector);
    if mac < settings.tracking.low_mac {
        return Ok(None);
    }
    let Some(half_pair) = eigen::nearest_eigenpair(&half.matrix, pair.value, &pair.vector).map_err(modes_error)? else {
        return Ok(None);
    };
    let fd_uncertainty = (half_pair.value - pair.value).norm();
    let rule = StabilityRule::new(
        settings.modes.neutral_rate,
        fd_uncertainty,
        settings.modes.max_neutral_uncertainty,
    );
    Ok(Some(ProbedMode {
        eigenvalue: pair.value,
        vector: pair.vector,
        fd_uncertainty,
        metrics: ModeMetrics::of(pair.value, &rule),
        mac,
    }))
}
