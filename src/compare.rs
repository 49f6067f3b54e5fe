//! Configuration comparisons: several cases, or variants of one case made with `--set`
//! overrides, swept over the same wind speeds; per named mode, the damping ratio and
//! period of every configuration side by side.
//!
//! The modes compared ([`compared_modes`]) are every named mode of every configuration:
//! each block's track names ([`Sweep::mode_names`]: `mixed:<a>+<b>` left out, in
//! frequency order), the first configuration's, then those only later ones have. A mode is
//! compared by its whole branch in each configuration ([`Sweep::branch`]), whatever the
//! plots draw.
//!
//! Worst ζ of a mode is compared over one set of speeds for every configuration
//! ([`common_points`]): the speeds above zero at which every configuration that has the
//! mode has a rankable point of it ([`ModePoint::rankable`]: analysed, resolved, not
//! neutral, ζ defined); the other speeds are dropped and listed. The configurations are
//! swept over the same speed list, so a speed is addressed by its index in it.
//! Configurations whose worst ζ differ by less than `settings.report.zeta_resolution` are
//! tied ([`crate::ranking`]).

use crate::linearize::BlockKind;
use crate::model::{parse_case, read_case_file, Case, CaseError, Model, Provenance};
use crate::sweep::{run_sweep, ModePoint, Sweep};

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
    pub sweep: Sweep,
}

/// Every configuration's sweep, in order. Every case is validated ([`Model::from_case`])
/// before any sweep runs: an invalid one is an error (bad input), not an outcome.
pub fn sweep_all(configurations: Vec<Configuration>, speeds: &[f64]) -> Result<Vec<ConfigurationSweep>, CaseError> {
    let models = configurations
        .iter()
        .map(|c| Model::from_case(&c.case))
        .collect::<Result<Vec<_>, _>>()?;
    Ok(configurations
        .into_iter()
        .zip(models)
        .map(|(c, model)| {
            let sweep = run_sweep(&model, speeds, &c.case.settings);
            ConfigurationSweep {
                configuration: c,
                sweep,
            }
        })
        .collect())
}

/// The named modes compared, per block (in the sweeps' block order, the first sweep's
/// first: longitudinal, then lateral for the single tether): the first
/// configuration's [`Sweep::mode_names`], then the names only later configurations have,
/// in their order.
pub fn compared_modes(sweeps: &[ConfigurationSweep]) -> Vec<(BlockKind, String)> {
    let mut blocks: Vec<BlockKind> = vec![];
    for kind in sweeps.iter().flat_map(|s| s.sweep.blocks()) {
        if !blocks.contains(&kind) {
            blocks.push(kind);
        }
    }
    let mut out = vec![];
    for block in blocks {
        for s in sweeps {
            for name in s.sweep.mode_names(block) {
                if !out.contains(&(block, name.clone())) {
                    out.push((block, name));
                }
            }
        }
    }
    out
}

/// The speed indices of `speeds` above zero at which every branch given (its points,
/// [`crate::sweep::Branch::points`]) has a rankable point, and those dropped because some branch has
/// none there.
pub fn common_points(speeds: &[f64], branches: &[&[ModePoint]]) -> (Vec<usize>, Vec<usize>) {
    (0..speeds.len())
        .filter(|&k| speeds[k] > 0.0)
        .partition(|&k| branches.iter().all(|b| b.iter().any(|p| p.point == k && p.rankable())))
}

/// Smallest damping ratio of a branch (its points, [`crate::sweep::Branch::points`]) over the speed
/// indices `at` (its rankable points there).
pub fn worst_zeta(branch: &[ModePoint], at: &[usize]) -> Option<f64> {
    branch
        .iter()
        .filter(|p| p.rankable() && at.contains(&p.point))
        .filter_map(|p| p.zeta)
        .min_by(f64::total_cmp)
}
