//! The whole chain at one wind speed: trim → element damping at the trim → state matrix
//! → block split by mirror symmetry → eigen-analysis and classification of each block → references.
//! [`probe`] is the cheap version for one mode (the bisection of a stability crossing).

pub mod compliance;
pub mod payload;
pub mod probe;

use nalgebra::Complex;
use rayon::prelude::*;

use crate::linearize::{self, split::split_at, Basis, BlockKind, Coupling, LinearizeError, StateMatrix, Symmetry};
use crate::model::{ElementDamping, Model};
use crate::modes::{self, geometry::TrimGeometry, groups::Groups, reference, Mode, ModesError};
use crate::settings::Settings;
use crate::trim::{self, Trim, TrimError, TrimSummary};

/// One block's results.
#[derive(Debug, Clone)]
pub struct BlockAnalysis {
    pub kind: BlockKind,
    /// Names of the block's coordinates, in block order (the states' names for a
    /// selection, `….sym` / `….anti` for a network on a mirror plane).
    pub states: Vec<String>,
    /// Full-state indices of the block's states; empty for combined coordinates (map a
    /// block vector v to the full state with `basis`: Qv).
    pub indices: Vec<usize>,
    /// The block's coordinates in the full state.
    pub basis: Basis,
    /// Every eigenvalue of the block (both members of each conjugate pair).
    pub eigenvalues: Vec<Complex<f64>>,
    /// One mode per eigenvalue with Im λ ≥ 0, by increasing ω_n.
    pub modes: Vec<Mode>,
}

impl BlockAnalysis {
    /// The mode with the smallest damping ratio, neutral modes and chain harmonics the
    /// discretization does not resolve ([`Mode::resolved`]) excluded.
    pub fn least_damped(&self) -> Option<&Mode> {
        self.modes
            .iter()
            .filter(|m| m.metrics.stability != modes::Stability::Neutral && m.resolved)
            .filter(|m| m.metrics.zeta.is_some())
            .min_by(|a, b| a.metrics.zeta.unwrap().total_cmp(&b.metrics.zeta.unwrap()))
    }

    /// The block's verdict ([`modes::Verdict`]).
    pub fn verdict(&self) -> modes::Verdict {
        modes::Verdict::of(self.modes.iter().map(|m| m.metrics.stability))
    }

    /// Modes with a given name.
    pub fn named<'a>(&'a self, name: &'a str) -> impl Iterator<Item = &'a Mode> + 'a {
        self.modes.iter().filter(move |m| m.name == name)
    }
}

#[derive(Debug, Clone)]
pub struct Analysis {
    pub wind_speed: f64,
    pub trim: Trim,
    pub summary: TrimSummary,
    pub damping: ElementDamping,
    pub state_matrix: StateMatrix,
    pub coupling: Coupling,
    /// The symmetry of the split: the layout's y = 0 plane, a network's mirror plane, or
    /// none and why.
    pub symmetry: Symmetry,
    /// The blocks of the trim's symmetry: longitudinal, then lateral, for the single
    /// tether; symmetric, then antisymmetric, for a network on a mirror plane.
    pub blocks: Vec<BlockAnalysis>,
    pub references: Vec<reference::Reference>,
}

impl Analysis {
    /// The block of a kind, if the analysis has it.
    pub fn find_block(&self, kind: BlockKind) -> Option<&BlockAnalysis> {
        self.blocks.iter().find(|b| b.kind == kind)
    }

    /// The block of a kind.
    ///
    /// # Panics
    /// When the analysis has no such block: every mirror-symmetric system (every case
    /// file) has `longitudinal` and `lateral`; one without the symmetry has only `full`.
    pub fn block(&self, kind: BlockKind) -> &BlockAnalysis {
        self.find_block(kind)
            .unwrap_or_else(|| panic!("the analysis has no {} block", kind.as_str()))
    }

    /// Every mode of both blocks.
    pub fn modes(&self) -> impl Iterator<Item = &Mode> {
        self.blocks.iter().flat_map(|b| b.modes.iter())
    }

    /// The verdict over both blocks ([`modes::Verdict`]).
    pub fn verdict(&self) -> modes::Verdict {
        modes::Verdict::of(self.modes().map(|m| m.metrics.stability))
    }

    /// True when no mode is unstable or undetermined.
    pub fn stable(&self) -> bool {
        self.verdict().is_stable()
    }
}

#[derive(Debug, Clone, thiserror::Error)]
pub enum AnalysisError {
    #[error(transparent)]
    Trim(#[from] TrimError),
    #[error("no trim at U = {} m/s: {}: {}", crate::format::fmt_num(trim.wind_speed), trim.status.as_str(), trim.message.as_deref().unwrap_or("no message"))]
    NoTrim { trim: Box<Trim> },
    #[error(transparent)]
    Linearize(#[from] LinearizeError),
    #[error("at U = {wind_speed} m/s: {source}")]
    Modes {
        wind_speed: f64,
        #[source]
        source: ModesError,
    },
}

/// Trim from scratch and analyse.
pub fn analyze(model: &Model, wind_speed: f64, settings: &Settings) -> Result<Analysis, AnalysisError> {
    let t = trim::trim(model, wind_speed, &settings.trim)?;
    analyze_trim(model, t, settings)
}

/// Analyse at a given trim.
pub fn analyze_trim(model: &Model, trim: Trim, settings: &Settings) -> Result<Analysis, AnalysisError> {
    if !trim.converged() {
        return Err(AnalysisError::NoTrim { trim: Box::new(trim) });
    }
    let u = trim.wind_speed;
    let summary = TrimSummary::of(model, &trim);
    let damping = ElementDamping::at_trim_of_lines(model.lines(), model.gravity, &summary.element_tensions);
    let sm = linearize::state_matrix(model, &damping, &trim, &settings.linearize)?;
    let frozen = model.frozen_rotation();
    let (blocks, coupling, symmetry) = split_at(model, &trim.state, u, &sm.a, frozen);
    let half_blocks: Vec<linearize::Block> = blocks.iter().map(|b| b.of(&sm.a_half_step)).collect();
    let geometry = TrimGeometry::of(model, &trim);
    let groups = match &symmetry {
        linearize::split::Symmetry::Plane { azimuth, .. } => {
            let plane = model.layout().mirror_planes().iter().find(|p| p.azimuth == *azimuth);
            let groups = Groups::of(model);
            match plane {
                Some(p) => groups.with_mirror(&p.line_image),
                None => groups,
            }
        }
        _ => Groups::of(model),
    };
    let references = reference::references(model, summary.top_tension, &geometry);
    let modes_error = |source| AnalysisError::Modes { wind_speed: u, source };
    let analyse = |block: &linearize::Block, half: &linearize::Block| -> Result<BlockAnalysis, AnalysisError> {
        let (modes, eigenvalues) = modes::analyze_block(
            model,
            &groups,
            &geometry,
            block,
            &half.matrix,
            &references,
            &settings.modes,
        )
        .map_err(modes_error)?;
        Ok(BlockAnalysis {
            kind: block.kind,
            states: block.basis.names(&sm.names),
            indices: block.basis.selection().map(<[usize]>::to_vec).unwrap_or_default(),
            basis: block.basis.clone(),
            eigenvalues,
            modes,
        })
    };
    // The blocks are independent: analysed on rayon, collected in block order, and the
    // first block's error wins as in a sequential loop (the output is the sequential one).
    let analysed = blocks
        .par_iter()
        .zip(&half_blocks)
        .map(|(block, half)| analyse(block, half))
        .collect::<Vec<_>>()
        .into_iter()
        .collect::<Result<Vec<_>, _>>()?;
    Ok(Analysis {
        wind_speed: u,
        trim,
        summary,
        damping,
        state_matrix: sm,
        coupling,
        symmetry,
        blocks: analysed,
        references,
    })
}
