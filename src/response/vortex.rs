//! The steady harmonic response to the spherical aerostat's vortex shedding (RESPONSE.md
//! section 5.3): `F = F₀ sin(ωt) v̂` at the sphere's centre ([`crate::model::vortex`]).
//!
//! ```text
//! y(t) = Re(a e^{jωt}),   a = −j F₀ H_yF(jω),   H_yF = C_x (jωI − A)⁻¹ B_F
//! ```
//!
//! with B_F the state derivative of a unit force along v̂ on the sphere (its velocity rows,
//! `v̂/m_inertial`: the point-mass law of [`crate::model::rhs`]), A the analysis' state
//! matrix and C_x the outputs' mechanical columns. A scalar's amplitude is |a|, its rms
//! |a|/√2; a vector's (the payload's in-plane error) rms is ‖a‖/√2 and its peak
//! `sqrt((‖a‖² + |aᵀa|)/2)`. With turbulence, independent of it:
//! `σ_combined² = σ² + |a|²/2` (section 9).
//!
//! The streamlined aerostat has no vortex forcing; a sphere at U = 0 none either.
//!
//! `aerostab response` adds the response's sensitivity to the tethers' C_dn and n_t
//! (`sensitivity`, [`super::vortex_sensitivity`]; `vortex_shedding.sensitivity = false`
//! leaves it out); a sweep's responses never compute it.

use nalgebra::{Complex, DMatrix, DVector};
use serde::Serialize;

use super::outputs::{Magnitude, Output};
use crate::analysis::Analysis;
use crate::model::topology::BodyDynamics;
pub use crate::model::vortex::VortexSpec;
use crate::model::vortex::{vortex_force, NaturalFrequencyRule, SphereOnLeash, VortexForce, VortexLaw};
use crate::model::{Case, Model};

/// One output's harmonic amplitude.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct HarmonicOutput {
    pub name: String,
    pub unit: &'static str,
    /// |a| (a vector's: its peak).
    pub amplitude: f64,
    /// |a|/√2 (a vector's ‖a‖/√2).
    pub rms: f64,
    /// arg a [deg] (None for a vector).
    pub phase_deg: Option<f64>,
}

/// The vortex response at one wind speed.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct VortexResponse {
    pub force: VortexForce,
    pub law: VortexLaw,
    pub natural_frequency_rule: NaturalFrequencyRule,
    /// Which mass and length eq. 2.5 took, in words.
    pub note: String,
    pub outputs: Vec<HarmonicOutput>,
    pub magnitudes: Vec<HarmonicOutput>,
    /// The response re-trimmed and re-linearized with the tethers' C_dn and n_t varied
    /// (the `response` command only; [`super::vortex_sensitivity`]).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub sensitivity: Option<Vec<super::vortex_sensitivity::SensitivityRow>>,
}

impl VortexResponse {
    /// The force in words after its law (the text and HTML reports' line): F₀, ω and f, V_R,
    /// f/f_n, f_n and what eq. 2.5 took, and a note when Table 2.7's last row was held.
    pub fn force_sentence(&self) -> String {
        let f = &self.force;
        let fmt = crate::format::fmt_num;
        format!(
            "F₀ = {} N across the wind at ω = {} rad/s (f = {} Hz), V_R = {}, f/f_n = {}, f_n = {} Hz ({}){}",
            fmt(f.amplitude),
            fmt(f.omega),
            fmt(f.omega / (2.0 * std::f64::consts::PI)),
            fmt(f.reduced_velocity),
            fmt(f.frequency_ratio),
            fmt(f.natural_frequency),
            self.note,
            if f.beyond_table {
                "; beyond Table 2.7's last row: its values held"
            } else {
                ""
            }
        )
    }
}

/// The sphere of a network case flying on its leash, as eq. 2.5 sees it.
fn sphere_of(case: &Case, model: &Model) -> Option<(usize, SphereOnLeash)> {
    let n = case.network.as_ref()?;
    let sphere = n.sphere.as_ref()?;
    let body = model.bodies().iter().position(|b| b.name == "aerostat")?;
    matches!(model.bodies()[body].dynamics, BodyDynamics::Point(_)).then_some((
        body,
        SphereOnLeash {
            diameter: sphere.diameter,
            mass: sphere.mass,
            buoyancy: sphere.buoyancy,
            leash_length: n.leash.length,
        },
    ))
}

/// B_F: the state derivative of a unit force along v̂ (horizontal, across the mean wind) on
/// the sphere of `case` (None: no sphere flying on a leash).
pub fn forcing_input(case: &Case, model: &Model) -> Option<Vec<f64>> {
    let (body, _) = sphere_of(case, model)?;
    let across = crate::model::gust::wind_axes(&model.wind.direction())[1];
    crate::model::rhs::point_force_input(model, body, &across)
}

/// The vortex response of `case` at the analysis' trim (None: no sphere, U = 0, disabled,
/// or no force at this speed).
pub fn vortex_response(
    case: &Case,
    model: &Model,
    analysis: &Analysis,
    outputs: &[Output],
    magnitudes: &[Magnitude],
    c: &DMatrix<f64>,
) -> Option<VortexResponse> {
    let spec = case.vortex_shedding.unwrap_or_default();
    if spec.disabled || analysis.wind_speed <= 0.0 {
        return None;
    }
    let (_, sphere) = sphere_of(case, model)?;
    let force = vortex_force(
        &sphere,
        model.rho,
        model.gravity,
        analysis.wind_speed,
        spec.law,
        spec.natural_frequency,
    )?;
    if force.amplitude <= 0.0 {
        return None;
    }
    let a = &analysis.state_matrix.a;
    let n = a.nrows();
    let b_f = forcing_input(case, model)?;
    let jw = Complex::new(0.0, force.omega);
    let shifted = DMatrix::from_fn(n, n, |i, j| {
        let d = if i == j { jw } else { Complex::new(0.0, 0.0) };
        d - Complex::new(a[(i, j)], 0.0)
    });
    let rhs = DVector::from_fn(n, |i, _| Complex::new(b_f[i], 0.0));
    let x = shifted.lu().solve(&rhs)?;
    let scale = Complex::new(0.0, -force.amplitude);
    let amplitude: Vec<Complex<f64>> = (0..outputs.len())
        .map(|k| scale * (0..n).map(|j| x[j] * c[(k, j)]).sum::<Complex<f64>>())
        .collect();
    let harmonic = outputs
        .iter()
        .zip(&amplitude)
        .map(|(o, a)| HarmonicOutput {
            name: o.name.clone(),
            unit: o.unit,
            amplitude: a.norm(),
            rms: a.norm() / std::f64::consts::SQRT_2,
            phase_deg: Some(a.arg().to_degrees()),
        })
        .collect();
    let vectors = magnitudes
        .iter()
        .map(|m| {
            let norm2: f64 = m.components.iter().map(|&k| amplitude[k].norm_sqr()).sum();
            let ata: Complex<f64> = m.components.iter().map(|&k| amplitude[k] * amplitude[k]).sum();
            HarmonicOutput {
                name: m.name.clone(),
                unit: m.unit,
                amplitude: ((norm2 + ata.norm()) / 2.0).sqrt(),
                rms: (norm2 / 2.0).sqrt(),
                phase_deg: None,
            }
        })
        .collect();
    Some(VortexResponse {
        force,
        law: spec.law,
        natural_frequency_rule: spec.natural_frequency,
        note: format!(
            "f_n of eq. 2.5 with m = {} kg{} and the unstretched leash L = {} m",
            crate::format::fmt_num(sphere.mass),
            match spec.natural_frequency {
                NaturalFrequencyRule::Mass => " alone (no added mass, no lumped leash mass)",
                NaturalFrequencyRule::WithAddedMass => " + 0.5ρV",
            },
            crate::format::fmt_num(sphere.leash_length)
        ),
        outputs: harmonic,
        magnitudes: vectors,
        sensitivity: None,
    })
}
