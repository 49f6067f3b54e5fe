//! Errors of the convergence studies. In [`super::converge`] an element count whose
//! analysis fails is an outcome (listed in [`super::LumpingStudy::failures`]); in
//! [`super::fd_study`] a step scale whose analysis fails ends the study.

use serde::{Serialize, Serializer};

use std::sync::Arc;

use crate::analysis::AnalysisError;
use crate::model::case::DragLumping;
use crate::model::CaseError;

#[derive(Debug, Clone, thiserror::Error)]
pub enum ConvergeError {
    /// The analysis with `elements` tether elements and the lumping `drag_lumping` did not
    /// complete; the text is the analysis layer's own.
    #[error("{source}")]
    Elements {
        elements: usize,
        drag_lumping: DragLumping,
        source: AnalysisError,
    },
    /// The case with `elements` tether elements and the lumping `drag_lumping` is not a
    /// valid case (`Model::from_case`: e.g. a tether whose free-node weight the aerostat
    /// cannot hold up at that count); nothing was analysed. Shared (`Arc`) to keep the
    /// error `Clone`.
    #[error("{source}")]
    Case {
        elements: usize,
        drag_lumping: DragLumping,
        source: Arc<CaseError>,
    },
    /// The network case with `elements` ground-tether elements does not build (its
    /// passive lengths, its spec: `crate::trim::system::model_of`); nothing was analysed.
    #[error("{source}")]
    System {
        elements: usize,
        source: Box<crate::trim::system::SystemError>,
    },
    /// The analysis with every finite-difference step multiplied by `scale` did not complete.
    #[error("FD step study, steps × {scale}: {source}")]
    StepScale { scale: f64, source: AnalysisError },
}

/// Reports record a failure as its text (the JSON of `converge --json`).
impl Serialize for ConvergeError {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.collect_str(self)
    }
}
