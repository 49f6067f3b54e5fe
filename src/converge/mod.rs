//! Discretization and finite-difference studies: how far to trust a number.
//!
//! - [`converge`]: the named modes' periods and damping ratios against the number of
//!   tether elements n, with the Richardson-extrapolated limit. The lumped chain's
//!   harmonic frequencies err by `1 − sin(kπ/2n)/(kπ/2n) ≈ (kπ/2n)²/6` (order 2); the
//!   modes dominated by the aerostat converge more slowly (order ≈ 1, the lumped top mass
//!   and tether inertia). The order p observed from the three finest counts is used when
//!   it lies in [0.5, 4], else 2: `T∞ = T₂ + (T₂ − T₁)/((n₂/n₁)^p − 1)` from the two finest
//!   (ζ∞ likewise, with the same order). The discretization error of the case's own n is
//!   `|T(n) − T∞|/T∞` and `(ζ(n) − ζ∞)/ζ∞`, beside the error the chain is expected to have
//!   there ([`crate::modes::discretization`]); a harmonic whose expected error exceeds
//!   `settings.modes.max_discretization_error` is flagged unresolved. The study runs once
//!   per drag lumping asked for (`tether.drag_lumping`: the two converge to the same limit
//!   from opposite sides for the harmonics' ζ).
//! - **Network cases** (NETWORK.md): n is the ground tethers' `network.tether_elements`
//!   n_t; the leash's `network.leash.elements` scales with it, `max(2, round(n_t·n_l/n_t₀))`
//!   of the case's n_l/n_t₀ ([`with_elements`]); the passive lengths are solved again at
//!   every count. The lines lump drag by element mean (the only lumping a network has).
//!   The modes followed are the network's own names ([`studied`]): every mode of the
//!   case's own count that is named once in its block, is not `mixed:` and, for a line
//!   harmonic, is one of the first three (`leash.pendulum.cross`, `aerostat.pitch`,
//!   `tether1.inplane.h2`, …), per block (`symmetric`/`antisymmetric`, or `full`).
//! - [`fd_study`]: the low modes' eigenvalues for FD steps h·{4, 2, 1, 1/2, 1/4}; a
//!   plateau (changes at round-off level between neighbours) shows where truncation and
//!   round-off balance.

pub mod error;

pub use error::ConvergeError;

use nalgebra::Complex;
use serde::Serialize;

use crate::analysis::{analyze, Analysis};
use crate::model::case::DragLumping;
use crate::model::state::BlockKind::{self, Lateral, Longitudinal};
use crate::model::{Case, Model};
use crate::modes::discretization::{assess, DiscretizationError};
use crate::modes::groups::Groups;
use crate::trim::system::model_of;

/// The modes a study of the single tether follows.
pub const STUDIED: [(BlockKind, &str); 11] = [
    (Longitudinal, "pendulum"),
    (Longitudinal, "pitch"),
    (Longitudinal, "axial_spring"),
    (Longitudinal, "tether_harmonic_1"),
    (Longitudinal, "tether_harmonic_2"),
    (Longitudinal, "tether_harmonic_3"),
    (Lateral, "pendulum"),
    (Lateral, "roll"),
    (Lateral, "tether_harmonic_1"),
    (Lateral, "tether_harmonic_2"),
    (Lateral, "tether_harmonic_3"),
];

#[derive(Debug, Clone, Serialize)]
pub struct ConvergencePoint {
    pub elements: usize,
    pub period_n: Option<f64>,
    pub zeta: Option<f64>,
}

#[derive(Debug, Clone, Serialize)]
pub struct ConvergenceRow {
    pub block: BlockKind,
    pub mode: String,
    pub points: Vec<ConvergencePoint>,
    /// Richardson limit of τ_n (the two finest counts, order `order_used`).
    pub period_limit: Option<f64>,
    pub zeta_limit: Option<f64>,
    /// Convergence order of τ_n observed from the three finest counts.
    pub observed_order: Option<f64>,
    /// The order the extrapolation used.
    pub order_used: f64,
    /// |τ_n(n_case) − τ∞| / τ∞.
    pub case_period_error: Option<f64>,
    /// (ζ(n_case) − ζ∞) / ζ∞ (signed: negative is under-damped).
    pub case_zeta_error: Option<f64>,
    /// The error expected at the case's n (chain harmonics only).
    pub expected_error: Option<DiscretizationError>,
    /// A harmonic whose expected error at the case's n exceeds
    /// `settings.modes.max_discretization_error`.
    pub unresolved: bool,
}

/// The study with one drag lumping.
#[derive(Debug, Clone, Serialize)]
pub struct LumpingStudy {
    pub drag_lumping: DragLumping,
    pub rows: Vec<ConvergenceRow>,
    /// Element counts whose analysis failed, with the reason (serialized as its text).
    pub failures: Vec<(usize, ConvergeError)>,
}

#[derive(Debug, Clone, Serialize)]
pub struct Convergence {
    pub wind_speed: f64,
    /// The case's own count: the single tether's n, a network's n_t.
    pub case_elements: usize,
    /// A network's leash element count per studied n_t (in the order of the counts);
    /// empty for the single tether.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub leash_elements: Vec<(usize, usize)>,
    /// The case's own lumping.
    pub case_drag_lumping: DragLumping,
    /// One study per lumping asked for, in the order asked.
    pub studies: Vec<LumpingStudy>,
}

impl Convergence {
    /// The study of one lumping, when it was run.
    pub fn study(&self, lumping: DragLumping) -> Option<&LumpingStudy> {
        self.studies.iter().find(|s| s.drag_lumping == lumping)
    }
}

/// `case` with `n` elements and drag lumping `lumping` (the single tether), or with
/// `network.tether_elements = n` and the leash scaled with it, at least 2 (a network,
/// whose lumping is fixed: element mean).
pub fn with_elements(case: &Case, n: usize, lumping: DragLumping) -> Case {
    let mut c = case.clone();
    if let Some(t) = c.tether.as_mut() {
        t.elements = n;
        t.drag_lumping = lumping;
    }
    if let Some(net) = c.network.as_mut() {
        net.leash.elements = leash_elements(net.leash.elements, net.tether_elements, n);
        net.tether_elements = n;
    }
    c
}

/// The leash's count at `n` ground-tether elements, in proportion to the case's
/// (`leash` at `tether`), at least 2.
pub fn leash_elements(leash: usize, tether: usize, n: usize) -> usize {
    ((n as f64 * leash as f64 / tether.max(1) as f64).round() as usize).max(2)
}

/// The case's own element count: the single tether's n or a network's n_t.
pub fn own_elements(case: &Case) -> usize {
    match (&case.network, &case.tether) {
        (Some(n), _) => n.tether_elements,
        (None, Some(t)) => t.elements,
        (None, None) => 0,
    }
}

/// The model of a count's case, or why it is no valid case.
fn model_for(case: &Case, n: usize, lumping: DragLumping) -> Result<Model, ConvergeError> {
    if case.network.is_some() {
        model_of(case).map_err(|source| ConvergeError::System {
            elements: n,
            source: Box::new(source),
        })
    } else {
        Model::from_case(case).map_err(|e| ConvergeError::Case {
            elements: n,
            drag_lumping: lumping,
            source: std::sync::Arc::new(e),
        })
    }
}

/// The (block, mode) pairs a network study follows: every mode of `a` named once in its
/// block, not `mixed:`, not a harmonic above the third; in the blocks' and modes' order.
pub fn studied(a: &Analysis) -> Vec<(BlockKind, String)> {
    let mut out = vec![];
    for b in &a.blocks {
        for m in &b.modes {
            let once = b.named(&m.name).count() == 1;
            if once && !m.name.starts_with("mixed:") && m.harmonic.is_none_or(|k| k <= 3) {
                out.push((b.kind, m.name.clone()));
            }
        }
    }
    out
}

fn one(a: &Analysis, block: BlockKind, name: &str) -> Option<(Option<f64>, Option<f64>)> {
    let found: Vec<_> = a.find_block(block)?.named(name).collect();
    match found.as_slice() {
        [m] => Some((m.metrics.period_n, m.metrics.zeta)),
        _ => None,
    }
}

/// Richardson limit of values at counts n1 < n2 for order p.
fn richardson(n1: usize, v1: f64, n2: usize, v2: f64, p: f64) -> f64 {
    v2 + (v2 - v1) / ((n2 as f64 / n1 as f64).powf(p) - 1.0)
}

/// The study at `elements` (and the case's own n) for each lumping of `lumpings` (a
/// network: once, element mean, whatever is asked).
pub fn converge(case: &Case, wind_speed: f64, elements: &[usize], lumpings: &[DragLumping]) -> Convergence {
    let own_elements = own_elements(case);
    let own_lumping = case
        .tether
        .as_ref()
        .map_or(DragLumping::ElementMean, |t| t.drag_lumping);
    let mut counts: Vec<usize> = elements.to_vec();
    if own_elements > 0 && !counts.contains(&own_elements) {
        counts.push(own_elements);
    }
    counts.sort_unstable();
    counts.dedup();
    let network = case.network.is_some();
    let lumpings: Vec<DragLumping> = if network {
        vec![DragLumping::ElementMean]
    } else {
        lumpings.to_vec()
    };
    let leash_elements = case.network.as_ref().map_or(vec![], |net| {
        counts
            .iter()
            .map(|&n| (n, leash_elements(net.leash.elements, net.tether_elements, n)))
            .collect()
    });
    Convergence {
        wind_speed,
        case_elements: own_elements,
        leash_elements,
        case_drag_lumping: own_lumping,
        studies: lumpings.iter().map(|&l| study(case, wind_speed, &counts, l)).collect(),
    }
}

fn study(case: &Case, wind_speed: f64, counts: &[usize], lumping: DragLumping) -> LumpingStudy {
    let mut analyses = vec![];
    let mut failures = vec![];
    // The case's own element count, with this lumping: what its harmonics are assessed at.
    let own = own_elements(case);
    let mut case_groups = None;
    for &n in counts {
        let c = with_elements(case, n, lumping);
        let model = match model_for(&c, n, lumping) {
            Ok(model) => model,
            Err(e) => {
                failures.push((n, e));
                continue;
            }
        };
        if n == own {
            case_groups = Some(Groups::of(&model));
        }
        match analyze(&model, wind_speed, &c.settings) {
            Ok(a) => analyses.push((n, a)),
            Err(source) => failures.push((
                n,
                ConvergeError::Elements {
                    elements: n,
                    drag_lumping: lumping,
                    source,
                },
            )),
        }
    }
    let followed: Vec<(BlockKind, String)> = if case.network.is_some() {
        analyses
            .iter()
            .find(|(n, _)| *n == own)
            .or(analyses.last())
            .map_or(vec![], |(_, a)| studied(a))
    } else {
        STUDIED.iter().map(|&(b, m)| (b, m.to_string())).collect()
    };
    let rows = followed
        .iter()
        .map(|(block, mode)| {
            let block = *block;
            let mode = mode.as_str();
            let points: Vec<ConvergencePoint> = analyses
                .iter()
                .map(|(n, a)| {
                    let (period_n, zeta) = one(a, block, mode).unwrap_or((None, None));
                    ConvergencePoint {
                        elements: *n,
                        period_n,
                        zeta,
                    }
                })
                .collect();
            let known: Vec<(usize, f64, Option<f64>)> = points
                .iter()
                .filter_map(|p| p.period_n.map(|t| (p.elements, t, p.zeta)))
                .collect();
            let observed_order = match known.as_slice() {
                [.., (n1, t1, _), (n2, t2, _), (_, t3, _)] if (t2 - t3).abs() > 0.0 && (t1 - t2) / (t2 - t3) > 0.0 => {
                    Some(((t1 - t2) / (t2 - t3)).ln() / (*n2 as f64 / *n1 as f64).ln())
                }
                _ => None,
            };
            let order_used = observed_order.filter(|p| (0.5..=4.0).contains(p)).unwrap_or(2.0);
            let (period_limit, zeta_limit) = match known.as_slice() {
                [.., (n1, t1, z1), (n2, t2, z2)] => (
                    Some(richardson(*n1, *t1, *n2, *t2, order_used)),
                    z1.zip(*z2).map(|(a, b)| richardson(*n1, a, *n2, b, order_used)),
                ),
                _ => (None, None),
            };
            let case_point = known.iter().find(|k| k.0 == own);
            let case_period_error = case_point.zip(period_limit).map(|(k, l)| (k.1 - l).abs() / l);
            let case_zeta_error = case_point.and_then(|k| k.2).zip(zeta_limit).map(|(z, l)| (z - l) / l);
            let (expected_error, resolved) = case_groups.as_ref().map_or((None, false), |groups| {
                assess(mode, groups, case.settings.modes.max_discretization_error)
            });
            ConvergenceRow {
                block,
                mode: mode.to_string(),
                points,
                period_limit,
                zeta_limit,
                observed_order,
                order_used,
                case_period_error,
                case_zeta_error,
                expected_error,
                unresolved: !resolved,
            }
        })
        .collect();
    LumpingStudy {
        drag_lumping: lumping,
        rows,
        failures,
    }
}

/// Step scales of the FD study.
pub const FD_SCALES: [f64; 5] = [4.0, 2.0, 1.0, 0.5, 0.25];

#[derive(Debug, Clone, Serialize)]
pub struct FdRow {
    pub block: BlockKind,
    pub mode: String,
    /// λ = [re, im] per scale of [`FD_SCALES`] (nearest eigenvalue of the block).
    pub eigenvalues: Vec<[f64; 2]>,
    /// |λ(scale) − λ(1)| / |λ(1)| per scale.
    pub relative_change: Vec<f64>,
}

/// The four lowest modes of each block at the case's steps, followed over step scales.
pub fn fd_study(model: &Model, case: &Case, wind_speed: f64) -> Result<Vec<FdRow>, ConvergeError> {
    let analyses: Vec<Analysis> = FD_SCALES
        .iter()
        .map(|s| {
            let mut settings = case.settings.clone();
            let l = &mut settings.linearize;
            l.step_position *= s;
            l.step_velocity *= s;
            l.step_angle *= s;
            l.step_rate *= s;
            analyze(model, wind_speed, &settings).map_err(|source| ConvergeError::StepScale { scale: *s, source })
        })
        .collect::<Result<_, _>>()?;
    let base = &analyses[2];
    let mut rows = vec![];
    for block in base.blocks.iter().map(|b| b.kind) {
        for m in base
            .block(block)
            .modes
            .iter()
            .filter(|m| m.metrics.omega_n > 0.0)
            .take(4)
        {
            let l0 = Complex::new(m.eigenvalue[0], m.eigenvalue[1]);
            let nearest: Vec<Complex<f64>> = analyses
                .iter()
                .map(|a| {
                    *a.block(block)
                        .eigenvalues
                        .iter()
                        .min_by(|x, y| (*x - l0).norm().total_cmp(&(*y - l0).norm()))
                        .expect("a block has eigenvalues")
                })
                .collect();
            rows.push(FdRow {
                block,
                mode: m.name.clone(),
                eigenvalues: nearest.iter().map(|c| [c.re, c.im]).collect(),
                relative_change: nearest.iter().map(|c| (c - l0).norm() / l0.norm()).collect(),
            });
        }
    }
    Ok(rows)
}
