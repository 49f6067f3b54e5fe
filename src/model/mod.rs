//! The physical model: case files, parameters and the nonlinear equations of motion of
//! the tethered aerostat (MODEL.md sections 1–6).
//!
//! Reading order: [`case`] (what a user writes) → [`validate`] → [`params`] (the derived
//! model) → the force laws [`tether`], [`hull`], [`fins`], [`statics`] → [`loads`]
//! (assembly, `r × F`) → [`rhs`] (`Ẋ = f(X)`), over the bodies and lines of a [`topology`]
//! whose state layout ([`state`]) names and places every state.

pub mod added_inertia;
pub mod attachment;
pub mod auxiliary;
pub mod case;
pub mod check_spec;
pub mod control;
pub mod control_case;
pub mod error;
pub mod fins;
pub mod frames;
pub mod gust;
pub mod hull;
pub mod load;
pub mod loads;
pub mod magnitude;
pub mod mode_names;
pub mod network;
pub mod network_case;
pub mod overrides;
pub mod params;
pub mod point_drag;
pub mod provenance;
pub mod range;
pub mod rhs;
pub mod shape;
pub mod state;
pub mod statics;
pub mod tether;
pub mod topology;
pub mod turbulence;
pub mod turbulence_case;
pub mod validate;
pub mod vertical_plane;
pub mod vortex;
pub mod wind;
pub mod wind_speeds;

pub use case::Case;
pub use error::{CaseError, Problem};
pub use load::{load_case, load_case_recorded, parse_case, read_case_file};
pub use params::Model;
pub use provenance::Provenance;
pub use rhs::{state_derivative, state_derivative_into};
pub use state::StateLayout;
pub use tether::ElementDamping;
pub use wind_speeds::WindSpeeds;
