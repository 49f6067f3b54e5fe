//! Errors of the matrix exponential, the exact discrete system and the linear Monte Carlo.
//! Every field is the number that broke the rule, so that a caller can say which input to
//! change. Outcomes (a clipped fraction, a wide band) are results, not errors.

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum MonteCarloError {
    /// A matrix of the wrong shape: `what` is `rows`×`columns`, `expected` says what it
    /// had to be.
    #[error("{what} is {rows}×{columns}; expected {expected}")]
    Shape {
        what: &'static str,
        rows: usize,
        columns: usize,
        expected: String,
    },
    /// An input entry that is not finite (checked before any work).
    #[error("{what} entry ({row}, {column}) = {value} is not finite")]
    NonFiniteInput {
        what: &'static str,
        row: usize,
        column: usize,
        value: f64,
    },
    /// A result entry that is not finite: `what` overflowed (e.g. the exponential of a
    /// matrix with a large positive eigenvalue).
    #[error("{what} entry ({row}, {column}) = {value} is not finite (overflow)")]
    NonFiniteResult {
        what: &'static str,
        row: usize,
        column: usize,
        value: f64,
    },
    /// A record whose state or maxima stopped being finite at some step.
    #[error("Monte Carlo record {record} produced a non-finite value")]
    NonFiniteRecord { record: usize },
    /// The Padé denominator `V − U` of the matrix exponential is singular (cannot happen
    /// within Higham's θ bounds unless the input is pathological).
    #[error("the Padé denominator of the {size}×{size} matrix exponential is singular")]
    SingularPade { size: usize },
    /// A matrix that must be symmetric (a covariance, a noise intensity) is not: entries
    /// (row, column) and (column, row) differ by `asymmetry`, over `tolerance`.
    #[error("{what} is not symmetric: entries ({row}, {column}) and ({column}, {row}) differ by {asymmetry:e} (tolerance {tolerance:e})")]
    NotSymmetric {
        what: &'static str,
        row: usize,
        column: usize,
        asymmetry: f64,
        tolerance: f64,
    },
    /// The state matrix is not Hurwitz: `‖Φ^(2^squarings)‖₁` never fell below ½
    /// (`last_norm` is the last norm computed), so `Φ = e^{AΔt}` has an eigenvalue on or
    /// outside the unit circle and no stationary process exists.
    #[error("A is not Hurwitz at dt = {dt}: ‖Φ^(2^{squarings})‖₁ = {last_norm:e} did not fall below 1/2")]
    NotHurwitz { dt: f64, squarings: u32, last_norm: f64 },
    /// `what` (P, or `Q_d = P − Φ P Φᵀ`) has negative eigenvalues summing to `negative`
    /// while its trace is not positive: P is not a covariance, or not the stationary one of A.
    #[error("{what} has trace {trace:e} and negative eigenvalues summing to {negative:e}: P is not the stationary covariance of A")]
    NotCovariance {
        what: &'static str,
        trace: f64,
        negative: f64,
    },
    /// The time step must be finite and positive.
    #[error("dt = {dt} s: the time step must be finite and positive")]
    BadDt { dt: f64 },
    /// The duration must be finite and positive.
    #[error("duration = {duration} s: the duration must be finite and positive")]
    BadDuration { duration: f64 },
    /// At least one record is needed.
    #[error("records = 0: at least one Monte Carlo record is needed")]
    NoRecords,
    /// Magnitude `magnitude` is malformed: `rule` says how.
    #[error("magnitude {magnitude}: {rule}")]
    BadMagnitude { magnitude: usize, rule: String },
    /// The work `records × steps × r²` (4 flops each: Φz and Lε) is over the cap.
    #[error("Monte Carlo work too large: {records} records × {steps} steps × r² (r = {states}) × 4 = {flops:.3e} flops, over the cap of {cap:.1e} flops (fewer records, a shorter duration or a larger dt)")]
    WorkCap {
        records: usize,
        steps: f64,
        states: usize,
        flops: f64,
        cap: f64,
    },
}
