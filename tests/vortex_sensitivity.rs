//! The vortex response's sensitivity to the tethers' C_dn and n_t (RESPONSE.md section 5.3,
//! `src/response/vortex_sensitivity.rs`) on the symmetric set B at 6 m/s.

mod common;

use aerostab::analysis::analyze;
use aerostab::model::{load_case, Provenance};
use aerostab::report::response_files::response_files;
use aerostab::report::response_json::ResponseReport;
use aerostab::report::response_text::render_response;
use aerostab::response::vortex_sensitivity::{run_variant, variants, Variant, Varied};
use aerostab::response::{respond, Response};
use aerostab::trim::system::model_of;

fn response(overrides: &[&str]) -> (aerostab::model::Case, aerostab::analysis::Analysis, Response) {
    let overrides: Vec<String> = overrides.iter().map(|s| s.to_string()).collect();
    let case = load_case(&common::case_path("lar-b-symmetric.json"), &overrides).expect("case loads");
    let model = model_of(&case).expect("model builds");
    let a = analyze(&model, 6.0, &case.settings).expect("analysis");
    let r = respond(&case, &model, &a).expect("response");
    (case, a, r)
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs().max(f64::MIN_POSITIVE)
}

/// The rows: the nominal first, with the nominal response's own values (bit for bit); C_dn
/// × 0.8 and × 1.25; n_t = 10 and 40. Every row has finite amplitudes, the same F₀ and ω
/// (they depend on U and f_n alone), the nearest mode in the antisymmetric block (the only
/// one the cross-wind force excites) and, as section 5.3 says of the symmetric
/// configuration, tethers 2 and 3 equal (to 1e-9) and opposite (180° to 1e-6 deg), tether 1
/// below 1e-6 of them. The variant with C_dn × 1.0 and the case's n_t, computed from
/// scratch, is the nominal row (to 1e-9: its output rows come from the model without gust
/// states). Every variant changes the response (the table is not the nominal five times).
#[test]
fn the_rows_of_set_b_at_6_m_s() {
    let (case, a, r) = response(&[]);
    let v = r.vortex.as_ref().expect("the sphere sheds at 6 m/s");
    let rows = v
        .sensitivity
        .as_ref()
        .expect("the response command computes the sensitivity");
    let kinds: Vec<(Varied, f64, usize)> = rows
        .iter()
        .map(|x| (x.variant.varied, x.variant.c_dn_factor, x.variant.tether_elements))
        .collect();
    assert_eq!(
        kinds,
        [
            (Varied::Nominal, 1.0, 20),
            (Varied::NormalDrag, 0.8, 20),
            (Varied::NormalDrag, 1.25, 20),
            (Varied::TetherElements, 1.0, 10),
            (Varied::TetherElements, 1.0, 40),
        ]
    );
    let out = |name: &str| v.outputs.iter().chain(&v.magnitudes).find(|o| o.name == name).unwrap();
    let nominal = &rows[0];
    assert_eq!(nominal.failure, None);
    assert_eq!(nominal.omega, Some(v.force.omega));
    assert_eq!(nominal.force, Some(v.force.amplitude));
    assert_eq!(nominal.aerostat_y, Some(out("aerostat.y").amplitude));
    assert_eq!(
        nominal.payload_out_of_plane,
        Some(out("payload.out_of_plane").amplitude)
    );
    assert_eq!(nominal.payload_in_plane_peak, Some(out("payload.in_plane").amplitude));
    let names: Vec<&str> = nominal.tensions.iter().map(|t| t.name.as_str()).collect();
    assert_eq!(names, ["tether1.tension", "tether2.tension", "tether3.tension"]);
    for t in &nominal.tensions {
        assert_eq!(t, out(&t.name));
    }
    for x in rows {
        let label = x.variant.label();
        assert_eq!(x.failure, None, "{label}");
        assert_eq!((x.omega, x.force), (nominal.omega, nominal.force), "{label}");
        for a in [x.aerostat_y, x.payload_out_of_plane, x.payload_in_plane_peak] {
            assert!(a.unwrap().is_finite(), "{label}");
        }
        let (t1, t2, t3) = (&x.tensions[0], &x.tensions[1], &x.tensions[2]);
        assert!(t2.amplitude.is_finite() && t2.amplitude > 0.0, "{label}");
        assert!(
            rel(t2.amplitude, t3.amplitude) < 1e-9,
            "{label}: {} vs {}",
            t2.amplitude,
            t3.amplitude
        );
        let dphase = (t2.phase_deg.unwrap() - t3.phase_deg.unwrap()).rem_euclid(360.0);
        assert!((dphase - 180.0).abs() < 1e-6, "{label}: {dphase}");
        assert!(t1.amplitude < 1e-6 * t2.amplitude, "{label}: {}", t1.amplitude);
        let m = x.nearest_mode.as_ref().expect("a nearest mode");
        assert_eq!(m.block.as_str(), "antisymmetric", "{label}: {}", m.name);
        assert!(rel(m.detuning * m.omega_d, x.omega.unwrap() - m.omega_d) < 1e-12);
        if x.variant.varied != Varied::Nominal {
            assert!(
                rel(x.payload_in_plane_peak.unwrap(), nominal.payload_in_plane_peak.unwrap()) > 1e-4,
                "{label} did not change the response"
            );
        }
    }
    let again = run_variant(
        &case,
        6.0,
        Variant {
            varied: Varied::NormalDrag,
            c_dn_factor: 1.0,
            c_dn: nominal.variant.c_dn,
            tether_elements: 20,
        },
    );
    assert_eq!(again.failure, None);
    assert_eq!((again.omega, again.force), (nominal.omega, nominal.force));
    assert_eq!(again.nearest_mode, nominal.nearest_mode);
    for (a, b) in [
        (again.aerostat_y, nominal.aerostat_y),
        (again.payload_in_plane_peak, nominal.payload_in_plane_peak),
    ] {
        assert!(rel(a.unwrap(), b.unwrap()) < 1e-9, "{a:?} vs {b:?}");
    }
    for (a, b) in again.tensions.iter().zip(&nominal.tensions).skip(1) {
        assert!(
            rel(a.amplitude, b.amplitude) < 1e-9,
            "{}: {} vs {}",
            a.name,
            a.amplitude,
            b.amplitude
        );
    }
    // The reports carry the table: the JSON under response.vortex.sensitivity, the text and
    // the page one row per variant.
    let json: serde_json::Value =
        serde_json::from_str(&ResponseReport::new(&case, &Provenance::in_memory(), &a, &r).to_json()).unwrap();
    let listed = json["response"]["vortex"]["sensitivity"].as_array().expect("a list");
    assert_eq!(listed.len(), rows.len());
    assert_eq!(listed[3]["tether_elements"], 10);
    assert_eq!(listed[1]["varied"], "normal_drag");
    assert!(listed[0]["failure"].is_null());
    let text = render_response("set B", &r);
    assert!(text.contains("sensitivity to the tethers' C_dn and n_t"), "{text}");
    let files = response_files(&case, &Provenance::in_memory(), &a, &r).unwrap();
    let page = String::from_utf8(files[0].1.clone()).unwrap();
    assert!(page.contains("id=\"vortex-sensitivity\""));
    for x in rows {
        assert!(text.contains(&x.variant.label()), "{}", x.variant.label());
        assert!(page.contains(&x.variant.label()), "{}", x.variant.label());
    }
}

/// A variant without a response (here an invalid one: a negative C_dn) is recorded with its
/// reason and null values; it never aborts.
#[test]
fn a_failed_variant_records_why() {
    let case = load_case(&common::case_path("lar-b-symmetric.json"), &[]).unwrap();
    let row = run_variant(
        &case,
        6.0,
        Variant {
            varied: Varied::NormalDrag,
            c_dn_factor: -1.0,
            c_dn: -1.2,
            tether_elements: 20,
        },
    );
    let why = row.failure.expect("a failure");
    assert!(why.contains("normal_drag"), "{why}");
    assert!(row.omega.is_none() && row.aerostat_y.is_none() && row.tensions.is_empty());
    // The variants of a case: n_t halved (at least 2) and doubled (at most 80), never the
    // nominal count twice.
    let mut small = case.clone();
    small.network.as_mut().unwrap().tether_elements = 3;
    let counts: Vec<usize> = variants(&small).iter().map(|v| v.tether_elements).collect();
    assert_eq!(counts, [3, 3, 3, 2, 6]);
    small.network.as_mut().unwrap().tether_elements = 60;
    let counts: Vec<usize> = variants(&small).iter().map(|v| v.tether_elements).collect();
    assert_eq!(counts, [60, 60, 60, 30, 80]);
    small.network.as_mut().unwrap().tether_elements = 2;
    let counts: Vec<usize> = variants(&small).iter().map(|v| v.tether_elements).collect();
    assert_eq!(counts, [2, 2, 2, 4]);
}

/// `--set vortex_shedding.sensitivity=false` removes the table from the response, the JSON,
/// the text and the page; the vortex response itself is unchanged. A value that is not a
/// boolean is refused as bad input naming the field (exit 2).
#[test]
fn the_option_off_removes_the_section() {
    let (case, a, r) = response(&["vortex_shedding.sensitivity=false"]);
    let v = r.vortex.as_ref().expect("still a vortex response");
    assert!(v.sensitivity.is_none());
    let json = ResponseReport::new(&case, &Provenance::in_memory(), &a, &r).to_json();
    assert!(!json.contains("\"sensitivity\": ["), "{json}");
    assert!(!render_response("set B", &r).contains("sensitivity to the tethers"));
    let files = response_files(&case, &Provenance::in_memory(), &a, &r).unwrap();
    let page = String::from_utf8(files[0].1.clone()).unwrap();
    assert!(page.contains("Vortex shedding") && !page.contains("vortex-sensitivity"));
    let path = common::case_path("lar-b-symmetric.json");
    let (code, _, err) = common::run_binary(
        &[
            "response",
            path.to_str().unwrap(),
            "--wind",
            "6",
            "--set",
            "vortex_shedding.sensitivity=maybe",
        ],
        None,
    );
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("sensitivity"), "{err}");
}
