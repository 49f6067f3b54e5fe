//! Configuration comparisons: several cases, or variants of one case made with `--set`
//! overrides, swept over the same wind speeds; per named mode, the damping ratio and
//! period of every configuration side by side.
//!
//! Worst ζ of a mode is compared over one set of speeds for every configuration
//! ([`common_speeds`]): the speeds above zero at which every configuration that has the
//! mode has a rankable point of it (analysed, resolved, not neutral, ζ defined); the
//! other speeds are dropped and listed. Configurations whose worst ζ differ by less than
//! `settings.report.zeta_resolution` are tied ([`crate::ranking`]).

use crate::linearize::BlockKind;
use crate::model::{parse_case, read_case_file, Case, CaseError, Model, Provenance};
use crate::report::sweep_files::plotted_tracks;
use crate::report::sweep_json::{SweepReport, TrackPointRecord, TrackRecord};
use crate::sweep::run_sweep;

/// One configuration to compare.
#[derive(Debug, Clone)]
pub struct Configuration {
    pub label: String,
    /// Overrides that made it from its case file (empty for a plain case).
    pub overrides: Vec<String>,
    pub case: Case,
    /// The case file, its hash and the overrides (the common `--set`s, then the variant's).
    pub provenance: Provenance,
}

/// A variant argument `NAME:k=v,k=v` → (name, overrides).
pub fn parse_variant(text: &str) -> Result<(String, Vec<String>), String> {
    let (name, sets) = text
        .split_once(':')
        .ok_or_else(|| format!("--set-variant {text}: expected NAME:key=value[,key=value…]"))?;
    let name = name.trim();
    if name.is_empty() {
        return Err(format!("--set-variant {text}: the NAME before ':' is empty"));
    }
    let sets: Vec<String> = sets
        .split(',')
        .map(|s| s.trim().to_string())
        .filter(|s| !s.is_empty())
        .collect();
    if sets.is_empty() {
        return Err(format!("--set-variant {text}: no key=value after the name"));
    }
    Ok((name.to_string(), sets))
}

/// Load a case file with overrides, for a configuration.
pub fn configuration(
    path: &std::path::Path,
    label: String,
    overrides: Vec<String>,
) -> Result<Configuration, CaseError> {
    let text = read_case_file(path)?;
    let case = parse_case(&text, &path.display().to_string(), &overrides)?;
    let provenance = Provenance::from_file(path, text.as_bytes(), &overrides);
    Ok(Configuration {
        label,
        overrides,
        case,
        provenance,
    })
}

/// A configuration's sweep.
pub struct ConfigurationSweep {
    pub configuration: Configuration,
    pub report: SweepReport,
}

pub fn sweep_all(configurations: Vec<Configuration>, speeds: &[f64]) -> Vec<ConfigurationSweep> {
    configurations
        .into_iter()
        .map(|c| {
            let model = Model::from_case(&c.case);
            let sweep = run_sweep(&model, speeds, &c.case.settings);
            let report = SweepReport::recorded(&c.case, &sweep, c.provenance.clone());
            ConfigurationSweep {
                configuration: c,
                report,
            }
        })
        .collect()
}

/// The named modes compared: the names of the first configuration's plotted modes in each
/// block (mixed modes left out), in frequency order.
pub fn compared_modes(sweeps: &[ConfigurationSweep]) -> Vec<(BlockKind, String)> {
    let mut out = vec![];
    if let Some(first) = sweeps.first() {
        for block in [BlockKind::Longitudinal, BlockKind::Lateral] {
            for t in plotted_tracks(&first.report, block, false) {
                if !t.name.starts_with("mixed:") && !out.contains(&(block, t.name.clone())) {
                    out.push((block, t.name.clone()));
                }
            }
        }
    }
    out
}

/// A configuration's branch for a named mode: the longest track with that name, joined
/// with the tracks it continues and is continued by ([`whole_branch`]: a branch is split
/// where its classifier name changes, e.g. the relative added-mass form's pitch branch is
/// `mixed:axial_spring+pitch` above 13 m/s); none when no track of the block has the name.
pub fn branch(report: &SweepReport, block: BlockKind, name: &str) -> Option<TrackRecord> {
    let in_block = || report.tracked_modes.iter().filter(move |t| t.block == block);
    let seed = in_block().filter(|t| t.name == name).max_by_key(|t| t.points.len())?;
    Some(whole_branch(report, seed))
}

/// A track joined with the tracks it continues and is continued by (a branch split where
/// its name changes, `continues`/`continued_by`), named by the name most of its points
/// carry (ties: the seed's); its key and flags are the seed's.
fn whole_branch(report: &SweepReport, seed: &TrackRecord) -> TrackRecord {
    let by_key = |key: &Option<String>| {
        key.as_ref().and_then(|k| {
            report
                .tracked_modes
                .iter()
                .find(|t| t.block == seed.block && &t.key == k)
        })
    };
    let mut pieces = vec![seed];
    let mut at = seed;
    while let Some(before) = by_key(&at.continues).filter(|t| !pieces.iter().any(|p| std::ptr::eq(*p, *t))) {
        pieces.insert(0, before);
        at = before;
    }
    at = seed;
    while let Some(after) = by_key(&at.continued_by).filter(|t| !pieces.iter().any(|p| std::ptr::eq(*p, *t))) {
        pieces.push(after);
        at = after;
    }
    let mut points: Vec<TrackPointRecord> = pieces.iter().flat_map(|t| t.points.iter().cloned()).collect();
    points.sort_by(|a, b| a.wind_speed.total_cmp(&b.wind_speed));
    let count = |n: &str| points.iter().filter(|p| p.name == n).count();
    let name = pieces
        .iter()
        .map(|t| t.name.as_str())
        .max_by(|a, b| count(a).cmp(&count(b)).then((*a == seed.name).cmp(&(*b == seed.name))))
        .unwrap_or(&seed.name)
        .to_string();
    TrackRecord {
        name,
        continues: None,
        continued_by: None,
        points,
        ..seed.clone()
    }
}

/// Whether a branch point counts for worst ζ: above zero wind (at U = 0 nothing is damped
/// aerodynamically, and a setting that acts through the air would tie there), resolved
/// (an unresolved chain harmonic's damping is the discretization's), not neutral, ζ
/// defined.
pub fn rankable(p: &TrackPointRecord) -> bool {
    p.wind_speed > 0.0 && p.resolved && p.stability != crate::modes::Stability::Neutral && p.zeta.is_some()
}

/// The speeds of `speeds` at which every branch given has a rankable point, and the
/// speeds above zero dropped because some branch has none there.
pub fn common_speeds(speeds: &[f64], branches: &[&TrackRecord]) -> (Vec<f64>, Vec<f64>) {
    speeds.iter().filter(|u| **u > 0.0).partition(|&&u| {
        branches
            .iter()
            .all(|t| t.points.iter().any(|p| p.wind_speed == u && rankable(p)))
    })
}

/// Smallest damping ratio of a branch over `speeds` (its rankable points there).
pub fn worst_zeta(t: &TrackRecord, speeds: &[f64]) -> Option<f64> {
    t.points
        .iter()
        .filter(|p| rankable(p) && speeds.contains(&p.wind_speed))
        .filter_map(|p| p.zeta)
        .min_by(f64::total_cmp)
}
