//! The loop transfer L(jω) of the winch loop, broken at the (delayed) errors (RESPONSE.md
//! section 8): `G(jω) = D(jω) C_e (jωI − A_p)⁻¹ B_u` ([`super::plant`]), `K(jω) = k(jω) I`
//! with `k = (k_p + k_i/(jω) + k_d jω/(1 + T_f jω)) / (1 + τ_w jω)` (T_f = 0: `k_d jω`;
//! τ_w = 0: no lag), and `L = −G K`, so that the closed-loop errors are
//! `e = (I + L)⁻¹ e_passive` per frequency. D is the case's Padé approximant (the model's
//! delay: the cross-check with the eigenvalue bisection) or the exact `e^{−jωτ}` (the exact
//! delay margin), τ = τ_L + T_s/2; `delay_model: none`: D = 1. Since D and K are scalar
//! (the three channels alike), `L = −k D C_e R B_u`.
//!
//! On a frequency grid ([`grid`]: log-spaced from [`OMEGA_MIN`] to 10 × the fastest plant
//! mode, refined around every plant mode), the eigenvalues λ_i(ω) of L (3 × 3) are tracked
//! (matched by the nearest permutation between neighbours), and crossings are refined by
//! bisection in ω to [`OMEGA_TOLERANCE`]:
//! - **gain crossings**: Im λ_i changes sign with Re λ_i < 0: `det(I + κL) = 0` at
//!   κ = −1/Re λ_i. For a stable nominal loop (Nyquist: stability can only change there)
//!   the upper margin is the smallest κ > 1, the lower the largest κ < 1;
//! - **exact delay margin**: |λ_i| = 1 with the exact delay at the case's latency:
//!   `Δτ = ((arg λ_i − π) mod 2π)/ω` (an extra delay rotates λ by −ωΔτ), the margin
//!   τ_L + min Δτ, at that crossover ω. It differs from the Padé bisection's margin by the
//!   approximant's phase error at ω τ;
//! - **loop at a time** (the model's delay): loop j open, the others closed, by the Schur
//!   complement `l_j = L_jj − L_jo (I + L_oo)⁻¹ L_oj` (o: the other two channels;
//!   `1 + l_j = det(I + L)/det(I + L_oo)`): gain margins κ = −1/l at the −180° crossings
//!   (Im l = 0, Re l < 0), phase margins PM = arg l + 180° (wrapped to (−180°, 180°]) at
//!   |l| = 1, the crossover ω_c and PM/ω_c [s].
//!
//! An unstable nominal loop has no margins (section 8): the crossings are still reported
//! (the frequencies at which |λ| = 1), the margins are null with the reason.

use std::cell::RefCell;
use std::collections::HashMap;

use nalgebra::{DMatrix, Matrix2, Matrix3};
use serde::Serialize;

use super::plant::Plant;
use super::resolvent::{Resolvent, Transfer, C64};
use crate::model::control::Controller;

/// The lowest frequency of the grid [rad/s].
pub const OMEGA_MIN: f64 = 1e-3;
/// Grid points per decade.
pub const PER_DECADE: usize = 200;
/// Points added around each plant mode (± 4 of its half-power widths |σ|, at least 1 % of ω).
pub const PER_MODE: usize = 24;
/// The relative width in ω at which a crossing's bisection stops.
pub const OMEGA_TOLERANCE: f64 = 1e-12;

/// The delay D(jω) of L.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Delay {
    /// The model's own (Padé, or none).
    Model,
    /// `e^{−jωτ}` at τ = τ_L + T_s/2 (none: 1).
    Exact,
}

/// The loop of a controlled model: plant resolvent and controller.
pub struct LoopTransfer<'a> {
    pub plant: &'a Plant,
    pub controller: &'a Controller,
    resolvent: Resolvent,
    /// `C_e (jωI − A_p)⁻¹ B_u`, undelayed, ungained.
    errors: Transfer,
    /// Its values by ω (bits): the grid is visited by several branches and loops.
    memo: RefCell<HashMap<u64, Matrix3<C64>>>,
}

/// k(jω) of the controller (see the module doc).
pub fn gain(c: &Controller, omega: f64) -> C64 {
    let s = C64::new(0.0, omega);
    let g = &c.gains;
    let derivative = if c.derivative_filter > 0.0 {
        g.kd * s / (1.0 + c.derivative_filter * s)
    } else {
        g.kd * s
    };
    let k = g.kp + g.ki / s + derivative;
    if c.winch_lag > 0.0 {
        k / (1.0 + c.winch_lag * s)
    } else {
        k
    }
}

/// D(jω) (see [`Delay`]).
pub fn delay(c: &Controller, which: Delay, omega: f64) -> C64 {
    let Some(p) = &c.delay else {
        return C64::new(1.0, 0.0);
    };
    match which {
        Delay::Model => p.formula(C64::new(0.0, omega)),
        Delay::Exact => C64::from_polar(1.0, -omega * (c.latency + 0.5 * c.sample_period)),
    }
}

impl<'a> LoopTransfer<'a> {
    pub fn new(plant: &'a Plant, controller: &'a Controller) -> Self {
        let resolvent = Resolvent::new(&plant.a);
        let errors = resolvent.transfer(&plant.b_u, &plant.c_e);
        Self {
            plant,
            controller,
            resolvent,
            errors,
            memo: RefCell::new(HashMap::new()),
        }
    }

    /// `C_e (jωI − A_p)⁻¹ B` for any input matrix B (n × m): the passive error response.
    pub fn passive_error(&self, omega: f64, b: &DMatrix<f64>) -> Option<DMatrix<C64>> {
        self.resolvent.transfer(b, &self.plant.c_e).at(omega)
    }

    /// G(jω) (3 × 3).
    pub fn plant_transfer(&self, omega: f64, which: Delay) -> Option<Matrix3<C64>> {
        let key = omega.to_bits();
        let cached = self.memo.borrow().get(&key).copied();
        let undelayed = match cached {
            Some(g) => g,
            None => {
                let g = self.errors.at(omega)?;
                let g = Matrix3::from_fn(|i, j| g[(i, j)]);
                self.memo.borrow_mut().insert(key, g);
                g
            }
        };
        Some(undelayed * delay(self.controller, which, omega))
    }

    /// L(jω) = −G K (3 × 3).
    pub fn at(&self, omega: f64, which: Delay) -> Option<Matrix3<C64>> {
        let k = gain(self.controller, omega);
        Some(self.plant_transfer(omega, which)? * (-k))
    }
}

/// Eigenvalues of a complex 3 × 3 matrix (complex Schur form).
pub fn eigenvalues(l: &Matrix3<C64>) -> Option<[C64; 3]> {
    let v = l.schur().eigenvalues()?;
    let out = [v[0], v[1], v[2]];
    out.iter().all(|z| z.re.is_finite() && z.im.is_finite()).then_some(out)
}

const PERMUTATIONS: [[usize; 3]; 6] = [[0, 1, 2], [0, 2, 1], [1, 0, 2], [1, 2, 0], [2, 0, 1], [2, 1, 0]];

/// `next` reordered to follow `previous` (the permutation of least total distance; ties:
/// the first in lexicographic order).
pub fn matched(previous: &[C64; 3], next: [C64; 3]) -> [C64; 3] {
    let cost = |p: &[usize; 3]| (0..3).map(|i| (next[p[i]] - previous[i]).norm()).sum::<f64>();
    let best = PERMUTATIONS
        .iter()
        .min_by(|a, b| cost(a).total_cmp(&cost(b)))
        .expect("six permutations");
    [next[best[0]], next[best[1]], next[best[2]]]
}

/// The frequency grid [rad/s], ascending, from [`OMEGA_MIN`] to 10 × the fastest plant
/// eigenvalue's modulus, with [`PER_MODE`] points around each plant mode.
pub fn grid(a: &DMatrix<f64>) -> Vec<f64> {
    let modes = a.complex_eigenvalues();
    let fastest = modes.iter().map(|z| z.norm()).fold(1.0_f64, f64::max);
    let top = 10.0 * fastest;
    let decades = (top / OMEGA_MIN).log10();
    let count = (decades * PER_DECADE as f64).ceil() as usize;
    let mut out: Vec<f64> = (0..=count)
        .map(|i| OMEGA_MIN * 10f64.powf(decades * i as f64 / count as f64))
        .collect();
    for z in modes.iter().filter(|z| z.im > 0.0) {
        let width = (4.0 * z.re.abs()).max(0.01 * z.im);
        for i in 0..=PER_MODE {
            let w = z.im - width + 2.0 * width * i as f64 / PER_MODE as f64;
            if w > OMEGA_MIN && w < top {
                out.push(w);
            }
        }
    }
    out.sort_by(f64::total_cmp);
    out.dedup();
    out
}

/// A point of a branch where a scalar function of λ changes sign, refined in ω.
#[derive(Debug, Clone, Copy)]
struct Root {
    omega: f64,
    value: C64,
}

/// The sign changes of `f(λ)` along every branch of `sample` (ω, λ per branch), each
/// refined by bisection with `at(ω)` (the branch followed by nearest value).
fn roots(
    samples: &[(f64, [C64; 3])],
    f: impl Fn(C64) -> f64,
    at: impl Fn(f64) -> Option<[C64; 3]>,
) -> Vec<(usize, Root)> {
    let mut out = vec![];
    for pair in samples.windows(2) {
        let ((w0, l0), (w1, l1)) = (&pair[0], &pair[1]);
        for i in 0..3 {
            let (f0, f1) = (f(l0[i]), f(l1[i]));
            if !(f0 == 0.0 || f0 * f1 < 0.0) {
                continue;
            }
            let (mut a, mut b, mut za, mut zb) = (*w0, *w1, l0[i], l1[i]);
            let fa = f0;
            while b - a > OMEGA_TOLERANCE * b && fa != 0.0 {
                let m = 0.5 * (a + b);
                let Some(lm) = at(m) else { break };
                let guess = za + (zb - za) * ((m - a) / (b - a));
                let zm = *lm
                    .iter()
                    .min_by(|p, q| (**p - guess).norm().total_cmp(&(**q - guess).norm()))
                    .expect("three");
                if f(zm) * fa > 0.0 {
                    a = m;
                    za = zm;
                } else {
                    b = m;
                    zb = zm;
                }
            }
            let (omega, value) = if fa == 0.0 {
                (a, za)
            } else {
                (0.5 * (a + b), 0.5 * (za + zb))
            };
            out.push((i, Root { omega, value }));
        }
    }
    out
}

/// A crossing of the negative real axis: `det(I + κL(jω)) = 0`.
#[derive(Debug, Clone, Serialize)]
pub struct GainCrossing {
    /// κ = −1/Re λ [-].
    pub kappa: f64,
    /// ω [rad/s].
    pub omega: f64,
    /// The branch (0 … 2, in the tracking's order).
    pub branch: usize,
}

/// A crossing of the unit circle |λ| = 1 with the exact delay.
#[derive(Debug, Clone, Serialize)]
pub struct UnitCrossing {
    /// ω [rad/s].
    pub omega: f64,
    /// arg λ [rad] in (−π, π].
    pub phase: f64,
    /// `((arg λ − π) mod 2π)/ω` [s].
    pub extra_delay: f64,
    pub branch: usize,
}

/// A loop-at-a-time gain crossing (l real negative).
#[derive(Debug, Clone, Serialize)]
pub struct ScalarGain {
    pub kappa: f64,
    pub omega: f64,
}

/// A loop-at-a-time crossover (|l| = 1).
#[derive(Debug, Clone, Serialize)]
pub struct Crossover {
    /// ω_c [rad/s].
    pub omega: f64,
    /// PM [deg] in (−180, 180].
    pub phase_margin_deg: f64,
    /// PM/ω_c [s] (PM in rad).
    pub delay_margin: f64,
}

/// The margins of loop j open, the other two closed.
#[derive(Debug, Clone, Serialize)]
pub struct LoopAtATime {
    /// The winch j (1, 2, 3).
    pub winch: usize,
    /// Every κ = −1/l at l's −180° crossings, ascending in ω.
    pub gain_crossings: Vec<ScalarGain>,
    /// The smallest κ > 1 (stable nominal loop only).
    pub upper: Option<f64>,
    /// The largest κ < 1 (stable nominal loop only).
    pub lower: Option<f64>,
    /// Every |l| = 1 crossing, ascending in ω.
    pub crossovers: Vec<Crossover>,
    /// The crossover of least PM/ω_c among positive PMs (stable nominal loop only).
    pub critical: Option<Crossover>,
}

/// The frequency-domain report.
#[derive(Debug, Clone, Serialize)]
pub struct LoopReport {
    /// Grid points, ω range [rad/s].
    pub grid_points: usize,
    pub omega_min: f64,
    pub omega_max: f64,
    /// With the model's delay: every κ ≤ [`super::GAIN_CAP`] where an eigenlocus crosses
    /// the negative real axis (ascending in ω).
    pub kappa_crossings: Vec<GainCrossing>,
    /// The crossings at κ above the cap, not listed: there |λ| < 1/GAIN_CAP, and far above
    /// it (|λ| near round-off) their places are noise.
    pub kappa_crossings_above_cap: usize,
    /// Stable nominal loop: the smallest crossing κ > 1, the largest κ < 1.
    pub kappa_upper: Option<f64>,
    pub kappa_lower: Option<f64>,
    /// The bisection's κ_up beside it, and |κ_freq/κ_bisection − 1|.
    pub kappa_upper_bisection: Option<f64>,
    pub kappa_upper_relative_difference: Option<f64>,
    /// Whether the frequency-domain κ_up lies inside the interval the bisection's checks
    /// verified (κ_up ∓ 1 %).
    pub kappa_upper_in_bracket: Option<bool>,
    /// With the exact delay at the case's latency: every |λ| = 1 crossing.
    pub unit_crossings: Vec<UnitCrossing>,
    /// τ_L + min Δτ [s] (stable nominal loop with a delay model only).
    pub delay_margin_exact: Option<f64>,
    /// Its crossover ω [rad/s].
    pub delay_crossover: Option<f64>,
    /// The Padé bisection's τ_L margin beside it [s].
    pub delay_margin_pade: Option<f64>,
    pub per_loop: Vec<LoopAtATime>,
    pub notes: Vec<String>,
}

#[derive(Debug, Clone, thiserror::Error)]
pub enum LoopTransferError {
    #[error(transparent)]
    Plant(#[from] super::plant::PlantError),
    #[error("L(jω) is singular or not finite at ω = {omega} rad/s (a plant eigenvalue on the imaginary axis)")]
    Singular { omega: f64 },
}

fn wrap(phase: f64) -> f64 {
    let p = phase.rem_euclid(2.0 * std::f64::consts::PI);
    if p > std::f64::consts::PI {
        p - 2.0 * std::f64::consts::PI
    } else {
        p
    }
}

/// The tracked eigenvalues of L on the grid.
fn track(omegas: &[f64], at: &impl Fn(f64) -> Option<[C64; 3]>) -> Result<Vec<(f64, [C64; 3])>, LoopTransferError> {
    let mut out: Vec<(f64, [C64; 3])> = Vec::with_capacity(omegas.len());
    for &w in omegas {
        let l = at(w).ok_or(LoopTransferError::Singular { omega: w })?;
        let l = match out.last() {
            Some((_, prev)) => matched(prev, l),
            None => l,
        };
        out.push((w, l));
    }
    Ok(out)
}

/// `l_j = L_jj − L_jo (I + L_oo)⁻¹ L_oj` (None when I + L_oo is singular).
pub fn loop_at_a_time(l: &Matrix3<C64>, j: usize) -> Option<C64> {
    let o: Vec<usize> = (0..3).filter(|&i| i != j).collect();
    let one = C64::new(1.0, 0.0);
    let m = Matrix2::new(
        one + l[(o[0], o[0])],
        l[(o[0], o[1])],
        l[(o[1], o[0])],
        one + l[(o[1], o[1])],
    );
    let inv = m.try_inverse()?;
    let row = nalgebra::RowVector2::new(l[(j, o[0])], l[(j, o[1])]);
    let col = nalgebra::Vector2::new(l[(o[0], j)], l[(o[1], j)]);
    Some(l[(j, j)] - (row * inv * col)[(0, 0)])
}

/// The bisection's side of the comparison.
#[derive(Debug, Clone, Copy)]
pub struct Bisection {
    /// κ_up (the σ = 0 root, else the bisection's midpoint) and the interval its checks
    /// verified (stable at one end, unstable at the other).
    pub kappa_upper: Option<(f64, f64, f64)>,
    /// τ_L margin [s].
    pub delay_margin: Option<f64>,
}

/// The frequency-domain report of the loop (see the module doc).
pub fn report(lt: &LoopTransfer, stable: bool, bisection: Bisection) -> Result<LoopReport, LoopTransferError> {
    let omegas = grid(&lt.plant.a);
    let c = lt.controller;
    let with = |which: Delay| move |w: f64| lt.at(w, which).and_then(|l| eigenvalues(&l));
    let model_at = with(Delay::Model);
    let exact_at = with(Delay::Exact);
    let samples = track(&omegas, &model_at)?;
    let mut notes = vec![];

    // κ crossings: Im λ = 0 with Re λ < 0.
    let mut kappa_crossings: Vec<GainCrossing> = roots(&samples, |z| z.im, model_at)
        .into_iter()
        .filter(|(_, r)| r.value.re < 0.0)
        .map(|(branch, r)| GainCrossing {
            kappa: -1.0 / r.value.re,
            omega: r.omega,
            branch,
        })
        .collect();
    let listed = kappa_crossings.len();
    kappa_crossings.retain(|g| g.kappa <= super::GAIN_CAP);
    let kappa_crossings_above_cap = listed - kappa_crossings.len();
    kappa_crossings.sort_by(|a, b| a.omega.total_cmp(&b.omega).then(a.branch.cmp(&b.branch)));
    let (kappa_upper, kappa_lower) = if stable {
        (
            kappa_crossings
                .iter()
                .map(|g| g.kappa)
                .filter(|k| *k > 1.0)
                .min_by(f64::total_cmp),
            kappa_crossings
                .iter()
                .map(|g| g.kappa)
                .filter(|k| *k < 1.0)
                .max_by(f64::total_cmp),
        )
    } else {
        notes.push("the nominal loop is unstable: the crossings are not margins (RESPONSE.md §8)".into());
        (None, None)
    };
    let (kappa_upper_bisection, kappa_upper_relative_difference, kappa_upper_in_bracket) =
        match (kappa_upper, bisection.kappa_upper) {
            (Some(f), Some((m, lo, hi))) => (Some(m), Some((f / m - 1.0).abs()), Some(lo <= f && f <= hi)),
            (_, b) => (b.map(|b| b.0), None, None),
        };

    // |λ| = 1 with the exact delay.
    let exact = track(&omegas, &exact_at)?;
    let two_pi = 2.0 * std::f64::consts::PI;
    let mut unit_crossings: Vec<UnitCrossing> = roots(&exact, |z| z.norm() - 1.0, exact_at)
        .into_iter()
        .map(|(branch, r)| {
            let phase = r.value.arg();
            UnitCrossing {
                omega: r.omega,
                phase,
                extra_delay: (phase - std::f64::consts::PI).rem_euclid(two_pi) / r.omega,
                branch,
            }
        })
        .collect();
    unit_crossings.sort_by(|a, b| a.omega.total_cmp(&b.omega).then(a.branch.cmp(&b.branch)));
    let critical = unit_crossings.iter().min_by(|a, b| {
        a.extra_delay
            .total_cmp(&b.extra_delay)
            .then(a.omega.total_cmp(&b.omega))
    });
    let (delay_margin_exact, delay_crossover) = match (stable, c.delay.is_some(), critical) {
        (true, true, Some(u)) => (Some(c.latency + u.extra_delay), Some(u.omega)),
        (true, false, _) => {
            notes.push("delay_model none: no exact delay margin (the loop has no delay)".into());
            (None, None)
        }
        (true, true, None) => {
            notes.push("no |λ| = 1 crossing on the grid: no delay margin".into());
            (None, None)
        }
        (false, ..) => (None, None),
    };
    if delay_margin_exact.is_some() && bisection.delay_margin.is_some() {
        notes.push(
            "the exact-delay margin differs from the Padé bisection's by the approximant's phase error at ω τ".into(),
        );
    }

    // Loop at a time (the model's delay).
    let per_loop = (0..c.winches.len().min(3))
        .map(|j| {
            let scalar = |w: f64| lt.at(w, Delay::Model).and_then(|l| loop_at_a_time(&l, j));
            let lifted = |w: f64| scalar(w).map(|z| [z, z, z]);
            let samples: Vec<(f64, [C64; 3])> = omegas
                .iter()
                .map(|&w| {
                    scalar(w)
                        .map(|z| (w, [z, z, z]))
                        .ok_or(LoopTransferError::Singular { omega: w })
                })
                .collect::<Result<_, _>>()?;
            let only_first = |v: Vec<(usize, Root)>| v.into_iter().filter(|(b, _)| *b == 0).map(|(_, r)| r);
            let gain_crossings: Vec<ScalarGain> = only_first(roots(&samples, |z| z.im, lifted))
                .filter(|r| r.value.re < 0.0)
                .map(|r| ScalarGain {
                    kappa: -1.0 / r.value.re,
                    omega: r.omega,
                })
                .collect();
            let crossovers: Vec<Crossover> = only_first(roots(&samples, |z| z.norm() - 1.0, lifted))
                .map(|r| {
                    let pm = wrap(r.value.arg() + std::f64::consts::PI);
                    Crossover {
                        omega: r.omega,
                        phase_margin_deg: pm.to_degrees(),
                        delay_margin: pm / r.omega,
                    }
                })
                .collect();
            let (upper, lower, critical) = if stable {
                (
                    gain_crossings
                        .iter()
                        .map(|g| g.kappa)
                        .filter(|k| *k > 1.0)
                        .min_by(f64::total_cmp),
                    gain_crossings
                        .iter()
                        .map(|g| g.kappa)
                        .filter(|k| *k < 1.0)
                        .max_by(f64::total_cmp),
                    crossovers
                        .iter()
                        .filter(|x| x.phase_margin_deg > 0.0)
                        .min_by(|a, b| {
                            a.delay_margin
                                .total_cmp(&b.delay_margin)
                                .then(a.omega.total_cmp(&b.omega))
                        })
                        .cloned(),
                )
            } else {
                (None, None, None)
            };
            Ok(LoopAtATime {
                winch: j + 1,
                gain_crossings,
                upper,
                lower,
                crossovers,
                critical,
            })
        })
        .collect::<Result<Vec<_>, LoopTransferError>>()?;

    Ok(LoopReport {
        grid_points: omegas.len(),
        omega_min: omegas.first().copied().unwrap_or(OMEGA_MIN),
        omega_max: omegas.last().copied().unwrap_or(OMEGA_MIN),
        kappa_crossings,
        kappa_crossings_above_cap,
        kappa_upper,
        kappa_lower,
        kappa_upper_bisection,
        kappa_upper_relative_difference,
        kappa_upper_in_bracket,
        unit_crossings,
        delay_margin_exact,
        delay_crossover,
        delay_margin_pade: bisection.delay_margin,
        per_loop,
        notes,
    })
}
