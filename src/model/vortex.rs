//! Vortex shedding of the spherical aerostat (RESPONSE.md section 5; thesis §2.4.1–2.4.3,
//! eqs. 2.4–2.5, Table 2.7, after Govardhan & Williamson 1997).
//!
//! The force is a harmonic input `F(t) = F₀ sin(ωt) v̂` at the sphere's centre, horizontal
//! and across the mean wind (v̂ = ẑ × û [choice of section 5.1]); F₀ and ω are inputs taken
//! from Table 2.7 (the set-B sphere, D = 6.57 m, m = 22.6 kg, B = 1514 N, on a 33.3 m leash).
//!
//! ```text
//! V_R = U / (f_n D)                                    (2.4)
//! f_n = (1/2π) sqrt((B − m g)/(m L))                   (2.5)  buoyant pendulum, leash L
//! ```
//!
//! **Law `force_coefficient`** (default [choice of section 5.2]): each table row gives
//! `C_F = F₀/(½ρU²A)` and `f/f_n` as functions of the row's `V_R = U/(f_n,T D)` with
//! `D = 6.57 m`, `f_n,T = 0.2086 Hz`, linear in V_R between rows (the rows U = 1 … 4 carry
//! no force: the onset ramps linearly from zero at U = 4 m/s, "the table rules" [choice]);
//! for the system at hand, its own `f_n` (eq. 2.5 with the sphere's mass alone and the
//! unstretched leash length, or with `m + 0.5ρV` under `with_added_mass`), `V_R = U/(f_n D)`,
//! `F₀ = C_F ½ρU²A`, `ω = 2π (f/f_n) f_n`. Outside the table's V_R range: below its first
//! row no force, above its last row the last row's C_F and f/f_n (held, and said).
//!
//! **Law `table`**: F₀ and ω straight from Table 2.7 at U (linear between integer speeds),
//! for the set-B sphere on its 33.3 m leash only; the thesis' values.
//!
//! The ρ of the table's C_F is the case's air density (the thesis' 1.229 kg/m³ for sets A–C).

use serde::{Deserialize, Serialize};

/// The table's sphere diameter [m] (RESPONSE.md section 5.1: 6.57 m; the table's own V_R
/// column used 6.67 m, a typo of section 11).
pub const TABLE_DIAMETER: f64 = 6.57;

/// The table's natural frequency f_n [Hz] (printed 0.209; eq. 2.5 gives 0.208557).
pub const TABLE_FN_HZ: f64 = 0.2086;

/// Table 2.7: (U [m/s], f/f_n (None where there is no force), F₀ [N]).
pub const TABLE_2_7: [(f64, Option<f64>, f64); 20] = [
    (1.0, None, 0.0),
    (2.0, None, 0.0),
    (3.0, None, 0.0),
    (4.0, None, 0.0),
    (5.0, Some(1.0), 70.0),
    (6.0, Some(1.0), 415.0),
    (7.0, Some(1.0), 350.0),
    (8.0, Some(1.1), 530.0),
    (9.0, Some(1.2), 750.0),
    (10.0, Some(1.2), 845.0),
    (11.0, Some(1.2), 950.0),
    (12.0, Some(1.2), 1040.0),
    (13.0, Some(1.2), 1150.0),
    (14.0, Some(1.3), 1480.0),
    (15.0, Some(1.3), 1525.0),
    (16.0, Some(1.3), 1550.0),
    (17.0, Some(1.3), 1575.0),
    (18.0, Some(1.4), 1885.0),
    (19.0, Some(1.4), 1885.0),
    (20.0, Some(1.5), 2180.0),
];

/// How F₀ and ω follow the system.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum VortexLaw {
    /// C_F and f/f_n against V_R, the system's own f_n (section 5.2).
    #[default]
    ForceCoefficient,
    /// Table 2.7 at U, as printed.
    Table,
}

/// Which f_n eq. 2.5 uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum NaturalFrequencyRule {
    /// The sphere's mass alone [choice of section 5.2].
    #[default]
    Mass,
    /// m + 0.5ρV (option `viv_fn: "with_added_mass"`).
    WithAddedMass,
}

/// The `vortex_shedding` section of a case.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VortexSpec {
    /// Leave the vortex forcing out (default false: a sphere sheds).
    #[serde(default)]
    pub disabled: bool,
    #[serde(default)]
    pub law: VortexLaw,
    #[serde(default)]
    pub natural_frequency: NaturalFrequencyRule,
    /// The `response` report's sensitivity of the vortex response to the tethers' C_dn and
    /// n_t (RESPONSE.md section 5.3; a few extra trims and linearizations; default true,
    /// `--set vortex_shedding.sensitivity=false` leaves it out).
    #[serde(default = "default_sensitivity")]
    pub sensitivity: bool,
}

fn default_sensitivity() -> bool {
    true
}

impl Default for VortexSpec {
    fn default() -> Self {
        Self {
            disabled: false,
            law: VortexLaw::default(),
            natural_frequency: NaturalFrequencyRule::default(),
            sensitivity: default_sensitivity(),
        }
    }
}

/// The sphere on its leash, as eq. 2.5 sees it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SphereOnLeash {
    /// D [m].
    pub diameter: f64,
    /// m [kg].
    pub mass: f64,
    /// B [N].
    pub buoyancy: f64,
    /// L, unstretched [m].
    pub leash_length: f64,
}

/// The harmonic force at one wind speed.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct VortexForce {
    /// F₀ [N].
    pub amplitude: f64,
    /// ω [rad/s] (0 when F₀ = 0).
    pub omega: f64,
    /// f_n of eq. 2.5 [Hz].
    pub natural_frequency: f64,
    /// V_R = U/(f_n D) [-].
    pub reduced_velocity: f64,
    /// C_F = F₀/(½ρU²A) [-].
    pub force_coefficient: f64,
    /// f/f_n [-].
    pub frequency_ratio: f64,
    /// The reduced velocity lies beyond the table's last row (its values are held).
    pub beyond_table: bool,
}

/// f_n of eq. 2.5 [Hz]: `(1/2π) sqrt((B − m g)/(m L))`, with `m + 0.5ρV` under
/// [`NaturalFrequencyRule::WithAddedMass`]. None when the net lift is not positive.
pub fn natural_frequency(s: &SphereOnLeash, rho: f64, g: f64, rule: NaturalFrequencyRule) -> Option<f64> {
    let lift = s.buoyancy - s.mass * g;
    let volume = std::f64::consts::PI * s.diameter.powi(3) / 6.0;
    let inertia = match rule {
        NaturalFrequencyRule::Mass => s.mass,
        NaturalFrequencyRule::WithAddedMass => s.mass + 0.5 * rho * volume,
    };
    (lift > 0.0 && s.leash_length > 0.0)
        .then(|| (lift / (inertia * s.leash_length)).sqrt() / (2.0 * std::f64::consts::PI))
}

/// Linear interpolation of `y` over ascending `x`, held at the ends.
fn interpolate(x: &[f64], y: &[f64], at: f64) -> f64 {
    if at <= x[0] {
        return y[0];
    }
    for k in 1..x.len() {
        if at <= x[k] {
            let t = (at - x[k - 1]) / (x[k] - x[k - 1]);
            return y[k - 1] + t * (y[k] - y[k - 1]);
        }
    }
    y[x.len() - 1]
}

/// The table's f/f_n at row k, the force-free rows taking the first forced row's (the
/// onset ramp changes F₀, not the frequency).
fn ratio_of_row(k: usize) -> f64 {
    TABLE_2_7[k]
        .1
        .or_else(|| TABLE_2_7.iter().find_map(|r| r.1))
        .expect("the table has forced rows")
}

/// The vortex force at wind speed `u` [m/s] on `sphere` in air of density `rho`.
pub fn vortex_force(
    sphere: &SphereOnLeash,
    rho: f64,
    g: f64,
    u: f64,
    law: VortexLaw,
    rule: NaturalFrequencyRule,
) -> Option<VortexForce> {
    let f_n = natural_frequency(sphere, rho, g, rule)?;
    let area = std::f64::consts::PI * sphere.diameter.powi(2) / 4.0;
    let q_area = 0.5 * rho * u * u * area;
    let speeds: Vec<f64> = TABLE_2_7.iter().map(|r| r.0).collect();
    let forces: Vec<f64> = TABLE_2_7.iter().map(|r| r.2).collect();
    let ratios: Vec<f64> = (0..TABLE_2_7.len()).map(ratio_of_row).collect();
    let reduced_velocity = if f_n > 0.0 { u / (f_n * sphere.diameter) } else { 0.0 };
    let (amplitude, frequency_ratio, beyond_table) = match law {
        VortexLaw::Table => (
            interpolate(&speeds, &forces, u),
            interpolate(&speeds, &ratios, u),
            u > speeds[speeds.len() - 1],
        ),
        VortexLaw::ForceCoefficient => {
            let table_vr: Vec<f64> = speeds.iter().map(|v| v / (TABLE_FN_HZ * TABLE_DIAMETER)).collect();
            let table_area = std::f64::consts::PI * TABLE_DIAMETER.powi(2) / 4.0;
            let coefficients: Vec<f64> = TABLE_2_7
                .iter()
                .map(|r| r.2 / (0.5 * rho * r.0 * r.0 * table_area))
                .collect();
            let below_first = reduced_velocity < table_vr[0];
            let c_f = if below_first {
                0.0
            } else {
                interpolate(&table_vr, &coefficients, reduced_velocity)
            };
            (
                c_f * q_area,
                interpolate(&table_vr, &ratios, reduced_velocity),
                reduced_velocity > table_vr[table_vr.len() - 1],
            )
        }
    };
    let omega = if amplitude > 0.0 {
        2.0 * std::f64::consts::PI * frequency_ratio * f_n
    } else {
        0.0
    };
    Some(VortexForce {
        amplitude,
        omega,
        natural_frequency: f_n,
        reduced_velocity,
        force_coefficient: if q_area > 0.0 { amplitude / q_area } else { 0.0 },
        frequency_ratio,
        beyond_table,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    const SET_B: SphereOnLeash = SphereOnLeash {
        diameter: 6.57,
        mass: 22.6,
        buoyancy: 1514.0,
        leash_length: 33.3,
    };

    /// Eq. 2.5 for the set-B sphere: 0.208557 Hz (RESPONSE.md section 5.2, printed 0.209);
    /// with added mass 0.093 Hz (section 5.2's option).
    #[test]
    fn natural_frequency_of_set_b() {
        let f = natural_frequency(&SET_B, 1.229, 9.81, NaturalFrequencyRule::Mass).unwrap();
        assert!((f - 0.208557).abs() < 5e-6, "{f}");
        let f = natural_frequency(&SET_B, 1.229, 9.81, NaturalFrequencyRule::WithAddedMass).unwrap();
        assert!((f - 0.093).abs() < 5e-4, "{f}");
    }

    /// On its own system the force-coefficient law returns the table's F₀ to within the
    /// table's rounding of f_n (0.2086 against 0.208557: V_R moves by 2e-4 relative, so F₀
    /// by that times the table's slope), and ω = 2π·1·f_n ≈ 1.3104 rad/s at 6 m/s.
    #[test]
    fn the_law_reproduces_the_table_on_its_system() {
        for (u, _, f0) in TABLE_2_7 {
            let law = vortex_force(
                &SET_B,
                1.229,
                9.81,
                u,
                VortexLaw::ForceCoefficient,
                NaturalFrequencyRule::Mass,
            )
            .unwrap();
            assert!(
                (law.amplitude - f0).abs() <= 0.01 * f0.max(1.0) + 2.0,
                "U = {u}: {} vs {f0}",
                law.amplitude
            );
        }
        let at6 = vortex_force(
            &SET_B,
            1.229,
            9.81,
            6.0,
            VortexLaw::ForceCoefficient,
            NaturalFrequencyRule::Mass,
        )
        .unwrap();
        assert!((at6.omega - 1.3104).abs() < 2e-4, "{}", at6.omega);
        let table = vortex_force(&SET_B, 1.229, 9.81, 6.0, VortexLaw::Table, NaturalFrequencyRule::Mass).unwrap();
        assert_eq!(table.amplitude, 415.0);
        // No force below the onset; the ramp from U = 4 to 5.
        let calm = vortex_force(&SET_B, 1.229, 9.81, 3.0, VortexLaw::Table, NaturalFrequencyRule::Mass).unwrap();
        assert_eq!((calm.amplitude, calm.omega), (0.0, 0.0));
        let ramp = vortex_force(&SET_B, 1.229, 9.81, 4.5, VortexLaw::Table, NaturalFrequencyRule::Mass).unwrap();
        assert_eq!(ramp.amplitude, 35.0);
    }

    /// The sensitivity option: on by default (an empty section, and no section), off when
    /// asked; a value that is not a boolean, or an unknown field, is refused.
    #[test]
    fn the_sensitivity_option_defaults_on() {
        let empty: VortexSpec = serde_json::from_str("{}").unwrap();
        assert!(empty.sensitivity && VortexSpec::default().sensitivity);
        assert_eq!(empty, VortexSpec::default());
        let off: VortexSpec = serde_json::from_str(r#"{"sensitivity": false}"#).unwrap();
        assert!(!off.sensitivity);
        assert!(serde_json::from_str::<VortexSpec>(r#"{"sensitivity": "no"}"#).is_err());
        assert!(serde_json::from_str::<VortexSpec>(r#"{"sensitivities": false}"#).is_err());
    }

    /// A shorter leash raises f_n, lowers V_R at the same U, and so moves the forcing to
    /// higher wind speeds (RESPONSE.md 5.1's check: V_R = 4 at 9 m/s needs a 12.3 m leash).
    #[test]
    fn a_short_leash_delays_the_onset() {
        let short = SphereOnLeash {
            leash_length: 12.3,
            ..SET_B
        };
        let f = natural_frequency(&short, 1.229, 9.81, NaturalFrequencyRule::Mass).unwrap();
        assert!((9.0 / (f * 6.57) - 4.0).abs() < 0.01, "V_R = {}", 9.0 / (f * 6.57));
        let long = vortex_force(
            &SET_B,
            1.229,
            9.81,
            5.0,
            VortexLaw::ForceCoefficient,
            NaturalFrequencyRule::Mass,
        )
        .unwrap();
        let shorter = vortex_force(
            &short,
            1.229,
            9.81,
            5.0,
            VortexLaw::ForceCoefficient,
            NaturalFrequencyRule::Mass,
        )
        .unwrap();
        assert!(long.amplitude > 0.0 && shorter.amplitude == 0.0);
    }
}
