//! The tri-tethered network of the integration tests (NETWORK.md): set B with its sphere,
//! symmetric, passive lengths; and NETWORK.md check 6's straight-tether stiffness.

use aerostab::model::network::builder::TETHERS;
use aerostab::model::network::sets::set_b;
use aerostab::model::network::{Network, NetworkSpec, Pointing};
use aerostab::settings::Settings;
use aerostab::trim::network_lengths::passive_lengths;
use aerostab::trim::Trim;
use nalgebra::{Matrix3, Vector3};

/// Set B with its sphere in the symmetric configuration (θ_ze = 0), wind toward θ_w = 0,
/// tether lengths the chords.
pub fn set_b_spec() -> NetworkSpec {
    let set = set_b();
    let pointing = Pointing::zenith();
    let p_d = set.geometry.desired_position(&pointing);
    let chords = set.geometry.chords(&p_d).map(|c| c.length);
    NetworkSpec::of_set(&set, pointing, 0.0, chords).expect("set B has a sphere")
}

/// [`set_b_spec`] with the passive lengths (P at p_d in zero wind to 1e-8 m).
pub fn set_b_network() -> Network {
    let mut spec = set_b_spec();
    let settings = Settings::default();
    spec.tether_lengths = passive_lengths(&spec, &settings.trim, 1e-8).expect("lengths").lengths;
    Network::build(&spec).expect("builds")
}

/// NETWORK.md check 6: `Σ_j [(T_j/l_j)(I − ê êᵀ) + (E_j A/L_j) ê êᵀ]`, T_j the tension at
/// P, l_j the stretched chord, L_j the unstretched length; with `ernst`, E_j is Ernst's
/// equivalent modulus `E/(1 + (μ g l_h)² EA/(12 T³))`, else plain E.
pub fn chord_stiffness(network: &Network, trim: &Trim, ernst: bool) -> Matrix3<f64> {
    let p = network.payload_position(&trim.state);
    let tensions = network.element_tensions(&trim.state);
    let g = network.model.gravity;
    let mut k = Matrix3::zeros();
    for j in TETHERS {
        let tether = &network.model.lines()[j].tether;
        let chord = p - network.spec.geometry.winch(j);
        let l = chord.norm();
        let e = chord / l;
        let t = network.tension_at_payload(&tensions, j);
        let ea = tether.axial_stiffness;
        let span = Vector3::new(chord.x, chord.y, 0.0).norm();
        let factor = if ernst {
            1.0 / (1.0 + (tether.linear_density * g * span).powi(2) * ea / (12.0 * t.powi(3)))
        } else {
            1.0
        };
        let axial = e * e.transpose();
        k += (t / l) * (Matrix3::identity() - axial) + (factor * ea / network.spec.tether_lengths[j]) * axial;
    }
    k
}
