//! The mode names the classifier gives (MODEL.md section 11), as data: the case's checks
//! validate a `mode` against them ([`super::check_spec`]) and `modes::classify` names the
//! modes with them, so the model layer holds the list and the classifier, later in the
//! pipeline, uses it.
//!
//! The names: a motion family's ([`FAMILY_NAMES`]), the numbered `<prefix>_<k>` (k ≥ 1,
//! [`HARMONIC_PREFIXES`]), the two real roots of an overdamped swing ([`OVERDAMPED_SLOW`],
//! [`OVERDAMPED_FAST`]) and `mixed:<a>+<b>` of two different family or numbered names.

/// The names a motion family gives to a line-shaped (or rigid-body) motion: both swings'
/// `pendulum`, then pitch, roll, yaw and the axial `axial_spring`. With the numbered names,
/// [`OVERDAMPED_SLOW`], [`OVERDAMPED_FAST`] and `mixed:<a>+<b>` of two different family
/// names, these are every name the classifier gives.
pub const FAMILY_NAMES: [&str; 5] = ["pendulum", "pitch", "roll", "yaw", "axial_spring"];
/// The prefixes of the numbered names `<prefix>_<k>` (k ≥ 1): swing, axial.
pub const HARMONIC_PREFIXES: [&str; 2] = ["tether_harmonic", "axial_harmonic"];

/// The names of the two real roots of one overdamped swing (`pendulum`): the slower
/// (smaller |λ|) and the faster.
pub const OVERDAMPED_SLOW: &str = "pendulum.slow";
pub const OVERDAMPED_FAST: &str = "pendulum.fast";
/// The suffixes of those two names: any line's pendulum `<name>` splits into
/// `<name>.slow` and `<name>.fast` (`leash.pendulum.cross.slow`).
pub const OVERDAMPED_SUFFIXES: [&str; 2] = ["slow", "fast"];
