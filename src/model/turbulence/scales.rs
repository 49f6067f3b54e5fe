//! Scale lengths and intensities of a station's turbulence (RESPONSE.md sections 3.1–3.2),
//! from its trim height h [m] (the c.m. for the streamlined hull) and mean wind U(h) [m/s].
//!
//! - **MIL-F-8785C low altitude** (Dryden, and von Kármán in MIL-F-8785C notation,
//!   L_v = L_u), h in **feet** inside the formulas only:
//!   `L_w = h`, `L_u = L_v = h/(0.177 + 0.000823h)^1.2`;
//!   `σ_u = I_u U`, `σ_v = σ_u`, `σ_w = σ_u (0.177 + 0.000823h)^0.4`.
//!   h is clamped to [10, 1000] ft \[choice\] in the scales and in the σ_w/σ_u factor alike:
//!   above 1000 ft (304.8 m) all three scales are 304.8 m and σ_w = σ_u (the factor is 1
//!   there: 0.177 + 0.823 = 1).
//! - **IEC 61400-1 Ed. 3** (Kaimal): `(L_u, L_v, L_w) = (8.1, 2.7, 0.66) Λ₁`,
//!   `Λ₁ = 0.7z` for z ≤ 60 m, else 42 m; `σ_v = 0.8σ_u`, `σ_w = 0.5σ_u`.
//!
//! Arrays are (u, v, w). These are pure laws: a NaN height or speed gives NaN; validate
//! case inputs where they enter ([`super::error`]).

/// Metres per foot (exact).
pub const METRES_PER_FOOT: f64 = 0.3048;
/// The MIL-F-8785C low-altitude height range [ft] \[choice: clamped, not refused\].
pub const MIL_HEIGHT_RANGE_FT: [f64; 2] = [10.0, 1000.0];
/// IEC 61400-1's Λ₁ = 0.7z up to this height [m], constant above.
pub const IEC_LAMBDA_HEIGHT: f64 = 60.0;

/// MIL's `0.177 + 0.000823h`, h the clamped height in feet.
fn mil_factor(height_m: f64) -> (f64, f64) {
    let [low, high] = MIL_HEIGHT_RANGE_FT;
    let h_ft = (height_m / METRES_PER_FOOT).clamp(low, high);
    (h_ft, 0.177 + 0.000823 * h_ft)
}

/// `(L_u, L_v, L_w)` [m] at height `height_m` (MIL-F-8785C low altitude, clamped).
pub fn mil_scale_lengths(height_m: f64) -> [f64; 3] {
    let (h_ft, factor) = mil_factor(height_m);
    let l_u = h_ft / factor.powf(1.2) * METRES_PER_FOOT;
    [l_u, l_u, h_ft * METRES_PER_FOOT]
}

/// `(σ_u, σ_v, σ_w)` [m/s] for intensity `intensity_u` = σ_u/U, mean wind `mean_speed`
/// [m/s] at height `height_m` (MIL-F-8785C low altitude, clamped).
pub fn mil_sigmas(intensity_u: f64, mean_speed: f64, height_m: f64) -> [f64; 3] {
    let sigma_u = intensity_u * mean_speed;
    let (_, factor) = mil_factor(height_m);
    [sigma_u, sigma_u, sigma_u * factor.powf(0.4)]
}

/// IEC 61400-1's longitudinal scale parameter Λ₁ [m] at height `height_m`.
pub fn iec_lambda(height_m: f64) -> f64 {
    if height_m <= IEC_LAMBDA_HEIGHT {
        0.7 * height_m
    } else {
        0.7 * IEC_LAMBDA_HEIGHT
    }
}

/// `(L_u, L_v, L_w) = (8.1, 2.7, 0.66) Λ₁` [m] (IEC 61400-1 Ed. 3, Kaimal).
pub fn iec_scale_lengths(height_m: f64) -> [f64; 3] {
    let lambda = iec_lambda(height_m);
    [8.1 * lambda, 2.7 * lambda, 0.66 * lambda]
}

/// `(σ_u, 0.8σ_u, 0.5σ_u)` [m/s] with `σ_u = I_u U` (IEC 61400-1 Ed. 3).
pub fn iec_sigmas(intensity_u: f64, mean_speed: f64) -> [f64; 3] {
    let sigma_u = intensity_u * mean_speed;
    [sigma_u, 0.8 * sigma_u, 0.5 * sigma_u]
}
