//! `scan` and `compare` on network cases (issue 13): set C (`cases/lar-c-symmetric.json`)
//! scanned over the leash length and over the aerostat kind (`network.aerostat`, a list of
//! words) runs and ranks; a bad kind exits 2 naming the field; compare of set C against a
//! `--set-variant` runs, and against a single-tether case is refused (exit 2). Few speeds
//! (0, 1, 2 m/s) and two designs keep each run near a second.

mod common;

use aerostab::model::network_case::AerostatKind;
use aerostab::model::{parse_case, CaseError};
use common::{run_binary, TempDir};

const SET_C: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/cases/lar-c-symmetric.json");
const SET_B: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/cases/lar-b-symmetric.json");
const BASELINE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/cases/baseline.json");
/// Set B's sphere (NETWORK.md Table 2.4) added to set C, so that one case flies either kind.
const SPHERE: &str = r#"network.sphere={"diameter":6.57,"mass":22.6,"buoyancy":1514,"drag_coefficient":0.15}"#;

fn report(dir: &TempDir) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(dir.0.join("out/report.json")).unwrap()).unwrap()
}

#[test]
fn a_leash_length_scan_of_set_c_runs_and_ranks() {
    let dir = TempDir::new("network-scan-leash");
    let out = dir.path("out");
    let (code, stdout, err) = run_binary(
        &[
            "scan",
            SET_C,
            "--param",
            "network.leash.length=20,33.3",
            "--wind",
            "0:2:1",
            "--out",
            &out,
        ],
        None,
    );
    assert_eq!(code, 0, "{stdout}\n{err}");
    assert!(stdout.contains("2 designs × 3 wind speeds"), "{stdout}");
    let r = report(&dir);
    let points = r["points"].as_array().unwrap();
    assert_eq!(points.len(), 2);
    for (p, leash) in points.iter().zip([20.0, 33.3]) {
        assert_eq!(p["design"][0].as_f64(), Some(leash));
        // Ranked: a trim at every speed, a worst ζ over U > 0.
        assert!(p["failures"].as_array().unwrap().is_empty(), "{p}");
        assert!(p["worst_zeta"].as_f64().is_some_and(f64::is_finite), "{p}");
    }
    assert!(!r["best_tied"].as_array().unwrap().is_empty(), "{r}");
    let csv = std::fs::read_to_string(dir.0.join("out/scan.csv")).unwrap();
    assert!(csv.starts_with("network.leash.length,wind_speed [m/s]"), "{csv}");
    assert_eq!(csv.lines().count(), 1 + 2 * 3, "{csv}");
}

#[test]
fn an_aerostat_kind_scan_runs_ranks_and_prints_the_words() {
    let dir = TempDir::new("network-scan-kind");
    let out = dir.path("out");
    let (code, stdout, err) = run_binary(
        &[
            "scan",
            SET_C,
            "--set",
            SPHERE,
            "--param",
            "network.aerostat=streamlined,sphere",
            "--wind",
            "0:2:1",
            "--out",
            &out,
        ],
        None,
    );
    assert_eq!(code, 0, "{stdout}\n{err}");
    assert!(
        stdout.contains("best design: network.aerostat = ") || stdout.contains("no single best design"),
        "{stdout}"
    );
    let r = report(&dir);
    let points = r["points"].as_array().unwrap();
    assert_eq!(points[0]["design"][0], "streamlined");
    assert_eq!(points[1]["design"][0], "sphere");
    for p in points {
        assert!(p["worst_zeta"].as_f64().is_some_and(f64::is_finite), "{p}");
    }
    // Two different systems, not one design twice.
    assert_ne!(points[0]["min_zeta"], points[1]["min_zeta"]);
    let csv = std::fs::read_to_string(dir.0.join("out/scan.csv")).unwrap();
    assert!(
        csv.lines().skip(1).take(3).all(|l| l.starts_with("streamlined,")),
        "{csv}"
    );
    assert!(csv.lines().skip(4).all(|l| l.starts_with("sphere,")), "{csv}");
    // A categorical axis: the words at 0, 1 in the map's label, and in the table.
    let svg = std::fs::read_to_string(dir.0.join("out/stability-map.svg")).unwrap();
    assert!(svg.contains("0 = streamlined, 1 = sphere"), "the map's axis legend");
    let html = std::fs::read_to_string(dir.0.join("out/index.html")).unwrap();
    assert!(html.contains(">sphere</td>"), "the table gives the word");
}

#[test]
fn bad_scan_values_exit_2_naming_the_field_or_the_rule() {
    let dir = TempDir::new("network-scan-bad");
    let out = dir.path("out");
    for (param, expected) in [
        ("network.aerostat=streamlined,blimp", "network.aerostat"),
        // Set C has no sphere section: the chosen kind's section must exist.
        ("network.aerostat=streamlined,sphere", "network.aerostat"),
        ("network.leash.length=33.3,20", "must increase"),
        ("network.aerostat=sphere,sphere", "given twice"),
        ("network.leash.length=20,,33.3", "empty value"),
    ] {
        let (code, stdout, err) = run_binary(
            &["scan", SET_C, "--param", param, "--wind", "0:2:1", "--out", &out],
            None,
        );
        assert_eq!(code, 2, "{param}: {stdout}\n{err}");
        assert!(err.contains(expected), "{param}: {err}");
        assert!(!dir.0.join("out").exists(), "{param}: nothing is written");
    }
}

#[test]
fn compare_of_set_c_and_a_variant_runs_and_a_mix_with_a_single_tether_is_refused() {
    let dir = TempDir::new("network-compare");
    let out = dir.path("out");
    let (code, stdout, err) = run_binary(
        &[
            "compare",
            SET_C,
            "--set-variant",
            "long:network.leash.length=50",
            "--wind",
            "0:2:1",
            "--at",
            "2",
            "--out",
            &out,
        ],
        None,
    );
    assert_eq!(code, 0, "{stdout}\n{err}");
    // The mirror blocks and the network's names, ranked across both configurations.
    for expected in [
        "antisymmetric payload.cross",
        "symmetric    leash.pendulum.along",
        "long",
    ] {
        assert!(stdout.contains(expected), "{expected}: {stdout}");
    }
    assert!(dir.0.join("out/index.html").exists());
    let (code, _, err) = run_binary(
        &[
            "compare",
            SET_C,
            BASELINE,
            "--wind",
            "0:2:1",
            "--out",
            &dir.path("mixed"),
        ],
        None,
    );
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("network case") && err.contains("single-tether") && err.contains("baseline"),
        "{err}"
    );
    assert!(!dir.0.join("mixed").exists());
}

fn with(path: &str, sets: &[&str]) -> Result<aerostab::model::Case, CaseError> {
    let text = std::fs::read_to_string(path).unwrap();
    let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
    parse_case(&text, path, &sets)
}

fn fields(e: CaseError) -> Vec<String> {
    match e {
        CaseError::Invalid { problems, .. } => problems.into_iter().map(|p| p.field).collect(),
        other => vec![other.to_string()],
    }
}

#[test]
fn network_aerostat_chooses_the_kind_and_names_itself_when_its_section_is_missing() {
    // The default: the section the case gives.
    let c = with(SET_C, &[]).unwrap();
    assert_eq!(
        c.network.as_ref().unwrap().kind(c.aerostat.is_some()),
        AerostatKind::Streamlined
    );
    let b = with(SET_B, &[]).unwrap();
    assert_eq!(
        b.network.as_ref().unwrap().kind(b.aerostat.is_some()),
        AerostatKind::Sphere
    );
    // Explicit and the same: the same case, the same size.
    let explicit = with(SET_C, &["network.aerostat=streamlined"]).unwrap();
    assert_eq!(explicit.budget_elements(), c.budget_elements());
    // Both sections, the choice picks one; the sphere has 6 states fewer (12 → 6).
    let sphere = with(SET_C, &[SPHERE, "network.aerostat=sphere"]).unwrap();
    let n = sphere.network.as_ref().unwrap();
    assert_eq!(n.kind(sphere.aerostat.is_some()), AerostatKind::Sphere);
    assert_eq!(
        sphere.budget_elements() + 1,
        c.budget_elements(),
        "the budget sees the kind"
    );
    // The chosen kind's section must exist.
    let e = with(SET_C, &["network.aerostat=sphere"]).unwrap_err();
    assert_eq!(fields(e), ["network.aerostat"]);
    let e = with(SET_B, &["network.aerostat=streamlined"]).unwrap_err();
    assert_eq!(fields(e), ["network.aerostat"]);
    // Not a kind: the deserializer names the field.
    let e = with(SET_C, &["network.aerostat=blimp"]).unwrap_err().to_string();
    assert!(e.contains("network.aerostat") && e.contains("blimp"), "{e}");
}
