//! Convex static stage of a tension-only elastic network (MODEL.md section 7; issue 12:
//! one cone program over all elements of all lines).
//!
//! For fixed external point loads `f_j` (weight, drag; a body's point also carries the
//! body's own pull), the equilibrium of elements that resist stretch only minimises
//!
//! ```text
//! Σ_e ½ k_e s_e² − Σ_j f_j · r_j   subject to   |r_top(e) − r_bottom(e)| ≤ ℓ₀,e + s_e,  s_e ≥ 0
//! ```
//!
//! where an element's ends are free points `r_j` or fixed points (anchors). It is a
//! quadratic program with second-order cones, convex, solved globally; its optimality
//! conditions are force balance at every free point with tension `k_e s_e` in every taut
//! element and none in a slack one. The points live in `dimensions` = 2 (the x–z plane of
//! a mirror-symmetric system: coordinates (x, z)) or 3 (x, y, z).
//!
//! Variables: `[r_1 (dimensions values), …, r_m, s_1, …, s_E]`. For the single tether (one
//! chain from the anchor, points = nodes 1 … n with n the attachment point) this is the
//! chain QP of the thesis' trim, entry for entry.

use super::conic::{Cone, ConicBackend, ConicProblem, ConicSolution, ConicStatus};

/// One end of an element.
#[derive(Debug, Clone, PartialEq)]
pub enum NetworkEnd {
    /// A fixed point, `dimensions` coordinates [m].
    Fixed(Vec<f64>),
    /// Free point `j`.
    Point(usize),
}

/// One tension-only elastic element.
#[derive(Debug, Clone, PartialEq)]
pub struct NetworkElement {
    pub bottom: NetworkEnd,
    pub top: NetworkEnd,
    /// k = EA/ℓ₀ [N/m].
    pub stiffness: f64,
    /// ℓ₀ [m].
    pub length: f64,
}

/// The network's shape found by the program.
#[derive(Debug, Clone)]
pub struct NetworkSolution {
    pub status: ConicStatus,
    pub iterations: u32,
    /// Free points, `dimensions` coordinates each [m].
    pub points: Vec<Vec<f64>>,
    /// Stretch s_e of each element [m].
    pub stretch: Vec<f64>,
}

/// Solve for the free points loaded by `loads[j]` (`dimensions` components each [N]).
pub fn solve_network(
    backend: &dyn ConicBackend,
    dimensions: usize,
    loads: &[Vec<f64>],
    elements: &[NetworkElement],
) -> Result<NetworkSolution, String> {
    let points = loads.len();
    let first_stretch = dimensions * points;
    let s_index = |e: usize| first_stretch + e;
    let variables = first_stretch + elements.len();
    let mut problem = ConicProblem {
        variables,
        q: vec![0.0; variables],
        ..Default::default()
    };
    for (j, f) in loads.iter().enumerate() {
        for (c, component) in f.iter().take(dimensions).enumerate() {
            problem.q[dimensions * j + c] = -component;
        }
    }
    for (e, element) in elements.iter().enumerate() {
        problem.p.push((s_index(e), s_index(e), element.stiffness));
    }
    // Second-order cone per element: s = (ℓ₀ + s_e, r_top − r_bottom) = b − A v.
    let mut row = 0;
    for (e, element) in elements.iter().enumerate() {
        problem.a.push((row, s_index(e), -1.0));
        problem.b.push(element.length);
        for c in 0..dimensions {
            let mut b = 0.0;
            match &element.top {
                NetworkEnd::Point(j) => problem.a.push((row + 1 + c, dimensions * j + c, -1.0)),
                NetworkEnd::Fixed(r) => b += r[c],
            }
            match &element.bottom {
                NetworkEnd::Point(j) => problem.a.push((row + 1 + c, dimensions * j + c, 1.0)),
                NetworkEnd::Fixed(r) => b -= r[c],
            }
            problem.b.push(b);
        }
        problem.cones.push(Cone::SecondOrder(1 + dimensions));
        row += 1 + dimensions;
    }
    // s_e ≥ 0.
    for e in 0..elements.len() {
        problem.a.push((row, s_index(e), -1.0));
        problem.b.push(0.0);
        row += 1;
    }
    problem.cones.push(Cone::Nonnegative(elements.len()));
    let ConicSolution { status, x, iterations } = backend.solve(&problem)?;
    Ok(NetworkSolution {
        status,
        iterations,
        points: (0..points)
            .map(|j| x[dimensions * j..dimensions * (j + 1)].to_vec())
            .collect(),
        stretch: (0..elements.len()).map(|e| x[s_index(e)]).collect(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::trim::conic::ClarabelBackend;

    /// A chain of `n` elements from a fixed point at the origin to free points 0 … n−1.
    fn chain(n: usize, k: f64, l0: f64) -> Vec<NetworkElement> {
        (0..n)
            .map(|e| NetworkElement {
                bottom: if e == 0 {
                    NetworkEnd::Fixed(vec![0.0, 0.0])
                } else {
                    NetworkEnd::Point(e - 1)
                },
                top: NetworkEnd::Point(e),
                stiffness: k,
                length: l0,
            })
            .collect()
    }

    /// A weightless chain pulled straight up by P: every element stretches by P/k.
    #[test]
    fn weightless_chain_stretches_uniformly() {
        let (k, l0, pull) = (1000.0, 2.0, 50.0);
        let mut loads = vec![vec![0.0, 0.0]; 4];
        loads[3] = vec![0.0, pull];
        let s = solve_network(&ClarabelBackend, 2, &loads, &chain(4, k, l0)).unwrap();
        for (e, stretch) in s.stretch.iter().enumerate() {
            assert!((stretch - pull / k).abs() < 1e-6, "element {e}: {stretch}");
        }
        assert!((s.points[3][1] - 4.0 * (l0 + pull / k)).abs() < 1e-5);
        assert!(s.points[3][0].abs() < 1e-6);
    }

    /// Weight w on points 0 … n−2 and a pull P on the last: element e (1-based) carries the
    /// pull less the weight of the points above its bottom end, T_e = P − (n − e) w.
    #[test]
    fn hanging_weights_reduce_the_tension_downwards() {
        let (k, l0, w, pull) = (1.0e4, 1.0, 2.0, 40.0);
        let n = 5;
        let mut loads = vec![vec![0.0, -w]; n];
        loads[n - 1] = vec![0.0, pull];
        let s = solve_network(&ClarabelBackend, 2, &loads, &chain(n, k, l0)).unwrap();
        for e in 1..=n {
            let expected = pull - (n - e) as f64 * w;
            assert!((k * s.stretch[e - 1] - expected).abs() < 1e-3, "element {e}");
        }
    }

    /// Three elements from anchors at 120° on a circle to one point lifted by P, in 3-D:
    /// by symmetry the point is above the centre and each tension T satisfies
    /// 3 T h / l = P with l = |point − anchor| (the tri-tether's ground lines, NETWORK.md).
    #[test]
    fn three_anchors_share_a_vertical_pull() {
        let (k, l0, pull, radius) = (5.0e4, 50.0, 3000.0, 30.0);
        let anchors: Vec<Vec<f64>> = (0..3)
            .map(|i| {
                let a = 2.0 * std::f64::consts::PI * i as f64 / 3.0;
                vec![radius * a.cos(), radius * a.sin(), 0.0]
            })
            .collect();
        let elements: Vec<NetworkElement> = anchors
            .iter()
            .map(|a| NetworkElement {
                bottom: NetworkEnd::Fixed(a.clone()),
                top: NetworkEnd::Point(0),
                stiffness: k,
                length: l0,
            })
            .collect();
        let s = solve_network(&ClarabelBackend, 3, &[vec![0.0, 0.0, pull]], &elements).unwrap();
        let p = &s.points[0];
        assert!(p[0].abs() < 1e-5 && p[1].abs() < 1e-5, "{p:?}");
        let h = p[2];
        let l = radius.hypot(h);
        for stretch in &s.stretch {
            let tension = k * stretch;
            assert!((3.0 * tension * h / l - pull).abs() < 1e-3 * pull, "T = {tension}");
            assert!(
                (l - (l0 + stretch)).abs() < 1e-5,
                "taut: l = {l}, ℓ₀ + s = {}",
                l0 + stretch
            );
        }
    }
}
