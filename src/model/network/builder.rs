//! The tri-tethered system as a [`Model`] (NETWORK.md section 2): three ground tethers,
//! the payload P at their confluence, a leash from P to the aerostat: a sphere (sets A, B)
//! or MODEL.md's streamlined aerostat (set C).
//!
//! - Lines, in state order (NETWORK.md section 9): `tether1`, `tether2`, `tether3` (each from
//!   its winch anchor p_wj, bottom, to P, top; `n_t` elements), `leash` (P, bottom, to the
//!   aerostat, top; `n_l` elements). All are the same rope.
//! - Bodies: `payload` (P), a point mass, and `aerostat`: a point mass (the sphere) or a
//!   rigid body (the streamlined aerostat, 12 states; names `tether2.node7.y`, `payload.x`,
//!   `aerostat.vz`, `aerostat.theta`).
//! - Lumped masses (MODEL.md section 4): P carries m_p plus half of each of the four
//!   elements meeting there; the aerostat (either kind) m plus the leash's top half-element.
//! - P: weight, drag `C_D,p` on `π D_p²/4` (constant, or Morrison's law), optional added mass
//!   0.5ρV_p and buoyancy ρgV_p (off by default, §5.2). The sphere: weight, lift B (net of
//!   helium), drag on `π D²/4`, inertia `m_e = m + 0.5ρV` plus its lumped half-element
//!   (§5.3, §6.2). The streamlined aerostat: MODEL.md section 5 ([`super::streamlined`]),
//!   the leash's top at its r₁ = (x_l, 0, z_l), heading θ_w + π in [`Network::straight_state`].
//! - Wind: the profile blowing toward θ_w, `w̄(z) = U(z)(cos θ_w, sin θ_w, 0)`.
//! - Damping: set B's constant b or set C's ζ rule, per element ([`Network::element_damping`]).

use nalgebra::Vector3;

use super::error::NetworkError;
use super::geometry::{Geometry, Pointing};
use super::sets::{Environment, ParameterSet, PayloadParams, SphereParams, TetherDamping, TetherMaterial};
use super::streamlined;
use crate::model::attachment::zero_wind_pitch;
use crate::model::case::{self, DampingRule, TetherSpec};
use crate::model::frames::body_to_inertial;
use crate::model::loads::loads;
use crate::model::params::{Model, Tether};
use crate::model::point_drag::{DragLaw, PointDrag};
use crate::model::state::{EULER, POSITION};
use crate::model::topology::{Body, BodyDynamics, End, Line, PointMass};
use crate::model::wind::{Wind, WindProfile};
use crate::model::ElementDamping;

/// Element counts [choice, NETWORK.md section 2]: n_t = 20, n_l = 5.
pub const TETHER_ELEMENTS: usize = 20;
pub const LEASH_ELEMENTS: usize = 5;

/// The strain limit of the ropes' linear law (MODEL.md's default, HMPE fibre).
const STRAIN_LIMIT: f64 = 0.04;

/// Line indices.
pub const TETHERS: [usize; 3] = [0, 1, 2];
pub const LEASH: usize = 3;
/// Body indices.
pub const PAYLOAD: usize = 0;
pub const AEROSTAT: usize = 1;

/// The payload P.
#[derive(Debug, Clone, PartialEq)]
pub struct PayloadSpec {
    pub params: PayloadParams,
    /// Its drag law; `DragLaw::Constant(params.drag_coefficient)` by default.
    pub drag: DragLaw,
    /// Add 0.5ρV_p to its inertia (off by default).
    pub added_mass: bool,
    /// Add the buoyancy ρgV_p (off by default).
    pub buoyancy: bool,
}

impl PayloadSpec {
    pub fn of(params: &PayloadParams) -> Self {
        Self {
            params: params.clone(),
            drag: DragLaw::Constant(params.drag_coefficient),
            added_mass: false,
            buoyancy: false,
        }
    }
}

/// The aerostat at the leash's top.
#[derive(Debug, Clone, PartialEq)]
pub enum AerostatSpec {
    /// A point mass (§2.1, §5.3), with its drag law (`Constant(params.drag_coefficient)`
    /// by default).
    Sphere { params: SphereParams, drag: DragLaw },
    /// MODEL.md's streamlined aerostat (a case's `aerostat` section; set C's is
    /// [`streamlined::set_c_aerostat`]), a rigid body with the leash at its attachment r₁.
    Streamlined(Box<case::AerostatSpec>),
}

/// Everything the builder needs, in SI units and radians.
#[derive(Debug, Clone, PartialEq)]
pub struct NetworkSpec {
    pub geometry: Geometry,
    pub pointing: Pointing,
    /// θ_w, the azimuth the mean wind blows toward [rad].
    pub wind_azimuth: f64,
    pub wind_profile: WindProfile,
    /// Unstretched L_j of tethers 1, 2, 3 [m].
    pub tether_lengths: [f64; 3],
    /// Unstretched leash length [m].
    pub leash_length: f64,
    pub tether_elements: usize,
    pub leash_elements: usize,
    /// The rope of the tethers and the leash.
    pub tether: TetherMaterial,
    pub payload: PayloadSpec,
    pub aerostat: AerostatSpec,
    pub environment: Environment,
}

impl NetworkSpec {
    /// A parameter set's geometry, rope and payload with `aerostat`; uniform wind, the
    /// default element counts and drag laws.
    fn with_aerostat(
        set: &ParameterSet,
        aerostat: AerostatSpec,
        pointing: Pointing,
        wind_azimuth: f64,
        tether_lengths: [f64; 3],
    ) -> Self {
        Self {
            geometry: set.geometry,
            pointing,
            wind_azimuth,
            wind_profile: WindProfile::Uniform,
            tether_lengths,
            leash_length: set.leash_length,
            tether_elements: TETHER_ELEMENTS,
            leash_elements: LEASH_ELEMENTS,
            tether: set.tether.clone(),
            payload: PayloadSpec::of(&set.payload),
            aerostat,
            environment: set.environment,
        }
    }

    /// A parameter set with a sphere, pointing, wind direction and tether lengths; uniform
    /// wind, the default element counts and drag laws.
    pub fn of_set(
        set: &ParameterSet,
        pointing: Pointing,
        wind_azimuth: f64,
        tether_lengths: [f64; 3],
    ) -> Result<Self, NetworkError> {
        let sphere = set.sphere.clone().ok_or(NetworkError::NoSphere { set: set.name })?;
        let aerostat = AerostatSpec::Sphere {
            drag: DragLaw::Constant(sphere.drag_coefficient),
            params: sphere,
        };
        Ok(Self::with_aerostat(
            set,
            aerostat,
            pointing,
            wind_azimuth,
            tether_lengths,
        ))
    }

    /// A parameter set's geometry, rope and payload with the streamlined aerostat `aerostat`
    /// (set C: [`streamlined::set_c_aerostat`]); uniform wind, the default element counts
    /// and drag laws.
    pub fn streamlined(
        set: &ParameterSet,
        aerostat: case::AerostatSpec,
        pointing: Pointing,
        wind_azimuth: f64,
        tether_lengths: [f64; 3],
    ) -> Self {
        let aerostat = AerostatSpec::Streamlined(Box::new(aerostat));
        Self::with_aerostat(set, aerostat, pointing, wind_azimuth, tether_lengths)
    }

    /// The heading of a streamlined aerostat's trim, ψ₀ = θ_w + π: the nose into the wind
    /// (NETWORK.md section 1; at U = 0 the heading the trim starts from, §8) [rad].
    pub fn trim_heading(&self) -> f64 {
        self.wind_azimuth + std::f64::consts::PI
    }

    /// p_d of the spec's pointing [m].
    pub fn desired_position(&self) -> Vector3<f64> {
        self.geometry.desired_position(&self.pointing)
    }
}

/// The built system: its model and what the model does not hold.
#[derive(Debug, Clone)]
pub struct Network {
    pub model: Model,
    pub spec: NetworkSpec,
}

fn positive(field: &'static str, value: f64) -> Result<f64, NetworkError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(NetworkError::Invalid {
            field,
            value,
            rule: "must be finite and positive",
        })
    }
}

fn drag(field: &'static str, diameter: f64, law: DragLaw) -> Result<PointDrag, NetworkError> {
    PointDrag::new(diameter, law).map_err(|source| NetworkError::Drag { field, source })
}

/// The rope of a line of `length` and `elements`.
fn rope(m: &TetherMaterial, length: f64, elements: usize) -> Tether {
    let (damping_ratio, damping_rule) = match m.damping {
        TetherDamping::Constant(_) => (0.0, DampingRule::TrimTension),
        TetherDamping::Ratio { zeta, rule } => (zeta, rule),
    };
    let constant_damping = match m.damping {
        TetherDamping::Constant(b) => Some(b),
        TetherDamping::Ratio { .. } => None,
    };
    let tether = Tether::from_spec(&TetherSpec {
        length,
        elements,
        diameter: m.diameter,
        density: m.density,
        elastic_modulus: m.elastic_modulus,
        damping_ratio,
        damping_rule,
        drag_lumping: m.drag_lumping,
        normal_drag: m.normal_drag,
        tangential_drag: m.tangential_drag,
        // No MBL given (sets A, B): no finite safety factor.
        break_strength: m.break_strength.unwrap_or(f64::INFINITY),
        strain_limit: STRAIN_LIMIT,
    });
    Tether {
        constant_damping,
        ..tether
    }
}

impl Network {
    /// Build the model of `spec`; every number is checked where it enters.
    pub fn build(spec: &NetworkSpec) -> Result<Self, NetworkError> {
        let env = &spec.environment;
        let rho = positive("environment.air_density", env.air_density)?;
        let g = positive("environment.gravity", env.gravity)?;
        positive("geometry.focal_length", spec.geometry.focal_length)?;
        positive("geometry.winch_radius", spec.geometry.winch_radius)?;
        for (field, v) in [
            ("pointing.zenith", spec.pointing.zenith),
            ("pointing.azimuth", spec.pointing.azimuth),
            ("wind_azimuth", spec.wind_azimuth),
        ] {
            if !v.is_finite() {
                return Err(NetworkError::Invalid {
                    field,
                    value: v,
                    rule: "must be finite",
                });
            }
        }
        const LENGTH_FIELDS: [&str; 3] = ["tether_lengths[0]", "tether_lengths[1]", "tether_lengths[2]"];
        for (field, &l) in LENGTH_FIELDS.iter().zip(&spec.tether_lengths) {
            positive(field, l)?;
        }
        positive("leash_length", spec.leash_length)?;
        for (field, n) in [
            ("tether_elements", spec.tether_elements),
            ("leash_elements", spec.leash_elements),
        ] {
            if n == 0 {
                return Err(NetworkError::Invalid {
                    field,
                    value: 0.0,
                    rule: "must be at least 1",
                });
            }
        }
        let m = &spec.tether;
        positive("tether.diameter", m.diameter)?;
        positive("tether.density", m.density)?;
        positive("tether.elastic_modulus", m.elastic_modulus)?;
        match m.damping {
            TetherDamping::Constant(b) | TetherDamping::Ratio { zeta: b, .. } if !(b.is_finite() && b >= 0.0) => {
                return Err(NetworkError::Invalid {
                    field: "tether.damping",
                    value: b,
                    rule: "must be finite and not negative",
                })
            }
            _ => {}
        }

        let tethers: Vec<Tether> = spec
            .tether_lengths
            .iter()
            .map(|&l| rope(m, l, spec.tether_elements))
            .collect();
        let leash = rope(m, spec.leash_length, spec.leash_elements);

        let p = &spec.payload;
        let d_p = positive("payload.diameter", p.params.diameter)?;
        let m_p = positive("payload.mass", p.params.mass)?;
        let v_p = std::f64::consts::PI * d_p.powi(3) / 6.0;
        let payload = PointMass {
            mass: m_p,
            lumped_mass: m_p + tethers.iter().map(|t| t.node_mass / 2.0).sum::<f64>() + leash.node_mass / 2.0,
            buoyancy: if p.buoyancy { rho * g * v_p } else { 0.0 },
            added_mass: if p.added_mass { 0.5 * rho * v_p } else { 0.0 },
            // Gust inertia follows the added-mass option: P is a fluid body only with it.
            displaced_mass: if p.added_mass { rho * v_p } else { 0.0 },
            drag: Some(drag("payload.drag", d_p, p.drag)?),
        };
        let (aerostat, attachment) = match &spec.aerostat {
            AerostatSpec::Sphere { params: s, drag: law } => {
                let d_s = positive("aerostat.diameter", s.diameter)?;
                let m_s = positive("aerostat.mass", s.mass)?;
                let sphere = PointMass {
                    mass: m_s,
                    lumped_mass: m_s + leash.node_mass / 2.0,
                    buoyancy: positive("aerostat.buoyancy", s.buoyancy)?,
                    added_mass: s.added_mass(rho),
                    displaced_mass: rho * s.volume(),
                    drag: Some(drag("aerostat.drag", d_s, *law)?),
                };
                (BodyDynamics::Point(sphere), Vector3::zeros())
            }
            AerostatSpec::Streamlined(a) => {
                let body = streamlined::derive(a, rho, g, leash.node_mass / 2.0)?;
                let r1 = body.attachment;
                (BodyDynamics::Rigid(Box::new(body)), r1)
            }
        };
        let bodies = vec![
            Body {
                name: "payload".into(),
                dynamics: BodyDynamics::Point(payload),
            },
            Body {
                name: "aerostat".into(),
                dynamics: aerostat,
            },
        ];
        let at = |body: usize| End::Body {
            body,
            point: if body == AEROSTAT { attachment } else { Vector3::zeros() },
        };
        let mut lines: Vec<Line> = tethers
            .into_iter()
            .enumerate()
            .map(|(j, tether)| Line {
                name: format!("tether{}", j + 1),
                tether,
                bottom: End::Anchor(spec.geometry.winch(j)),
                top: at(PAYLOAD),
            })
            .collect();
        lines.push(Line {
            name: "leash".into(),
            tether: leash,
            bottom: at(PAYLOAD),
            top: at(AEROSTAT),
        });
        let wind = Wind::toward_azimuth(spec.wind_profile, spec.wind_azimuth);
        let model = Model::new(rho, g, wind, bodies, lines)?;
        Ok(Self {
            model,
            spec: spec.clone(),
        })
    }

    /// The position of body `body` in state `x` [m].
    pub fn body_position(&self, body: usize, x: &[f64]) -> Vector3<f64> {
        let k = self.model.layout().body(body) + POSITION;
        Vector3::new(x[k], x[k + 1], x[k + 2])
    }

    /// P's position in state `x` [m].
    pub fn payload_position(&self, x: &[f64]) -> Vector3<f64> {
        self.body_position(PAYLOAD, x)
    }

    /// A state at rest with every line straight: the tethers from their winches to
    /// `payload`, the leash vertical up to the aerostat (its attachment point) at its
    /// unstretched length above. A streamlined aerostat heads θ_w + π at its eq. 2.9 pitch
    /// (exact at zero wind: the vertical leash pulls F_b − m_a g).
    pub fn straight_state(&self, payload: &Vector3<f64>) -> Vec<f64> {
        let layout = self.model.layout();
        let mut x = vec![0.0; layout.len()];
        let aerostat = payload + Vector3::new(0.0, 0.0, self.spec.leash_length);
        if let BodyDynamics::Rigid(a) = &self.model.bodies()[AEROSTAT].dynamics {
            let pull = a.buoyancy - a.lumped_mass * self.model.gravity;
            let r1 = a.attachment;
            let c = a.centre_of_buoyancy;
            let theta = zero_wind_pitch(r1.x, r1.z, a.buoyancy, c.x, c.z, pull);
            let psi = self.spec.trim_heading();
            let k = layout.body(AEROSTAT);
            x[k + EULER + 1] = theta;
            x[k + EULER + 2] = psi;
            let centre = aerostat - body_to_inertial(0.0, theta, psi) * r1;
            x[k + POSITION..k + POSITION + 3].copy_from_slice(centre.as_slice());
        }
        for (l, line) in self.model.lines().iter().enumerate() {
            let (bottom, top) = match line.bottom {
                End::Anchor(w) => (w, *payload),
                End::Body { .. } => (*payload, aerostat),
            };
            let n = line.elements();
            for i in 1..n {
                let p = bottom + (top - bottom) * (i as f64 / n as f64);
                let k = layout.line_node(l, i);
                x[k..k + 3].copy_from_slice(p.as_slice());
            }
        }
        let k = layout.body(PAYLOAD) + POSITION;
        x[k..k + 3].copy_from_slice(payload.as_slice());
        if !self.model.bodies()[AEROSTAT].is_rigid() {
            let k = layout.body(AEROSTAT) + POSITION;
            x[k..k + 3].copy_from_slice(aerostat.as_slice());
        }
        x
    }

    /// Every element's elastic tension k(l − ℓ₀) at state `x` (no damping term), per line [N].
    pub fn element_tensions(&self, x: &[f64]) -> Vec<Vec<f64>> {
        let l = loads(&self.model, &ElementDamping::none(self.model.total_elements()), 0.0, x);
        l.lines
            .iter()
            .map(|line| line.elements.iter().map(|e| e.tension).collect())
            .collect()
    }

    /// The tension of tether j's (0, 1, 2) top element, at P [N]; `tensions` as from
    /// [`Self::element_tensions`].
    pub fn tension_at_payload(&self, tensions: &[Vec<f64>], j: usize) -> f64 {
        *tensions[TETHERS[j]].last().expect("a line has elements")
    }

    /// Every element's damping b [kg/s], line after line: the rope's constant b, or its ζ
    /// rule with the trim tensions `tensions` (per line, [`Self::element_tensions`]).
    pub fn element_damping(&self, tensions: &[Vec<f64>]) -> ElementDamping {
        let g = self.model.gravity;
        ElementDamping(
            self.model
                .lines()
                .iter()
                .zip(tensions)
                .flat_map(|(line, t)| ElementDamping::at_trim(&line.tether, g, t).0)
                .collect(),
        )
    }
}
