//! The stationary covariance of the augmented system (RESPONSE.md section 4) and the
//! output statistics read from it.
//!
//! **Routes**: the block-triangular modal route ([`super::lyapunov::modal`]) on the
//! analysis' eigenvectors (fast: no new eigen-decomposition), accepted when the condition
//! of V is at most [`MAX_MODAL_CONDITION`] and its relative residual
//! `‖A_aP + PA_aᵀ + B_nB_nᵀ‖_F/(2‖A_a‖_F‖P‖_F + ‖B_nB_nᵀ‖_F)` at most [`MAX_RESIDUAL`];
//! otherwise the matrix-sign-function route ([`super::lyapunov::sign`]) on the whole A_a.
//! Both report the residual: the sign route's exact, the modal route's estimated on 16
//! Gaussian probes ([`super::lyapunov::probe`]: outside a probability < 3e-7 the true
//! residual is at most 8× the estimate, far inside the margin between round-off, ≈ 1e-14,
//! and [`MAX_RESIDUAL`]).
//!
//! The modal route keeps P in modal coordinates, P̃ ([`super::lyapunov::modal_covariance`]):
//! the outputs' statistics are read from it in O(p n²); P itself (O(n³)) is formed only when
//! a caller asks for it ([`Covariance::p`]).
//!
//! **Outputs**: `Σ_y = C P Cᵀ`. The rate `ẏ = C A_a z + C B_n n` has a finite variance
//! `(C A_a) P (C A_a)ᵀ` only when `C B_n = 0` (the output reads no noise-driven state);
//! otherwise it is infinite (a gust velocity has no finite-variance derivative: the
//! filters' relative degree is 1).
//!
//! **Modal shares** (modal route only): with `z = T w`, `T = diag(V, I)`, an output's
//! variance `c P cᵀ = Σ_i s_i`, `s_i = Re[(cT)_i Σ_j P̃_ij conj((cT)_j)]`; a conjugate pair's
//! two shares are one mode's, and each is reported as a fraction of the variance; the
//! filter coordinates' shares together are [`DIRECT_GUST`].

use std::sync::OnceLock;

use nalgebra::DMatrix;
use serde::Serialize;

use super::augmented::Augmented;
use super::error::ResponseError;
use super::lyapunov::{modal_covariance, sign_lyapunov, ModalCovariance, ModalProblem, SignSettings};
use super::modal_basis::{modal_basis, ModalBasis};
use super::ModeShare;
use crate::analysis::Analysis;

/// The largest condition estimate of V for which the modal route is trusted [-]: its
/// relative error grows like cond(V) × round-off (1e-16): 1e8 keeps ≈ 1e-8.
pub const MAX_MODAL_CONDITION: f64 = 1e8;

/// The largest relative Lyapunov residual a solution is accepted with [-].
pub const MAX_RESIDUAL: f64 = 1e-8;

/// The name of the share carried by the gust states themselves (an output that reads a
/// gust velocity directly, such as the airspeed: the filters' own coordinates).
pub const DIRECT_GUST: &str = "gust (direct)";

/// A share below this fraction of the variance is not listed.
pub const MIN_SHARE: f64 = 0.01;

/// How the covariance was solved.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Method {
    LyapunovModal,
    LyapunovSign,
    /// The frequency-domain route ([`super::frequency_route`]): an irrational spectrum
    /// (Kaimal) or the IEC coherence.
    Frequency,
}

/// What a report says of the solve.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Summary {
    pub method: Method,
    /// The relative Lyapunov residual: the sign route's exact, the modal route's probe estimate.
    pub residual: f64,
    /// cond(V) estimate of the modal route (None when it did not run).
    pub modal_condition: Option<f64>,
    /// Why the sign route ran, when it did.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub fallback_reason: Option<String>,
    /// States n + m of the augmented system.
    pub states: usize,
    /// The frequency route's error estimate of the output covariance (absolute, Frobenius).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub quadrature_error: Option<f64>,
}

impl Summary {
    /// How the covariance was solved, in words (the text and HTML reports' line):
    /// `LyapunovModal over 397 states, relative Lyapunov residual 1.4e-13, cond(V) 1.4e4`.
    pub fn sentence(&self) -> String {
        format!(
            "{:?} over {} states, relative Lyapunov residual {:.1e}{}",
            self.method,
            self.states,
            self.residual,
            self.modal_condition
                .map(|k| format!(", cond(V) {k:.1e}"))
                .unwrap_or_default()
        )
    }
}

/// A solved covariance.
#[derive(Debug, Clone)]
pub struct Covariance {
    /// P, (n + m)²: the sign route's, or the modal route's formed on first use.
    p: OnceLock<DMatrix<f64>>,
    pub summary: Summary,
    /// The modal solution (P̃, factored) and basis, when the modal route was accepted.
    pub modal: Option<(ModalCovariance, ModalBasis)>,
}

impl Covariance {
    pub fn summary(&self) -> Summary {
        self.summary.clone()
    }

    /// P, (n + m)², symmetric; the modal route's is formed from P̃ on the first call (O(n³)).
    pub fn p(&self) -> &DMatrix<f64> {
        self.p.get_or_init(|| match &self.modal {
            Some((m, _)) => m.full().0,
            None => unreachable!("the sign route's P is set when it is solved"),
        })
    }
}

/// Solve the covariance of `aug`, the modal route on `analysis`' eigenvectors first.
pub fn solve(aug: &Augmented, analysis: &Analysis) -> Result<Covariance, ResponseError> {
    let states = aug.a.nrows();
    let fallback_reason;
    let mut modal_condition = None;
    if let Some(basis) = modal_basis(analysis) {
        let problem = ModalProblem {
            a_aug: &aug.a,
            mechanical: aug.mechanical,
            filter_blocks: &aug.filter_blocks,
            eigenvalues: &basis.eigenvalues,
            eigenvectors: &basis.eigenvectors,
            noise: &aug.noise,
        };
        match modal_covariance(&problem) {
            Ok(solution) => {
                modal_condition = Some(solution.condition);
                if solution.condition > MAX_MODAL_CONDITION {
                    fallback_reason = Some(format!(
                        "cond(V) = {:.1e} > {MAX_MODAL_CONDITION:.0e}",
                        solution.condition
                    ));
                } else if solution.residual.is_nan() || solution.residual > MAX_RESIDUAL {
                    fallback_reason = Some(format!("modal residual {:.1e} > {MAX_RESIDUAL:.0e}", solution.residual));
                } else {
                    return Ok(Covariance {
                        p: OnceLock::new(),
                        summary: Summary {
                            method: Method::LyapunovModal,
                            residual: solution.residual,
                            modal_condition,
                            fallback_reason: None,
                            states,
                            quadrature_error: None,
                        },
                        modal: Some((solution, basis)),
                    });
                }
            }
            Err(e) => fallback_reason = Some(format!("modal route: {e}")),
        }
    } else {
        fallback_reason = Some("the analysis' modes do not span the state".into());
    }
    let q = &aug.noise * aug.noise.transpose();
    let solution = sign_lyapunov(&aug.a, &q, &SignSettings::default())
        .map_err(|e| ResponseError::Lyapunov { reason: e.to_string() })?;
    if solution.residual.is_nan() || solution.residual > MAX_RESIDUAL {
        return Err(ResponseError::Lyapunov {
            reason: format!(
                "the sign route's relative residual is {:.1e} (> {MAX_RESIDUAL:.0e}) after {}",
                solution.residual,
                fallback_reason.unwrap_or_default()
            ),
        });
    }
    Ok(Covariance {
        p: OnceLock::from(solution.p),
        summary: Summary {
            method: Method::LyapunovSign,
            residual: solution.residual,
            modal_condition,
            fallback_reason,
            states,
            quadrature_error: None,
        },
        modal: None,
    })
}

/// Output covariances and rate variances.
#[derive(Debug, Clone)]
pub struct OutputCovariance {
    /// C P Cᵀ.
    pub sigma: DMatrix<f64>,
    /// Per output: the rate's variance, None when infinite.
    pub rate_variance: Vec<Option<f64>>,
    /// Per output: each w-coordinate's share of its variance (modal route only).
    coordinate_shares: Vec<Vec<f64>>,
}

/// A noise gain below this (relative to the largest of B_n) is zero: C B_n ≠ 0 means an
/// infinite rate variance.
pub const NOISE_FEED_TOLERANCE: f64 = 1e-12;

/// The statistics of the outputs C.
pub fn output_statistics(
    solution: &Covariance,
    aug: &Augmented,
    c: &DMatrix<f64>,
) -> Result<OutputCovariance, ResponseError> {
    let lyapunov = |e: super::lyapunov::LyapunovError| ResponseError::Lyapunov { reason: e.to_string() };
    let rates = c * &aug.a;
    let feed = c * &aug.noise;
    let scale = crate::numeric::max_abs(aug.noise.iter().copied()).max(f64::MIN_POSITIVE);
    let (sigma, rate_sigma, coordinate_shares) = match &solution.modal {
        Some((m, _)) => {
            let outputs = m.output_shares(c).map_err(lyapunov)?;
            let rate_sigma = m.output_covariance(&rates).map_err(lyapunov)?;
            (outputs.covariance, rate_sigma, outputs.shares)
        }
        None => {
            let p = solution.p();
            (c * p * c.transpose(), &rates * p * rates.transpose(), vec![])
        }
    };
    let rate_variance = (0..c.nrows())
        .map(|i| {
            let c_norm = c
                .row(i)
                .iter()
                .fold(0.0_f64, |m, v| m.max(v.abs()))
                .max(f64::MIN_POSITIVE);
            let feeds = feed
                .row(i)
                .iter()
                .any(|v| v.abs() > NOISE_FEED_TOLERANCE * scale * c_norm);
            (!feeds).then(|| rate_sigma[(i, i)].max(0.0))
        })
        .collect();
    Ok(OutputCovariance {
        sigma,
        rate_variance,
        coordinate_shares,
    })
}

impl OutputCovariance {
    /// Covariances without modal shares (the frequency route).
    pub fn without_shares(sigma: DMatrix<f64>, rate_variance: Vec<Option<f64>>) -> Self {
        Self {
            sigma,
            rate_variance,
            coordinate_shares: vec![],
        }
    }

    /// Per output, each complex modal coordinate's share as a fraction of its variance
    /// (empty without the modal route; zeros for an output that does not move).
    pub fn share_fractions(&self) -> Vec<Vec<f64>> {
        self.coordinate_shares
            .iter()
            .enumerate()
            .map(|(k, s)| {
                let total = self.variance(k);
                s.iter().map(|v| if total > 0.0 { v / total } else { 0.0 }).collect()
            })
            .collect()
    }

    /// Variance of output k (≥ 0).
    pub fn variance(&self, k: usize) -> f64 {
        self.sigma[(k, k)].max(0.0)
    }

    /// σ and σ_ẏ (None: infinite) of output k.
    pub fn sigma_and_rate(&self, k: usize) -> (f64, Option<f64>) {
        (self.variance(k).sqrt(), self.rate_variance[k].map(f64::sqrt))
    }

    /// The modes' shares of output k's variance, named from `analysis` (empty without the
    /// modal route or when the output does not move).
    pub fn shares(&self, k: usize, analysis: &Analysis, basis: Option<&ModalBasis>) -> Vec<ModeShare> {
        let (Some(s), Some(basis)) = (self.coordinate_shares.get(k), basis) else {
            return vec![];
        };
        let total = self.variance(k);
        if total <= 0.0 {
            return vec![];
        }
        let mut by_mode: Vec<((usize, usize), f64)> = vec![];
        for (i, share) in s.iter().enumerate().take(basis.mode_of.len()) {
            let key = basis.mode_of[i];
            match by_mode.iter_mut().find(|(m, _)| *m == key) {
                Some(entry) => entry.1 += share,
                None => by_mode.push((key, *share)),
            }
        }
        let direct: f64 = s.iter().skip(basis.mode_of.len()).sum();
        let mut shares: Vec<ModeShare> = by_mode
            .into_iter()
            .map(|((b, m), share)| {
                let block = &analysis.blocks[b];
                ModeShare {
                    mode: block.modes[m].name.clone(),
                    block: Some(block.kind),
                    fraction: share / total,
                }
            })
            .chain(std::iter::once(ModeShare {
                mode: DIRECT_GUST.into(),
                block: None,
                fraction: direct / total,
            }))
            .filter(|s| s.fraction.abs() >= MIN_SHARE)
            .collect();
        shares.sort_by(|a, b| {
            b.fraction
                .abs()
                .total_cmp(&a.fraction.abs())
                .then_with(|| a.mode.cmp(&b.mode))
        });
        shares
    }
}
