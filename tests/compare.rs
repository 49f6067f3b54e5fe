//! Configuration comparisons: a mode named otherwise in one configuration is still
//! compared (by its branch), and configurations that tie are not ranked.

mod common;

use aerostab::compare::{configuration, sweep_all};
use aerostab::report::compare_files::{compare_files, CompareProvenance, CompareReport};
use aerostab::sweep::default_speeds;

fn compare(variant: &[&str]) -> CompareReport {
    let path = common::case_path("baseline.json");
    let configs = vec![
        configuration(&path, "baseline".into(), vec![]).unwrap(),
        configuration(&path, "variant".into(), variant.iter().map(|s| s.to_string()).collect()).unwrap(),
    ];
    let speeds = default_speeds();
    let sweeps = sweep_all(configs, &speeds);
    let variants = [("variant".to_string(), variant.iter().map(|s| s.to_string()).collect())];
    let provenance = CompareProvenance::new(&sweeps, &[], &variants);
    CompareReport::new(&sweeps, &[1.0, 10.0], provenance)
}

/// The relative added-mass form's classifier names the pitch branch
/// `mixed:axial_spring+pitch` at most speeds; the comparison takes that branch (the one
/// with the most points named `pitch`), says so, and plots it.
#[test]
fn a_mode_named_otherwise_is_compared_by_its_branch() {
    let r = compare(&["aerostat.added_mass.form=relative"]);
    let pitch = r.modes.iter().find(|m| m.name == "pitch").expect("pitch is compared");
    let row = &pitch.rows[1];
    assert_eq!(row.branch_name.as_deref(), Some("mixed:axial_spring+pitch"), "{row:?}");
    assert!(
        row.worst_zeta.is_some() && row.at.iter().all(|a| a.zeta.is_some()),
        "{row:?}"
    );
    assert!(pitch.rows[0].branch_name.is_none());
    let files = compare_files(&r).unwrap();
    let damping = &files.iter().find(|(n, _)| n == "compare-damping.svg").unwrap().1;
    let svg = String::from_utf8_lossy(damping);
    assert!(
        svg.contains("variant (mixed:axial_spring+pitch)"),
        "the substituted branch is plotted and labelled"
    );
}

/// Two configurations that are the same case have equal worst ζ everywhere: no most or
/// least damped one is named (before: the last one was named both).
#[test]
fn tied_configurations_are_not_ranked() {
    let (case, _) = common::baseline(&[]);
    let same = format!("tether.length={}", case.tether.length);
    let r = compare(&[same.as_str()]);
    for m in &r.modes {
        if m.ranking.top.is_empty() {
            // Nothing to rank: the mode is an unresolved harmonic (never ranked).
            assert!(m.rows.iter().all(|r| r.unresolved && r.worst_zeta.is_none()), "{m:?}");
            continue;
        }
        assert!(m.ranking.tied, "{} {}: {:?}", m.block.as_str(), m.name, m.ranking);
        assert!(m.ranking.describe().starts_with("tied within Δζ = 0.001: "));
    }
}

/// The comparison's plot legends mark the branches the chain does not resolve (the 2nd
/// harmonic at n = 10: its ζ errs by 8 % with the element-mean lumping).
#[test]
fn compare_plots_mark_unresolved_branches() {
    let r = compare(&["aerostat.added_mass.form=relative"]);
    let files = aerostab::report::compare_files::compare_files(&r).unwrap();
    let damping = files
        .iter()
        .find(|(name, _)| name == "compare-damping.svg")
        .map(|(_, bytes)| String::from_utf8_lossy(bytes).into_owned())
        .unwrap();
    assert!(
        damping.contains("(unresolved)"),
        "no unresolved mark in compare-damping.svg"
    );
}
