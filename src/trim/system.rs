//! The model of a validated case, whatever its system: the single tether directly
//! ([`Model::from_case`]); a network (NETWORK.md) with its ground tethers' unstretched
//! lengths, given in the case or the passive ones (P at p_d in zero wind, NETWORK.md
//! section 4), which need zero-wind trims ([`super::network_lengths::passive_lengths`]) —
//! hence this lives in the trim layer.

use super::network_lengths::{passive_lengths, NominalLengthsError};
use crate::model::network::{Network, NetworkError};
use crate::model::network_case::{spec_of, TetherLengths};
use crate::model::{Case, CaseError, Model};

/// How close P must be to p_d with the passive lengths [m]: far below any offset a report
/// prints (mm), well above the trim's round-off (1e-9 m).
pub const PASSIVE_TOLERANCE: f64 = 1e-8;

/// Why a case's model could not be built.
#[derive(Debug, Clone, thiserror::Error)]
pub enum SystemError {
    /// Shared (`Arc`) to keep the error `Clone`.
    #[error(transparent)]
    Case(std::sync::Arc<CaseError>),
    #[error("case {case:?}: {field}: {rule}")]
    Spec { case: String, field: String, rule: String },
    #[error("case {case:?}: the network does not build: {source}")]
    Network {
        case: String,
        #[source]
        source: NetworkError,
    },
    #[error("case {case:?}: no passive tether lengths: {source}")]
    Lengths {
        case: String,
        #[source]
        source: Box<NominalLengthsError>,
    },
}

/// The model of `case` (validated first, as [`Model::from_case`] does).
pub fn model_of(case: &Case) -> Result<Model, SystemError> {
    if case.network.is_none() {
        return Model::from_case(case).map_err(|e| SystemError::Case(e.into()));
    }
    let problems = crate::model::validate::problems(case);
    if !problems.is_empty() {
        return Err(SystemError::Case(
            CaseError::Invalid {
                path: format!("case {:?}", case.name),
                problems,
            }
            .into(),
        ));
    }
    Ok(network_of(case)?.model)
}

/// The network of a validated network case, its lengths resolved.
pub fn network_of(case: &Case) -> Result<Network, SystemError> {
    let spec_error = |p: crate::model::error::Problem| SystemError::Spec {
        case: case.name.clone(),
        field: p.field,
        rule: p.rule,
    };
    let network = case.network.as_ref().ok_or_else(|| SystemError::Spec {
        case: case.name.clone(),
        field: "network".into(),
        rule: "required: this is not a network case".into(),
    })?;
    let given = match network.tether_lengths {
        TetherLengths::Given(l) => Some(l),
        TetherLengths::Keyword(_) => None,
    };
    let mut spec = spec_of(case, given.unwrap_or([1.0; 3])).map_err(spec_error)?;
    if given.is_none() {
        spec.tether_lengths = passive_lengths(&spec, &case.settings.trim, PASSIVE_TOLERANCE)
            .map_err(|source| SystemError::Lengths {
                case: case.name.clone(),
                source: Box::new(source),
            })?
            .lengths;
    }
    let network = Network::build(&spec).map_err(|source| SystemError::Network {
        case: case.name.clone(),
        source,
    })?;
    match &case.control {
        None => Ok(network),
        Some(control) => crate::model::control::attach(network, control).map_err(|e| SystemError::Spec {
            case: case.name.clone(),
            field: "control".into(),
            rule: e.to_string(),
        }),
    }
}
