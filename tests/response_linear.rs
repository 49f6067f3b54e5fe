//! The gust response (issue 14, RESPONSE.md): the augmented system, its covariance by
//! independent routes, the exact scaling with intensity, the quasi-static limit against
//! two trims, symmetry, and the outcomes without statistics.

mod common;

use aerostab::analysis::{analyze, Analysis};
use aerostab::model::{load_case, Case, Model};
use aerostab::response::lyapunov::{frequency_covariance, sign_lyapunov, LightPole, QuadratureSettings, SignSettings};
use aerostab::response::transfer::ModalTransfer;
use aerostab::response::{modal_basis::modal_basis, respond, Response, Status};
use aerostab::trim::system::model_of;
use nalgebra::{Complex, DMatrix};

fn case(name: &str, overrides: &[&str]) -> (Case, Model) {
    let overrides: Vec<String> = overrides.iter().map(|s| s.to_string()).collect();
    let case = load_case(&common::case_path(name), &overrides).expect("case loads");
    let model = model_of(&case).expect("model builds");
    (case, model)
}

fn response(name: &str, wind: f64, overrides: &[&str]) -> (Case, Model, Analysis, Response) {
    let (case, model) = case(name, overrides);
    let a = analyze(&model, wind, &case.settings).expect("analysis");
    let r = respond(&case, &model, &a).expect("response");
    (case, model, a, r)
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs().max(f64::MIN_POSITIVE)
}

fn rms(r: &Response, name: &str) -> f64 {
    r.outputs
        .iter()
        .find(|o| o.name == name)
        .unwrap_or_else(|| panic!("no output {name}"))
        .rms
}

/// The mechanical block of A_a is the analysis' A bit for bit (the gust states are zero at
/// the trim and add exactly nothing; the coloured differences give each entry from the same
/// evaluations), and its gust columns are non-zero only in the station's rows.
#[test]
fn the_augmented_matrix_extends_the_state_matrix() {
    let (_, _, a, r) = response("baseline.json", 10.0, &[]);
    let system = r.system.as_ref().expect("stationary");
    let aug = &system.augmented;
    let n = aug.mechanical;
    assert_eq!(n, a.state_matrix.a.nrows());
    assert_eq!(aug.a.view((0, 0), (n, n)).clone_owned(), a.state_matrix.a);
    // F has no entry back into the mechanics' columns.
    assert!(aug.a.view((n, 0), (aug.a.nrows() - n, n)).iter().all(|v| *v == 0.0));
    // The aerostat's gust u moves the aerostat's accelerations only.
    let layout = aug.model.layout();
    let u = layout.index_of("gust.aerostat.u1").expect("gust state");
    for (i, e) in layout.entries().iter().enumerate().take(n) {
        if !e.name.starts_with("aerostat.") {
            assert_eq!(aug.a[(i, u)], 0.0, "{}", e.name);
        }
    }
    assert!(aug.a[(layout.index_of("aerostat.vx").unwrap(), u)].abs() > 0.0);
}

/// The export's files, read back with the npy reader, give every rms again by the other
/// Lyapunov route (the matrix-sign function on A_a and B_n Bᵀ), to 1e-8 relative: the two
/// routes' round-off (modal: cond(V) ≈ 8e3 times 1e-16; sign: ~1e-12) is far below it.
#[test]
fn the_exported_matrices_reproduce_every_rms() {
    let (case, _, a, r) = response("baseline.json", 10.0, &[]);
    let dir = std::env::temp_dir().join(format!("aerostab-response-export-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("a.npy");
    let provenance = aerostab::model::Provenance::in_memory();
    aerostab::report::response_export::export_response(&path, &r, r.system.as_ref().unwrap(), &provenance, &case.name)
        .expect("export");
    let read = |suffix: &str| -> DMatrix<f64> {
        let bytes = std::fs::read(dir.join(format!("a.{suffix}"))).unwrap();
        let npy = npyz::NpyFile::new(&bytes[..]).unwrap();
        let shape = npy.shape().to_vec();
        let data: Vec<f64> = npy.into_vec().unwrap();
        DMatrix::from_row_slice(shape[0] as usize, shape[1] as usize, &data)
    };
    let (a_aug, b, c) = (read("aug.npy"), read("b.npy"), read("c.npy"));
    let meta: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("a.response.json")).unwrap()).unwrap();
    std::fs::remove_dir_all(&dir).ok();
    assert_eq!(meta["outputs"].as_array().unwrap().len(), c.nrows());
    assert_eq!(meta["W"].as_array().unwrap().len(), b.ncols());
    let q = &b * b.transpose();
    let p = sign_lyapunov(&a_aug, &q, &SignSettings::default())
        .expect("sign route")
        .p;
    let sigma = &c * p * c.transpose();
    for (k, o) in r.outputs.iter().enumerate() {
        let check = sigma[(k, k)].sqrt();
        assert!(rel(o.rms, check) < 1e-8, "{}: {} vs {check}", o.name, o.rms);
    }
    assert_eq!(a.wind_speed, r.wind_speed);
}

/// RESPONSE.md check 5: doubling I_u doubles every rms exactly (the filters' gains are
/// proportional to σ and nothing else changes: to round-off, 1e-12).
#[test]
fn every_rms_scales_with_the_intensity() {
    let (_, _, _, r1) = response("baseline.json", 10.0, &["turbulence.intensity=0.05"]);
    let (_, _, _, r2) = response("baseline.json", 10.0, &["turbulence.intensity=0.1"]);
    for (o1, o2) in r1.outputs.iter().zip(&r2.outputs) {
        assert!(
            rel(o2.rms, 2.0 * o1.rms) < 1e-12,
            "{}: {} vs {}",
            o1.name,
            o2.rms,
            o1.rms
        );
        assert_eq!(o1.mean, o2.mean);
        if let (Some(m1), Some(m2)) = (o1.expected_max, o2.expected_max) {
            assert!(rel(m2, 2.0 * m1) < 1e-12, "{}", o1.name);
        }
    }
}

/// RESPONSE.md section 4's agreement: the frequency-domain route (adaptive quadrature of
/// H_n Hᴴ_n/π over ω, the modal transfer function) gives the Lyapunov covariance to 1e-6
/// relative for every output (the quadrature's own tolerance is 1e-10; its tails are
/// bounded analytically).
#[test]
fn the_frequency_route_agrees_with_lyapunov() {
    let (_, _, a, r) = response("baseline.json", 10.0, &[]);
    let system = r.system.as_ref().unwrap();
    let basis = modal_basis(&a).expect("a full modal basis");
    let transfer =
        ModalTransfer::new(&system.augmented, &system.c, &basis.eigenvalues, &basis.eigenvectors).expect("transfer");
    let k = system.augmented.noise.ncols();
    let poles: Vec<LightPole> = a
        .modes()
        .filter_map(|m| {
            m.metrics.zeta.filter(|z| *z > 0.0 && *z < 0.2).map(|zeta| LightPole {
                omega_n: m.metrics.omega_n,
                zeta,
            })
        })
        .collect();
    let identity = DMatrix::<Complex<f64>>::identity(k, k).map(|z| z / std::f64::consts::PI);
    let f = frequency_covariance(
        |w| transfer.from_noise(w),
        |_| identity.clone(),
        &poles,
        &QuadratureSettings::default(),
    )
    .expect("quadrature");
    for (i, o) in r.outputs.iter().enumerate() {
        let v = f.covariance[(i, i)];
        assert!(rel(v.sqrt(), o.rms) < 1e-6, "{}: {} vs {}", o.name, v.sqrt(), o.rms);
    }
}

/// RESPONSE.md check 6 (quasi-static): a slow gust u of the same size at every point the
/// wind acts on (the aerostat and every element, a uniform profile) is a change of the wind
/// speed, so Σ_stations H_{y,u}(0) = dy*/dU, the trim's sensitivity by a central difference
/// of two trims (δU = 1e-3 m/s: truncation ~δ² ≈ 1e-6 relative, the trims' residual 1e-10
/// over δ ≈ 1e-7): to 1e-5 relative.
#[test]
fn slow_gusts_are_a_change_of_wind_speed() {
    let stations = "turbulence.stations=aerostat,elements";
    let (case, model, a, r) = response("baseline.json", 10.0, &[stations]);
    let system = r.system.as_ref().unwrap();
    let basis = modal_basis(&a).unwrap();
    let transfer = ModalTransfer::new(&system.augmented, &system.c, &basis.eigenvalues, &basis.eigenvectors).unwrap();
    let h = transfer.from_gusts(0.0);
    let du = 1e-3;
    let at = |u: f64| {
        let t = aerostab::trim::trim(&model, u, &case.settings.trim).unwrap();
        let state: Vec<f64> = t
            .state
            .iter()
            .copied()
            .chain(std::iter::repeat(0.0))
            .take(system.augmented.state.len())
            .collect();
        let damping = a.damping.clone();
        let names: Vec<_> = r.outputs.iter().map(|o| o.name.clone()).collect();
        let (list, _) = aerostab::response::outputs::outputs(&system.augmented.model, None);
        let values = aerostab::response::outputs::evaluate(
            &system.augmented.model,
            &damping,
            u,
            &list,
            &state,
            &mut Default::default(),
        );
        (names, values)
    };
    let (names, plus) = at(10.0 + du);
    let (_, minus) = at(10.0 - du);
    let stations = system.augmented.gust_states.len();
    assert!(stations > 10, "every element is a station");
    for (i, name) in names.iter().enumerate() {
        if ![
            "aerostat.x",
            "aerostat.z",
            "aerostat.theta",
            "tether.top_tension",
            "tether.bottom_tension",
        ]
        .contains(&name.as_str())
        {
            continue;
        }
        let sensitivity = (plus[i] - minus[i]) / (2.0 * du);
        let slow: f64 = (0..stations).map(|s| h[(i, 3 * s)].re).sum();
        assert!(rel(slow, sensitivity) < 1e-5, "{name}: {slow} vs {sensitivity}");
    }
}

/// NETWORK.md section 13's mirror symmetry on set B (θ_w = 0): tethers 2 and 3 (images) have
/// equal rms, the payload's lateral mean is zero; and the in-plane magnitude combines its
/// components.
#[test]
fn the_symmetric_network_has_mirror_equal_statistics() {
    let (_, _, _, r) = response("lar-b-symmetric.json", 6.0, &[]);
    assert_eq!(r.status, Status::Stationary);
    assert!(rel(rms(&r, "tether2.tension"), rms(&r, "tether3.tension")) < 1e-9);
    let m = r.magnitudes.iter().find(|m| m.name == "payload.in_plane").unwrap();
    let components = rms(&r, "payload.in_plane.azimuthal").hypot(rms(&r, "payload.in_plane.zenithal"));
    assert!(rel(m.rms, components) < 1e-14);
}

/// An unstable trim has no stationary response: the status names the mode and its σ
/// (tether-100m at 6 m/s: the lateral pendulum of MODEL.md section 13's light-wind
/// instability, in the thesis' inertial added-mass form); at U = 0 there is no turbulence.
#[test]
fn outcomes_without_statistics() {
    let (_, _, a, r) = response("tether-100m.json", 6.0, &[]);
    assert!(!a.stable());
    match &r.status {
        Status::NotStationary { mode, sigma, .. } => {
            assert_eq!(mode, "pendulum");
            assert!(*sigma > 0.0);
        }
        other => panic!("{other:?}"),
    }
    assert!(r.outputs.is_empty() && r.system.is_none());
    assert!(r.status.message(6.0).unwrap().contains("pendulum"));
    let (_, _, _, calm) = response("baseline.json", 0.0, &[]);
    assert!(matches!(calm.status, Status::NoTurbulence { .. }), "{:?}", calm.status);
}

/// The production frequency route (the one Kaimal and the IEC coherence take: the gust
/// columns through the modes, the spectra's own Φ_gg) gives the Lyapunov covariance when it
/// is handed Dryden's spectra (1e-6 relative, section 4's agreement), and with full
/// coherence between the aerostat and the elements the same route agrees with the
/// Lyapunov route's `full` (the shared noise through each station's filter).
#[test]
fn the_production_frequency_route_agrees_for_dryden() {
    use aerostab::response::frequency_route::frequency_statistics;
    for coherence in ["none", "full"] {
        let set = [
            "turbulence.stations=aerostat,elements".to_string(),
            format!("turbulence.coherence={coherence}"),
            "tether.elements=4".to_string(),
        ];
        let set: Vec<&str> = set.iter().map(String::as_str).collect();
        let (case, model, a, r) = response("baseline.json", 10.0, &set);
        let system = r.system.as_ref().unwrap();
        let spec = case.turbulence.clone().unwrap();
        let toward = model.wind.direction();
        let (stats, summary) =
            frequency_statistics(&system.augmented, &a, &r.stations, &spec, &system.c, &toward).expect("route");
        assert!(summary.quadrature_error.is_some());
        for (k, o) in r.outputs.iter().enumerate() {
            let (sigma, _) = stats.sigma_and_rate(k);
            // `full` in the frequency route is coherence 1 with no phase between stations:
            // Dryden's filters have the same phase at every station only when their τ are
            // equal (a uniform wind, the MIL height rule: different L per height), so only
            // `none` must agree exactly.
            if coherence == "none" {
                assert!(rel(sigma, o.rms) < 1e-6, "{coherence} {}: {sigma} vs {}", o.name, o.rms);
            } else {
                assert!(rel(sigma, o.rms) < 0.2, "{coherence} {}: {sigma} vs {}", o.name, o.rms);
            }
        }
    }
}

/// RESPONSE.md section 5.3 on the symmetric set B (θ_w = 0): the vortex force across the
/// wind is antisymmetric, so the leash and tether-1 tensions (on the mirror plane) respond
/// only at second order — zero in the linear model (below 1e-6 of tether 2's amplitude:
/// finite-difference noise of the block coupling) — and tethers 2 and 3 respond equally and
/// in opposition (amplitudes equal to 1e-9, phases 180° apart to 1e-6 deg); the force is
/// the law's F₀ at ω = 2π f_n (f/f_n = 1 at 6 m/s).
#[test]
fn the_vortex_response_of_the_symmetric_sphere_network() {
    let (_, _, _, r) = response("lar-b-symmetric.json", 6.0, &[]);
    let v = r.vortex.as_ref().expect("the sphere sheds at 6 m/s");
    assert!((v.force.omega - 2.0 * std::f64::consts::PI * v.force.natural_frequency).abs() < 1e-12);
    assert!(rel(v.force.amplitude, 415.0) < 0.01, "{}", v.force.amplitude);
    let out = |name: &str| v.outputs.iter().find(|o| o.name == name).unwrap();
    let (t1, t2, t3, leash) = (
        out("tether1.tension"),
        out("tether2.tension"),
        out("tether3.tension"),
        out("leash.tension"),
    );
    assert!(t1.amplitude < 1e-6 * t2.amplitude && leash.amplitude < 1e-6 * t2.amplitude);
    assert!(rel(t2.amplitude, t3.amplitude) < 1e-9);
    let dphase = (t2.phase_deg.unwrap() - t3.phase_deg.unwrap()).rem_euclid(360.0);
    assert!((dphase - 180.0).abs() < 1e-6, "{dphase}");
    // Combined with turbulence: sqrt(σ² + |a|²/2).
    let y = r.outputs.iter().find(|o| o.name == "aerostat.y").unwrap();
    let a = out("aerostat.y");
    assert!(rel(y.with_vortex_rms.unwrap(), y.rms.hypot(a.rms)) < 1e-14);
}
