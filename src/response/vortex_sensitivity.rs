//! The vortex response's sensitivity to the ground tethers' normal drag coefficient C_dn and
//! element count n_t (RESPONSE.md section 5.3 [choice]: the set-B tethers' first transverse
//! harmonic lies within a few per cent of the shedding frequency, so the response may be
//! resonant and hang on what sets that harmonic's frequency and damping).
//!
//! **Variants** ([`variants`]): the nominal case; C_dn × [`C_DN_FACTORS`] (the case's rope
//! `network.rope.normal_drag`, which is the ground tethers' and the leash's alike: a case has
//! one rope); n_t halved (at least [`MIN_TETHER_ELEMENTS`]) and doubled (at most
//! [`MAX_TETHER_ELEMENTS`]), the leash's n_l kept. A variant equal to the nominal is not
//! repeated. Each variant is a copy of the case, checked like a file
//! ([`crate::model::validate`]), re-trimmed and re-linearized by the library's own pipeline
//! ([`crate::trim::system::model_of`], [`crate::analysis::analyze`]), and its harmonic
//! response computed as the nominal's ([`super::vortex::vortex_response`], the output rows C
//! from the variant's model without gust states: the mechanical columns are all the
//! harmonic response reads).
//!
//! **Row** ([`SensitivityRow`]): the forcing's ω [rad/s] and F₀ [N] — they follow from U and
//! f_n alone (eq. 2.5: the sphere and the leash length), so they are the same in every row —,
//! the harmonic amplitudes of `aerostat.y` [m], `payload.out_of_plane` [m] and the peak of
//! `payload.in_plane` [m], the ground tethers' tensions `tether<j>.tension` [N] (amplitude,
//! rms and phase), and the mode nearest the forcing: the oscillatory mode (ω_d > 0) of a
//! block the force excites (‖Qᵀ B_F‖ > [`EXCITED`] ‖B_F‖ for the block's basis Q) with the
//! least |ω_d − ω| (then the name), with its ω_d, ω_n, ζ and detuning (ω − ω_d)/ω_d.
//!
//! **Outcomes**: the nominal row is the nominal response's own values (never recomputed). A
//! variant without a response — an invalid case, no trim, a refused linearization, a mode not
//! damped (the harmonic response is not steady), a singular jωI − A or a non-finite
//! amplitude — records why in `failure` (its values null) and the report goes on; the
//! variants' runs never touch the nominal results.

use rayon::prelude::*;
use serde::Serialize;

use super::outputs;
use super::vortex::{forcing_input, vortex_response, HarmonicOutput, VortexResponse};
use crate::analysis::payload::focal_frame;
use crate::analysis::{analyze, Analysis};
use crate::linearize::BlockKind;
use crate::model::{validate, Case, Model};

/// The factors applied to the nominal C_dn.
pub const C_DN_FACTORS: [f64; 2] = [0.8, 1.25];
/// The fewest tether elements a variant takes (a chain of one element has no transverse
/// harmonic).
pub const MIN_TETHER_ELEMENTS: usize = 2;
/// The most tether elements a variant takes (`converge`'s largest default count).
pub const MAX_TETHER_ELEMENTS: usize = 80;
/// A block is excited when its basis keeps more than this fraction of ‖B_F‖.
pub const EXCITED: f64 = 1e-9;

/// What a row varies.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Varied {
    Nominal,
    NormalDrag,
    TetherElements,
}

impl Varied {
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Nominal => "nominal",
            Self::NormalDrag => "normal_drag",
            Self::TetherElements => "tether_elements",
        }
    }
}

/// One variant of the case.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Variant {
    pub varied: Varied,
    /// C_dn / the case's C_dn.
    pub c_dn_factor: f64,
    /// The variant's C_dn [-].
    pub c_dn: f64,
    /// The variant's n_t.
    pub tether_elements: usize,
}

impl Variant {
    /// `nominal`, `C_dn × 0.8`, `n_t = 40`.
    pub fn label(&self) -> String {
        match self.varied {
            Varied::Nominal => "nominal".into(),
            Varied::NormalDrag => format!("C_dn × {}", crate::format::fmt_num(self.c_dn_factor)),
            Varied::TetherElements => format!("n_t = {}", self.tether_elements),
        }
    }
}

/// The mode nearest the forcing frequency.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct NearestMode {
    pub name: String,
    pub block: BlockKind,
    /// Im λ [rad/s].
    pub omega_d: f64,
    /// |λ| [rad/s].
    pub omega_n: f64,
    pub zeta: Option<f64>,
    /// (ω − ω_d)/ω_d [-].
    pub detuning: f64,
}

/// One variant's vortex response, or why there is none.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SensitivityRow {
    #[serde(flatten)]
    pub variant: Variant,
    /// ω [rad/s].
    pub omega: Option<f64>,
    /// F₀ [N].
    pub force: Option<f64>,
    /// |a| of `aerostat.y` [m].
    pub aerostat_y: Option<f64>,
    /// |a| of `payload.out_of_plane` [m].
    pub payload_out_of_plane: Option<f64>,
    /// The peak of `payload.in_plane` [m].
    pub payload_in_plane_peak: Option<f64>,
    /// The ground tethers' `tether<j>.tension` [N], in order.
    pub tensions: Vec<HarmonicOutput>,
    pub nearest_mode: Option<NearestMode>,
    /// Why the variant has no response (null when it has one).
    pub failure: Option<String>,
}

/// The variants of `case` (none without a network): the nominal first, then C_dn, then n_t.
pub fn variants(case: &Case) -> Vec<Variant> {
    let Some(n) = case.network.as_ref() else {
        return vec![];
    };
    let (c_dn, n_t) = (n.rope.normal_drag, n.tether_elements);
    let mut list = vec![Variant {
        varied: Varied::Nominal,
        c_dn_factor: 1.0,
        c_dn,
        tether_elements: n_t,
    }];
    for factor in C_DN_FACTORS {
        list.push(Variant {
            varied: Varied::NormalDrag,
            c_dn_factor: factor,
            c_dn: c_dn * factor,
            tether_elements: n_t,
        });
    }
    for elements in [(n_t / 2).max(MIN_TETHER_ELEMENTS), (2 * n_t).min(MAX_TETHER_ELEMENTS)] {
        if elements != n_t && !list.iter().any(|v| v.tether_elements == elements) {
            list.push(Variant {
                varied: Varied::TetherElements,
                c_dn_factor: 1.0,
                c_dn,
                tether_elements: elements,
            });
        }
    }
    list
}

/// The case of a variant (C_dn and n_t set), checked like a file.
pub fn variant_case(case: &Case, v: &Variant) -> Result<Case, String> {
    let mut varied = case.clone();
    let n = varied.network.as_mut().ok_or("not a network case")?;
    n.rope.normal_drag = v.c_dn;
    n.tether_elements = v.tether_elements;
    let problems = validate::problems(&varied);
    if problems.is_empty() {
        Ok(varied)
    } else {
        let list: Vec<String> = problems.iter().map(ToString::to_string).collect();
        Err(format!("the variant case is invalid: {}", list.join("; ")))
    }
}

/// The mode of `analysis` nearest ω among the blocks `b_f` excites.
pub fn nearest_mode(analysis: &Analysis, b_f: &[f64], omega: f64) -> Option<NearestMode> {
    let n = b_f.len();
    let force = nalgebra::DVector::from_column_slice(b_f);
    let norm = force.norm();
    analysis
        .blocks
        .iter()
        .filter(|b| (b.basis.columns(n).transpose() * &force).norm() > EXCITED * norm)
        .flat_map(|b| b.modes.iter())
        .filter(|m| m.metrics.omega_d > 0.0)
        .min_by(|a, b| {
            (a.metrics.omega_d - omega)
                .abs()
                .total_cmp(&(b.metrics.omega_d - omega).abs())
                .then_with(|| a.name.cmp(&b.name))
        })
        .map(|m| NearestMode {
            name: m.name.clone(),
            block: m.block,
            omega_d: m.metrics.omega_d,
            omega_n: m.metrics.omega_n,
            zeta: m.metrics.zeta,
            detuning: (omega - m.metrics.omega_d) / m.metrics.omega_d,
        })
}

/// The row of a computed vortex response.
pub fn row_of(variant: Variant, v: &VortexResponse, analysis: &Analysis, b_f: &[f64]) -> SensitivityRow {
    let amplitude = |name: &str| {
        v.outputs
            .iter()
            .chain(&v.magnitudes)
            .find(|o| o.name == name)
            .map(|o| o.amplitude)
    };
    SensitivityRow {
        variant,
        omega: Some(v.force.omega),
        force: Some(v.force.amplitude),
        aerostat_y: amplitude("aerostat.y"),
        payload_out_of_plane: amplitude("payload.out_of_plane"),
        payload_in_plane_peak: amplitude("payload.in_plane"),
        tensions: v
            .outputs
            .iter()
            .filter(|o| o.name.starts_with("tether") && o.name.ends_with(".tension"))
            .cloned()
            .collect(),
        nearest_mode: nearest_mode(analysis, b_f, v.force.omega),
        failure: None,
    }
}

fn failed(variant: Variant, why: String) -> SensitivityRow {
    SensitivityRow {
        variant,
        omega: None,
        force: None,
        aerostat_y: None,
        payload_out_of_plane: None,
        payload_in_plane_peak: None,
        tensions: vec![],
        nearest_mode: None,
        failure: Some(why),
    }
}

/// One variant's row at wind speed `u`, computed from scratch.
pub fn run_variant(case: &Case, u: f64, variant: Variant) -> SensitivityRow {
    match vortex_of(case, u, &variant) {
        Ok(row) => row,
        Err(why) => failed(variant, why),
    }
}

fn vortex_of(case: &Case, u: f64, variant: &Variant) -> Result<SensitivityRow, String> {
    let case = variant_case(case, variant)?;
    let model = crate::trim::system::model_of(&case).map_err(|e| e.to_string())?;
    let analysis = analyze(&model, u, &case.settings).map_err(|e| e.to_string())?;
    if let Some(super::Status::NotStationary {
        mode,
        block,
        stability,
        sigma,
        ..
    }) = super::undamped_mode(&analysis)
    {
        return Err(format!(
            "mode {mode} ({} block) is {} (σ = {} 1/s): no steady harmonic response",
            block.as_str(),
            stability.as_str(),
            crate::format::fmt_num(sigma)
        ));
    }
    let focal = focal_frame(&case);
    let (list, magnitudes) = outputs::outputs(&model, focal.as_ref());
    let (mut means, mut c) = outputs::linearize_outputs(
        &model,
        &analysis.damping,
        u,
        &list,
        &analysis.trim.state,
        &case.settings.linearize,
    );
    outputs::rate_rows(&list, &mut means, &mut c, &analysis.state_matrix.a, None, 0.0);
    let b_f = forcing_input(&case, &model).ok_or("no sphere on a leash")?;
    let v = vortex_response(&case, &model, &analysis, &list, &magnitudes, &c)
        .ok_or("no harmonic response (no force at this speed, or jωI − A is singular)")?;
    let row = row_of(*variant, &v, &analysis, &b_f);
    let mut values: Vec<f64> = [row.aerostat_y, row.payload_out_of_plane, row.payload_in_plane_peak]
        .into_iter()
        .flatten()
        .collect();
    values.extend(row.tensions.iter().map(|t| t.amplitude));
    if values.iter().any(|x| !x.is_finite()) {
        return Err("a harmonic amplitude is not finite".into());
    }
    Ok(row)
}

/// The sensitivity rows of the nominal response `nominal` of `case` (its `model` and
/// `analysis`): the nominal row from `nominal` itself, every other variant computed
/// (in parallel, collected in order). Empty without a network or a forcing input.
pub fn sensitivity(case: &Case, model: &Model, analysis: &Analysis, nominal: &VortexResponse) -> Vec<SensitivityRow> {
    let Some(b_f) = forcing_input(case, model) else {
        return vec![];
    };
    let u = analysis.wind_speed;
    variants(case)
        .into_par_iter()
        .map(|v| match v.varied {
            Varied::Nominal => row_of(v, nominal, analysis, &b_f),
            _ => run_variant(case, u, v),
        })
        .collect()
}

/// Add the sensitivity to `response`'s vortex response, when it has one and the case asks
/// for it (`vortex_shedding.sensitivity`, default true).
pub fn attach(case: &Case, model: &Model, analysis: &Analysis, response: &mut super::Response) {
    let wanted = case.vortex_shedding.unwrap_or_default().sensitivity;
    if let (true, Some(v)) = (wanted, response.vortex.as_mut()) {
        let rows = sensitivity(case, model, analysis, v);
        v.sensitivity = (!rows.is_empty()).then_some(rows);
    }
}
