//! Review fixes: compare labels and rankings, converge counts, simulate round-off and
//! large perturbations, sweep warnings on stdout, compare plot titles.

mod common;

/// The binary run from the repository root (`common::run_binary`).
fn aerostab(args: &[&str]) -> (i32, String, String) {
    common::run_binary(args, Some(std::path::Path::new(env!("CARGO_MANIFEST_DIR"))))
}

fn temp_dir(name: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("aerostab-fixa-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

#[test]
fn a_variant_named_like_a_configuration_is_bad_input() {
    let (code, _, err) = aerostab(&[
        "compare",
        "cases/baseline.json",
        "--set-variant",
        "baseline:tether.length=100",
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("--set-variant") && err.contains("`baseline`") && err.contains("own label"),
        "{err}"
    );
}

#[test]
fn nothing_ranked_says_which_configuration_lacks_the_mode_and_titles_name_the_configurations() {
    let dir = temp_dir("compare");
    let d = dir.to_str().unwrap();
    let (code, out, err) = aerostab(&[
        "compare",
        "cases/baseline.json",
        "--set-variant",
        "fine:tether.elements=40",
        "--out",
        d,
    ]);
    assert_eq!(code, 0, "{err}");
    let line = out
        .lines()
        .find(|l| l.starts_with("longitudinal") && l.contains("tether_harmonic_2"))
        .expect("a row for tether_harmonic_2");
    assert!(!line.contains("no configuration has the mode resolved"), "{line}");
    assert!(
        line.contains("not every configuration") && line.contains("in baseline"),
        "{line}"
    );
    for f in ["compare-damping.svg", "compare-period.svg"] {
        let svg = std::fs::read_to_string(dir.join(f)).unwrap();
        assert!(
            svg.contains("baseline · fine"),
            "{f} title does not name the configurations"
        );
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn repeated_element_counts_are_bad_input() {
    let (code, _, err) = aerostab(&["converge", "cases/baseline.json", "--wind", "5", "--elements", "10,10"]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("--elements") && err.contains("once"), "{err}");
}

#[test]
fn round_off_responses_are_not_excited_and_a_large_perturbation_is_flagged() {
    let dir = temp_dir("simulate");
    let d = dir.to_str().unwrap();
    let (code, out, err) = aerostab(&[
        "simulate",
        "cases/baseline.json",
        "--wind",
        "5",
        "--perturb",
        "theta=3",
        "--out",
        d,
    ]);
    assert_eq!(code, 0, "{err}");
    for v in ["y", "phi", "psi"] {
        let line = out
            .lines()
            .find(|l| l.trim_start().starts_with(&format!("{v} ")))
            .unwrap_or_else(|| panic!("no line for {v}:\n{out}"));
        assert!(line.contains("not excited") && !line.contains('%'), "{line}");
    }
    assert!(out.contains("perturbation is large") && out.contains("theta"), "{out}");
    std::fs::remove_dir_all(&dir).unwrap();
    let (_, small, err) = aerostab(&[
        "simulate",
        "cases/baseline.json",
        "--wind",
        "5",
        "--duration",
        "2",
        "--out",
        d,
    ]);
    assert!(!small.contains("perturbation is large"), "{small}{err}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn sweep_prints_its_overload_warnings() {
    let dir = temp_dir("sweep");
    let d = dir.to_str().unwrap();
    let (code, out, err) = aerostab(&[
        "sweep",
        "cases/baseline.json",
        "--wind",
        "1:20:1",
        "--set",
        "tether.break_strength=4000",
        "--out",
        d,
    ]);
    assert_eq!(code, 0, "{err}");
    let line = out
        .lines()
        .find(|l| l.starts_with("warning: overload (safety factor < 1) at U = "))
        .unwrap_or_else(|| panic!("no overload line:\n{out}"));
    assert!(line.ends_with("speeds)") && line.contains("20 m/s"), "{line}");
    std::fs::remove_dir_all(&dir).unwrap();
}
