//! Mode tracking across a wind-speed sweep (MODEL.md section 11).
//!
//! Between neighbouring speeds, modes are matched by the modal assurance criterion of their
//! eigenvectors, `MAC(v, w) = |vᴴw|² / (|v|² |w|²)`, weighted by frequency closeness
//! `exp(−|ln((ω_a + ω₀)/(ω_b + ω₀))| / s)` (ω₀ = 1e-3 rad/s keeps λ = 0 finite), and by
//! [`NAME_MISMATCH`] when the two modes' names differ (the classifier's names come from the
//! same eigenvectors' energies, so between two candidates of similar MAC the one that is
//! still the same motion wins: at U = 0 → 1 m/s the baseline's lateral pendulum matches
//! the pendulum, not the weathervane root that inherits its sway), and the
//! matching is solved as an assignment problem (Hungarian method: the best total, not a
//! greedy pick), where a pair scoring below the minimum is left unmatched: its
//! predecessor's branch ends and a new branch starts (e.g. a complex pair that splits into
//! two real eigenvalues, or the neutral yaw at U = 0).

pub use crate::settings::TrackSettings;
use nalgebra::{Complex, DVector};
use rayon::prelude::*;
use serde::Serialize;

use super::assignment::match_or_leave;
use super::Mode;

/// What the tracker needs of a mode.
pub trait Trackable {
    fn eigenvalue(&self) -> Complex<f64>;
    fn shape(&self) -> &DVector<Complex<f64>>;
    /// The classifier's name, when the mode has one (a bisection probe has none).
    fn name(&self) -> Option<&str> {
        None
    }
}

/// Factor on the score of a pair whose names differ (both named).
pub const NAME_MISMATCH: f64 = 0.5;

impl Trackable for Mode {
    fn eigenvalue(&self) -> Complex<f64> {
        Complex::new(self.eigenvalue[0], self.eigenvalue[1])
    }
    fn shape(&self) -> &DVector<Complex<f64>> {
        &self.vector
    }
    fn name(&self) -> Option<&str> {
        Some(&self.name)
    }
}

fn name_factor<A: Trackable, B: Trackable>(a: &A, b: &B) -> f64 {
    match (a.name(), b.name()) {
        (Some(x), Some(y)) if x != y => NAME_MISMATCH,
        _ => 1.0,
    }
}

/// MAC of two complex vectors (0 when either is zero).
pub fn mac(v: &DVector<Complex<f64>>, w: &DVector<Complex<f64>>) -> f64 {
    mac_from(v.dotc(w), v.norm_squared(), w.norm_squared())
}

/// MAC from the inner product `vᴴw` and the squared norms `|v|²`, `|w|²` (the tracker has
/// the norms once per mode and the inner products from one matrix product per step).
fn mac_from(vw: Complex<f64>, vv: f64, ww: f64) -> f64 {
    if vv == 0.0 || ww == 0.0 {
        0.0
    } else {
        vw.norm_sqr() / (vv * ww)
    }
}

const OMEGA_FLOOR: f64 = 1e-3;

/// Match score of two modes in [0, 1], and their MAC. When the frequencies alone rule the
/// pair out (closeness below the minimum score, so score < min_score whatever the MAC),
/// the MAC is not computed and both are 0.
pub fn match_score<A: Trackable, B: Trackable>(a: &A, b: &B, settings: &TrackSettings) -> (f64, f64) {
    let scorer = Scorer::new(settings);
    scorer.score(a, &Prepared::of(a), b, &Prepared::of(b))
}

/// (score, MAC) of every pair of two neighbouring steps' modes, row = previous step.
type ScoreMatrix = Vec<Vec<(f64, f64)>>;

/// What the score needs of one mode, computed once per mode rather than once per pair.
struct Prepared {
    /// |λ| + ω₀.
    omega: f64,
    /// |v|².
    norm_sqr: f64,
}

impl Prepared {
    fn of<T: Trackable>(m: &T) -> Self {
        Self {
            omega: m.eigenvalue().norm() + OMEGA_FLOOR,
            norm_sqr: m.shape().norm_squared(),
        }
    }
}

/// The score without a logarithm or exponential per pair: with r = min(ω_a, ω_b)/max(…),
/// closeness = exp(−|ln r|/s) = r^(1/s), below min_score exactly when r < min_score^s.
struct Scorer {
    inverse_scale: f64,
    ratio_floor: f64,
}

impl Scorer {
    fn new(settings: &TrackSettings) -> Self {
        Self {
            inverse_scale: 1.0 / settings.frequency_scale,
            ratio_floor: settings.min_score.powf(settings.frequency_scale),
        }
    }

    /// The frequency closeness, None when it alone rules the pair out.
    fn closeness(&self, pa: &Prepared, pb: &Prepared) -> Option<f64> {
        let ratio = pa.omega.min(pb.omega) / pa.omega.max(pb.omega);
        if ratio < self.ratio_floor {
            return None;
        }
        Some(if self.inverse_scale == 1.0 {
            ratio
        } else {
            ratio.powf(self.inverse_scale)
        })
    }

    fn score<A: Trackable, B: Trackable>(&self, a: &A, pa: &Prepared, b: &B, pb: &Prepared) -> (f64, f64) {
        match self.closeness(pa, pb) {
            None => (0.0, 0.0),
            Some(c) => {
                let m = mac_from(a.shape().dotc(b.shape()), pa.norm_sqr, pb.norm_sqr);
                (m * c * name_factor(a, b), m)
            }
        }
    }

    /// (score, MAC) of every pair of two neighbouring steps, the MAC numerators from one
    /// matrix product.
    fn matrix<T: Trackable>(&self, prev: &[T], pp: &[Prepared], now: &[T], pn: &[Prepared]) -> ScoreMatrix {
        fn shapes<T: Trackable>(m: &[T]) -> Vec<&DVector<Complex<f64>>> {
            m.iter().map(|x| x.shape()).collect()
        }
        let gram = super::eigen::inner_products(&shapes(prev), &shapes(now));
        pp.iter()
            .enumerate()
            .map(|(i, pa)| {
                pn.iter()
                    .enumerate()
                    .map(|(j, pb)| match self.closeness(pa, pb) {
                        None => (0.0, 0.0),
                        Some(c) => {
                            let m = mac_from(gram[(i, j)], pa.norm_sqr, pb.norm_sqr);
                            (m * c * name_factor(&prev[i], &now[j]), m)
                        }
                    })
                    .collect()
            })
            .collect()
    }
}

/// One point of a branch: mode `mode` of step `step`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BranchPoint {
    pub step: usize,
    pub mode: usize,
    /// MAC with the branch's previous point (None at the branch's start).
    pub mac: Option<f64>,
}

/// A tracked branch: one physical mode followed across the steps.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Branch {
    pub id: usize,
    pub points: Vec<BranchPoint>,
}

/// Track the modes of consecutive steps (one block, increasing wind speed). The score
/// rows are computed in parallel (rayon); the result does not depend on the thread count.
pub fn track<T: Trackable + Sync>(steps: &[&[T]], settings: &TrackSettings) -> Vec<Branch> {
    let prepared: Vec<Vec<Prepared>> = steps
        .iter()
        .map(|modes| modes.iter().map(Prepared::of).collect())
        .collect();
    let scorer = Scorer::new(settings);
    // Score matrices of every pair of neighbouring steps, in parallel over the steps.
    let mut all_scores: Vec<Option<ScoreMatrix>> = (0..steps.len())
        .into_par_iter()
        .map(|s| {
            (s > 0 && !steps[s - 1].is_empty() && !steps[s].is_empty())
                .then(|| scorer.matrix(steps[s - 1], &prepared[s - 1], steps[s], &prepared[s]))
        })
        .collect();
    let mut branches: Vec<Branch> = vec![];
    // For the previous step: mode index → branch index.
    let mut open: Vec<usize> = vec![];
    for (s, modes) in steps.iter().enumerate() {
        let mut now = vec![usize::MAX; modes.len()];
        if let Some(scores) = all_scores[s].take() {
            let cost: Vec<Vec<f64>> = scores
                .iter()
                .map(|r| r.iter().map(|(sc, _)| 1.0 - sc).collect())
                .collect();
            let matched = match_or_leave(&cost, modes.len(), 1.0 - settings.min_score);
            for (i, j) in matched.iter().enumerate() {
                if let Some(j) = *j {
                    let b = open[i];
                    branches[b].points.push(BranchPoint {
                        step: s,
                        mode: j,
                        mac: Some(scores[i][j].1),
                    });
                    now[j] = b;
                }
            }
        }
        for (j, slot) in now.iter_mut().enumerate() {
            if *slot == usize::MAX {
                branches.push(Branch {
                    id: branches.len(),
                    points: vec![BranchPoint {
                        step: s,
                        mode: j,
                        mac: None,
                    }],
                });
                *slot = branches.len() - 1;
            }
        }
        open = now;
    }
    branches
}

#[cfg(test)]
mod tests {
    use super::*;

    struct Synthetic {
        lambda: Complex<f64>,
        shape: DVector<Complex<f64>>,
    }

    impl Trackable for Synthetic {
        fn eigenvalue(&self) -> Complex<f64> {
            self.lambda
        }
        fn shape(&self) -> &DVector<Complex<f64>> {
            &self.shape
        }
    }

    fn mode(omega: f64, shape: [f64; 3]) -> Synthetic {
        Synthetic {
            lambda: Complex::new(-0.01, omega),
            shape: DVector::from_iterator(3, shape.iter().map(|&x| Complex::new(x, 0.0))),
        }
    }

    /// Two modes whose frequencies cross (A rises through B): sorted by frequency, the
    /// labels would swap at the crossing; by eigenvector they must not.
    #[test]
    fn crossing_modes_keep_their_identity() {
        let omegas_a = [1.0, 1.4, 1.8, 2.2, 2.6];
        let omega_b = 2.0;
        let steps: Vec<Vec<Synthetic>> = omegas_a
            .iter()
            .map(|&wa| {
                // List them by increasing frequency, as an eigen-solver would.
                let a = mode(wa, [1.0, 0.1, 0.0]);
                let b = mode(omega_b, [0.0, 0.2, 1.0]);
                if wa < omega_b {
                    vec![a, b]
                } else {
                    vec![b, a]
                }
            })
            .collect();
        let refs: Vec<&[Synthetic]> = steps.iter().map(|s| s.as_slice()).collect();
        let branches = track(&refs, &TrackSettings::default());
        assert_eq!(branches.len(), 2, "{branches:?}");
        for b in &branches {
            assert_eq!(b.points.len(), omegas_a.len());
            let first = &steps[0][b.points[0].mode];
            for p in &b.points {
                let m = &steps[p.step][p.mode];
                assert!(
                    mac(first.shape(), m.shape()) > 0.99,
                    "branch {} jumped at step {}",
                    b.id,
                    p.step
                );
            }
        }
        // A frequency sort would have paired index 0 with index 0 throughout: check the
        // tracker did not.
        let a_branch = branches.iter().find(|b| b.points[0].mode == 0).unwrap();
        assert_eq!(a_branch.points.last().unwrap().mode, 1);
    }

    #[test]
    fn a_mode_that_appears_starts_a_branch() {
        let steps = [
            vec![mode(1.0, [1.0, 0.0, 0.0])],
            vec![mode(1.05, [1.0, 0.0, 0.0]), mode(5.0, [0.0, 0.0, 1.0])],
        ];
        let refs: Vec<&[Synthetic]> = steps.iter().map(|s| s.as_slice()).collect();
        let branches = track(&refs, &TrackSettings::default());
        assert_eq!(branches.len(), 2);
        assert_eq!(branches[0].points.len(), 2);
        assert_eq!(branches[1].points[0].step, 1);
    }

    #[test]
    fn mac_is_scale_and_phase_invariant() {
        let v = DVector::from_vec(vec![Complex::new(1.0, 2.0), Complex::new(-0.5, 0.1)]);
        let w = &v * Complex::new(0.0, -3.0);
        assert!((mac(&v, &w) - 1.0).abs() < 1e-14);
    }
}
