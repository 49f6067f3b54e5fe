//! Shaping filters (RESPONSE.md section 3, check 3): the state-space realisation of a
//! rational gust law ([`super::rational`]) that turns unit-intensity white noise n
//! (`E[n(t)n(t')] = δ(t − t')`) into one gust component y [m/s] with `|H(jω)|²/π = Φ(ω)`.
//!
//! - **Realisation**: observable canonical form with output = state 0. For
//!   `H(s) = (b_{m−1}s^{m−1} + … + b₀)/(s^m + a_{m−1}s^{m−1} + … + a₀)`:
//!   `ẋ₀ = −a_{m−1}x₀ + x₁ + b_{m−1}n`, …, `ẋ_{m−1} = −a₀x₀ + b₀n`, `y = x₀`. The gust
//!   velocity is the first state; no direct feed-through (every law has relative degree
//!   ≥ 1).
//! - Dryden's v and w have a double pole at −1/τ: their companion matrix is similar to a
//!   Jordan block and is never diagonalized.
//! - **Stationary covariance**: `A P + P Aᵀ + b bᵀ = 0`, solved by Kronecker
//!   (`(I ⊗ A + A ⊗ I) vec P = −vec(b bᵀ)`, m ≤ 3, so at most 9 unknowns) on the balanced
//!   system `D⁻¹AD` with `D = diag(t₀^−i)`, `t₀ = a₀^(−1/m)` the filter's time scale, which
//!   makes every entry O(1/t₀) for any τ; `P = D P̃ D`.
//! - States are named `<component><k>`, k from 1: `u1`; `v1, v2`; von Kármán `v1, v2, v3`.
//!
//! Units: τ [s], σ [m/s], ω [rad/s]; n [s^−½] (unit intensity); state i [m·s^−(1+i)]
//! (x₀ the gust [m/s], each next state the rate of the one before, less its own terms);
//! `noise_gain` i [m·s^−(3/2+i)]; H [m·s^−½].

use nalgebra::{Complex, DMatrix, DVector};

use super::error::{non_negative, positive, TurbulenceError};
use super::rational::{rational_law, RationalLaw};
use super::spectrum::{Component, SpectrumKind};

/// `ẋ = dynamics · x + noise_gain · n`, gust = x₀.
#[derive(Debug, Clone, PartialEq)]
pub struct ShapingFilter {
    /// A (m × m), observable canonical form.
    pub dynamics: DMatrix<f64>,
    /// b (m).
    pub noise_gain: DVector<f64>,
    /// One name per state (`u1`, `v1`, `v2`, …), appended to the station's prefix.
    pub state_suffixes: Vec<String>,
}

/// The shaping filter of `kind`'s `component` with rms `sigma` ≥ 0 [m/s] and time constant
/// `tau = L/V` > 0 [s]. Kaimal has none (`NoRationalFilter`); a σ or τ that breaks its
/// rule is an error naming it (`sigma_u`, `tau_v`, …).
pub fn shaping_filter(
    kind: SpectrumKind,
    component: Component,
    sigma: f64,
    tau: f64,
) -> Result<ShapingFilter, TurbulenceError> {
    let law = rational_law(kind, component)?;
    let (sigma_field, tau_field) = match component {
        Component::U => ("sigma_u", "tau_u"),
        Component::V => ("sigma_v", "tau_v"),
        Component::W => ("sigma_w", "tau_w"),
    };
    let sigma = non_negative(sigma_field, sigma)?;
    let tau = positive(tau_field, tau)?;
    Ok(realise(&law, component, sigma, tau))
}

/// The observable canonical form of `σ √τ g N(τs)/D(τs)`.
fn realise(law: &RationalLaw, component: Component, sigma: f64, tau: f64) -> ShapingFilter {
    let m = law.denominator.len() - 1;
    let gain = sigma * tau.sqrt() * law.gain;
    // Coefficient of s^k over the leading one: d_k τ^k / (d_m τ^m).
    let scale = |k: usize| tau.powi(k as i32 - m as i32) / law.denominator[m];
    let a = |k: usize| law.denominator[k] * scale(k);
    let b = |k: usize| gain * law.numerator.get(k).copied().unwrap_or(0.0) * scale(k);
    let mut dynamics = DMatrix::zeros(m, m);
    let mut noise_gain = DVector::zeros(m);
    for i in 0..m {
        dynamics[(i, 0)] = -a(m - 1 - i);
        if i + 1 < m {
            dynamics[(i, i + 1)] = 1.0;
        }
        noise_gain[i] = b(m - 1 - i);
    }
    let state_suffixes = (1..=m).map(|k| format!("{}{k}", component.as_str())).collect();
    ShapingFilter {
        dynamics,
        noise_gain,
        state_suffixes,
    }
}

impl ShapingFilter {
    /// The number of states m.
    pub fn order(&self) -> usize {
        self.noise_gain.len()
    }

    /// `H(jω) = e₀ᵀ (jωI − A)⁻¹ b` [m·s^−½]. NaN only for a hand-built A with an
    /// eigenvalue at jω (never for a filter of [`shaping_filter`], whose A is Hurwitz).
    pub fn transfer(&self, omega: f64) -> Complex<f64> {
        let m = self.order();
        let jw = Complex::new(0.0, omega);
        let matrix = DMatrix::from_fn(m, m, |i, j| {
            let diagonal = if i == j { jw } else { Complex::new(0.0, 0.0) };
            diagonal - Complex::new(self.dynamics[(i, j)], 0.0)
        });
        let rhs = self.noise_gain.map(|b| Complex::new(b, 0.0));
        match matrix.lu().solve(&rhs) {
            Some(x) if m > 0 => x[0],
            _ => Complex::new(f64::NAN, f64::NAN),
        }
    }

    /// The stationary covariance P of the states: `A P + P Aᵀ + b bᵀ = 0` (module docs).
    /// NaN entries for a hand-built singular Kronecker sum (A with eigenvalues λ_i + λ_j = 0).
    pub fn stationary_covariance(&self) -> DMatrix<f64> {
        let m = self.order();
        let t0 = self.time_scale();
        let d: Vec<f64> = (0..m).map(|i| t0.powi(-(i as i32))).collect();
        let a = DMatrix::from_fn(m, m, |i, j| self.dynamics[(i, j)] * d[j] / d[i]);
        let b = DVector::from_fn(m, |i, _| self.noise_gain[i] / d[i]);
        let identity = DMatrix::<f64>::identity(m, m);
        let sum = identity.kronecker(&a) + a.kronecker(&identity);
        let rhs = -(&b * b.transpose());
        let rhs = DVector::from_column_slice(rhs.as_slice());
        let Some(vec_p) = sum.lu().solve(&rhs) else {
            return DMatrix::from_element(m, m, f64::NAN);
        };
        let p = DMatrix::from_column_slice(m, m, vec_p.as_slice());
        DMatrix::from_fn(m, m, |i, j| 0.5 * (p[(i, j)] + p[(j, i)]) * d[i] * d[j])
    }

    /// The gust's stationary variance `P₀₀` [(m/s)²]: σ² for every filter of
    /// [`shaping_filter`] (check 3).
    pub fn stationary_variance(&self) -> f64 {
        if self.order() == 0 {
            return 0.0;
        }
        self.stationary_covariance()[(0, 0)]
    }

    /// The rms of each state, `sqrt(P_ii)` (0 when σ = 0): a size per state, so that a
    /// caller can take finite-difference steps proportional to it.
    pub fn state_scales(&self) -> Vec<f64> {
        let p = self.stationary_covariance();
        (0..self.order()).map(|i| p[(i, i)].max(0.0).sqrt()).collect()
    }

    /// `t₀ = a₀^(−1/m)` [s] with `a₀ = −A[m−1, 0]` (the canonical form's constant
    /// coefficient: the geometric mean of the pole time constants); 1 when that is not a
    /// finite positive number (a hand-built A).
    fn time_scale(&self) -> f64 {
        let m = self.order();
        if m == 0 {
            return 1.0;
        }
        let t0 = (-self.dynamics[(m - 1, 0)]).powf(-1.0 / m as f64);
        if t0.is_finite() && t0 > 0.0 {
            t0
        } else {
            1.0
        }
    }
}
