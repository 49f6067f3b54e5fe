//! The `analyze --json` contract of a network case (issue 13): `payload.position`,
//! `payload.offset.in_plane`/`out_of_plane` (NETWORK.md section 12.1), `payload.compliance`
//! (3×3, m/N), top-level `lines` (one per line), `blocks` as a named list. Through the
//! binary, in a temporary folder.

use std::path::PathBuf;
use std::process::Command;

use serde_json::Value;

/// P's distance from p_d at zero wind with the passive lengths [m]: they put P on p_d to
/// `PASSIVE_TOLERANCE` (1e-8 m, src/trim/system.rs); the analyze trim re-converges to its
/// own residual, far below a micrometre.
const CALM_OFFSET: f64 = 1e-6;

/// Round-off of the focal-error components against the offset's own components [m]: the
/// same numbers through a dot product with a unit axis (θ_ze = 0: n̂ = ẑ, û = x̂).
const ROUND_OFF: f64 = 1e-12;

fn temp_dir(tag: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("aerostab-network-json-{tag}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn analyze(case: &str, wind: f64, tag: &str) -> Value {
    let dir = temp_dir(tag);
    let path = dir.join("a.json");
    let root = env!("CARGO_MANIFEST_DIR");
    let out = Command::new(env!("CARGO_BIN_EXE_aerostab"))
        .current_dir(root)
        .args(["analyze", case, "--wind", &wind.to_string(), "--json"])
        .arg(&path)
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let text = std::fs::read_to_string(&path).unwrap();
    std::fs::remove_dir_all(&dir).unwrap();
    assert!(!text.contains("NaN"));
    serde_json::from_str(&text).unwrap()
}

fn f(v: &Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"))
}

fn vector3(v: &Value, what: &str) -> [f64; 3] {
    let a = v.as_array().unwrap_or_else(|| panic!("{what}: not an array"));
    assert_eq!(a.len(), 3, "{what}");
    [f(&a[0]), f(&a[1]), f(&a[2])]
}

fn shapes(v: &Value) {
    let p = &v["payload"];
    vector3(&p["position"], "payload.position");
    vector3(&p["offset"]["vector"], "payload.offset.vector");
    for key in ["in_plane", "out_of_plane", "azimuthal", "zenithal", "norm"] {
        f(&p["offset"][key]);
    }
    let c = &p["compliance"];
    assert!(p["compliance_problem"].is_null(), "{}", p["compliance_problem"]);
    for key in ["inertial", "stiffness", "principal_axes"] {
        let rows = c[key].as_array().unwrap_or_else(|| panic!("compliance.{key}"));
        assert_eq!(rows.len(), 3);
        for r in rows {
            vector3(r, key);
        }
    }
    vector3(&c["singular_values"], "singular_values");
    let principal = vector3(&c["principal_values"], "principal_values");
    assert!(
        principal.iter().all(|&x| x > 0.0),
        "a stable network is stiff: {principal:?}"
    );
    f(&c["asymmetry"]);
    let lines = v["lines"].as_array().unwrap();
    let names: Vec<&str> = lines.iter().map(|l| l["name"].as_str().unwrap()).collect();
    assert_eq!(names, ["tether1", "tether2", "tether3", "leash"]);
    for l in lines {
        for key in [
            "top_tension",
            "bottom_tension",
            "max_tension",
            "safety_factor",
            "lowest_z",
        ] {
            assert!(f(&l[key]).is_finite(), "{key}");
        }
        assert!(f(&l["top_tension"]) > 0.0 && f(&l["safety_factor"]) > 1.0);
    }
    // The blocks: a list with names, whose eigenvalues are every state's.
    let blocks = v["blocks"].as_array().unwrap();
    let mut count = 0;
    for b in blocks {
        let name = b["name"].as_str().unwrap();
        assert!(["symmetric", "antisymmetric", "full"].contains(&name), "{name}");
        for e in b["eigenvalues"].as_array().unwrap() {
            assert_eq!(e.as_array().unwrap().len(), 2);
            count += 1;
        }
    }
    assert_eq!(count, v["state_matrix"]["size"].as_u64().unwrap() as usize);
    for m in v["modes"].as_array().unwrap() {
        let block = m["block"].as_str().unwrap();
        assert!(blocks.iter().any(|b| b["name"] == block), "mode block {block}");
    }
}

#[test]
fn streamlined_symmetric_payload_keys_and_offsets() {
    let calm = analyze("cases/lar-c-symmetric.json", 0.0, "c0");
    shapes(&calm);
    let e = &calm["payload"]["offset"];
    assert!(f(&e["norm"]) < CALM_OFFSET, "zero wind: P on p_d ({})", e["norm"]);
    assert_eq!(e["basis"], "wind", "θ_ze = 0: the in-plane axes are the wind frame's");

    let windy = analyze("cases/lar-c-symmetric.json", 3.0, "c3");
    shapes(&windy);
    let e = &windy["payload"]["offset"];
    let vector = vector3(&e["vector"], "offset");
    let p = vector3(&windy["payload"]["position"], "position");
    let p_d = vector3(&windy["payload"]["desired_position"], "p_d");
    for k in 0..3 {
        assert!((vector[k] - (p[k] - p_d[k])).abs() <= ROUND_OFF);
    }
    // θ_ze = 0, wind toward +x, the x–z mirror plane: the defocus is the offset's z, the
    // in-plane error its x (downwind), and there is no cross-wind error.
    assert!(vector[0] > 1e-3, "the wind pushes P downwind: {vector:?}");
    assert!((f(&e["out_of_plane"]) - vector[2]).abs() <= ROUND_OFF);
    assert!((f(&e["in_plane"]) - vector[0]).abs() <= ROUND_OFF + 1e-9 * vector[0]);
    assert!((f(&e["zenithal"]) - vector[0]).abs() <= ROUND_OFF);
    assert!(f(&e["azimuthal"]).abs() <= 1e-9, "{}", e["azimuthal"]);
}

#[test]
fn sphere_payload_keys() {
    let v = analyze("cases/lar-b-symmetric.json", 3.0, "b3");
    shapes(&v);
    let c = &v["payload"]["compliance"];
    assert!(f(&c["asymmetry"]) > 0.0, "in wind, drag makes C non-symmetric");
}
