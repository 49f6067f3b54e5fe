//! Engineering summary of a trim: where the aerostat flies, how hard the tether pulls,
//! and whether the point is inside the model's validity (fins unstalled, tether taut,
//! blow-down below 60°, tension below the break strength, strain below the material's
//! limit: [`super::warning`]).

use serde::Serialize;

use super::warning::{ValidityWarning, WarningKind};
use super::Trim;
use crate::model::loads::loads;
use crate::model::topology::{BodyDynamics, End};
use crate::model::{ElementDamping, Model};

/// Blow-down beyond this [deg] leaves the regime the thesis studied.
pub const BLOW_DOWN_LIMIT_DEG: f64 = 60.0;

#[derive(Debug, Clone, Serialize)]
pub struct FinAngle {
    pub name: String,
    pub alpha_deg: f64,
    pub stalled: bool,
}

/// One line at the trim.
#[derive(Debug, Clone, Serialize)]
pub struct LineSummary {
    pub name: String,
    /// Tension of the top element (at its top end) [N].
    pub top_tension: f64,
    /// Tension of the bottom element (at a winch: the winch tension) [N].
    pub bottom_tension: f64,
    /// Largest element tension [N].
    pub max_tension: f64,
    /// Break strength / largest tension (∞ without a break strength).
    pub safety_factor: f64,
    /// Largest element strain [-].
    pub max_strain: f64,
    /// Height of its lowest point, ends included [m].
    pub lowest_z: f64,
}

/// One body at the trim.
#[derive(Debug, Clone, Serialize)]
pub struct BodySummary {
    pub name: String,
    /// c.m. position, inertial [m].
    pub position: [f64; 3],
}

/// More than one entry: the single tether's report keeps its keys.
fn at_most_one<T>(v: &[T]) -> bool {
    v.len() <= 1
}

/// The engineering summary. The aerostat's fields refer to the body named `aerostat`
/// (else the first rigid body, else the last body) and the line it is attached to (for
/// the single tether: the aerostat and its tether; for the tri-tethered system: the
/// aerostat and its leash); tensions, strain and safety factor are the worst over every line.
#[derive(Debug, Clone, Serialize)]
pub struct TrimSummary {
    /// c.m. position, inertial [m].
    pub aerostat_position: [f64; 3],
    /// Attachment point, inertial [m].
    pub attachment_position: [f64; 3],
    /// θ [deg], positive nose-down (0 for a point-mass aerostat).
    pub pitch_deg: f64,
    /// Tension of the aerostat line's top element [N].
    pub top_tension: f64,
    /// Largest element tension [N].
    pub max_tension: f64,
    /// Tension of every element, line after line, bottom first [N].
    pub element_tensions: Vec<f64>,
    /// The smallest break strength / largest tension over the lines.
    pub safety_factor: f64,
    /// Angle of the aerostat line's chord (bottom end → attachment) from the vertical [deg].
    pub blow_down_deg: f64,
    /// Elevation of the aerostat line's top element above the horizontal [deg].
    pub top_elevation_deg: f64,
    /// Elevation of the aerostat line's bottom element above the horizontal [deg].
    pub anchor_elevation_deg: f64,
    /// Air-relative speed at the aerostat's c.m. [m/s].
    pub airspeed: f64,
    pub fins: Vec<FinAngle>,
    /// Largest element strain (l − ℓ₀)/ℓ₀ [-].
    pub max_strain: f64,
    /// Reasons the point lies outside the model's validity (empty when inside).
    pub validity_warnings: Vec<ValidityWarning>,
    /// Every line (written when there is more than one).
    #[serde(skip_serializing_if = "at_most_one")]
    pub lines: Vec<LineSummary>,
    /// Every body (written when there is more than one).
    #[serde(skip_serializing_if = "at_most_one")]
    pub bodies: Vec<BodySummary>,
}

/// The aerostat's body index (module doc of [`TrimSummary`]).
pub fn aerostat_body(model: &Model) -> usize {
    let bodies = model.bodies();
    bodies
        .iter()
        .position(|b| b.name == "aerostat")
        .or_else(|| bodies.iter().position(|b| b.is_rigid()))
        .unwrap_or(bodies.len() - 1)
}

impl TrimSummary {
    pub fn of(model: &Model, trim: &Trim) -> Self {
        let l = loads(
            model,
            &ElementDamping::none(model.total_elements()),
            trim.wind_speed,
            &trim.state,
        );
        let b = aerostat_body(model);
        let body = &l.bodies[b];
        // The line attached to the aerostat, and the attachment point on it.
        let (line_index, point) = model
            .lines()
            .iter()
            .enumerate()
            .find_map(|(i, line)| match line.top {
                End::Body { body, point } if body == b => Some((i, point)),
                _ => None,
            })
            .unwrap_or((0, nalgebra::Vector3::zeros()));
        let (attach, _) = body.pose.point(&point);
        let several = model.lines().len() > 1;
        let elevation = |t: &nalgebra::Vector3<f64>| t.z.atan2(t.x.hypot(t.y)).to_degrees();
        let fins: Vec<FinAngle> = match &model.bodies()[b].dynamics {
            BodyDynamics::Rigid(a) => a
                .fins
                .iter()
                .zip(&body.own.fins)
                .map(|(fin, load)| FinAngle {
                    name: fin.name.clone(),
                    alpha_deg: load.alpha.to_degrees(),
                    stalled: load.stalled,
                })
                .collect(),
            BodyDynamics::Point(_) => vec![],
        };
        let mut warnings = vec![];
        for f in fins.iter().filter(|f| f.stalled) {
            warnings.push(ValidityWarning::new(
                WarningKind::FinStalled,
                format!("fin `{}` is past stall (α = {:.1}°)", f.name, f.alpha_deg),
            ));
        }
        let mut lines = vec![];
        let mut element_tensions = vec![];
        for (line, loads) in model.lines().iter().zip(&l.lines) {
            let tether = &line.tether;
            let prefix = if several {
                format!("line `{}`: ", line.name)
            } else {
                String::new()
            };
            let tensions: Vec<f64> = loads.elements.iter().map(|e| e.tension).collect();
            let max_tension = crate::numeric::max_abs(tensions.iter().copied());
            let max_strain = loads
                .elements
                .iter()
                .enumerate()
                .map(|(i, e)| {
                    let l0 = tether.rest_length(i + 1);
                    (e.length - l0) / l0
                })
                .fold(f64::NEG_INFINITY, f64::max);
            let safety_factor = tether.break_strength / max_tension.max(f64::MIN_POSITIVE);
            let slack: Vec<usize> = (0..tensions.len()).filter(|&e| tensions[e] <= 0.0).collect();
            if let Some(&first) = slack.first() {
                let which = if slack.len() == 1 {
                    format!("{prefix}element {} is slack", first + 1)
                } else {
                    format!(
                        "{prefix}{} elements are slack (the first: element {})",
                        slack.len(),
                        first + 1
                    )
                };
                warnings.push(ValidityWarning::new(WarningKind::SlackElement, which));
            }
            if safety_factor < 1.0 {
                warnings.push(ValidityWarning::new(
                    WarningKind::Overload,
                    format!(
                        "{prefix}tension {:.4e} N exceeds the break strength {:.4e} N (safety factor {safety_factor:.2}): the tether breaks",
                        max_tension, tether.break_strength
                    ),
                ));
            }
            if max_strain > tether.strain_limit {
                warnings.push(ValidityWarning::new(
                    WarningKind::StrainLimit,
                    format!(
                        "{prefix}strain {:.3} % exceeds the material's limit {:.3} % (tether.strain_limit): the linear elastic law does not hold",
                        100.0 * max_strain,
                        100.0 * tether.strain_limit
                    ),
                ));
            }
            // Node heights: the bottom end, then each element's top (tangent × length).
            let bottom_end = line_bottom(&l, line);
            let mut z = bottom_end.z;
            let mut lowest_z = z;
            for e in &loads.elements {
                z += e.tangent.z * e.length;
                lowest_z = lowest_z.min(z);
            }
            lines.push(LineSummary {
                name: line.name.clone(),
                top_tension: *tensions.last().expect("a line has elements"),
                bottom_tension: tensions[0],
                max_tension,
                safety_factor,
                max_strain,
                lowest_z,
            });
            element_tensions.extend(tensions);
        }
        let aerostat_line = &l.lines[line_index];
        let bottom = line_bottom(&l, &model.lines()[line_index]);
        let chord = attach - bottom;
        let blow_down_deg = chord.x.hypot(chord.y).atan2(chord.z).to_degrees();
        if blow_down_deg > BLOW_DOWN_LIMIT_DEG {
            warnings.push(ValidityWarning::new(
                WarningKind::BlowDown,
                format!("blow-down {blow_down_deg:.1}° exceeds {BLOW_DOWN_LIMIT_DEG}°"),
            ));
        }
        // Keep the single tether's order of warnings: slack, blow-down, overload, strain.
        warnings.sort_by_key(|w| warning_rank(w.kind));
        let worst =
            |f: fn(&LineSummary) -> f64, pick: fn(f64, f64) -> f64, start: f64| lines.iter().map(f).fold(start, pick);
        Self {
            aerostat_position: body.pose.position.into(),
            attachment_position: attach.into(),
            pitch_deg: body.pose.euler.y.to_degrees(),
            top_tension: lines[line_index].top_tension,
            max_tension: worst(|s| s.max_tension, f64::max, 0.0),
            safety_factor: worst(|s| s.safety_factor, f64::min, f64::INFINITY),
            max_strain: worst(|s| s.max_strain, f64::max, f64::NEG_INFINITY),
            element_tensions,
            blow_down_deg,
            top_elevation_deg: elevation(&aerostat_line.elements.last().expect("a line has elements").tangent),
            anchor_elevation_deg: elevation(&aerostat_line.elements[0].tangent),
            airspeed: body.own.v_air.norm(),
            fins,
            validity_warnings: warnings,
            lines,
            bodies: model
                .bodies()
                .iter()
                .zip(&l.bodies)
                .map(|(b, loads)| BodySummary {
                    name: b.name.clone(),
                    position: loads.pose.position.into(),
                })
                .collect(),
        }
    }
}

/// Where a line's bottom end is at the trim [m].
fn line_bottom(l: &crate::model::loads::Loads, line: &crate::model::topology::Line) -> nalgebra::Vector3<f64> {
    match &line.bottom {
        End::Anchor(p) => *p,
        End::Body { body, point } => l.bodies[*body].pose.point(point).0,
    }
}

/// The single tether's order of warnings (fin stall, slack, blow-down, overload, strain).
fn warning_rank(kind: WarningKind) -> u8 {
    match kind {
        WarningKind::FinStalled | WarningKind::FinReversedFlow => 0,
        WarningKind::SlackElement => 1,
        WarningKind::BlowDown => 2,
        WarningKind::Overload => 3,
        WarningKind::StrainLimit => 4,
    }
}
