//! Auxiliary states: states that are not mechanics, with linear dynamics
//!
//! ```text
//! ẋ_a = A x_a + Σ_k g_k x[s_k]
//! ```
//!
//! (a gust shaping filter, a Padé delay, a controller's integrator: RESPONSE.md). A group is
//! added to a model as entries of its state layout ([`super::Model::with_auxiliary`]): its
//! states get names `{group}.{suffix}`, a unit, a finite-difference step, a mirror parity
//! (so they fall into the right block) and a sparsity (their rows depend on their own group
//! through A and on the mechanical states they read), and the state derivative appends
//! their rows after the mechanics' — the mechanics are not touched. Feeding an auxiliary
//! state back into the mechanics (a gust into the wind, a winch command into a line's
//! length) is the business of the law that uses it.

use nalgebra::DMatrix;

use super::state::Parity;

/// One auxiliary state.
#[derive(Debug, Clone, PartialEq)]
pub struct AuxiliaryState {
    /// Name suffix: the state is `{group}.{suffix}`.
    pub suffix: String,
    /// Its unit, for reports.
    pub unit: String,
    /// Central-difference step [its unit].
    pub step: f64,
    /// How it maps under the mirror plane y = 0 (the states it reads must map alike).
    pub parity: Parity,
}

/// One input term `g · x[state]` into row `row` of the group.
#[derive(Debug, Clone, PartialEq)]
pub struct AuxiliaryInput {
    /// The group's state (index into its `states`).
    pub row: usize,
    /// The layout name of the state read (a mechanical state, e.g. `ring.z`).
    pub state: String,
    pub gain: f64,
}

/// A group of auxiliary states with linear dynamics.
#[derive(Debug, Clone, PartialEq)]
pub struct LinearAuxiliary {
    pub name: String,
    pub states: Vec<AuxiliaryState>,
    /// A, `states.len()` square.
    pub dynamics: DMatrix<f64>,
    pub inputs: Vec<AuxiliaryInput>,
}

/// Why an auxiliary group cannot be added.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum AuxiliaryError {
    #[error("auxiliary group `{group}`: its dynamics matrix is {rows}×{cols}, it has {states} states")]
    Shape {
        group: String,
        rows: usize,
        cols: usize,
        states: usize,
    },
    #[error("auxiliary group `{group}`: input row {row} is not one of its {states} states")]
    NoSuchRow { group: String, row: usize, states: usize },
    #[error("auxiliary group `{group}`: it reads `{state}`, which is not a state of the model")]
    NoSuchState { group: String, state: String },
    #[error("auxiliary group `{group}`: state `{suffix}` is {parity:?} under the mirror plane but reads `{state}`, which is not: the block split would be broken")]
    Parity {
        group: String,
        suffix: String,
        parity: Parity,
        state: String,
    },
    #[error("gust station `{group}`: {why}")]
    Station { group: String, why: String },
    #[error("auxiliary group `{group}`: a value is not finite or a step is not positive")]
    NotFinite { group: String },
}

/// A group as added to a model: its inputs resolved to layout indices.
#[derive(Debug, Clone, PartialEq)]
pub struct ResolvedAuxiliary {
    pub group: LinearAuxiliary,
    /// Index of the group's first state in the layout.
    pub first: usize,
    /// (row of the group, layout index read, gain).
    pub reads: Vec<(usize, usize, f64)>,
}

impl ResolvedAuxiliary {
    /// The group's rows of `ẋ`: `A x_a + Σ g x[s]`, written into `xdot`.
    pub fn derivative_into(&self, x: &[f64], xdot: &mut [f64]) {
        let m = self.group.states.len();
        for r in 0..m {
            xdot[self.first + r] = (0..m)
                .map(|c| self.group.dynamics[(r, c)] * x[self.first + c])
                .sum::<f64>();
        }
        for &(row, state, gain) in &self.reads {
            xdot[self.first + row] += gain * x[state];
        }
    }

    /// Put the group at its equilibrium `A x_a = −Σ g x[s]` for the other states of `x`
    /// (a trim). Returns false, leaving the group at zero, when A is singular (an
    /// integrator: its equilibrium is whatever value the closed loop settles at).
    pub fn settle(&self, x: &mut [f64]) -> bool {
        let m = self.group.states.len();
        let mut forcing = nalgebra::DVector::zeros(m);
        for &(row, state, gain) in &self.reads {
            forcing[row] -= gain * x[state];
        }
        let solved = self.group.dynamics.clone().lu().solve(&forcing);
        match solved.filter(|v| v.iter().all(|s| s.is_finite())) {
            Some(v) => {
                x[self.first..self.first + m].copy_from_slice(v.as_slice());
                true
            }
            None => {
                x[self.first..self.first + m].fill(0.0);
                false
            }
        }
    }
}
