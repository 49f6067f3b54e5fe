//! Both added-mass forms of a network's streamlined aerostat (MODEL.md section 5.1: the
//! thesis' inertial form `M_e (Rᵀ r̈) = F_B` and the Kirchhoff form on the air-relative
//! velocity), side by side: each form's instability ranges and least-damped mode per wind
//! speed, and whether a light-wind lateral instability appears in one form and not the
//! other.
//!
//! **Contract**: a *light-wind lateral instability* is an instability range that starts at
//! `from` ≤ [`LIGHT_WIND_LIMIT`] of an out-of-plane mode: a mode of the `antisymmetric` or
//! `lateral` block, or of the `full` block whose name says it is out of plane (it contains
//! one of [`LATERAL_WORDS`]). MODEL.md section 13: its margin is small and sensitive to the
//! added-mass form, so where the two forms disagree the report says so and asks for the
//! nonlinear `simulate` to decide. Built from the two sweep records only (no computation).

use serde::{Deserialize, Serialize};

use super::sweep_json::{LeastDampedRecord, RangeRecord, SweepReport};
use crate::linearize::BlockKind;
use crate::model::case::AddedMassForm;

/// A range starting at or below this wind speed [m/s] is a light-wind instability [choice:
/// the low-wind end of the thesis' 1–20 m/s, where the lateral pendulum's margin is small].
pub const LIGHT_WIND_LIMIT: f64 = 8.0;

/// Words of a `full`-block mode name that mark it as out of plane.
pub const LATERAL_WORDS: [&str; 5] = ["cross", "lateral", "outofplane", "yaw", "roll"];

/// One form's results.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FormRecord {
    pub form: AddedMassForm,
    /// The case's own form (the sweep the rest of the report shows).
    pub as_run: bool,
    pub instability_ranges: Vec<RangeRecord>,
    pub least_damped: Vec<LeastDampedRecord>,
    /// The ranges that are light-wind lateral instabilities (module doc).
    pub light_wind_lateral: Vec<RangeRecord>,
}

/// Both forms, the case's first.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct AddedMassForms {
    pub forms: Vec<FormRecord>,
    /// A light-wind lateral instability in one form and not in the other.
    pub differs: bool,
    /// The verdict in words.
    pub statement: String,
}

/// The form's name as in the case file.
pub fn form_name(form: AddedMassForm) -> &'static str {
    match form {
        AddedMassForm::Inertial => "inertial",
        AddedMassForm::Relative => "relative",
    }
}

/// The other form.
pub fn other_form(form: AddedMassForm) -> AddedMassForm {
    match form {
        AddedMassForm::Inertial => AddedMassForm::Relative,
        AddedMassForm::Relative => AddedMassForm::Inertial,
    }
}

/// Whether `r` is a light-wind lateral instability (module doc).
pub fn is_light_wind_lateral(r: &RangeRecord) -> bool {
    let out_of_plane = match r.block {
        BlockKind::Antisymmetric | BlockKind::Lateral => true,
        BlockKind::Full => LATERAL_WORDS.iter().any(|w| r.mode.contains(w)),
        BlockKind::Symmetric | BlockKind::Longitudinal => false,
    };
    out_of_plane && r.from <= LIGHT_WIND_LIMIT
}

fn record(report: &SweepReport, as_run: bool) -> Option<FormRecord> {
    let form = report.case.aerostat.as_ref()?.added_mass.form;
    Some(FormRecord {
        form,
        as_run,
        instability_ranges: report.instability_ranges.clone(),
        least_damped: report.least_damped.clone(),
        light_wind_lateral: report
            .instability_ranges
            .iter()
            .filter(|r| is_light_wind_lateral(r))
            .cloned()
            .collect(),
    })
}

fn ranges(f: &FormRecord) -> String {
    f.light_wind_lateral
        .iter()
        .map(|r| format!("{} {} {}", r.block.as_str(), r.mode, r.describe()))
        .collect::<Vec<_>>()
        .join("; ")
}

impl AddedMassForms {
    /// `run` (the case's form) and `other` (the same sweep in the other form); None unless
    /// both are network cases with a streamlined aerostat.
    pub fn of(run: &SweepReport, other: &SweepReport) -> Option<Self> {
        run.case.network.as_ref()?;
        let (a, b) = (record(run, true)?, record(other, false)?);
        let (name_a, name_b) = (form_name(a.form), form_name(b.form));
        let (la, lb) = (!a.light_wind_lateral.is_empty(), !b.light_wind_lateral.is_empty());
        let statement = match (la, lb) {
            (true, false) | (false, true) => {
                let (yes, no, f) = if la { (name_a, name_b, &a) } else { (name_b, name_a, &b) };
                format!(
                    "A light-wind lateral instability appears in the {yes} added-mass form ({}) and not in the {no} form: the result depends on the added-mass form (MODEL.md section 13); confirm it with the nonlinear `aerostab simulate`.",
                    ranges(f)
                )
            }
            (true, true) => format!(
                "A light-wind lateral instability appears in both added-mass forms ({name_a}: {}; {name_b}: {}); confirm it with the nonlinear `aerostab simulate`.",
                ranges(&a),
                ranges(&b)
            ),
            (false, false) => format!(
                "No light-wind lateral instability (an out-of-plane mode unstable from U ≤ {LIGHT_WIND_LIMIT} m/s) in either added-mass form ({name_a}, {name_b})."
            ),
        };
        Some(Self {
            forms: vec![a, b],
            differs: la != lb,
            statement,
        })
    }
}
