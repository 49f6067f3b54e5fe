//! Engineering summary of a trim: where the aerostat flies, how hard the tether pulls,
//! and whether the point is inside the model's validity (fins unstalled, tether taut,
//! blow-down below 60°, tension below the break strength, strain below the material's
//! limit: [`super::warning`]).

use serde::Serialize;

use super::warning::{ValidityWarning, WarningKind};
use super::Trim;
use crate::model::loads::loads;
use crate::model::{ElementDamping, Model};

/// Blow-down beyond this [deg] leaves the regime the thesis studied.
pub const BLOW_DOWN_LIMIT_DEG: f64 = 60.0;

#[derive(Debug, Clone, Serialize)]
pub struct FinAngle {
    pub name: String,
    pub alpha_deg: f64,
    pub stalled: bool,
}

#[derive(Debug, Clone, Serialize)]
pub struct TrimSummary {
    /// c.m. position, inertial [m].
    pub aerostat_position: [f64; 3],
    /// Attachment point, inertial [m].
    pub attachment_position: [f64; 3],
    /// θ [deg], positive nose-down.
    pub pitch_deg: f64,
    /// Tension of the top element [N].
    pub top_tension: f64,
    /// Largest element tension [N].
    pub max_tension: f64,
    /// Tension of every element, anchor first [N].
    pub element_tensions: Vec<f64>,
    /// Break strength / largest tension.
    pub safety_factor: f64,
    /// Angle of the anchor → attachment line from the vertical [deg].
    pub blow_down_deg: f64,
    /// Elevation of the top element above the horizontal [deg].
    pub top_elevation_deg: f64,
    /// Elevation of the anchor element above the horizontal [deg].
    pub anchor_elevation_deg: f64,
    /// Air-relative speed at the c.m. [m/s].
    pub airspeed: f64,
    pub fins: Vec<FinAngle>,
    /// Largest element strain (l − ℓ₀)/ℓ₀ [-].
    pub max_strain: f64,
    /// Reasons the point lies outside the model's validity (empty when inside).
    pub validity_warnings: Vec<ValidityWarning>,
}

impl TrimSummary {
    pub fn of(model: &Model, trim: &Trim) -> Self {
        let n = model.tether().elements;
        let l = loads(model, &ElementDamping::none(n), trim.wind_speed, &trim.state);
        let (attach, _) = l.aerostat().pose.point(&model.aerostat().attachment);
        let tensions: Vec<f64> = l.tether().elements.iter().map(|e| e.tension).collect();
        let max_tension = crate::numeric::max_abs(tensions.iter().copied());
        let elevation = |t: &nalgebra::Vector3<f64>| t.z.atan2(t.x.hypot(t.y)).to_degrees();
        let fins: Vec<FinAngle> = model
            .aerostat()
            .fins
            .iter()
            .zip(&l.aerostat().own.fins)
            .map(|(fin, load)| FinAngle {
                name: fin.name.clone(),
                alpha_deg: load.alpha.to_degrees(),
                stalled: load.stalled,
            })
            .collect();
        let blow_down_deg = attach.x.hypot(attach.y).atan2(attach.z).to_degrees();
        let l0 = model.tether().element_length;
        let max_strain = l
            .tether()
            .elements
            .iter()
            .map(|e| (e.length - l0) / l0)
            .fold(f64::NEG_INFINITY, f64::max);
        let safety_factor = model.tether().break_strength / max_tension.max(f64::MIN_POSITIVE);
        let mut warnings = vec![];
        for f in fins.iter().filter(|f| f.stalled) {
            warnings.push(ValidityWarning::new(
                WarningKind::FinStalled,
                format!("fin `{}` is past stall (α = {:.1}°)", f.name, f.alpha_deg),
            ));
        }
        let slack: Vec<usize> = (0..n).filter(|&e| tensions[e] <= 0.0).collect();
        if let Some(&first) = slack.first() {
            let which = if slack.len() == 1 {
                format!("element {} is slack", first + 1)
            } else {
                format!("{} elements are slack (the first: element {})", slack.len(), first + 1)
            };
            warnings.push(ValidityWarning::new(WarningKind::SlackElement, which));
        }
        if blow_down_deg > BLOW_DOWN_LIMIT_DEG {
            warnings.push(ValidityWarning::new(
                WarningKind::BlowDown,
                format!("blow-down {blow_down_deg:.1}° exceeds {BLOW_DOWN_LIMIT_DEG}°"),
            ));
        }
        if safety_factor < 1.0 {
            warnings.push(ValidityWarning::new(
                WarningKind::Overload,
                format!(
                    "tension {:.4e} N exceeds the break strength {:.4e} N (safety factor {safety_factor:.2}): the tether breaks",
                    max_tension, model.tether().break_strength
                ),
            ));
        }
        if max_strain > model.tether().strain_limit {
            warnings.push(ValidityWarning::new(
                WarningKind::StrainLimit,
                format!(
                    "strain {:.3} % exceeds the material's limit {:.3} % (tether.strain_limit): the linear elastic law does not hold",
                    100.0 * max_strain,
                    100.0 * model.tether().strain_limit
                ),
            ));
        }
        Self {
            aerostat_position: l.aerostat().pose.position.into(),
            attachment_position: attach.into(),
            pitch_deg: l.aerostat().pose.euler.y.to_degrees(),
            top_tension: tensions[n - 1],
            max_tension,
            safety_factor,
            max_strain,
            element_tensions: tensions,
            blow_down_deg,
            top_elevation_deg: elevation(&l.tether().elements[n - 1].tangent),
            anchor_elevation_deg: elevation(&l.tether().elements[0].tangent),
            airspeed: l.aerostat().own.v_air.norm(),
            fins,
            validity_warnings: warnings,
        }
    }
}
