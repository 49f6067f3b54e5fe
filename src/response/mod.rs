//! The linear response about a trim (RESPONSE.md): turbulence through shaping filters at
//! gust stations, white-noise covariances (Lyapunov and frequency-domain routes), spectra,
//! expected maxima, each mode's share of each variance, and harmonic (vortex-shedding)
//! forcing.

pub mod lyapunov;
pub mod monte_carlo;
