//! Convex static-tether stage (MODEL.md section 7), in the symmetric x-z plane.
//!
//! For fixed external nodal loads `f_j` (weight, drag; the top node also carries the
//! aerostat's pull), the tension-only elastic chain's equilibrium minimises
//!
//! ```text
//! Σ_e ½ k s_e² − Σ_j f_j · r_j   subject to   |r_e − r_(e−1)| ≤ ℓ₀ + s_e,  s_e ≥ 0
//! ```
//!
//! (r₀ = 0, the anchor): a QP with second-order cones, globally solvable. Its optimality
//! conditions are the chain's equilibrium with tension `k s_e` in every taut element.
//! Variables: `[x₁, z₁, …, x_n, z_n, s₁, …, s_n]`; node n is the attachment point.

use nalgebra::Vector2;

use super::conic::{Cone, ConicBackend, ConicProblem, ConicSolution, ConicStatus};

/// The chain's shape found by the QP.
#[derive(Debug, Clone)]
pub struct ChainSolution {
    pub status: ConicStatus,
    pub iterations: u32,
    /// Nodes 1 … n, (x, z) [m].
    pub nodes: Vec<Vector2<f64>>,
    /// Stretch s_e of each element [m].
    pub stretch: Vec<f64>,
}

/// Solve the chain for loads `loads[j−1]` on node j (j = 1 … n), element stiffness
/// `k` [N/m] and unstretched element length `l0` [m].
pub fn solve_chain(
    backend: &dyn ConicBackend,
    loads: &[Vector2<f64>],
    k: f64,
    l0: f64,
) -> Result<ChainSolution, String> {
    let n = loads.len();
    let s_index = |e: usize| 2 * n + (e - 1);
    let mut problem = ConicProblem {
        variables: 3 * n,
        q: vec![0.0; 3 * n],
        ..Default::default()
    };
    for (j, f) in loads.iter().enumerate() {
        problem.q[2 * j] = -f.x;
        problem.q[2 * j + 1] = -f.y;
    }
    for e in 1..=n {
        problem.p.push((s_index(e), s_index(e), k));
    }
    // Second-order cone per element: s = (ℓ₀ + s_e, r_e − r_(e−1)) = b − A v.
    let mut row = 0;
    for e in 1..=n {
        problem.a.push((row, s_index(e), -1.0));
        problem.b.push(l0);
        for c in 0..2 {
            problem.a.push((row + 1 + c, 2 * (e - 1) + c, -1.0));
            if e >= 2 {
                problem.a.push((row + 1 + c, 2 * (e - 2) + c, 1.0));
            }
            problem.b.push(0.0);
        }
        problem.cones.push(Cone::SecondOrder(3));
        row += 3;
    }
    // s_e ≥ 0.
    for e in 1..=n {
        problem.a.push((row, s_index(e), -1.0));
        problem.b.push(0.0);
        row += 1;
    }
    problem.cones.push(Cone::Nonnegative(n));
    let ConicSolution { status, x, iterations } = backend.solve(&problem)?;
    Ok(ChainSolution {
        status,
        iterations,
        nodes: (0..n).map(|j| Vector2::new(x[2 * j], x[2 * j + 1])).collect(),
        stretch: (1..=n).map(|e| x[s_index(e)]).collect(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::trim::conic::ClarabelBackend;

    /// A weightless chain pulled straight up by P: every element stretches by P/k.
    #[test]
    fn weightless_chain_stretches_uniformly() {
        let (k, l0, pull) = (1000.0, 2.0, 50.0);
        let mut loads = vec![Vector2::zeros(); 4];
        loads[3] = Vector2::new(0.0, pull);
        let s = solve_chain(&ClarabelBackend, &loads, k, l0).unwrap();
        for (e, stretch) in s.stretch.iter().enumerate() {
            assert!((stretch - pull / k).abs() < 1e-6, "element {e}: {stretch}");
        }
        assert!((s.nodes[3].y - 4.0 * (l0 + pull / k)).abs() < 1e-5);
        assert!(s.nodes[3].x.abs() < 1e-6);
    }

    /// Weight w on nodes 1 … n−1 and a pull P on node n: element e carries the pull less
    /// the weight of the nodes e … n−1 above its bottom end, T_e = P − (n − e) w.
    #[test]
    fn hanging_weights_reduce_the_tension_downwards() {
        let (k, l0, w, pull) = (1.0e4, 1.0, 2.0, 40.0);
        let n = 5;
        let mut loads = vec![Vector2::new(0.0, -w); n];
        loads[n - 1] = Vector2::new(0.0, pull);
        let s = solve_chain(&ClarabelBackend, &loads, k, l0).unwrap();
        for e in 1..=n {
            let expected = pull - (n - e) as f64 * w;
            assert!((k * s.stretch[e - 1] - expected).abs() < 1e-3, "element {e}");
        }
    }
}
