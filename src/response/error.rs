//! Why a response could not be computed ("could not start": an unstable trim or a
//! response without turbulence is an outcome, [`super::Status`], not an error).

use crate::model::auxiliary::AuxiliaryError;
use crate::model::turbulence::TurbulenceError;

#[derive(Debug, Clone, thiserror::Error)]
pub enum ResponseError {
    #[error("gust station `{station}`: {source}")]
    Station {
        station: String,
        #[source]
        source: AuxiliaryError,
    },
    #[error(transparent)]
    Turbulence(#[from] TurbulenceError),
    #[error("{what} is not finite ({value})")]
    NonFinite { what: String, value: f64 },
    #[error("the covariance could not be solved: {reason}")]
    Lyapunov { reason: String },
    #[error("`freeze_rotation` leaves the aerostat's angle and rate states undamped (their rows are zero): the linear gust response needs every state damped; run it with the rotation free")]
    FrozenRotation,
}
