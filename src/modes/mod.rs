//! Modal analysis of the state-matrix blocks (MODEL.md sections 10–12): eigenpairs with
//! faer ([`eigen`]), metrics ([`metrics`]), kinetic-energy shares ([`energy`]), tether
//! shapes ([`shape`]), names ([`classify`]) and analytic references ([`reference`]).

pub mod assignment;
pub mod balance;
pub mod classify;
pub mod control;
pub mod deadline;
pub mod discretization;
pub mod eigen;
pub mod energy;
pub mod error;
pub mod gate;
pub mod geometry;
pub mod groups;
pub mod metrics;
pub mod reference;
pub mod sensitivity;
pub mod shape;
pub mod track;

pub use error::ModesError;
pub use metrics::{ModeMetrics, Stability, StabilityRule, Verdict};

use nalgebra::{Complex, DMatrix, DVector};
use serde::Serialize;

use crate::linearize::{Block, BlockKind};
use crate::model::Model;
use crate::settings::ModeSettings;
use energy::EnergyShares;
use geometry::TrimGeometry;
use groups::Groups;
use reference::Reference;

/// One mode of one block: an eigenvalue with Im λ ≥ 0 (a conjugate pair counts once).
#[derive(Debug, Clone, Serialize)]
pub struct Mode {
    pub block: BlockKind,
    pub name: String,
    /// [Re λ, Im λ] [1/s].
    pub eigenvalue: [f64; 2],
    #[serde(flatten)]
    pub metrics: ModeMetrics,
    pub energy_shares: EnergyShares,
    pub confidence: f64,
    pub harmonic: Option<usize>,
    /// |λ(h) − λ(h/2)|: how much the eigenvalue moves when the FD steps are halved
    /// ([`sensitivity`]).
    pub fd_uncertainty: f64,
    /// Eigenvalue condition number κ = 1/|wᴴv| (unit left and right eigenvectors): a
    /// perturbation E of the block moves λ by at most κ‖E‖ to first order. ∞ (null in
    /// JSON) for a defective eigenvalue.
    pub condition: f64,
    /// Expected relative error of ω and ζ from the chain's discretization, for a chain
    /// harmonic or a mix of two ([`discretization`]); None for the other modes.
    pub discretization_error: Option<discretization::DiscretizationError>,
    /// False for a chain harmonic whose `discretization_error` exceeds
    /// `settings.modes.max_discretization_error`, and for a harmonic mixed with a body
    /// mode or with an unresolved harmonic ([`discretization::assess`]).
    pub resolved: bool,
    /// The matching analytic reference, when there is one.
    pub reference: Option<Reference>,
    /// The fraction of the eigenvector in the winch controller's states ([`control`]);
    /// absent without a controller.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub control_share: Option<f64>,
    /// Eigenvector over the block's states (unit norm, largest entry real positive).
    #[serde(skip)]
    pub vector: DVector<Complex<f64>>,
}

/// Eigen-analysis and classification of one block: its modes (by increasing ω_n) and every
/// eigenvalue of the block (both members of each conjugate pair).
pub fn analyze_block(
    model: &Model,
    groups: &Groups,
    geometry: &TrimGeometry,
    block: &Block,
    half_step_matrix: &DMatrix<f64>,
    references: &[Reference],
    settings: &ModeSettings,
) -> Result<(Vec<Mode>, Vec<Complex<f64>>), ModesError> {
    let (eigenvalues, pairs) = eigen::modal_decomposition(&block.matrix)?;
    let fd_uncertainties =
        sensitivity::fd_uncertainties(&block.matrix, half_step_matrix, &pairs.iter().collect::<Vec<_>>())?;
    let full_len = model.layout().len();
    let control_coordinates = control::control_coordinates(model, &block.basis);
    let evidence: Vec<_> = pairs
        .into_iter()
        .map(|p| -> Result<_, ModesError> {
            let full = block.basis.to_full(&p.vector, full_len);
            let d = energy::modal_displacement(model, groups, geometry, &full);
            let energy = energy::modal_energy(model, groups, geometry, &d);
            let (shares, total) = (energy::shares_of(groups, &energy), energy.total);
            let share = control::control_share(control_coordinates.as_deref(), &p.vector, &p.left);
            let controller_mode = share.is_some_and(|s| s >= control::CONTROL_DOMINANCE);
            if controller_mode {
                let c = classify::Classification {
                    name: "control".into(),
                    confidence: share.unwrap_or(1.0),
                    harmonic: None,
                    runner_up: "control".into(),
                    heading_participation: 0.0,
                    oscillatory: p.value.im != 0.0,
                    rate: p.value.norm(),
                    yaw_share: 0.0,
                    pendulum: false,
                    out_of_plane: false,
                    weathervane: None,
                };
                return Ok((p, shares, c, share));
            }
            if !(total.is_finite() && total > 0.0) {
                return Err(ModesError::NonFiniteEnergy {
                    re: p.value.re,
                    im: p.value.im,
                    energy: total,
                });
            }
            let c = classify::classify(
                &classify::ModeEvidence {
                    eigenvalue: p.value,
                    shares: &shares,
                    energy: &energy,
                    displacement: &d,
                    groups,
                    block: block.kind,
                },
                settings.dominance,
            );
            Ok((p, shares, c, share))
        })
        .collect::<Result<_, _>>()?;
    let is_control = |e: &(eigen::EigenTriple, EnergyShares, classify::Classification, Option<f64>)| {
        e.3.is_some_and(|s| s >= control::CONTROL_DOMINANCE)
    };
    let mechanical: Vec<usize> = (0..evidence.len()).filter(|&i| !is_control(&evidence[i])).collect();
    let mut classes: Vec<classify::Classification> = evidence.iter().map(|e| e.2.clone()).collect();
    let mut mechanical_classes: Vec<classify::Classification> =
        mechanical.iter().map(|&i| classes[i].clone()).collect();
    classify::resolve_duplicates(&mut mechanical_classes, block.kind);
    for (&i, c) in mechanical.iter().zip(mechanical_classes) {
        classes[i] = c;
    }
    let mut modes: Vec<Mode> = evidence
        .into_iter()
        .zip(classes)
        .zip(fd_uncertainties)
        .map(|(((p, shares, _, control_share), c), fd_uncertainty)| {
            let rule = StabilityRule::new(settings.neutral_rate, fd_uncertainty, settings.max_neutral_uncertainty);
            let metrics = ModeMetrics::of(p.value, &rule);
            let reference = references
                .iter()
                .find(|r| r.block == block.kind && r.mode == c.name)
                .cloned();
            let (discretization_error, resolved) =
                discretization::assess(&c.name, groups, settings.max_discretization_error);
            Mode {
                block: block.kind,
                name: c.name,
                eigenvalue: [p.value.re, p.value.im],
                metrics,
                energy_shares: shares,
                confidence: c.confidence,
                harmonic: c.harmonic,
                fd_uncertainty,
                condition: p.condition,
                discretization_error,
                resolved,
                reference,
                control_share,
                vector: p.vector,
            }
        })
        .collect();
    modes.sort_by(|a, b| a.metrics.omega_n.total_cmp(&b.metrics.omega_n));
    let mut k = 0;
    for m in &mut modes {
        if m.control_share.is_some_and(|s| s >= control::CONTROL_DOMINANCE) {
            k += 1;
            m.name = control::control_name(k, block.kind);
        }
    }
    Ok((modes, eigenvalues))
}
