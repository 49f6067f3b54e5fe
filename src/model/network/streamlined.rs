//! The streamlined aerostat of set C (NETWORK.md sections 2 and 5.4): MODEL.md's Aeros
//! hull and fins, the `aerostat` section of the baseline case (`cases/baseline.json`,
//! compiled in), with the leash at r₁ = (x_l, 0, z_l) in body axes, z_l = −11 m and x_l
//! giving the zero-wind trim pitch θ₀ = −4° under the model's own pull F_b − m_a g, m_a
//! including the leash's top half-element (eq. 2.9, [choice, as MODEL.md]).
//!
//! The derived rigid body comes from [`Aerostat::from_spec`], the single-tether model's
//! derivation: one source of the inertia, added mass and attachment rule.

use super::error::NetworkError;
use crate::model::case::{AerostatSpec, AttachmentSpec};
use crate::model::params::Aerostat;
use crate::model::parse_case;

/// z_l of set C [m] (NETWORK.md §5.4).
pub const ATTACHMENT_Z: f64 = -11.0;

/// θ₀ of set C, the zero-wind trim pitch x_l is solved for [deg] (NETWORK.md §5.4).
pub const ZERO_WIND_PITCH_DEG: f64 = -4.0;

/// The baseline case, compiled in: its `aerostat` section is set C's.
const BASELINE: &str = include_str!("../../../cases/baseline.json");

/// Set C's aerostat: the baseline case's `aerostat` section with the attachment
/// `{ pitch_deg: −4, z: −11 }` (x_l solved at build time with the leash's half-element).
///
/// # Panics
/// Never for the compiled-in baseline case (it is a valid case file; tested).
pub fn set_c_aerostat() -> AerostatSpec {
    let case = parse_case(BASELINE, "cases/baseline.json (compiled in)", &[])
        .unwrap_or_else(|e| panic!("the compiled-in baseline case parses and validates, but {e}"));
    AerostatSpec {
        attachment: AttachmentSpec {
            x: None,
            pitch_deg: Some(ZERO_WIND_PITCH_DEG),
            z: ATTACHMENT_Z,
        },
        ..case
            .aerostat
            .expect("the baseline case is a single tether with an aerostat")
    }
}

fn finite_positive(field: &'static str, value: f64) -> Result<(), NetworkError> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(NetworkError::Invalid {
            field,
            value,
            rule: "must be finite and positive",
        })
    }
}

/// The rigid body of `spec` in air of density `rho` under gravity `g`, with the leash's
/// top half-element `half_element` [kg] lumped at its c.m. The numbers the derivation
/// divides by or that set the pull are checked here (the rest follow a case file's rules:
/// [`set_c_aerostat`] comes from a validated one); the attachment must come out finite,
/// which needs the pull F_b − m_a g to be positive.
pub fn derive(spec: &AerostatSpec, rho: f64, g: f64, half_element: f64) -> Result<Aerostat, NetworkError> {
    finite_positive("aerostat.mass", spec.mass)?;
    finite_positive("aerostat.volume", spec.volume)?;
    if let Some(b) = spec.buoyancy {
        finite_positive("aerostat.buoyancy", b)?;
    }
    let a = Aerostat::from_spec(spec, rho, g, half_element).map_err(NetworkError::Aerostat)?;
    let pull = a.buoyancy - a.lumped_mass * g;
    if !(pull.is_finite() && pull > 0.0) {
        return Err(NetworkError::Invalid {
            field: "aerostat.buoyancy",
            value: pull,
            rule: "the pull F_b − m_a g (m_a with the leash's top half-element) must be positive",
        });
    }
    if let Some(bad) = a.attachment.iter().find(|v| !v.is_finite()) {
        return Err(NetworkError::Invalid {
            field: "aerostat.attachment",
            value: *bad,
            rule: "must be finite",
        });
    }
    Ok(a)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::attachment::zero_wind_pitch;

    /// The compiled-in section is MODEL.md's aerostat; the derived x_l gives θ₀ = −4° back
    /// through eq. 2.9 to round-off (1e-12 rad: a few ulps through atan of a ratio).
    #[test]
    fn set_c_aerostat_is_models_with_the_leash_rule() {
        let spec = set_c_aerostat();
        assert_eq!(spec.mass, 357.9);
        let half = 0.5 * 0.02375 * 33.3 / 5.0;
        let a = derive(&spec, 1.229, 9.81, half).unwrap();
        assert_eq!(a.lumped_mass, 357.9 + half);
        assert_eq!(a.attachment.z, ATTACHMENT_Z);
        let pull = a.buoyancy - a.lumped_mass * 9.81;
        let theta = zero_wind_pitch(
            a.attachment.x,
            a.attachment.z,
            a.buoyancy,
            a.centre_of_buoyancy.x,
            a.centre_of_buoyancy.z,
            pull,
        );
        assert!((theta - ZERO_WIND_PITCH_DEG.to_radians()).abs() < 1e-12, "θ₀ = {theta}");
        // Less lumped rope than the 300 m baseline tether's: x_l a little below its 0.766 m.
        assert!(
            a.attachment.x > 0.76 && a.attachment.x < 0.766,
            "x_l = {}",
            a.attachment.x
        );
    }

    #[test]
    fn a_spec_without_pull_is_refused_with_its_field() {
        let mut spec = set_c_aerostat();
        spec.buoyancy = Some(100.0);
        let e = derive(&spec, 1.229, 9.81, 0.1).unwrap_err();
        assert!(
            matches!(
                e,
                NetworkError::Invalid {
                    field: "aerostat.buoyancy",
                    ..
                }
            ),
            "{e}"
        );
        spec.mass = f64::NAN;
        assert!(matches!(
            derive(&spec, 1.229, 9.81, 0.1),
            Err(NetworkError::Invalid {
                field: "aerostat.mass",
                ..
            })
        ));
    }
}
