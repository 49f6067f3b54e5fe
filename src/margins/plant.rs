//! The plant of the winch loop at the controlled trim (RESPONSE.md section 8): the
//! mechanical model with its static pay-outs and no controller
//! ([`crate::model::Model::passive`] at ΔL*), linearized at the trim's mechanical state x*:
//! - `A_p = ∂f/∂x` (n × n) by the analysis' central differences ([`crate::linearize::fd`],
//!   its steps, the closed-loop analysis' element damping, so that A_p is the closed loop's
//!   mechanical block);
//! - `B_u = ∂f/∂ΔL_j` (n × 3): f of the passive model at ΔL* ± h e_j, central differences,
//!   h = [`CONTROL_STEP`] m (per winch j, tether j's static bottom pay-out);
//! - `C_e = ∂e_j/∂x` (3 × n): `−ĉ_jᵀ` on P's position rows (analytic; the differences of
//!   the controller's error function agree, see the tests);
//! - `B_P` (n × 3): a unit acceleration [m/s²] on P's velocity rows along x, y, z (a force
//!   F = m_P a on P's translational equation, up to P's effective mass).
//!
//! Units: e [m], ΔL [m], x the layout's units, t [s].

use nalgebra::DMatrix;

use crate::analysis::Analysis;
use crate::linearize::fd;
use crate::model::control::CONTROL_STEP;
use crate::model::{state_derivative, Model};
use crate::settings::Settings;

#[derive(Debug, Clone, thiserror::Error)]
pub enum PlantError {
    #[error("control: required: the model has no winch controller")]
    NoController,
    #[error("the passive model has {passive} states, the controller's mechanical part {mechanical}: a case with auxiliary states has no loop transfer here")]
    Layout { passive: usize, mechanical: usize },
    #[error("the plant's {what} has a non-finite entry at ({row}, {column})")]
    NonFinite {
        what: &'static str,
        row: usize,
        column: usize,
    },
}

/// The linearized plant (see the module doc).
#[derive(Debug, Clone)]
pub struct Plant {
    pub a: DMatrix<f64>,
    pub b_u: DMatrix<f64>,
    pub c_e: DMatrix<f64>,
    pub b_p: DMatrix<f64>,
    /// ΔL* per winch [m].
    pub payouts: Vec<f64>,
    /// x* (mechanical part).
    pub state: Vec<f64>,
}

fn finite(what: &'static str, m: &DMatrix<f64>) -> Result<(), PlantError> {
    match m.iter().position(|v| !v.is_finite()) {
        None => Ok(()),
        Some(k) => Err(PlantError::NonFinite {
            what,
            row: k % m.nrows(),
            column: k / m.nrows(),
        }),
    }
}

impl Plant {
    /// The plant of `model` (with its controller) at the closed-loop analysis `a`.
    pub fn at(model: &Model, a: &Analysis, settings: &Settings) -> Result<Self, PlantError> {
        let c = model.control().ok_or(PlantError::NoController)?;
        let payouts = crate::trim::controlled::payouts(model, &a.trim.state).ok_or(PlantError::NoController)?;
        let per_line = |extra: Option<(usize, f64)>| {
            let mut out = vec![0.0; model.lines().len()];
            for (w, winch) in c.winches.iter().enumerate() {
                out[winch.line] = payouts[w] + extra.filter(|(j, _)| *j == w).map_or(0.0, |(_, d)| d);
            }
            out
        };
        let passive = model.passive(&per_line(None));
        let n = passive.layout().len();
        if n != c.mechanical {
            return Err(PlantError::Layout {
                passive: n,
                mechanical: c.mechanical,
            });
        }
        let x = a.trim.state[..n].to_vec();
        let u = a.wind_speed;
        let jacobian = if settings.linearize.coloured {
            fd::jacobian_coloured
        } else {
            fd::jacobian
        };
        let steps = fd::steps(passive.layout(), &settings.linearize, 1.0);
        let a_p = jacobian(&passive, &a.damping, u, &x, &steps);
        finite("A_p", &a_p)?;
        let winches = c.winches.len();
        let h = CONTROL_STEP;
        let mut b_u = DMatrix::zeros(n, winches);
        for w in 0..winches {
            let plus = state_derivative(&model.passive(&per_line(Some((w, h)))), &a.damping, u, &x);
            let minus = state_derivative(&model.passive(&per_line(Some((w, -h)))), &a.damping, u, &x);
            for i in 0..n {
                b_u[(i, w)] = (plus[i] - minus[i]) / (2.0 * h);
            }
        }
        finite("B_u", &b_u)?;
        let k = c.payload;
        let mut c_e = DMatrix::zeros(winches, n);
        let mut b_p = DMatrix::zeros(n, 3);
        for (w, winch) in c.winches.iter().enumerate() {
            let r = nalgebra::Vector3::new(x[k], x[k + 1], x[k + 2]) - winch.position;
            let chat = r / r.norm();
            for d in 0..3 {
                c_e[(w, k + d)] = -chat[d];
            }
        }
        for d in 0..3 {
            b_p[(k + 3 + d, d)] = 1.0;
        }
        finite("C_e", &c_e)?;
        Ok(Self {
            a: a_p,
            b_u,
            c_e,
            b_p,
            payouts,
            state: x,
        })
    }

    /// `C_e` by central differences of the controller's error function (step `h` [m]).
    pub fn c_e_by_differences(model: &Model, state: &[f64], h: f64) -> Option<DMatrix<f64>> {
        let c = model.control()?;
        let n = c.mechanical;
        let mut out = DMatrix::zeros(c.winches.len(), n);
        let mut x = state.to_vec();
        for j in 0..n {
            let x0 = x[j];
            x[j] = x0 + h;
            let plus: Vec<f64> = (0..c.winches.len()).map(|w| c.error(w, &x).0).collect();
            x[j] = x0 - h;
            let minus: Vec<f64> = (0..c.winches.len()).map(|w| c.error(w, &x).0).collect();
            x[j] = x0;
            for w in 0..c.winches.len() {
                out[(w, j)] = (plus[w] - minus[w]) / (2.0 * h);
            }
        }
        Some(out)
    }
}
