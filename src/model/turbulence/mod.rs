//! Turbulence (RESPONSE.md section 3): spectra, scale lengths and intensities, shaping filters.
