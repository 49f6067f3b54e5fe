//! The conic solver behind one trait, so that the static-tether stage does not depend on
//! a particular solver. The only implementation is Clarabel (interior point, quadratic
//! objective, nonnegative and second-order cones); this is the one file that uses it.
//!
//! Problem form (Clarabel's): minimise `½ xᵀP x + qᵀx` subject to `A x + s = b`,
//! `s ∈ K`, with K a product of cones in row order. P holds its upper triangle only.

use clarabel::algebra::CscMatrix;
use clarabel::solver::{DefaultSettingsBuilder, DefaultSolver, IPSolver, SolverStatus, SupportedConeT};

/// A cone of the product K, with its number of rows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Cone {
    Nonnegative(usize),
    /// Rows `(t, u)` with `‖u‖ ≤ t`.
    SecondOrder(usize),
}

/// Sparse triplet (row, column, value).
pub type Triplet = (usize, usize, f64);

#[derive(Debug, Clone, Default)]
pub struct ConicProblem {
    pub variables: usize,
    /// Upper triangle of P.
    pub p: Vec<Triplet>,
    pub q: Vec<f64>,
    pub a: Vec<Triplet>,
    pub b: Vec<f64>,
    pub cones: Vec<Cone>,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum ConicStatus {
    Solved,
    AlmostSolved,
    Infeasible,
    Unbounded,
    Failed,
}

#[derive(Debug, Clone)]
pub struct ConicSolution {
    pub status: ConicStatus,
    pub x: Vec<f64>,
    pub iterations: u32,
}

/// Something that solves a [`ConicProblem`]. `Err` only when the problem could not be
/// set up; an unsolved problem is a status.
pub trait ConicBackend {
    fn solve(&self, problem: &ConicProblem) -> Result<ConicSolution, String>;
}

/// Clarabel with its default tolerances, silent.
#[derive(Debug, Clone, Copy, Default)]
pub struct ClarabelBackend;

fn csc(rows: usize, cols: usize, triplets: &[Triplet]) -> CscMatrix<f64> {
    let (i, j, v) = triplets
        .iter()
        .fold((vec![], vec![], vec![]), |(mut i, mut j, mut v), &(r, c, x)| {
            i.push(r);
            j.push(c);
            v.push(x);
            (i, j, v)
        });
    CscMatrix::new_from_triplets(rows, cols, i, j, v)
}

impl ConicBackend for ClarabelBackend {
    fn solve(&self, problem: &ConicProblem) -> Result<ConicSolution, String> {
        let n = problem.variables;
        let m = problem.b.len();
        let p = csc(n, n, &problem.p);
        let a = csc(m, n, &problem.a);
        let cones: Vec<SupportedConeT<f64>> = problem
            .cones
            .iter()
            .map(|c| match *c {
                Cone::Nonnegative(k) => SupportedConeT::NonnegativeConeT(k),
                Cone::SecondOrder(k) => SupportedConeT::SecondOrderConeT(k),
            })
            .collect();
        let settings = DefaultSettingsBuilder::default()
            .verbose(false)
            .build()
            .map_err(|e| format!("clarabel settings: {e:?}"))?;
        let mut solver = DefaultSolver::new(&p, &problem.q, &a, &problem.b, &cones, settings)
            .map_err(|e| format!("clarabel setup: {e:?}"))?;
        solver.solve();
        let status = match solver.solution.status {
            SolverStatus::Solved => ConicStatus::Solved,
            SolverStatus::AlmostSolved => ConicStatus::AlmostSolved,
            SolverStatus::PrimalInfeasible | SolverStatus::AlmostPrimalInfeasible => ConicStatus::Infeasible,
            SolverStatus::DualInfeasible | SolverStatus::AlmostDualInfeasible => ConicStatus::Unbounded,
            _ => ConicStatus::Failed,
        };
        Ok(ConicSolution {
            status,
            x: solver.solution.x.clone(),
            iterations: solver.solution.iterations,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// min ½ t² − x s.t. ‖x‖ ≤ 1 + t … a 1-D chain link: the optimum is t = 1, x = 2.
    #[test]
    fn solves_a_small_socp() {
        // variables (x, t); rows: SOC (1 + t, x): s = b − A v.
        let problem = ConicProblem {
            variables: 2,
            p: vec![(1, 1, 1.0)],
            q: vec![-1.0, 0.0],
            a: vec![(0, 1, -1.0), (1, 0, -1.0)],
            b: vec![1.0, 0.0],
            cones: vec![Cone::SecondOrder(2)],
        };
        let s = ClarabelBackend.solve(&problem).unwrap();
        assert_eq!(s.status, ConicStatus::Solved);
        assert!((s.x[0] - 2.0).abs() < 1e-6 && (s.x[1] - 1.0).abs() < 1e-6, "{:?}", s.x);
    }
}
