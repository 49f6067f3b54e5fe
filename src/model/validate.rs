//! Value checks on a parsed case: every problem is collected (not just the first), each
//! with its dotted field path and the rule it breaks.

use super::case::{AddedInertiaSpec, Case, WindSpec};
use super::error::Problem;
use crate::format::fmt_num;
use crate::settings::{FieldProblem, Rules};

/// More elements than this make the state matrix (6n+6)² dense and the lumped chain finer
/// than the physics needs (the harmonics of interest converge by n ≈ 40).
pub const MAX_ELEMENTS: usize = 2000;

/// The largest axial wave speed √(E/ρ_t) of a rope [m/s]. Real ropes lie far below it
/// (steel 4.3, Spectra 4.5, Plasma 6.7, carbon fibre ~11 km/s); a rope much lighter for its
/// stiffness is an input error (a density in the wrong unit), and it makes the chain's node
/// modes so fast that the state matrix spans ten decades or more (density × 1e-6 on set B:
/// node rates ~1e9 1/s), where the eigen-analysis relies on balancing alone.
pub const MAX_WAVE_SPEED: f64 = 30_000.0;

/// `density` must not make the rope's axial wave speed exceed [`MAX_WAVE_SPEED`].
pub fn rope_wave_speed(c: &mut Rules<Problem>, density_field: &str, elastic_modulus: f64, density: f64) {
    if !(elastic_modulus > 0.0 && density > 0.0) {
        return; // reported by the positivity rules
    }
    let speed = (elastic_modulus / density).sqrt();
    if speed > MAX_WAVE_SPEED {
        c.fail(
            density_field,
            format!(
                "the rope's axial wave speed sqrt(E/density) = {} m/s exceeds {} m/s (real ropes: 4-11 km/s); is the density in kg/m^3?",
                fmt_num(speed.round()),
                fmt_num(MAX_WAVE_SPEED)
            ),
        );
    }
}

/// The lowest `environment.wind.reference_height` [m]: below it U_ref (z/z_ref)^p at the
/// aerostat's height is not a physical wind (at 1e-300 m it overflows to ∞ and the loads to NaN).
pub const MIN_REFERENCE_HEIGHT: f64 = 1e-3;

/// The case's problem collector: the settings' [`Rules`] (one set of number rules).
type Checker = Rules<Problem>;

impl FieldProblem for Problem {
    fn of(field: String, rule: String) -> Self {
        Self { field, rule }
    }
}

impl Checker {
    fn vector(&mut self, field: &str, value: &[f64; 3]) {
        for (i, v) in value.iter().enumerate() {
            self.finite(&format!("{field}.{i}"), *v);
        }
    }
}

/// Longest case name: it becomes a folder name (`reports/<name>`, `compare-<name>`, …).
pub const MAX_NAME_LEN: usize = 64;

/// A case's `name` is a file name, not a path: 1 to [`MAX_NAME_LEN`] characters from
/// `A–Z a–z 0–9 . _ + -` and the space, not starting with `.` or a space, not ending with
/// a space. So it holds no `/` or `\`, is never `.`, `..`, hidden or absolute, and has no
/// control characters, and the default output folders stay inside `reports/`.
pub fn name_rule(name: &str) -> Result<(), String> {
    if name.is_empty() {
        return Err("must not be empty".into());
    }
    if name.chars().count() > MAX_NAME_LEN {
        return Err(format!("must be at most {MAX_NAME_LEN} characters (it names a folder)"));
    }
    let allowed = |ch: char| ch.is_ascii_alphanumeric() || matches!(ch, '.' | '_' | '+' | '-' | ' ');
    if let Some(bad) = name.chars().find(|&ch| !allowed(ch)) {
        return Err(format!(
            "{bad:?} is not allowed: a name (it names a folder) uses only A-Z a-z 0-9 . _ + - and spaces"
        ));
    }
    if name.starts_with('.') || name.starts_with(' ') || name.ends_with(' ') {
        return Err("must not start with `.` or a space, nor end with a space (it names a folder)".into());
    }
    Ok(())
}

/// More fins than this is not an aerostat (the Aeros hull has three); the loads loop over
/// them at every evaluation of f.
pub const MAX_FINS: usize = 16;
/// The principal moments of every real mass distribution satisfy the triangle inequality
/// I₁ + I₂ ≥ I₃ (I₁ + I₂ − I₃ = 2∫z² dm ≥ 0 in principal axes). A tensor that breaks it
/// is no body's, and near the edge (ixz² → ixx·izz) the state matrix reaches 1e12.
/// `None` when the rule holds (or the entries are not finite: reported elsewhere).
fn triangle_rule(i: &super::case::InertiaSpec) -> Option<String> {
    let m = nalgebra::Matrix3::new(i.ixx, 0.0, -i.ixz, 0.0, i.iyy, 0.0, -i.ixz, 0.0, i.izz);
    if !m.iter().all(|v| v.is_finite()) {
        return None;
    }
    let mut p: Vec<f64> = nalgebra::SymmetricEigen::new(m).eigenvalues.iter().copied().collect();
    p.sort_by(f64::total_cmp);
    // Round-off of the eigenvalues: a few ε of the largest moment.
    let slack = 1e-12 * p[2].abs();
    (p[0] + p[1] < p[2] - slack).then(|| {
        format!(
            "the principal moments {:.6e}, {:.6e}, {:.6e} kg·m² break the triangle inequality I₁ + I₂ ≥ I₃ that every real body satisfies",
            p[0], p[1], p[2]
        )
    })
}

/// All problems of a case, settings included ([`crate::settings::Settings::problems`]);
/// empty when it is valid.
pub fn problems(case: &Case) -> Vec<Problem> {
    let mut c = Checker::new();
    if let Err(rule) = name_rule(&case.name) {
        c.fail("name", rule);
    }
    let env = &case.environment;
    c.positive("environment.air_density", env.air_density);
    c.positive("environment.gravity", env.gravity);
    if let WindSpec::PowerLaw {
        reference_height,
        exponent,
        ..
    } = env.wind
    {
        let z_ref = "environment.wind.reference_height";
        if c.finite(z_ref, reference_height) && reference_height < MIN_REFERENCE_HEIGHT {
            c.fail(
                z_ref,
                format!(
                    "must be >= {} m (a wind measured at a height below 1 mm is not a wind profile: (z/z_ref)^p overflows), got {}",
                    fmt_num(MIN_REFERENCE_HEIGHT),
                    fmt_num(reference_height)
                ),
            );
        }
        if c.finite("environment.wind.exponent", exponent) && !(0.0..1.0).contains(&exponent) {
            c.fail(
                "environment.wind.exponent",
                format!("must be in [0, 1), got {}", fmt_num(exponent)),
            );
        }
    }

    match (&case.network, &case.aerostat, &case.tether) {
        (None, Some(a), Some(t)) => {
            aerostat_rules(a, &mut c);
            tether_rules(t, &mut c);
        }
        (None, a, t) => {
            if a.is_none() {
                c.fail(
                    "aerostat",
                    "required: a single-tether case gives its aerostat (a network case gives a `network` section)",
                );
            }
            if t.is_none() {
                c.fail("tether", "required: a single-tether case gives its tether");
            }
        }
        (Some(n), a, t) => {
            if t.is_some() {
                c.fail(
                    "tether",
                    "a network case gives its rope in `network.rope` and its lines in `network`: remove `tether`",
                );
            }
            if let Some(a) = a {
                aerostat_rules(a, &mut c);
            }
            super::network_case::problems(n, a.is_some(), &mut c);
            if let Some(theta) = case.environment.wind.direction_deg() {
                c.finite("environment.wind.direction_deg", theta);
            }
        }
    }
    if case.network.is_none() && case.environment.wind.direction_deg().is_some() {
        c.fail(
            "environment.wind.direction_deg",
            "a single-tether case flies in MODEL.md's frame, the wind toward -x: remove `direction_deg` (network cases only)",
        );
    }

    if let Some(t) = &case.turbulence {
        super::turbulence_case::problems(t, case.network.is_some(), &mut c);
    }
    if let Some(control) = &case.control {
        super::control_case::problems(control, case.network.is_some(), &mut c);
    }
    c.problems.extend(super::check_spec::problems(&case.checks));
    if let Some(sweep) = &case.sweep {
        use super::wind_speeds::{WindSpeeds, WindSpeedsError};
        for problem in WindSpeeds::problems(&sweep.wind_speeds) {
            match &problem {
                WindSpeedsError::Speed { index, .. } => {
                    c.fail(&format!("sweep.wind_speeds.{index}"), problem.to_string())
                }
                _ => c.fail("sweep.wind_speeds", problem.to_string()),
            }
        }
    }
    c.problems.extend(case.settings.problems().into_iter().map(|p| Problem {
        field: p.field,
        rule: p.rule,
    }));
    c.problems.extend(super::magnitude::magnitude_problems(case));

    if c.problems.is_empty() {
        lift_rules(case, &mut c);
    }
    c.problems
}

/// The streamlined aerostat's rules (MODEL.md section 2).
fn aerostat_rules(a: &super::case::AerostatSpec, c: &mut Checker) {
    c.positive("aerostat.mass", a.mass);
    c.positive("aerostat.volume", a.volume);
    if let Some(b) = a.buoyancy {
        c.positive("aerostat.buoyancy", b);
    }
    c.vector("aerostat.centre_of_buoyancy", &a.centre_of_buoyancy);
    c.vector("aerostat.nose", &a.nose);
    c.positive("aerostat.inertia.ixx", a.inertia.ixx);
    c.positive("aerostat.inertia.iyy", a.inertia.iyy);
    c.positive("aerostat.inertia.izz", a.inertia.izz);
    if c.finite("aerostat.inertia.ixz", a.inertia.ixz) && a.inertia.ixx * a.inertia.izz <= a.inertia.ixz * a.inertia.ixz
    {
        c.fail(
            "aerostat.inertia.ixz",
            "ixz² must be below ixx·izz (the inertia tensor must be positive definite)",
        );
    } else if let Some(rule) = triangle_rule(&a.inertia) {
        c.fail("aerostat.inertia", rule);
    }
    c.non_negative("aerostat.added_mass.k1", a.added_mass.k1);
    c.non_negative("aerostat.added_mass.k3", a.added_mass.k3);
    match &a.added_mass.inertia {
        Some(AddedInertiaSpec::Explicit(d)) => {
            for (i, v) in d.iter().enumerate() {
                c.non_negative(&format!("aerostat.added_mass.inertia.explicit.{i}"), *v);
            }
        }
        Some(AddedInertiaSpec::Lamb { fineness_ratio }) => {
            let f = "aerostat.added_mass.inertia.lamb.fineness_ratio";
            if c.finite(f, *fineness_ratio) && *fineness_ratio <= 1.0 {
                c.fail(
                    f,
                    format!("must be > 1 (a prolate spheroid), got {}", fmt_num(*fineness_ratio)),
                );
            }
        }
        None => {}
    }
    let h = &a.hull;
    c.non_negative("aerostat.hull.efficiency", h.efficiency);
    c.non_negative("aerostat.hull.cross_flow_drag", h.cross_flow_drag);
    c.non_negative("aerostat.hull.axial_drag", h.axial_drag);
    c.positive("aerostat.hull.reference_area", h.reference_area);
    c.non_negative("aerostat.hull.i1", h.i1);
    c.finite("aerostat.hull.i3", h.i3);
    c.non_negative("aerostat.hull.j1", h.j1);
    c.finite("aerostat.hull.j2", h.j2);

    let f = &a.fins;
    c.positive("aerostat.fins.area", f.area);
    c.positive("aerostat.fins.aspect_ratio", f.aspect_ratio);
    c.non_negative("aerostat.fins.lift_slope", f.lift_slope);
    c.non_negative("aerostat.fins.parasitic_drag", f.parasitic_drag);
    c.positive("aerostat.fins.oswald_efficiency", f.oswald_efficiency);
    let stall = f.stall_angle_deg;
    if c.finite("aerostat.fins.stall_angle_deg", stall) && !(stall > 0.0 && stall < 90.0) {
        c.fail(
            "aerostat.fins.stall_angle_deg",
            format!("must be in (0, 90) degrees, got {}", fmt_num(stall)),
        );
    }
    if f.list.is_empty() {
        c.fail("aerostat.fins.list", "must hold at least one fin");
    } else if f.list.len() > MAX_FINS {
        c.fail(
            "aerostat.fins.list",
            format!("holds {} fins; at most {MAX_FINS}", f.list.len()),
        );
        return;
    }
    for (i, fin) in f.list.iter().enumerate() {
        let at = |k: &str| format!("aerostat.fins.list.{i}.{k}");
        if fin.name.trim().is_empty() {
            c.fail(&at("name"), "must not be empty");
        } else if f.list[..i].iter().any(|other| other.name == fin.name) {
            c.fail(&at("name"), format!("`{}` is used by an earlier fin", fin.name));
        }
        c.vector(&at("position"), &fin.position);
        c.finite(&at("roll_deg"), fin.roll_deg);
        if let Some(area) = fin.area {
            c.positive(&at("area"), area);
        }
        if let Some(slope) = fin.lift_slope {
            c.non_negative(&at("lift_slope"), slope);
        }
    }
    let att = &a.attachment;
    c.finite("aerostat.attachment.z", att.z);
    match (att.x, att.pitch_deg) {
        (Some(x), None) => {
            c.finite("aerostat.attachment.x", x);
        }
        (None, Some(p)) => {
            if c.finite("aerostat.attachment.pitch_deg", p) && !(p > -90.0 && p < 90.0) {
                c.fail(
                    "aerostat.attachment.pitch_deg",
                    format!("must be in (-90, 90) degrees, got {}", fmt_num(p)),
                );
            }
        }
        _ => c.fail(
            "aerostat.attachment",
            "give exactly one of `x` (metres) and `pitch_deg` (zero-wind trim pitch)",
        ),
    }
}

/// The single tether's rules (MODEL.md section 4).
fn tether_rules(t: &super::case::TetherSpec, c: &mut Checker) {
    c.positive("tether.length", t.length);
    if t.elements == 0 || t.elements > MAX_ELEMENTS {
        c.fail(
            "tether.elements",
            format!(
                "must be in 1..={MAX_ELEMENTS} (the state matrix is dense, (6n+6)² entries), got {}",
                t.elements
            ),
        );
    }
    c.positive("tether.diameter", t.diameter);
    c.positive("tether.density", t.density);
    c.positive("tether.elastic_modulus", t.elastic_modulus);
    rope_wave_speed(c, "tether.density", t.elastic_modulus, t.density);
    c.non_negative("tether.damping_ratio", t.damping_ratio);
    c.non_negative("tether.normal_drag", t.normal_drag);
    c.non_negative("tether.tangential_drag", t.tangential_drag);
    c.positive("tether.break_strength", t.break_strength);
    c.positive("tether.strain_limit", t.strain_limit);
}

/// Cross-field rules that need the derived quantities: the aerostat must be lighter than
/// air and its net lift must carry the tether.
fn lift_rules(case: &Case, c: &mut Checker) {
    // Network cases: their lift rules need the nominal lengths (the trim's network stage
    // reports "no equilibrium" with its numbers).
    let Some((a, t)) = case.single_tether() else {
        return;
    };
    let env = &case.environment;
    let g = env.gravity;
    let buoyancy = a.buoyancy.unwrap_or(env.air_density * g * a.volume);
    let net_lift = buoyancy - a.mass * g;
    if net_lift <= 0.0 {
        c.fail(
            "aerostat.mass",
            format!(
                "the aerostat is not lighter than air: buoyancy {} N, weight {} N, net lift {} N",
                fmt_num(buoyancy),
                fmt_num(a.mass * g),
                fmt_num(net_lift)
            ),
        );
        return;
    }
    // The lumped chain's exact zero-wind limit: the aerostat carries its own mass plus half
    // the top element (m_a) and must hold up the n − 1 free nodes.
    let mu_l0 = t.density * std::f64::consts::PI * t.diameter * t.diameter / 4.0 * t.length / t.elements as f64;
    let pull = net_lift - 0.5 * mu_l0 * g;
    let hanging = (t.elements - 1) as f64 * mu_l0 * g;
    if pull <= hanging {
        c.fail(
            "tether.length",
            format!(
                "at zero wind the aerostat's pull {} N cannot hold up the tether's {} N of free node weight: no equilibrium exists",
                fmt_num(pull),
                fmt_num(hanging)
            ),
        );
    }
    // Eq. 2.9: the aerostat hangs from its attachment point, pitch-stable only when the
    // point lies below F_b z_b / F_lz (the denominator F_lz z_l − F_b z_b must be < 0);
    // above it the zero-wind pitch balance is inverted and θ₀ cannot be a stable trim.
    let z_b = a.centre_of_buoyancy[2];
    let highest = buoyancy * z_b / pull;
    if a.attachment.z >= highest {
        c.fail(
            "aerostat.attachment.z",
            format!(
                "z_l = {} m is not below F_b z_b / F_lz = {} m: the aerostat would hang upside down in pitch (eq. 2.9 has no stable zero-wind trim)",
                fmt_num(a.attachment.z),
                fmt_num(highest)
            ),
        );
    }
}
