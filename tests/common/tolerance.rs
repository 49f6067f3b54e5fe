//! Tolerances shared by several test files, each with the reason for its value (a tolerance
//! used by one file is a `const` in that file).

/// A bisected end of an unstable wind-speed range [m/s] against the README's printed value
/// (two decimals, README "Example reports": baseline 1.37–3.34, L = 33.3 m 3.38–17.27 m/s):
/// the sweep bisects to `aerostab::sweep::CROSSING_RESOLUTION` = 0.01 m/s, and the printed
/// value rounds it by up to 0.005 m/s, so 0.02 m/s is one bisection step plus the rounding,
/// with margin. Measured: 1.371875 (tests/check.rs), 1.37109375 and 3.33984375
/// (tests/rankings.rs), 3.37890625–17.26953125 (tests/check.rs).
pub const BISECTED_SPEED: f64 = 0.02;

/// The trim's lateral residual (out-of-plane loads of a mirror-symmetric trim in the x–z
/// plane): exactly zero in exact arithmetic, so only round-off of terms that cancel.
/// Measured ≤ 1.5e-16 (tests/trim.rs, U = 1 … 20 m/s, n = 10) and 7.5e-17 (tests/trim_large.rs,
/// n = 2000, U = 10 m/s); 1e-12 leaves four orders of margin.
pub const LATERAL_RESIDUAL: f64 = 1e-12;
