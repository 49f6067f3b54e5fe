//! The `response` JSON report (RESPONSE.md; `src/response`). Format (SI; angles in deg
//! where the unit says so; `null` where a quantity is undefined, never NaN):
//!
//! ```text
//! {
//!   "tool", "provenance", "title", "case", "settings",      as in the analyze report
//!   "wind_speed": U,                                         m/s
//!   "stable": bool, "least_damped": { "block", "name", "zeta" } | null,
//!   "response": {
//!     "status": { "kind": "stationary" }
//!             | { "kind": "not_stationary", "mode", "block", "stability", "sigma", "omega" }
//!             | { "kind": "no_turbulence", "reason" },
//!     "message": null | the sentence the text report prints instead of statistics,
//!     "method": "lyapunov_modal" | "lyapunov_sign" | null,
//!     "spectrum": "dryden" | "von_karman" | "kaimal_iec", "intensity": I_u,
//!     "coherence": "none" | "full" | "frequency", "duration": T [s],
//!     "gust_inertia": bool, "gust_inertia_stations": [names of the stations that take it],
//!     "stations": [{ "name", "height" m, "mean_speed" m/s, "sigma": [σ_u, σ_v, σ_w] m/s,
//!                    "scale_length": [L_u, L_v, L_w] m, "time_constant": [τ_u, τ_v, τ_w] s }],
//!     "covariance": { "method", "residual", "modal_condition", "fallback_reason"?, "states" } | null,
//!     "outputs": [{ "name", "unit", "mean" (trim value), "rms" (standard deviation about the
//!                   mean), "rate_rms" | null (infinite), "zero_crossing_rate" ν₀ 1/s | null,
//!                   "expected_max": E[max |y − ȳ|] over T | null, "expected_max_note"?,
//!                   "total_rms": sqrt(mean² + rms²),
//!                   "shares": [{ "mode", "block", "fraction" }] (≥ 1 % of the variance),
//!                   "passive_rms"?, "ratio_to_passive"? (with a winch controller only:
//!                   the passive rms of the same output and rms / passive_rms, null where
//!                   the passive system has no such output (the winch outputs) or no
//!                   stationary response) }],
//!                  scalar outputs, in the row order of the exported C
//!     "passive"?: {                                           with a winch controller only
//!       "outcome": { "kind": "stationary" } | { "kind": "not_stationary", "status", "message" }
//!                | { "kind": "failed", "reason" },
//!       "payouts": [ΔL_j* m per winch], "trim_iterations": Newton iterations of the passive
//!       trim from the controlled trim's state (0: that state taken as it is),
//!       "trim_residual": its scaled static residual | null }
//!                                               (the open loop at the controlled trim,
//!                                                RESPONSE.md 10.7; src/response/passive_ratio.rs)
//!     "maxima": null | { "records", "seed", "dt" s, "steps", "modes_kept", "least_retained",
//!       "step"?: { "dt", "bandwidth" ω_y rad/s | null, "bandwidth_output" | null,
//!                  "predicted_loss": (ω_y Δt)²/24 },
//!       "gap_smooth"?, "gap_rough"?: { "output", "relative" } (the maxima's change from 2Δt
//!       to Δt; src/response/mc_step.rs), "skipped"?: why it did not run }
//!     "magnitudes": [{ "name": "payload.in_plane" | "payload.offset", "unit", "components",
//!                      "mean", "rms": sqrt(Σ component variances), "total_rms" }],
//!     "vortex": null | {                                    a sphere's shedding (section 5)
//!       "force": { "amplitude" F₀ N, "omega" rad/s, "natural_frequency" f_n Hz,
//!                  "reduced_velocity", "force_coefficient", "frequency_ratio", "beyond_table" },
//!       "law": "force_coefficient" | "table", "natural_frequency_rule": "mass" | "with_added_mass",
//!       "note": which mass and length eq. 2.5 took,
//!       "outputs": [{ "name", "unit", "amplitude" |a|, "rms" |a|/√2, "phase_deg" arg a }],
//!       "magnitudes": [{ "name", "unit", "amplitude" (peak), "rms", "phase_deg": null }],
//!       "sensitivity"?: [{                                  `response` only, unless
//!                                                           vortex_shedding.sensitivity = false
//!         "varied": "nominal" | "normal_drag" | "tether_elements",
//!         "c_dn_factor", "c_dn", "tether_elements",         the variant (n_t; the leash's kept)
//!         "omega" rad/s, "force" F₀ N,                      U and f_n alone: equal in every row
//!         "aerostat_y", "payload_out_of_plane" |a| m, "payload_in_plane_peak" m,
//!         "tensions": [{ "name": "tether<j>.tension", "unit", "amplitude", "rms", "phase_deg" }],
//!         "nearest_mode": { "name", "block", "omega_d", "omega_n", "zeta", "detuning" (ω − ω_d)/ω_d } | null,
//!         "failure": null | why the variant has no response (its values null, tensions [])
//!       }]                                                  nominal first (its values are the
//!     }                                                     nominal response's), then C_dn, n_t
//!   }
//! }
//! ```
//!
//! The outputs' `with_vortex_rms` (sqrt(rms² + |a|²/2)) is present when there is a vortex
//! response. The sensitivity's variants: [`crate::response::vortex_sensitivity`].
//!
//! Names: `aerostat.x|y|z` m, `aerostat.phi|theta|psi` deg, `aerostat.airspeed` m/s,
//! `aerostat.alpha|beta` deg, `aerostat.fin<k>.alpha` deg, `tether.top_tension` and
//! `tether.bottom_tension` N (single tether); `payload.x|y|z`, `payload.out_of_plane`,
//! `payload.in_plane.azimuthal|zenithal` m, `leash.tension`, `tether<j>.tension` N
//! (network; [`crate::response::outputs`]); with a winch controller `tether<j>.payout` m,
//! `tether<j>.winch_speed` m/s and `tether<j>.winch_power` W (T̄_j L̇_j), whose `rms` is null
//! where it is infinite (the pay-out reads white noise: gust inertia at P with k_d).

use serde::Serialize;

use super::json::ToolInfo;
use crate::analysis::Analysis;
use crate::model::{Case, Provenance};
use crate::response::Response;
use crate::settings::Settings;

#[derive(Debug, Serialize)]
struct LeastDamped<'a> {
    block: &'static str,
    name: &'a str,
    zeta: Option<f64>,
}

#[derive(Debug, Serialize)]
struct ResponseBody<'a> {
    #[serde(flatten)]
    response: &'a Response,
    message: Option<String>,
    method: Option<crate::response::covariance::Method>,
}

#[derive(Debug, Serialize)]
pub struct ResponseReport<'a> {
    tool: ToolInfo,
    provenance: &'a Provenance,
    title: String,
    case: &'a Case,
    settings: &'a Settings,
    wind_speed: f64,
    stable: bool,
    least_damped: Option<LeastDamped<'a>>,
    response: ResponseBody<'a>,
}

impl<'a> ResponseReport<'a> {
    pub fn new(case: &'a Case, provenance: &'a Provenance, analysis: &'a Analysis, response: &'a Response) -> Self {
        let least = analysis.blocks.iter().filter_map(|b| b.least_damped()).min_by(|a, b| {
            a.metrics
                .zeta
                .unwrap_or(f64::INFINITY)
                .total_cmp(&b.metrics.zeta.unwrap_or(f64::INFINITY))
                .then_with(|| a.name.cmp(&b.name))
        });
        Self {
            tool: ToolInfo::current(),
            provenance,
            title: provenance.title(&case.name),
            case,
            settings: &case.settings,
            wind_speed: response.wind_speed,
            stable: analysis.stable(),
            least_damped: least.map(|m| LeastDamped {
                block: m.block.as_str(),
                name: &m.name,
                zeta: m.metrics.zeta,
            }),
            response: ResponseBody {
                response,
                message: response.status.message(response.wind_speed),
                method: response.covariance.as_ref().map(|c| c.method),
            },
        }
    }

    pub fn to_json(&self) -> String {
        let mut text = serde_json::to_string_pretty(self).expect("the response report serializes");
        text.push('\n');
        text
    }
}
