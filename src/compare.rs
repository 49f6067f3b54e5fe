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
//!
//! Network cases compare as single-tether ones do: each configuration's model is built by
//! [`model_of`], the blocks are the sweeps' own ([`BlockKind`]: symmetric/antisymmetric on a
//! mirror plane, else full) and the names as classified (`payload.cross`, `leash.h1`, …).
//! A network and a single-tether case have no mode in common (different blocks and names):
//! mixing them is refused ([`CompareError::Mixed`]).

use crate::linearize::BlockKind;
use crate::model::{parse_case, read_case_file, Case, CaseError, Provenance};
use crate::sweep::{run_sweep, ModePoint, Sweep};
use crate::trim::system::{model_of, SystemError};

/// Why the configurations cannot be compared (bad input), before any sweep.
#[derive(Debug, thiserror::Error)]
pub enum CompareError {
    /// A configuration's case is invalid, or its model does not build.
    #[error(transparent)]
    System(#[from] SystemError),
    /// Network and single-tether configurations together: they share no block and no mode.
    #[error("configuration {network:?} is a network case (it has `network`) and {single:?} a single-tether case: their blocks and mode names differ entirely, so nothing can be compared (compare network cases with network cases, single-tether cases with single-tether cases)")]
    Mixed { network: String, single: String },
}

/// Refuse network and single-tether configurations together ([`CompareError::Mixed`]).
pub fn same_system(configurations: &[Configuration]) -> Result<(), CompareError> {
    let network = configurations.iter().find(|c| c.case.network.is_some());
    let single = configurations.iter().find(|c| c.case.network.is_none());
    match (network, single) {
        (Some(n), Some(s)) => Err(CompareError::Mixed {
            network: n.label_or_name(),
            single: s.label_or_name(),
        }),
        _ => Ok(()),
    }
}

impl Configuration {
    /// The label, or the case name while the label is not yet given.
    fn label_or_name(&self) -> String {
        if self.label.is_empty() {
            self.case.name.clone()
        } else {
            self.label.clone()
        }
    }
}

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

/// Every configuration's sweep, in order. Every case is validated and its model built
/// ([`model_of`]: a network's passive lengths too) before any sweep runs: an invalid one is
/// an error (bad input), not an outcome; so is a mix of network and single-tether cases.
pub fn sweep_all(configurations: Vec<Configuration>, speeds: &[f64]) -> Result<Vec<ConfigurationSweep>, CompareError> {
    same_system(&configurations)?;
    let models = configurations
        .iter()
        .map(|c| model_of(&c.case))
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
