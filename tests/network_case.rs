//! Network case files (issue 13): `cases/lar-b-symmetric.json` runs through `analyze`
//! (passive lengths, trim, modes named per line and body, `--json` with the per-line
//! summary), bad network fields exit 2 naming the field, `simulate` and `converge` run on
//! it, and a network without enough lift says why with its numbers.

mod common;

use common::run_binary;

const CASE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/cases/lar-b-symmetric.json");

#[test]
fn the_set_b_case_is_analysed_with_modes_named_per_group() {
    let dir = std::env::temp_dir().join(format!("aerostab-network-case-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let json = dir.join("a.json");
    let (code, out, err) = run_binary(
        &["analyze", CASE, "--wind", "3", "--json", json.to_str().unwrap()],
        None,
    );
    assert_eq!(code, 0, "{out}\n{err}");
    for name in [
        "leash.pendulum.along",
        "leash.pendulum.cross",
        "leash.axial",
        "payload.along",
        "tether1.inplane.h1",
    ] {
        assert!(out.contains(name), "{name} missing:\n{out}");
    }
    let report: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    let lines = report["trim"]["lines"].as_array().expect("per-line summary");
    let names: Vec<&str> = lines.iter().map(|l| l["name"].as_str().unwrap()).collect();
    assert_eq!(names, ["tether1", "tether2", "tether3", "leash"]);
    // Symmetric configuration, wind along tether 1's plane: tethers 2 and 3 carry equal
    // tensions (mirror images), to the trim's tolerance.
    let top = |i: usize| lines[i]["top_tension"].as_f64().unwrap();
    assert!((top(1) - top(2)).abs() < 1e-6 * top(1), "{} vs {}", top(1), top(2));
    let bodies = report["trim"]["bodies"].as_array().expect("per-body summary");
    assert_eq!(bodies.len(), 2);
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn bad_network_fields_exit_2_with_the_field() {
    for (set, field) in [
        ("network.zenith_deg=95", "network.zenith_deg"),
        ("network.leash.length=-1", "network.leash.length"),
        ("network.tether_elements=0", "network.tether_elements"),
        ("network.payload.mass=0", "network.payload.mass"),
        (
            "network.tether_lengths=\"active\"",
            "network.tether_lengths: expected \"passive\" or three",
        ),
        ("network.tether_lengths=[400,400]", "network.tether_lengths: expected"),
        (
            "network.rope.density=0.01",
            "network.rope.density: the rope's axial wave speed",
        ),
    ] {
        let (code, out, err) = run_binary(&["analyze", CASE, "--wind", "3", "--set", set], None);
        assert_eq!(code, 2, "{set}: {out}\n{err}");
        assert!(err.contains(field), "{set}: {err}");
    }
}

#[test]
fn simulate_and_converge_run_a_network_case() {
    // Issue 13: both work on a network (tests/network_simulate.rs, tests/network_converge.rs);
    // the sphere is perturbed in translation only.
    let dir = std::env::temp_dir().join(format!("aerostab-network-case-sim-{}", std::process::id()));
    let d = dir.to_str().unwrap();
    let (code, out, err) = run_binary(
        &[
            "simulate",
            CASE,
            "--wind",
            "3",
            "--duration",
            "0.2",
            "--out",
            d,
            "--force",
        ],
        None,
    );
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("payload.x") && out.contains("leash.top_tension"), "{out}");
    std::fs::remove_dir_all(&dir).ok();
    let (code, out, err) = run_binary(&["converge", CASE, "--wind", "3", "--elements", "5,10"], None);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("leash.pendulum"), "{out}");
    let (code, _, err) = run_binary(
        &[
            "converge",
            CASE,
            "--wind",
            "3",
            "--elements",
            "5,10",
            "--drag-lumping",
            "node",
        ],
        None,
    );
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("--drag-lumping"), "{err}");
    // A single-tether case cannot turn its wind.
    let baseline = concat!(env!("CARGO_MANIFEST_DIR"), "/cases/baseline.json");
    let (code, _, err) = run_binary(
        &[
            "analyze",
            baseline,
            "--wind",
            "3",
            "--set",
            "environment.wind.direction_deg=90",
        ],
        None,
    );
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("environment.wind.direction_deg"), "{err}");
}

#[test]
fn a_network_without_enough_lift_says_why() {
    let (code, _, err) = run_binary(
        &["analyze", CASE, "--wind", "3", "--set", "network.sphere.buoyancy=100"],
        None,
    );
    assert_eq!(code, 1, "{err}");
    assert!(err.contains("no equilibrium") && err.contains("N"), "{err}");
}
