//! Linear Monte Carlo of expected maxima (RESPONSE.md section 9).
