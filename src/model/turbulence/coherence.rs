//! Spatial coherence of the IEC option (RESPONSE.md section 4, `"iec"`; IEC 61400-1 Ed. 3):
//! between two stations a separation r [m] apart normal to the mean wind,
//! `Coh(f) = exp(−12 sqrt((f r/U)² + (0.12 r/L_c)²))`, `L_c = 8.1 Λ₁`, applied to every
//! component, with no convective phase \[choice\], so `Φ_ab = Coh · sqrt(Φ_aa Φ_bb)`.
//!
//! f in Hz, U the mean wind [m/s]. Coh = 1 at r = 0 (even at U = 0, where f r/U is 0/0).
//! A pure law: NaN in, NaN out.

use super::scales::iec_lambda;

/// `exp(−12 sqrt((f r/U)² + (0.12 r/L_c)²))` at `f_hz` for stations `separation_m` apart
/// in a mean wind `mean_speed`, coherence scale `coherence_scale_m` = L_c.
pub fn iec_coherence(f_hz: f64, separation_m: f64, mean_speed: f64, coherence_scale_m: f64) -> f64 {
    if separation_m == 0.0 {
        return 1.0;
    }
    let reduced = f_hz * separation_m / mean_speed;
    let spatial = 0.12 * separation_m / coherence_scale_m;
    (-12.0 * reduced.hypot(spatial)).exp()
}

/// `L_c = 8.1 Λ₁` [m] at height `height_m`.
pub fn iec_coherence_scale(height_m: f64) -> f64 {
    8.1 * iec_lambda(height_m)
}
