//! # aerostab
//!
//! Linear stability analysis of a tethered streamlined aerostat, after C. Lambert,
//! *Dynamics Modeling and Conceptual Design of a Multi-tethered Aerostat System* (MASc,
//! University of Victoria, 2002), as specified in `MODEL.md`. The mechanics are built over
//! a topology of bodies (rigid, or point masses) and lines between them and fixed anchors
//! ([`model::topology`]), whose state layout ([`model::state`]) is the one source of state
//! offsets, names, blocks and sparsity. Case files build two topologies: one tether (a
//! chain of elements from a fixed ground anchor) holding one rigid aerostat (MODEL.md), and
//! the tri-tethered positioning system (NETWORK.md: three winched ground tethers, a payload,
//! a leash to a streamlined or spherical aerostat).
//!
//! The pipeline, earliest first; a module uses only modules of its own stage or earlier
//! ones, never a later one (`tests/layering.rs` checks every `crate::` path and `super::`
//! chain in `src/`, and modules of one stage never use each other both ways):
//!
//! 1. foundation: [`numeric`], [`format`], [`budget`] (work and memory estimates),
//!    [`settings`] (numerical settings), [`ranking`] (ties within a resolution),
//!    [`jacobian`] (the one central-difference Jacobian routine, coloured by a sparsity
//!    pattern);
//! 2. [`model`]: the case, its validation, parameters, the state layout and `Ẋ = f(X)`;
//! 3. [`trim`]: the static equilibrium;
//! 4. [`linearize`]: the state matrix by central differences, the longitudinal/lateral split;
//! 5. [`modes`]: eigen-analysis, metrics, classification, tracking, analytic references;
//! 6. [`analysis`]: the whole chain at one wind speed;
//! 7. [`response`]: the linear response about a trim to turbulence and harmonic forcing
//!    (RESPONSE.md): gust stations and shaping filters, covariances, spectra, maxima;
//! 8. [`sweep`] (a wind-speed sweep, and the queries on its result), [`check`] (a case's
//!    checks), [`simulate`] (time responses), [`converge`] (element-count convergence),
//!    [`margins`] (gain and delay margins of the winch loop);
//! 9. [`compare`] (configurations side by side), [`scan`] (design scans), both from sweeps;
//! 10. [`report`]: text, JSON, CSV, `.npy`, SVG and HTML, serializing and drawing the results;
//! 11. [`bench`]: timing of the pipeline;
//! 12. [`cli`]: the commands (`main` only parses and calls [`cli::run`]).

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
pub mod margins;
pub mod model;
pub mod modes;
pub mod numeric;
pub mod ranking;
pub mod report;
pub mod response;
pub mod scan;
pub mod settings;
pub mod simulate;
pub mod sweep;
pub mod trim;
