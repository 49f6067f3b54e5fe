//! Errors of the linearization layer.

#[derive(Debug, Clone, thiserror::Error)]
pub enum LinearizeError {
    #[error("refusing to linearize at U = {wind_speed} m/s: the trim is {} (scaled residual {residual:.3e}, limit {limit:.1e}); the state matrix of a non-equilibrium is meaningless", status.as_str())]
    NotAnEquilibrium {
        wind_speed: f64,
        status: crate::trim::TrimStatus,
        residual: f64,
        limit: f64,
    },
    #[error("the state matrix entry d({row})/d({column}) is not finite ({value}) at U = {wind_speed} m/s")]
    NonFinite {
        wind_speed: f64,
        row: String,
        column: String,
        value: f64,
    },
}
