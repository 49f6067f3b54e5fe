//! Tether damping rules (MODEL.md section 4) and their dependence on the element count.
//!
//! Point-mass limit at zero wind: the axial spring is a top mass M = m + k₃ρV on a chain
//! of n springs k and dampers b in series, so ζ_axial = b / (2 sqrt(n k M)).
//! - `trim_tension` (the thesis): b = 2ζ_t sqrt(k T/g) → ζ_axial = ζ_t sqrt(T/(g M n)):
//!   it falls like 1/√n — a discretization dependence of the thesis' rule;
//! - `kelvin_voigt`: b = 2ζ_t sqrt(n k T/g) → ζ_axial = ζ_t sqrt(T/(g M)) for every n.

mod common;

use aerostab::linearize::BlockKind::Longitudinal;
use common::{analysis, mode, rel};

/// The axial spring's ζ against the point-mass estimate, relative: the chain's own mass
/// (m_t/3 ≈ 0.3 % of M) and the tension falling down the tether shift the estimate slightly;
/// the 1/√n law itself is exact for the series chain. Measured 0.51 % (kelvin_voigt, n = 10
/// and 40) and 0.50 % (trim_tension); 3 % allows the n-independent shift six times over.
const POINT_MASS_DAMPING: f64 = 0.03;

fn axial_zeta(rule: &str, n: usize) -> f64 {
    let a = analysis(
        0.0,
        &[
            "aerostat.freeze_rotation=true",
            &format!("tether.damping_rule={rule}"),
            &format!("tether.elements={n}"),
        ],
    );
    mode(&a, Longitudinal, "axial_spring").metrics.zeta.unwrap()
}

#[test]
fn per_element_rule_falls_like_one_over_root_n_and_kelvin_voigt_does_not() {
    let (_, model) = common::baseline(&[]);
    let m = model.aerostat().mass + model.aerostat().added_mass.z;
    let t = model.net_lift();
    let zeta_t = model.tether().damping_ratio;
    let expected_kv = zeta_t * (t / (model.gravity * m)).sqrt();
    for n in [10, 40] {
        let kv = axial_zeta("kelvin_voigt", n);
        assert!(
            rel(kv, expected_kv) < POINT_MASS_DAMPING,
            "kelvin_voigt n = {n}: {kv} vs {expected_kv}"
        );
        let thesis = axial_zeta("trim_tension", n);
        assert!(
            rel(thesis, expected_kv / (n as f64).sqrt()) < POINT_MASS_DAMPING,
            "trim_tension n = {n}: {thesis}"
        );
    }
}
