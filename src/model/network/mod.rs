//! The tethered-aerostat network of NETWORK.md: the tri-tethered LAR positioning system
//! (three winched ground tethers, the payload P at their confluence, a leash up to an
//! aerostat), built as a [`crate::model::Model`] of the generic topology.
//!
//! - [`geometry`]: winches, desired position, chords (section 3.1);
//! - [`wind_frame`]: the wind frame W (section 1);
//! - [`symmetry`]: the mirror planes a configuration lies on (section 3.2);
//! - [`sets`]: the parameter sets A, B, C (section 5);
//! - [`streamlined`]: set C's streamlined aerostat (sections 2, 5.4);
//! - [`builder`]: the model of a [`builder::NetworkSpec`] (sections 2, 6);
//! - [`error`]: why a spec does not build.
//!
//! The passive nominal lengths (section 4), which need the trim, are in
//! `crate::trim::network_lengths`.

pub mod builder;
pub mod error;
pub mod geometry;
pub mod sets;
pub mod streamlined;
pub mod symmetry;
pub mod wind_frame;

pub use builder::{AerostatSpec, Network, NetworkSpec, PayloadSpec};
pub use error::NetworkError;
pub use geometry::{Chord, Geometry, Pointing};
pub use sets::{ParameterSet, TetherDamping, TetherMaterial};
