//! Why a network specification does not build a model.

use crate::model::error::Problem;
use crate::model::point_drag::PointDragError;
use crate::model::topology::TopologyError;

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum NetworkError {
    /// A number that breaks its rule.
    #[error("network: {field} = {value}: {rule}")]
    Invalid {
        field: &'static str,
        value: f64,
        rule: &'static str,
    },
    #[error("network: {field}: {source}")]
    Drag {
        field: &'static str,
        source: PointDragError,
    },
    #[error("network: parameter set {set} has no spherical aerostat (its aerostat is the streamlined one: NetworkSpec::streamlined)")]
    NoSphere { set: &'static str },
    /// The streamlined aerostat's derivation refused its spec (MODEL.md's rules).
    #[error("network: {0}")]
    Aerostat(Problem),
    #[error("network: {0}")]
    Topology(#[from] TopologyError),
}
