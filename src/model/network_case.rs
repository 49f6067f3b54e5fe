//! The `network` section of a case file: the tri-tethered system of NETWORK.md (three
//! winched ground tethers to the payload P, a leash from P up to the aerostat).
//!
//! ```json
//! "network": {
//!   "focal_length": 166.7, "winch_radius": 400.0,      R, R_w [m] (NETWORK.md §3.1)
//!   "zenith_deg": 0.0, "azimuth_deg": 0.0,              θ_ze ∈ [0, 90), θ_az [deg]
//!   "rope": { "diameter", "density", "elastic_modulus",  the tethers' and the leash's rope
//!             "damping_ratio" + "damping_rule" | "damping_coefficient" (b [kg/s]),
//!             "normal_drag", "tangential_drag", "break_strength" (N) },
//!   "tether_elements": 20,                              n_t (default 20, §2)
//!   "tether_lengths": "passive" | [L1, L2, L3],         unstretched [m]; "passive" (default):
//!                                                       P at p_d in zero wind (§4)
//!   "leash": { "length": 33.3, "elements": 5 },         unstretched [m], n_l (default 5)
//!   "payload": { "mass", "diameter", "drag_coefficient", "added_mass": false, "buoyancy": false },
//!   "sphere": { "diameter", "mass", "buoyancy", "drag_coefficient" },  the spherical aerostat
//!   "aerostat": "streamlined" | "sphere"                which one flies on the leash
//! }
//! ```
//!
//! The wind blows toward `environment.wind.direction_deg` (θ_w, default 0). The aerostat on
//! the leash is the one `aerostat` names ([`AerostatKind`]): the `sphere` here or the case's
//! streamlined top-level `aerostat` section. Without `aerostat` it is `sphere` when
//! `network.sphere` is present, else streamlined. The chosen kind's section must exist; the
//! other may be present too (validated, unused): a scan over `network.aerostat` flies both
//! from one case. Units: SI, angles in
//! degrees in the file and radians in code. Every rule is checked with its dotted field
//! path ([`problems`]).

use serde::{Deserialize, Serialize};

use super::case::DampingRule;
use super::error::Problem;
use super::validate::MAX_ELEMENTS;
use crate::format::fmt_num;
use crate::settings::Rules;

fn default_tether_elements() -> usize {
    20
}

fn default_leash_elements() -> usize {
    5
}

#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct NetworkCaseSpec {
    /// Focal length R [m]: the radius of the focal hemisphere.
    pub focal_length: f64,
    /// Winch-circle radius R_w [m].
    pub winch_radius: f64,
    /// θ_ze [deg], 0 at the zenith.
    #[serde(default)]
    pub zenith_deg: f64,
    /// θ_az [deg], counter-clockwise from +x (winch 1).
    #[serde(default)]
    pub azimuth_deg: f64,
    pub rope: RopeSpec,
    /// n_t, elements of each ground tether.
    #[serde(default = "default_tether_elements")]
    pub tether_elements: usize,
    #[serde(default)]
    pub tether_lengths: TetherLengths,
    pub leash: LeashSpec,
    pub payload: PayloadCaseSpec,
    /// The spherical aerostat; absent when the case's `aerostat` (streamlined) flies on the leash.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sphere: Option<SphereCaseSpec>,
    /// Which aerostat flies on the leash; None: the one section the case gives.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub aerostat: Option<AerostatKind>,
}

/// The aerostat on the leash: the case's streamlined `aerostat` section, or `network.sphere`.
#[derive(Debug, Clone, Copy, Serialize, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum AerostatKind {
    Streamlined,
    Sphere,
}

impl AerostatKind {
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Streamlined => "streamlined",
            Self::Sphere => "sphere",
        }
    }
}

impl NetworkCaseSpec {
    /// The aerostat that flies on the leash, `streamlined_section` when the case gives a
    /// top-level `aerostat`: the chosen `aerostat` kind, else `sphere` when `sphere` is
    /// present, else streamlined (validation rejects the ambiguous and missing cases).
    pub fn kind(&self, streamlined_section: bool) -> AerostatKind {
        match (self.aerostat, &self.sphere, streamlined_section) {
            (Some(kind), _, _) => kind,
            (None, Some(_), _) => AerostatKind::Sphere,
            (None, None, _) => AerostatKind::Streamlined,
        }
    }

    /// The state count: 6 per free node of every line, 6 for P, 6 (sphere) or 12
    /// (streamlined) for the aerostat (NETWORK.md §2).
    pub fn state_count(&self, streamlined: bool) -> usize {
        let nodes = 3 * self.tether_elements.saturating_sub(1) + self.leash.elements.saturating_sub(1);
        6 * nodes + 6 + if streamlined { 12 } else { 6 }
    }
}

/// The ground tethers' unstretched lengths: `"passive"` or `[L1, L2, L3]` (read by hand so
/// that anything else is refused with what was expected, not serde's "did not match any
/// variant").
#[derive(Debug, Clone, Serialize, PartialEq)]
#[serde(untagged)]
pub enum TetherLengths {
    /// `"passive"`: the lengths that put P at p_d in zero wind.
    Keyword(LengthKeyword),
    /// L₁, L₂, L₃ [m].
    Given([f64; 3]),
}

#[derive(Debug, Clone, Copy, Serialize, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum LengthKeyword {
    Passive,
}

impl<'de> Deserialize<'de> for TetherLengths {
    fn deserialize<D: serde::Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        use serde::de::Error;
        let value = serde_json::Value::deserialize(deserializer)?;
        let expected = "expected \"passive\" or three unstretched lengths [L1, L2, L3] in metres";
        match &value {
            serde_json::Value::String(s) if s == "passive" => Ok(Self::Keyword(LengthKeyword::Passive)),
            serde_json::Value::Array(items) if items.len() == 3 => {
                let mut lengths = [0.0; 3];
                for (l, item) in lengths.iter_mut().zip(items) {
                    *l = item
                        .as_f64()
                        .ok_or_else(|| D::Error::custom(format!("{expected}, got {value}")))?;
                }
                Ok(Self::Given(lengths))
            }
            _ => Err(D::Error::custom(format!("{expected}, got {value}"))),
        }
    }
}

impl Default for TetherLengths {
    fn default() -> Self {
        Self::Keyword(LengthKeyword::Passive)
    }
}

/// The rope of the ground tethers and the leash.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct RopeSpec {
    /// d [m].
    pub diameter: f64,
    /// ρ_t [kg/m³].
    pub density: f64,
    /// E [Pa].
    pub elastic_modulus: f64,
    /// ζ_t [-] with `damping_rule` (MODEL.md section 4); give this or `damping_coefficient`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub damping_ratio: Option<f64>,
    #[serde(default)]
    pub damping_rule: DampingRule,
    /// A constant b per element [kg/s] (set B's `T_D = b l̇`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub damping_coefficient: Option<f64>,
    /// C_dn on d l [-].
    pub normal_drag: f64,
    /// C_dt on π d l [-].
    #[serde(default)]
    pub tangential_drag: f64,
    /// Where element drag is evaluated and applied (as the single tether's
    /// `tether.drag_lumping`; NETWORK.md §5.1 asks for `node` before a result that hinges on
    /// the chain's high harmonics is believed).
    #[serde(default)]
    pub drag_lumping: super::case::DragLumping,
    /// Minimum break strength [N]: every line's safety factor is this over its largest
    /// tension (where the thesis gives none, derive it from the fibre's strength, e.g.
    /// Table 4.2's GPa on A_t).
    pub break_strength: f64,
}

#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct LeashSpec {
    /// Unstretched length [m].
    pub length: f64,
    /// n_l.
    #[serde(default = "default_leash_elements")]
    pub elements: usize,
}

#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct PayloadCaseSpec {
    /// m_p [kg].
    pub mass: f64,
    /// D_p [m].
    pub diameter: f64,
    /// C_D,p on π D_p²/4 [-].
    pub drag_coefficient: f64,
    /// Add 0.5ρV_p to its inertia (NETWORK.md §5.2; off by default).
    #[serde(default)]
    pub added_mass: bool,
    /// Add the buoyancy ρgV_p (off by default).
    #[serde(default)]
    pub buoyancy: bool,
}

#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct SphereCaseSpec {
    /// D [m].
    pub diameter: f64,
    /// m, helium excluded [kg].
    pub mass: f64,
    /// B, gross lift net of the helium's weight [N] (NETWORK.md §5.3).
    pub buoyancy: f64,
    /// C_D on π D²/4 [-].
    pub drag_coefficient: f64,
}

/// Every problem of a network section, with its dotted path; `streamlined` when the case's
/// `aerostat` section flies on the leash.
pub fn problems(n: &NetworkCaseSpec, streamlined: bool, c: &mut Rules<Problem>) {
    let at = |k: &str| format!("network.{k}");
    c.positive(&at("focal_length"), n.focal_length);
    c.positive(&at("winch_radius"), n.winch_radius);
    if c.finite(&at("zenith_deg"), n.zenith_deg) && !(0.0..90.0).contains(&n.zenith_deg) {
        c.fail(
            &at("zenith_deg"),
            format!(
                "must be in [0, 90) degrees (0 is the zenith), got {}",
                fmt_num(n.zenith_deg)
            ),
        );
    }
    c.finite(&at("azimuth_deg"), n.azimuth_deg);
    let r = &n.rope;
    c.positive(&at("rope.diameter"), r.diameter);
    c.positive(&at("rope.density"), r.density);
    c.positive(&at("rope.elastic_modulus"), r.elastic_modulus);
    super::validate::rope_wave_speed(c, &at("rope.density"), r.elastic_modulus, r.density);
    match (r.damping_ratio, r.damping_coefficient) {
        (Some(z), None) => c.non_negative(&at("rope.damping_ratio"), z),
        (None, Some(b)) => c.non_negative(&at("rope.damping_coefficient"), b),
        _ => c.fail(
            &at("rope"),
            "give exactly one of `damping_ratio` (ζ_t, with `damping_rule`) and `damping_coefficient` (b, kg/s)",
        ),
    }
    c.non_negative(&at("rope.normal_drag"), r.normal_drag);
    c.non_negative(&at("rope.tangential_drag"), r.tangential_drag);
    c.positive(&at("rope.break_strength"), r.break_strength);
    for (field, elements) in [
        ("tether_elements", n.tether_elements),
        ("leash.elements", n.leash.elements),
    ] {
        if elements == 0 || elements > MAX_ELEMENTS {
            c.fail(&at(field), format!("must be in 1..={MAX_ELEMENTS}, got {elements}"));
        }
    }
    if let TetherLengths::Given(lengths) = &n.tether_lengths {
        for (j, l) in lengths.iter().enumerate() {
            c.positive(&format!("network.tether_lengths.{j}"), *l);
        }
    }
    c.positive(&at("leash.length"), n.leash.length);
    let p = &n.payload;
    c.positive(&at("payload.mass"), p.mass);
    c.positive(&at("payload.diameter"), p.diameter);
    c.non_negative(&at("payload.drag_coefficient"), p.drag_coefficient);
    if let Some(sphere) = &n.sphere {
        c.positive(&at("sphere.diameter"), sphere.diameter);
        c.positive(&at("sphere.mass"), sphere.mass);
        c.positive(&at("sphere.buoyancy"), sphere.buoyancy);
        c.non_negative(&at("sphere.drag_coefficient"), sphere.drag_coefficient);
    }
    match (n.aerostat, n.sphere.is_some(), streamlined) {
        (Some(AerostatKind::Sphere), false, _) => c.fail(
            &at("aerostat"),
            "`sphere` needs the `network.sphere` section (diameter, mass, buoyancy, drag_coefficient)",
        ),
        (Some(AerostatKind::Streamlined), _, false) => c.fail(
            &at("aerostat"),
            "`streamlined` needs the case's top-level `aerostat` section (the streamlined aerostat)",
        ),
        (None, false, false) => c.fail(
            &at("sphere"),
            "required: the aerostat on the leash (or a streamlined `aerostat` section)",
        ),
        _ => {}
    }
}

/// The builder's spec of a validated network case, with ground-tether lengths `lengths`
/// [m] (the case's, or the passive ones a trim found). The case's wind profile blows toward
/// θ_w = `environment.wind.direction_deg` (default 0).
pub fn spec_of(case: &super::case::Case, lengths: [f64; 3]) -> Result<super::network::NetworkSpec, Problem> {
    use super::network::builder::{AerostatSpec as Aerostat, PayloadSpec};
    use super::network::sets::{Environment, PayloadParams, SphereParams, TetherDamping, TetherMaterial};
    use super::network::{Geometry, Pointing};
    use super::point_drag::DragLaw;
    let missing = |field: &str, rule: &str| Problem {
        field: field.into(),
        rule: rule.into(),
    };
    let n = case
        .network
        .as_ref()
        .ok_or_else(|| missing("network", "required: this is not a network case"))?;
    let r = &n.rope;
    let damping = match (r.damping_ratio, r.damping_coefficient) {
        (Some(zeta), None) => TetherDamping::Ratio {
            zeta,
            rule: r.damping_rule,
        },
        (None, Some(b)) => TetherDamping::Constant(b),
        _ => {
            return Err(missing(
                "network.rope",
                "give exactly one of `damping_ratio` and `damping_coefficient`",
            ))
        }
    };
    let payload = PayloadParams {
        diameter: n.payload.diameter,
        mass: n.payload.mass,
        drag_coefficient: n.payload.drag_coefficient,
        source: "case file",
    };
    Ok(super::network::NetworkSpec {
        geometry: Geometry {
            focal_length: n.focal_length,
            winch_radius: n.winch_radius,
        },
        pointing: Pointing::from_degrees(n.zenith_deg, n.azimuth_deg),
        wind_azimuth: case.environment.wind.direction_deg().unwrap_or(0.0).to_radians(),
        wind_profile: (&case.environment.wind).into(),
        tether_lengths: lengths,
        leash_length: n.leash.length,
        tether_elements: n.tether_elements,
        leash_elements: n.leash.elements,
        tether: TetherMaterial {
            name: "case rope",
            diameter: r.diameter,
            density: r.density,
            elastic_modulus: r.elastic_modulus,
            damping,
            break_strength: Some(r.break_strength),
            normal_drag: r.normal_drag,
            tangential_drag: r.tangential_drag,
            drag_lumping: r.drag_lumping,
            source: "case file",
        },
        payload: PayloadSpec {
            added_mass: n.payload.added_mass,
            buoyancy: n.payload.buoyancy,
            ..PayloadSpec::of(&payload)
        },
        aerostat: match (n.kind(case.aerostat.is_some()), &n.sphere, &case.aerostat) {
            (AerostatKind::Sphere, Some(sphere), _) => Aerostat::Sphere {
                drag: DragLaw::Constant(sphere.drag_coefficient),
                params: SphereParams {
                    diameter: sphere.diameter,
                    mass: sphere.mass,
                    buoyancy: sphere.buoyancy,
                    drag_coefficient: sphere.drag_coefficient,
                    source: "case file",
                },
            },
            (AerostatKind::Streamlined, _, Some(streamlined)) => Aerostat::Streamlined(Box::new(streamlined.clone())),
            (kind, _, _) => {
                return Err(missing(
                    "network.aerostat",
                    &format!("`{}`: the case has no such aerostat section", kind.as_str()),
                ))
            }
        },
        environment: Environment {
            air_density: case.environment.air_density,
            kinematic_viscosity: super::network::sets::ENVIRONMENT.kinematic_viscosity,
            gravity: case.environment.gravity,
        },
    })
}
