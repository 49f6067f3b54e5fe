//! The case file: what a user writes (`cases/*.json`), as serde structs.
//!
//! Units are SI throughout; an angle is in degrees only when its field name ends in
//! `_deg`. Every struct rejects unknown fields, so a misspelt key is an error, not a
//! silently ignored setting. Body-frame vectors (`[x, y, z]`) are in the aerostat's body
//! axes of MODEL.md section 1 (x to the nose, y to port, z up), measured from the c.m.
//!
//! This file only describes the *shape* of a case; [`super::validate`] checks the values
//! and [`super::params::Model`] derives the physical model from a valid case.

use serde::{Deserialize, Serialize};

use crate::settings::Settings;

/// A complete case: one aerostat on one tether in one environment.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Case {
    /// Short identifier, shown in every report header.
    pub name: String,
    /// What this case is and where its numbers come from.
    #[serde(default)]
    pub description: String,
    pub environment: Environment,
    /// The streamlined aerostat: required for the single tether; for a network, present
    /// when the leash carries the streamlined aerostat (else `network.sphere`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub aerostat: Option<AerostatSpec>,
    /// The single tether (absent in a network case, whose ropes are in `network`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tether: Option<TetherSpec>,
    /// The tri-tethered system (NETWORK.md): ground tethers, payload, leash
    /// ([`super::network_case::NetworkCaseSpec`]). Absent for the single tether.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub network: Option<super::network_case::NetworkCaseSpec>,
    /// Reference values `aerostab check` verifies (with their sources and tolerances).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub checks: Vec<CheckSpec>,
    /// Turbulence for the gust response (RESPONSE.md sections 2–3); the defaults of
    /// [`super::turbulence_case::TurbulenceSpec`] when absent.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub turbulence: Option<super::turbulence_case::TurbulenceSpec>,
    /// The winch controller of a network case (RESPONSE.md sections 6–7,
    /// [`super::control_case::ControlSpec`]); passive when absent.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub control: Option<super::control_case::ControlSpec>,
    /// The spherical aerostat's vortex shedding (RESPONSE.md section 5): on by default for
    /// a sphere ([`super::vortex::VortexSpec`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub vortex_shedding: Option<super::vortex::VortexSpec>,
    /// Default wind speeds of a sweep; 0, 1, …, 20 m/s when absent.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sweep: Option<SweepSpec>,
    /// Numerical settings (trim, finite differences, classification); defaults if absent.
    #[serde(default)]
    pub settings: Settings,
}

/// One entry of `checks`: its schema and rules are in [`super::check_spec`].
pub use super::check_spec::CheckSpec;

impl Case {
    /// The single tether's aerostat and tether, when this is a single-tether case.
    pub fn single_tether(&self) -> Option<(&AerostatSpec, &TetherSpec)> {
        match (&self.network, &self.aerostat, &self.tether) {
            (None, Some(a), Some(t)) => Some((a, t)),
            _ => None,
        }
    }

    /// The lumped-mass element count the run-time budget is estimated with
    /// ([`crate::budget`]): the single tether's n, or the network's state count over 6.
    pub fn budget_elements(&self) -> usize {
        match (&self.network, &self.tether) {
            (Some(n), _) => n
                .state_count(n.kind(self.aerostat.is_some()) == super::network_case::AerostatKind::Streamlined)
                .div_ceil(6)
                .saturating_sub(1),
            (None, Some(t)) => t.elements,
            (None, None) => 1,
        }
    }
}

#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct SweepSpec {
    /// Reference wind speeds [m/s], increasing.
    pub wind_speeds: Vec<f64>,
}

#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Environment {
    /// Air density ρ [kg/m³].
    pub air_density: f64,
    /// Gravitational acceleration g [m/s²].
    pub gravity: f64,
    pub wind: WindSpec,
}

/// Wind speed against height; the wind blows toward −x (MODEL.md section 3).
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(tag = "profile", rename_all = "snake_case", deny_unknown_fields)]
pub enum WindSpec {
    /// U(z) = U for every height. (A struct variant, so that stray keys are rejected.)
    Uniform {
        /// θ_w, the azimuth the wind blows toward [deg] (NETWORK.md section 1): network
        /// cases only (default 0); the single tether flies in MODEL.md's frame (toward −x).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        direction_deg: Option<f64>,
    },
    /// U(z) = U_ref (z / z_ref)^p for z > 0, 0 at and below the ground. The wind speed a
    /// command is given is U_ref.
    PowerLaw {
        /// z_ref [m].
        reference_height: f64,
        /// p [-], e.g. 1/7 over open country.
        exponent: f64,
        /// θ_w [deg], as for `uniform`.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        direction_deg: Option<f64>,
    },
}

impl WindSpec {
    /// θ_w [deg] as given.
    pub fn direction_deg(&self) -> Option<f64> {
        match self {
            Self::Uniform { direction_deg } | Self::PowerLaw { direction_deg, .. } => *direction_deg,
        }
    }
}

#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct AerostatSpec {
    /// Total mass m: hull, fins, gases, ballonet, blowers [kg].
    pub mass: f64,
    /// Displaced volume V [m³].
    pub volume: f64,
    /// Buoyancy F_b [N]; ρ g V when absent.
    #[serde(default)]
    pub buoyancy: Option<f64>,
    /// Centre of buoyancy from the c.m., body axes [m].
    pub centre_of_buoyancy: [f64; 3],
    /// Hull nose (reference point of the hull aerodynamics) from the c.m., body axes [m].
    pub nose: [f64; 3],
    pub inertia: InertiaSpec,
    pub added_mass: AddedMassSpec,
    pub hull: HullSpec,
    pub fins: FinsSpec,
    pub attachment: AttachmentSpec,
    /// Freeze the aerostat's rotation (angular accelerations set to zero): the point-mass
    /// limit of MODEL.md section 13, for checking against section 12.
    #[serde(default)]
    pub freeze_rotation: bool,
}

/// Rigid-body inertia about the c.m. [kg·m²]. The tensor is
/// `[[ixx, 0, −ixz], [0, iyy, 0], [−ixz, 0, izz]]` (MODEL.md section 2: I_xz = −641 gives
/// J₁₃ = +641).
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct InertiaSpec {
    pub ixx: f64,
    pub iyy: f64,
    pub izz: f64,
    /// Product of inertia I_xz (the tensor entry J₁₃ is −ixz).
    #[serde(default)]
    pub ixz: f64,
}

#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct AddedMassSpec {
    /// Axial added-mass coefficient k₁ [-].
    pub k1: f64,
    /// Lateral added-mass coefficient k₃ [-] (also used for y).
    pub k3: f64,
    /// Which added-mass dynamics (MODEL.md section 5.1).
    #[serde(default)]
    pub form: AddedMassForm,
    /// Rotational added inertia; none when absent (the thesis baseline).
    #[serde(default)]
    pub inertia: Option<AddedInertiaSpec>,
}

#[derive(Debug, Clone, Copy, Serialize, Deserialize, PartialEq, Eq, Default)]
#[serde(rename_all = "snake_case")]
pub enum AddedMassForm {
    /// Thesis form: M_e (Rᵀ r̈) = F_B.
    #[default]
    Inertial,
    /// Kirchhoff form on the air-relative velocity.
    Relative,
}

#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum AddedInertiaSpec {
    /// (ΔI_xx, ΔI_yy, ΔI_zz) [kg·m²].
    Explicit([f64; 3]),
    /// Lamb's prolate-spheroid value for the case's volume and this fineness ratio.
    Lamb { fineness_ratio: f64 },
}

/// Jones & DeLaurier hull coefficients (MODEL.md section 5.3).
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct HullSpec {
    /// Hull efficiency factor η_k [-].
    pub efficiency: f64,
    /// Cross-flow drag coefficient (Cd_c)_h [-].
    pub cross_flow_drag: f64,
    /// Zero-angle axial drag coefficient (Cd_h)₀ [-].
    pub axial_drag: f64,
    /// Reference area S_h [m²].
    pub reference_area: f64,
    /// I₁ [m²].
    pub i1: f64,
    /// I₃ [m³].
    pub i3: f64,
    /// J₁ [m²].
    pub j1: f64,
    /// J₂ [m³].
    pub j2: f64,
}

/// The tail fins: shared coefficients and the list of surfaces (MODEL.md section 5.4).
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct FinsSpec {
    /// Planform area A_f of each fin [m²].
    pub area: f64,
    /// Aspect ratio A [-].
    pub aspect_ratio: f64,
    /// 3-D lift slope C_Lα, hull interference included [1/rad].
    pub lift_slope: f64,
    /// Parasitic drag C_D0 [-].
    pub parasitic_drag: f64,
    /// Stall angle α_stall [deg]; the lift is flat beyond it.
    pub stall_angle_deg: f64,
    /// Oswald efficiency e [-].
    pub oswald_efficiency: f64,
    pub list: Vec<FinSpec>,
}

#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct FinSpec {
    pub name: String,
    /// Centre of pressure (quarter chord, mid-span) from the c.m., body axes [m].
    pub position: [f64; 3],
    /// Roll angle γ of the fin's local frame [deg].
    pub roll_deg: f64,
    /// This fin's area [m²], overriding the shared one.
    #[serde(default)]
    pub area: Option<f64>,
    /// This fin's lift slope [1/rad], overriding the shared one.
    #[serde(default)]
    pub lift_slope: Option<f64>,
}

/// Tether attachment (confluence point) on the aerostat, body axes.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct AttachmentSpec {
    /// x_l [m] directly. Give exactly one of `x` and `pitch_deg`.
    #[serde(default)]
    pub x: Option<f64>,
    /// Zero-wind trim pitch θ₀ [deg] (negative = nose up); x_l follows from eq. 2.9.
    #[serde(default)]
    pub pitch_deg: Option<f64>,
    /// z_l [m] (negative: below the c.m.).
    pub z: f64,
}

#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct TetherSpec {
    /// Unstretched length L [m].
    pub length: f64,
    /// Number of lumped-mass elements n [-].
    pub elements: usize,
    /// Diameter d_t [m].
    pub diameter: f64,
    /// Material density ρ_t [kg/m³].
    pub density: f64,
    /// Elastic modulus E [Pa].
    pub elastic_modulus: f64,
    /// Structural damping ratio ζ_t [-].
    pub damping_ratio: f64,
    /// Which mass the damping ratio refers to (MODEL.md section 4).
    #[serde(default)]
    pub damping_rule: DampingRule,
    /// Where element drag is evaluated and applied (MODEL.md section 4, [`DragLumping`]).
    #[serde(default)]
    pub drag_lumping: DragLumping,
    /// Normal drag coefficient C_dn [-] (on d_t l).
    pub normal_drag: f64,
    /// Tangential drag coefficient C_dt [-] (on π d_t l).
    #[serde(default)]
    pub tangential_drag: f64,
    /// Minimum break strength [N]; the report gives the safety factor at trim.
    pub break_strength: f64,
    /// Element strain beyond which the linear elastic law does not hold [-]; a trim past
    /// it carries a `strain_limit` validity warning. Default 0.04: HMPE fibre ropes like
    /// Plasma break at about 3.5–4 % elongation.
    #[serde(default = "default_strain_limit")]
    pub strain_limit: f64,
}

fn default_strain_limit() -> f64 {
    0.04
}

/// How the tether's aerodynamic drag is lumped onto the nodes.
#[derive(Debug, Clone, Copy, Serialize, Deserialize, PartialEq, Eq, Default)]
#[serde(rename_all = "snake_case")]
pub enum DragLumping {
    /// The thesis' form: each element's drag from the mean of its two end velocities, half
    /// to each end. Harmonic k keeps only cos²(kπ/2n) of its drag damping.
    #[default]
    ElementMean,
    /// Lumped-mass mooring codes' form (MoorDyn): each end node's half of an element
    /// feels drag from that node's own velocity (and the wind at its height); a node's
    /// drag is over its tributary length, the aerostat's over the top half-element.
    Node,
}

impl DragLumping {
    pub fn as_str(self) -> &'static str {
        match self {
            Self::ElementMean => "element_mean",
            Self::Node => "node",
        }
    }
}

#[derive(Debug, Clone, Copy, Serialize, Deserialize, PartialEq, Eq, Default)]
#[serde(rename_all = "snake_case")]
pub enum DampingRule {
    /// b = 2 ζ_t sqrt(k T_trim/g): the thesis' rule.
    #[default]
    TrimTension,
    /// b = 2 ζ_t sqrt(k μ ℓ₀).
    ElementMass,
    /// b = ζ_t sqrt(k μ ℓ₀) (MoorDyn).
    Moordyn,
    /// b = 2 ζ_t sqrt(n k T_trim/g): a Kelvin–Voigt material, ζ_t being the damping ratio
    /// of the *whole* tether holding its trim tension as a hanging load. Unlike the
    /// per-element rules, the axial modes' damping does not change with n.
    KelvinVoigt,
}
