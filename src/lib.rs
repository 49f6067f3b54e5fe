//! # aerostab
//!
//! Linear stability analysis of a single-tethered streamlined aerostat, after C. Lambert,
//! *Dynamics Modeling and Conceptual Design of a Multi-tethered Aerostat System* (MASc,
//! University of Victoria, 2002), as specified in `MODEL.md`.
//!
//! The pipeline, one module per stage (dependencies point one way):
//! [`model`] (case, parameters, `Ẋ = f(X)`) → [`trim`] (static equilibrium) →
//! [`linearize`] (state matrix by central differences, long/lat split) → [`modes`]
//! (eigen-analysis, metrics, classification, analytic references) → [`analysis`] (the
//! whole chain for one wind speed) → [`report`] (text, JSON, `.npy`) → [`cli`].

pub mod analysis;
pub mod bench;
pub mod budget;
pub mod check;
pub mod cli;
pub mod compare;
pub mod converge;
pub mod format;
pub mod jacobian;
pub mod linearize;
pub mod model;
pub mod modes;
pub mod numeric;
pub mod ranking;
pub mod report;
pub mod scan;
pub mod settings;
pub mod simulate;
pub mod sweep;
pub mod trim;
