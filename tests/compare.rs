//! Configuration comparisons: a mode named otherwise in one configuration is still
//! compared (by its branch), configurations that tie are not ranked, and every named mode
//! is compared, not only the plotted ones.

mod common;

use aerostab::compare::{configuration, sweep_all};
use aerostab::linearize::BlockKind;
use aerostab::report::compare_files::{compare_files, CompareProvenance, CompareReport};
use aerostab::report::sweep_files::PLOTTED_MODES;
use aerostab::sweep::default_speeds;

fn compare(variant: &[&str]) -> CompareReport {
    let path = common::case_path("baseline.json");
    let configs = vec![
        configuration(&path, "baseline".into(), vec![]).unwrap(),
        configuration(&path, "variant".into(), variant.iter().map(|s| s.to_string()).collect()).unwrap(),
    ];
    let speeds = default_speeds();
    let sweeps = sweep_all(configs, &speeds).unwrap();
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
    let same = format!("tether.length={}", case.tether.as_ref().unwrap().length);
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

/// Every named mode of every configuration is compared, not only those the plots draw
/// (before: the first configuration's six lowest per block, the plotting cap, chose them);
/// a mode only the second configuration has (its finer chain resolves more harmonics) is
/// compared too, and the first configuration's row says it has none.
#[test]
fn every_named_mode_of_every_configuration_is_compared() {
    let path = common::case_path("baseline.json");
    let configs = vec![
        configuration(&path, "baseline".into(), vec![]).unwrap(),
        configuration(&path, "fine".into(), vec!["tether.elements=12".into()]).unwrap(),
    ];
    let sweeps = sweep_all(configs, &[0.0, 2.0, 5.0, 10.0]).unwrap();
    let provenance = CompareProvenance::new(&sweeps, &[], &[("fine".into(), vec!["tether.elements=12".into()])]);
    let r = CompareReport::new(&sweeps, &[5.0], provenance);
    let compared: Vec<(BlockKind, &str)> = r.modes.iter().map(|m| (m.block, m.name.as_str())).collect();
    for s in &sweeps {
        for t in s.sweep.tracks.iter().filter(|t| !t.name.starts_with("mixed:")) {
            assert!(
                compared.contains(&(t.block, t.name.as_str())),
                "{} {} of {} is not compared",
                t.block.as_str(),
                t.name,
                s.configuration.label
            );
        }
    }
    assert!(compared.len() > 2 * PLOTTED_MODES, "{compared:?}");
    let only_fine = r
        .modes
        .iter()
        .find(|m| sweeps[0].sweep.branch(m.block, &m.name).is_none())
        .expect("the 12-element chain has a harmonic the 10-element one has not");
    assert!(only_fine.rows[0].at.iter().all(|a| a.zeta.is_none()), "{only_fine:?}");
    assert!(only_fine.rows[1].at.iter().any(|a| a.zeta.is_some()), "{only_fine:?}");
}
