//! Reference values with their provenance (MODEL.md sections 12–13).
//!
//! Each check names its source, its tolerance and why. A disagreement is investigated
//! and explained, never absorbed by a looser tolerance.

mod common;

use aerostab::linearize::BlockKind::{Lateral, Longitudinal};
use common::{analysis, mode, period, rel};

/// Lambert (2002), Table 3.2, "linear model" column, baseline (L = 300 m, θ₀ = −4°) at
/// U = 1 m/s. 5 %: the thesis' own model differs from ours in inputs it does not state
/// (tether drag coefficient, fin Oswald factor, the exact m_e; MODEL.md sections 2 and 13),
/// so agreement is expected to a few per cent, not to its printed digits.
const TABLE_3_2_TOLERANCE: f64 = 0.05;

struct Entry {
    block: aerostab::linearize::BlockKind,
    mode: &'static str,
    period: f64,
}

const TABLE_3_2: [Entry; 4] = [
    Entry {
        block: Longitudinal,
        mode: "pendulum",
        period: 44.4,
    },
    Entry {
        block: Lateral,
        mode: "pendulum",
        period: 67.4,
    },
    // The harmonics are compared in the longitudinal block: in the lateral block the 1st
    // harmonic mixes with roll (MODEL.md section 13), which shortens it to ≈ 1.63 s.
    Entry {
        block: Longitudinal,
        mode: "tether_harmonic_1",
        period: 1.78,
    },
    Entry {
        block: Longitudinal,
        mode: "tether_harmonic_2",
        period: 0.90,
    },
];

#[test]
fn thesis_table_3_2_at_one_metre_per_second() {
    let a = analysis(1.0, &[]);
    for e in &TABLE_3_2 {
        let got = period(mode(&a, e.block, e.mode));
        assert!(
            rel(got, e.period) < TABLE_3_2_TOLERANCE,
            "{:?} {}: {got:.3} s vs thesis {} s",
            e.block,
            e.mode,
            e.period
        );
    }
    // The lateral 2nd harmonic is clean in both blocks.
    assert!(rel(period(mode(&a, Lateral, "tether_harmonic_2")), 0.90) < TABLE_3_2_TOLERANCE);
}

/// Table 3.2 lists the axial spring at 2.96 s. Here it mixes with pitch (MODEL.md section
/// 13): at the eq. 2.9 trim the net lift's line passes through the attachment point but the
/// c.m. lies 1.5 m off the tether line (buoyancy acts at the c.b.), so rocking about the
/// attachment point moves the c.m. vertically and the heave spring and the pitch mode
/// couple inertially. The pair repels: pitch ≈ 4.1 s, axial ≈ 2.6 s (uncoupled 3.07 s);
/// the effect is unchanged with x_l = 0. The check is that the mode is found, named after
/// the axial family, carries a substantial pitch share, and that freezing the rotation
/// restores the point-mass value (`point_mass_limit_at_zero_wind`).
#[test]
fn axial_spring_is_reported_with_its_pitch_mixing() {
    let a = analysis(1.0, &[]);
    let m = a
        .block(Longitudinal)
        .modes
        .iter()
        .find(|m| m.name == "axial_spring" || m.name.starts_with("mixed:axial_spring"))
        .expect("an axial-spring mode");
    assert!(m.energy_shares.pitch > 0.1, "pitch share {}", m.energy_shares.pitch);
    let t = period(m);
    assert!(t > 2.0 && t < 3.07, "axial spring period {t}");
}

/// Point-mass limit (rotation frozen), U = 0: MODEL.md section 13 says section 12 holds
/// within about 1.5 %. What remains is physical: the tether's own mass (≈ m_t/3 on the top
/// mass, 0.3 %), the tension falling by the tether weight toward the anchor (0.7 %), the
/// stretched length and the pitched axes of M_e (0.2 %). The harmonics are compared with
/// the lumped-chain value of section 12 (the chain's harmonic is lower by
/// sin(kπ/2n)/(kπ/2n), 1.6 % for k = 2 at n = 10).
const POINT_MASS_TOLERANCE: f64 = 0.015;

/// |λ| [1/s] of the zero-wind yaw: rotation about the vertical tether costs nothing, so λ is
/// zero but for the finite-difference round-off of a zero stiffness. Measured 5.3e-9 1/s;
/// 1e-4 1/s is a period of 17 h, far from any physical mode.
const NEUTRAL_YAW_OMEGA: f64 = 1e-4;

#[test]
fn point_mass_limit_at_zero_wind() {
    let a = analysis(0.0, &["aerostat.freeze_rotation=true"]);
    let check = |block, name: &str, lumped: bool| {
        let m = mode(&a, block, name);
        let r = m.reference.as_ref().expect("reference attached");
        let expected = if lumped { r.lumped_chain.unwrap() } else { r.point_mass };
        let got = period(m);
        assert!(
            rel(got, expected) < POINT_MASS_TOLERANCE,
            "{block:?} {name}: {got:.4} s vs section 12 {expected:.4} s"
        );
    };
    check(Longitudinal, "pendulum", false);
    check(Lateral, "pendulum", false);
    check(Longitudinal, "axial_spring", false);
    for block in [Longitudinal, Lateral] {
        check(block, "tether_harmonic_1", true);
        check(block, "tether_harmonic_2", true);
    }
}

/// The continuum reference (x tan x = m_t/M) includes the tether's mass: in the point-mass
/// limit it must be closer to the model than the massless formula for the pendulum.
#[test]
fn continuum_reference_is_the_sharper_one_for_the_pendulum() {
    let a = analysis(0.0, &["aerostat.freeze_rotation=true"]);
    for block in [Longitudinal, Lateral] {
        let m = mode(&a, block, "pendulum");
        let r = m.reference.as_ref().unwrap();
        let got = period(m);
        assert!(rel(got, r.continuum) < rel(got, r.point_mass), "{block:?}");
    }
}

/// Zero wind: no aerodynamic damping at all and a neutral yaw (rotation about the
/// vertical tether costs nothing). The transverse modes must come out neutral, the yaw
/// as neutral λ ≈ 0, nothing unstable.
#[test]
fn zero_wind_is_neutral_not_unstable() {
    use aerostab::modes::Stability;
    let a = analysis(0.0, &[]);
    assert!(a.stable(), "no mode may be unstable at U = 0");
    let lateral = a.block(Lateral);
    let yaw: Vec<_> = lateral.named("yaw").collect();
    assert!(!yaw.is_empty(), "neutral yaw expected");
    for m in yaw {
        assert_eq!(m.metrics.stability, Stability::Neutral);
        assert!(m.metrics.omega_n < NEUTRAL_YAW_OMEGA);
    }
    assert_eq!(mode(&a, Longitudinal, "pendulum").metrics.stability, Stability::Neutral);
    assert_eq!(mode(&a, Lateral, "pendulum").metrics.stability, Stability::Neutral);
}
