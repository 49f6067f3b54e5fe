//! The parameter sets A, B and C of the tri-tethered system (NETWORK.md section 5, with
//! the thesis' table numbers as provenance), SI units. Inputs only: derived values (A_t,
//! μ, EA, the sphere's V and m_e) are computed, never stored.
//!
//! - **A**: the full-scale LAR prototype (Table 2.1), with a sphere.
//! - **B**: the Froude-scaled model λ = 1/3 (Table 2.4), with a sphere; [`plasma`] is its
//!   option `tether: "plasma"` (set C's rope on set B's geometry, payload and sphere).
//! - **C**: the one-third-scale experimental design (ch. 4, §2.5.8): Table 2.4 geometry,
//!   Plasma tethers, the streamlined aerostat of MODEL.md (not held here: it comes from the
//!   MODEL.md case).
//!
//! The leash is the same rope as the ground tethers [choice, §5.1]. The sphere's "buoyancy"
//! is the listed gross lift net of the helium weight, and its mass excludes the helium
//! [inferred, §5.3].

use super::geometry::Geometry;
use crate::model::case::DampingRule;

/// The tether's internal damping (NETWORK.md sections 5.1 and 6.1).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum TetherDamping {
    /// A constant b per element [kg/s] (it depends on the discretisation).
    Constant(f64),
    /// A damping ratio ζ_t and the rule that turns it into b ([`crate::model::ElementDamping`]).
    Ratio { zeta: f64, rule: DampingRule },
}

/// A braided rope (ground tethers and leash).
#[derive(Debug, Clone, PartialEq)]
pub struct TetherMaterial {
    pub name: &'static str,
    /// d [m].
    pub diameter: f64,
    /// ρ_t [kg/m³].
    pub density: f64,
    /// E [Pa].
    pub elastic_modulus: f64,
    pub damping: TetherDamping,
    /// Minimum break strength [N], where the thesis gives one.
    pub break_strength: Option<f64>,
    /// C_dn on d l [-] (1.2, MODEL.md).
    pub normal_drag: f64,
    /// C_dt on π d l [-] (0, MODEL.md).
    pub tangential_drag: f64,
    /// Where element drag is evaluated (default the thesis' element mean).
    pub drag_lumping: crate::model::case::DragLumping,
    pub source: &'static str,
}

impl TetherMaterial {
    /// A_t = π d²/4 [m²].
    pub fn area(&self) -> f64 {
        std::f64::consts::PI * self.diameter * self.diameter / 4.0
    }

    /// μ = ρ_t A_t [kg/m].
    pub fn linear_density(&self) -> f64 {
        self.density * self.area()
    }

    /// EA [N].
    pub fn axial_stiffness(&self) -> f64 {
        self.elastic_modulus * self.area()
    }
}

/// The receiver at P: "a spherical point mass subject to gravity and aerodynamic drag".
#[derive(Debug, Clone, PartialEq)]
pub struct PayloadParams {
    /// D_p [m].
    pub diameter: f64,
    /// m_p [kg].
    pub mass: f64,
    /// C_D,p on π D_p²/4 [-] (0.2, [choice] §5.2).
    pub drag_coefficient: f64,
    pub source: &'static str,
}

/// The spherical aerostat (§5.3).
#[derive(Debug, Clone, PartialEq)]
pub struct SphereParams {
    /// D [m].
    pub diameter: f64,
    /// m, helium excluded [kg].
    pub mass: f64,
    /// B, gross lift net of the helium weight [N].
    pub buoyancy: f64,
    /// C_D on π D²/4 [-] (0.15, [choice] §5.3).
    pub drag_coefficient: f64,
    pub source: &'static str,
}

impl SphereParams {
    /// V = π D³/6 [m³].
    pub fn volume(&self) -> f64 {
        std::f64::consts::PI * self.diameter.powi(3) / 6.0
    }

    /// Lamb's added mass of a sphere, 0.5 ρ V [kg].
    pub fn added_mass(&self, rho: f64) -> f64 {
        0.5 * rho * self.volume()
    }

    /// m_e = m + 0.5 ρ V [kg] (before the leash's lumped half-element).
    pub fn effective_mass(&self, rho: f64) -> f64 {
        self.mass + self.added_mass(rho)
    }
}

/// Air and gravity (§5.4).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Environment {
    /// ρ [kg/m³] (Table 2.8).
    pub air_density: f64,
    /// ν [m²/s] [choice].
    pub kinematic_viscosity: f64,
    /// g [m/s²].
    pub gravity: f64,
}

/// ρ = 1.229 kg/m³, ν = 1.46e-5 m²/s, g = 9.81 m/s².
pub const ENVIRONMENT: Environment = Environment {
    air_density: 1.229,
    kinematic_viscosity: 1.46e-5,
    gravity: 9.81,
};

/// One parameter set.
#[derive(Debug, Clone, PartialEq)]
pub struct ParameterSet {
    pub name: &'static str,
    pub geometry: Geometry,
    /// Unstretched leash length [m].
    pub leash_length: f64,
    pub tether: TetherMaterial,
    pub payload: PayloadParams,
    /// The spherical aerostat; `None` for set C (the streamlined aerostat of MODEL.md).
    pub sphere: Option<SphereParams>,
    pub environment: Environment,
    pub source: &'static str,
}

/// C_dn of every rope (MODEL.md section 2; NETWORK.md §5.1, Re ≈ 2.5e3).
const ROPE_NORMAL_DRAG: f64 = 1.2;

/// Set A's rope: Spectra, Table 2.1.
pub fn spectra() -> TetherMaterial {
    TetherMaterial {
        name: "spectra",
        diameter: 18.5e-3,
        density: 840.0,
        elastic_modulus: 16.8e9,
        damping: TetherDamping::Constant(10000.0),
        break_strength: None,
        normal_drag: ROPE_NORMAL_DRAG,
        tangential_drag: 0.0,
        drag_lumping: crate::model::case::DragLumping::ElementMean,
        source: "Lambert 2002 Table 2.1 (b \"chosen arbitrarily\", §2.3)",
    }
}

/// Set B's rope: Froude-scaled Spectra, Table 2.4.
pub fn scaled_spectra() -> TetherMaterial {
    TetherMaterial {
        name: "scaled",
        diameter: 6.17e-3,
        density: 840.0,
        elastic_modulus: 5.6e9,
        damping: TetherDamping::Constant(641.5),
        break_strength: None,
        normal_drag: ROPE_NORMAL_DRAG,
        tangential_drag: 0.0,
        drag_lumping: crate::model::case::DragLumping::ElementMean,
        source: "Lambert 2002 Table 2.4",
    }
}

/// Set C's rope (and set B's option `tether: "plasma"`): Plasma 12-strand, Table 2.10,
/// MBL 35.6 kN (§4.2.2), ζ_t = 0.017 with the trim-tension rule (MODEL.md section 4).
pub fn plasma() -> TetherMaterial {
    TetherMaterial {
        name: "plasma",
        diameter: 6e-3,
        density: 840.0,
        elastic_modulus: 37.4e9,
        damping: TetherDamping::Ratio {
            zeta: 0.017,
            rule: DampingRule::TrimTension,
        },
        break_strength: Some(35.6e3),
        normal_drag: ROPE_NORMAL_DRAG,
        tangential_drag: 0.0,
        drag_lumping: crate::model::case::DragLumping::ElementMean,
        source: "Lambert 2002 Table 2.10, §4.2.2 (MBL)",
    }
}

/// The one-third-scale geometry: R = 166.7 m, R_w = 400 m (Table 2.4).
const SCALED_GEOMETRY: Geometry = Geometry {
    focal_length: 166.7,
    winch_radius: 400.0,
};

fn scaled_payload() -> PayloadParams {
    PayloadParams {
        diameter: 2.0,
        mass: 18.5,
        drag_coefficient: 0.2,
        source: "Lambert 2002 Table 2.4; C_D,p 0.2 [choice, NETWORK.md §5.2]",
    }
}

/// Set A: the full-scale LAR prototype.
pub fn set_a() -> ParameterSet {
    ParameterSet {
        name: "A",
        geometry: Geometry {
            focal_length: 500.0,
            winch_radius: 1200.0,
        },
        leash_length: 100.0,
        tether: spectra(),
        payload: PayloadParams {
            diameter: 6.0,
            mass: 500.0,
            drag_coefficient: 0.2,
            source: "Lambert 2002 Table 2.1; C_D,p 0.2 [choice, NETWORK.md §5.2]",
        },
        sphere: Some(SphereParams {
            diameter: 19.7,
            mass: 609.6,
            buoyancy: 40876.0,
            drag_coefficient: 0.15,
            source: "Lambert 2002 Table 2.1; C_D 0.15 [choice, NETWORK.md §5.3]",
        }),
        environment: ENVIRONMENT,
        source: "Lambert 2002 Table 2.1; leash 100 m \"chosen arbitrarily\" (§4.2.3)",
    }
}

/// Set B: the Froude-scaled model, λ = 1/3.
pub fn set_b() -> ParameterSet {
    ParameterSet {
        name: "B",
        geometry: SCALED_GEOMETRY,
        leash_length: 33.3,
        tether: scaled_spectra(),
        payload: scaled_payload(),
        sphere: Some(SphereParams {
            diameter: 6.57,
            mass: 22.6,
            buoyancy: 1514.0,
            drag_coefficient: 0.15,
            source: "Lambert 2002 Tables 2.4, 2.6; C_D 0.15 [choice, NETWORK.md §5.3]",
        }),
        environment: ENVIRONMENT,
        source: "Lambert 2002 Table 2.4 (leash 33.3 m, Table 2.6)",
    }
}

/// Set C: the one-third-scale experimental design (streamlined aerostat, not held here).
pub fn set_c() -> ParameterSet {
    ParameterSet {
        name: "C",
        geometry: SCALED_GEOMETRY,
        leash_length: 33.3,
        tether: plasma(),
        payload: scaled_payload(),
        sphere: None,
        environment: ENVIRONMENT,
        source: "Lambert 2002 ch. 4, §2.5.8: Table 2.4 geometry, Table 2.10 tethers, Tables 2.8-2.9 aerostat",
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// |got − printed| within half a unit of the printed value's last digit `unit`.
    fn printed(got: f64, want: f64, unit: f64) -> bool {
        (got - want).abs() <= 0.5 * unit * (1.0 + 1e-9)
    }

    /// NETWORK.md §5.1's "derived" row: A_t; μ; EA.
    #[test]
    fn the_derived_row() {
        let rows = [
            (spectra(), (2.688e-4, 1e-7), (0.2258, 1e-4), (4.516e6, 1e3)),
            (scaled_spectra(), (2.990e-5, 1e-8), (0.02512, 1e-5), (167.4e3, 1e2)),
            (plasma(), (2.827e-5, 1e-8), (0.02375, 1e-5), (1.0575e6, 1e2)),
        ];
        for (m, (a, ua), (mu, umu), (ea, uea)) in rows {
            assert!(printed(m.area(), a, ua), "{}: A_t = {}", m.name, m.area());
            assert!(
                printed(m.linear_density(), mu, umu),
                "{}: μ = {}",
                m.name,
                m.linear_density()
            );
            assert!(
                printed(m.axial_stiffness(), ea, uea),
                "{}: EA = {}",
                m.name,
                m.axial_stiffness()
            );
        }
    }

    /// §5.3 for set B: V = 148.5 m³, ρV = 182.5 kg, m_e = 113.85 kg; net lift 1292.3 N.
    #[test]
    fn the_set_b_sphere() {
        let set = set_b();
        let s = set.sphere.as_ref().unwrap();
        let rho = set.environment.air_density;
        assert!(printed(s.volume(), 148.5, 0.1), "V = {}", s.volume());
        assert!(printed(rho * s.volume(), 182.5, 0.1), "ρV = {}", rho * s.volume());
        assert!(
            printed(s.effective_mass(rho), 113.85, 0.01),
            "m_e = {}",
            s.effective_mass(rho)
        );
        let net = s.buoyancy - s.mass * set.environment.gravity;
        assert!(printed(net, 1292.3, 0.1), "B − mg = {net}");
        // Set A's net lift, 34896 N.
        let a = set_a().sphere.unwrap();
        assert!(printed(a.buoyancy - a.mass * 9.81, 34896.0, 1.0));
    }
}
