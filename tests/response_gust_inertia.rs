//! Gust inertia (`turbulence.gust_inertia`, RESPONSE.md section 2): the Froude–Krylov force
//! and the added mass on the gust acceleration, `(ρV I + M_A) ġ` at the body stations.
//! Off by default and then bit for bit the system without it; an independent high-frequency
//! limit of the transfer from a gust to the body's velocity (the sphere, the streamlined
//! hull along its axis); the two covariance routes agree with it; intensity scaling and the
//! quasi-static limit; the nonlinear Monte Carlo refuses it.

mod common;

use aerostab::analysis::{analyze, Analysis};
use aerostab::model::turbulence_case::TurbulenceSpec;
use aerostab::model::{load_case, Case, Model};
use aerostab::response::augmented::augment;
use aerostab::response::frequency_route::frequency_statistics;
use aerostab::response::transfer::ModalTransfer;
use aerostab::response::{modal_basis::modal_basis, respond, Response};
use aerostab::trim::system::model_of;
use common::{case_path, run_binary};
use nalgebra::{Complex, DMatrix, Vector3};

const SET_B: &str = "lar-b-symmetric.json";
const ON: &str = "turbulence.gust_inertia=true";

fn response(name: &str, wind: f64, overrides: &[&str]) -> (Case, Model, Analysis, Response) {
    let overrides: Vec<String> = overrides.iter().map(|s| s.to_string()).collect();
    let case = load_case(&case_path(name), &overrides).expect("case loads");
    let model = model_of(&case).expect("model builds");
    let a = analyze(&model, wind, &case.settings).expect("analysis");
    let r = respond(&case, &model, &a).expect("response");
    (case, model, a, r)
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs().max(f64::MIN_POSITIVE)
}

fn case_json(name: &str) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(case_path(name)).unwrap()).unwrap()
}

/// The output rows reading the velocity states `names` of the augmented layout.
fn velocity_rows(r: &Response, names: &[&str]) -> DMatrix<f64> {
    let aug = &r.system.as_ref().unwrap().augmented;
    let layout = aug.model.layout();
    let total = aug.a.nrows();
    let mut c = DMatrix::zeros(names.len(), total);
    for (i, name) in names.iter().enumerate() {
        c[(i, layout.index_of(name).unwrap_or_else(|| panic!("no state {name}")))] = 1.0;
    }
    c
}

/// The transfer from station 0's (the aerostat's) gust components to the rows `c`, at ω.
fn transfer_at(r: &Response, a: &Analysis, c: &DMatrix<f64>, omega: f64) -> DMatrix<Complex<f64>> {
    let system = r.system.as_ref().unwrap();
    let basis = modal_basis(a).expect("a full modal basis");
    let t = ModalTransfer::new(&system.augmented, c, &basis.eigenvalues, &basis.eigenvectors).unwrap();
    t.from_gusts(omega)
}

/// The largest |λ| of the mechanics [rad/s].
fn fastest(a: &Analysis) -> f64 {
    a.blocks
        .iter()
        .flat_map(|b| b.eigenvalues.iter())
        .map(|l| l.norm())
        .fold(0.0, f64::max)
}

/// Off by default: the default section, `gust_inertia=false` and a fresh augment with the
/// default spec give bit-identical A_a and B_n; on, A_a's mechanical block and every
/// filter row are untouched (the terms enter the bodies' velocity rows only, in the
/// filter columns and the noise).
#[test]
fn off_by_default_and_on_only_in_the_velocity_rows() {
    let (case, model, a, default) = response(SET_B, 6.0, &[]);
    let (_, _, _, off) = response(SET_B, 6.0, &["turbulence.gust_inertia=false"]);
    let (_, _, _, on) = response(SET_B, 6.0, &[ON]);
    let d = &default.system.as_ref().unwrap().augmented;
    let f = &off.system.as_ref().unwrap().augmented;
    let fresh = augment(
        &model,
        &a.damping,
        6.0,
        &a.trim.state,
        &default.stations,
        &TurbulenceSpec::default(),
        &case.settings.linearize,
    )
    .unwrap();
    for other in [f, &fresh] {
        assert_eq!(d.a, other.a);
        assert_eq!(d.noise, other.noise);
        assert!(other.gust_acceleration_input.iter().all(|v| *v == 0.0));
    }
    assert!(!default.gust_inertia && default.gust_inertia_stations.is_empty());
    let o = &on.system.as_ref().unwrap().augmented;
    assert!(on.gust_inertia);
    // P has no added-mass option in the case: the aerostat only.
    assert_eq!(on.gust_inertia_stations, vec!["aerostat".to_string()]);
    let n = d.mechanical;
    assert_eq!(o.a.view((0, 0), (n, n)), d.a.view((0, 0), (n, n)));
    assert_eq!(o.gust_input, d.gust_input);
    let layout = o.model.layout();
    let velocity: Vec<usize> = ["aerostat.vx", "aerostat.vy", "aerostat.vz"]
        .iter()
        .map(|s| layout.index_of(s).unwrap())
        .collect();
    for i in 0..o.a.nrows() {
        if velocity.contains(&i) {
            continue;
        }
        assert_eq!(o.a.row(i), d.a.row(i), "row {}", layout.names()[i]);
        assert_eq!(o.noise.row(i), d.noise.row(i), "row {}", layout.names()[i]);
    }
    for &i in &velocity {
        assert_ne!(o.noise.row(i), d.noise.row(i));
    }
    let text = aerostab::report::response_text::render_response("t", &on);
    assert!(text.contains("gust inertia: on (Froude–Krylov + added mass"), "{text}");
    assert!(text.contains(": aerostat\n"), "{text}");
    assert!(aerostab::report::response_text::render_response("t", &off).contains("gust inertia: off"));
    let json = serde_json::to_value(&on).unwrap();
    assert_eq!(json["gust_inertia"], true);
    assert_eq!(json["gust_inertia_stations"], serde_json::json!(["aerostat"]));
    assert_eq!(serde_json::to_value(&off).unwrap()["gust_inertia"], false);
}

/// The independent high-frequency limit, set B at 6 m/s: the transfer from the aerostat's
/// u gust to the sphere's velocity along û tends to `(ρV + 0.5ρV)/(m + 0.5ρV + μℓ_e/2)`
/// (the case's numbers: D, m, ρ, the leash's rope) with gust inertia, and without it to the
/// drag alone, `|H| = c/(m_i ω)`, `c = ρ C_D (πD²/4) U`.
///
/// ω = 100 |λ|max (1.4e6 rad/s: the leash's stiff node modes reach |λ| ≈ 1.4e4 1/s, so
/// 200 rad/s is not above every mode). In the series
/// `H = B_ġ + (A B_ġ + B_g)/(jω) + A(A B_ġ + B_g)/(jω)² + …` the first correction is in quadrature (≈ 3e-7 here: it changes |H| only at second
/// order) and the second is about `(k_e/m_i)/ω² ≈ 1e-10` for the sphere on its leash
/// element (measured 8e-11): tolerance 1e-8. Without gust inertia `|H| ω = |B_g|`, whose
/// drag derivative comes from central differences (≈ 1e-8 relative): tolerance 1e-6.
#[test]
fn the_sphere_velocity_follows_the_gust_at_high_frequency() {
    let json = case_json(SET_B);
    let (rho, net) = (json["environment"]["air_density"].as_f64().unwrap(), &json["network"]);
    let sphere = &net["sphere"];
    let (d, m, cd) = (
        sphere["diameter"].as_f64().unwrap(),
        sphere["mass"].as_f64().unwrap(),
        sphere["drag_coefficient"].as_f64().unwrap(),
    );
    let rope = &net["rope"];
    let mu =
        rope["density"].as_f64().unwrap() * std::f64::consts::PI * rope["diameter"].as_f64().unwrap().powi(2) / 4.0;
    let leash = &net["leash"];
    let half_element = 0.5 * mu * leash["length"].as_f64().unwrap() / leash["elements"].as_f64().unwrap();
    let volume = std::f64::consts::PI * d.powi(3) / 6.0;
    let m_i = m + 0.5 * rho * volume + half_element;
    let limit = 1.5 * rho * volume / m_i;
    let u = 6.0;
    let c_drag = rho * cd * std::f64::consts::PI * d * d / 4.0 * u;
    for inertia in [true, false] {
        let (_, _, a, r) = response(SET_B, u, &[if inertia { ON } else { "turbulence.gust_inertia=false" }]);
        let omega = 100.0 * fastest(&a);
        assert!(omega > 1e5, "ω = {omega}");
        let c = velocity_rows(&r, &["aerostat.vx", "aerostat.vy", "aerostat.vz"]);
        let h = transfer_at(&r, &a, &c, omega);
        let u_hat = r.stations[0].axes[0];
        assert_eq!(r.stations[0].name, "aerostat");
        let along: Complex<f64> = (0..3).map(|i| h[(i, 0)] * u_hat[i]).sum();
        if inertia {
            assert!(rel(along.norm(), limit) < 1e-8, "|H| = {} vs {limit}", along.norm());
            assert!(limit > 2.3 && limit < 2.5, "274 kg over 114 kg: {limit}");
        } else {
            assert!(
                rel(along.norm() * omega, c_drag / m_i) < 1e-6,
                "|H|ω = {} vs c/m = {}",
                along.norm() * omega,
                c_drag / m_i
            );
        }
    }
}

/// The streamlined hull (set C at 6 m/s, relative added-mass form, stable there): a gust
/// along the trim's body x axis, `Σ_c (x_b·ê_c) H_c` over u, v, w, moves the velocity along
/// x_b by `(ρV + k₁ρV)/(m + μℓ_e/2 + k₁ρV)` at high frequency (the case's numbers);
/// ω = 100 |λ|max, tolerance 1e-8 as for the sphere (measured 1e-12).
#[test]
fn the_hull_follows_an_axial_gust_at_high_frequency() {
    let name = "lar-c-symmetric.json";
    let json = case_json(name);
    let rho = json["environment"]["air_density"].as_f64().unwrap();
    let hull = &json["aerostat"];
    let (volume, m, k1) = (
        hull["volume"].as_f64().unwrap(),
        hull["mass"].as_f64().unwrap(),
        hull["added_mass"]["k1"].as_f64().unwrap(),
    );
    let net = &json["network"];
    let rope = &net["rope"];
    let mu =
        rope["density"].as_f64().unwrap() * std::f64::consts::PI * rope["diameter"].as_f64().unwrap().powi(2) / 4.0;
    let half_element = 0.5 * mu * net["leash"]["length"].as_f64().unwrap() / net["leash"]["elements"].as_f64().unwrap();
    let rho_v = rho * volume;
    let limit = (rho_v + k1 * rho_v) / (m + half_element + k1 * rho_v);
    let (_, _, a, r) = response(name, 6.0, &[ON, "aerostat.added_mass.form=relative"]);
    assert_eq!(r.gust_inertia_stations, vec!["aerostat".to_string()]);
    let aug = &r.system.as_ref().unwrap().augmented;
    let layout = aug.model.layout();
    let euler = ["aerostat.phi", "aerostat.theta", "aerostat.psi"].map(|s| aug.state[layout.index_of(s).unwrap()]);
    let x_b = aerostab::model::frames::body_to_inertial(euler[0], euler[1], euler[2]) * Vector3::x();
    let omega = 100.0 * fastest(&a);
    let c = velocity_rows(&r, &["aerostat.vx", "aerostat.vy", "aerostat.vz"]);
    let h = transfer_at(&r, &a, &c, omega);
    let axes = r.stations[0].axes;
    let along: Complex<f64> = (0..3)
        .flat_map(|i| (0..3).map(move |k| (i, k)))
        .map(|(i, k)| h[(i, k)] * x_b[i] * x_b.dot(&axes[k]))
        .sum();
    assert!(rel(along.norm(), limit) < 1e-8, "|H| = {} vs {limit}", along.norm());
}

/// RESPONSE.md section 4's agreement with gust inertia on (set B, 6 elements per tether,
/// the aerostat and P as stations): the production frequency route, whose input is
/// `B_g + jω B_ġ`, gives the Lyapunov route's rms of the positions and tensions to 1e-6
/// relative, and both routes agree on which rates are infinite (the leash tension's damping
/// reads the aerostat's velocity, which a white ġ moves directly; the positions' rates stay
/// finite).
#[test]
fn the_routes_agree_with_gust_inertia() {
    let set = [ON, "network.tether_elements=6", "network.payload.added_mass=true"];
    let (case, model, a, r) = response(SET_B, 6.0, &set);
    assert_eq!(
        r.gust_inertia_stations,
        vec!["aerostat".to_string(), "payload".to_string()]
    );
    let system = r.system.as_ref().unwrap();
    let spec = case.turbulence.clone().unwrap();
    let (stats, _) = frequency_statistics(
        &system.augmented,
        &a,
        &r.stations,
        &spec,
        &system.c,
        &model.wind.direction(),
    )
    .expect("route");
    let mut checked = 0;
    for (k, o) in r.outputs.iter().enumerate() {
        let (sigma, rate) = stats.sigma_and_rate(k);
        assert_eq!(
            rate.is_none(),
            o.rate_rms.is_none(),
            "{}: which rates are infinite",
            o.name
        );
        let position = o.unit == "m";
        let tension = o.name.ends_with("tension");
        if position || tension {
            assert!(o.rms.is_finite() && o.rms > 0.0, "{}", o.name);
            assert!(rel(sigma, o.rms) < 1e-6, "{}: {sigma} vs {}", o.name, o.rms);
            checked += 1;
        }
        if o.name == "leash.tension" {
            assert!(
                o.rate_rms.is_none(),
                "{}: its damping reads the aerostat's velocity, moved by a white ġ",
                o.name
            );
        }
        if position && (o.name.starts_with("aerostat.") || o.name.starts_with("payload.")) {
            assert!(o.rate_rms.is_some(), "{}: a position's rate is a velocity", o.name);
        }
    }
    assert!(checked >= 10, "{checked} outputs checked");
}

/// RESPONSE.md check 5 with gust inertia: doubling I_u doubles every rms (1e-12); and the
/// quasi-static limit is unchanged (ġ → 0 as ω → 0): the gust transfer at ω = 0 is the
/// one without gust inertia bit for bit, and the difference grows like ω (the inertia
/// term is `jω B_ġ`: ω(ρV + M_A)/c ≈ 7.3 s × ω of the sphere's u drag, twice that across
/// the wind): below 1e-3 of the transfer at 1e-5 rad/s, ten times more at 1e-4 rad/s to
/// 1 % (the next term is O(ω τ) with the slowest τ of a few seconds).
#[test]
fn intensity_scaling_and_the_quasi_static_limit() {
    let (_, _, _, r1) = response(SET_B, 6.0, &[ON, "turbulence.intensity=0.05"]);
    let (_, _, a, r2) = response(SET_B, 6.0, &[ON, "turbulence.intensity=0.1"]);
    for (o1, o2) in r1.outputs.iter().zip(&r2.outputs) {
        assert!(
            rel(o2.rms, 2.0 * o1.rms) < 1e-12,
            "{}: {} vs {}",
            o1.name,
            o2.rms,
            o1.rms
        );
    }
    let (_, _, _, off) = response(SET_B, 6.0, &["turbulence.intensity=0.1"]);
    let c = &r2.system.as_ref().unwrap().c;
    let (h_on, h_off) = (transfer_at(&r2, &a, c, 0.0), transfer_at(&off, &a, c, 0.0));
    assert_eq!(h_on, h_off);
    let change = |omega: f64| {
        let (h_on, h_off) = (transfer_at(&r2, &a, c, omega), transfer_at(&off, &a, c, omega));
        ((h_on - &h_off).norm(), h_off.norm())
    };
    let (slow, scale) = change(1e-5);
    let (faster, _) = change(1e-4);
    assert!(slow > 0.0 && slow < 1e-3 * scale, "{slow} vs {scale}");
    assert!(
        rel(faster / slow, 10.0) < 1e-2,
        "the change grows like ω: {}",
        faster / slow
    );
    // Gust inertia moves the response: the aerostat's rms changes.
    let x = |r: &Response| r.outputs.iter().find(|o| o.name == "aerostat.x").unwrap().rms;
    assert!(rel(x(&r2), x(&off)) > 1e-3, "{} vs {}", x(&r2), x(&off));
}

/// `simulate --turbulence` refuses gust inertia with exit 2, naming the field and why.
#[test]
fn the_nonlinear_monte_carlo_refuses_gust_inertia() {
    let case = case_path(SET_B).to_string_lossy().into_owned();
    let (code, _, stderr) = run_binary(&["simulate", &case, "--wind", "6", "--turbulence", "--set", ON], None);
    assert_eq!(code, 2, "{stderr}");
    assert!(stderr.contains("turbulence.gust_inertia"), "{stderr}");
    assert!(stderr.contains("linear response only"), "{stderr}");
}
