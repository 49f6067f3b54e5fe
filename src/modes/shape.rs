//! The tether's mode shape along its length (MODEL.md section 11).
//!
//! For one displacement component u(s) along the chain (s_i = iℓ₀, node 0 the anchor at
//! rest, node n the attachment point): remove the straight line through the anchor and
//! the top, `r_i = u_i − u_n s_i/L`, then project the remainder on the discrete sine
//! modes, `c_k = (2/n) Σ_{i=1}^{n−1} r_i sin(kπ i/n)` (exactly orthogonal on the nodes,
//! k = 1 … n−1). The mass-weighted energy of the line (tether nodes plus the aerostat's
//! share in that direction) against the remainder tells a pendulum-like mode (the line)
//! from a harmonic; the largest |c_k| gives the harmonic number.

use nalgebra::Complex;
use serde::Serialize;

type C = Complex<f64>;

#[derive(Debug, Clone, Serialize)]
pub struct ShapeAnalysis {
    /// Mass-weighted energy of the straight-line part, aerostat included.
    pub line_energy: f64,
    /// Mass-weighted energy of the remainder.
    pub remainder_energy: f64,
    /// |c_k|² for k = 1 … n−1 (entry k−1).
    pub sine_powers: Vec<f64>,
}

impl ShapeAnalysis {
    /// The dominant harmonic k and its share of the sine power.
    pub fn dominant_harmonic(&self) -> Option<(usize, f64)> {
        let total: f64 = self.sine_powers.iter().sum();
        if total <= 0.0 {
            return None;
        }
        self.sine_powers
            .iter()
            .enumerate()
            .max_by(|a, b| a.1.total_cmp(b.1))
            .map(|(k, p)| (k + 1, p / total))
    }

    /// Line share of the (line + remainder) energy.
    pub fn line_fraction(&self) -> f64 {
        let total = self.line_energy + self.remainder_energy;
        if total > 0.0 {
            self.line_energy / total
        } else {
            0.0
        }
    }
}

/// Shape of component values `u` at nodes 1 … n (`u[n−1]` at the attachment point), node
/// mass `node_mass`, and `aerostat_energy` (the aerostat's energy in this direction).
pub fn analyze_shape(u: &[C], node_mass: f64, aerostat_energy: f64) -> ShapeAnalysis {
    let n = u.len();
    let top = u[n - 1];
    let mut line_energy = aerostat_energy.max(0.0);
    let mut remainder_energy = 0.0;
    let remainder: Vec<C> = (1..n)
        .map(|i| {
            let line = top * (i as f64 / n as f64);
            line_energy += node_mass * line.norm_sqr();
            let r = u[i - 1] - line;
            remainder_energy += node_mass * r.norm_sqr();
            r
        })
        .collect();
    let sine_powers = (1..n)
        .map(|k| {
            let c: C = remainder
                .iter()
                .enumerate()
                .map(|(j, r)| r * (k as f64 * std::f64::consts::PI * (j + 1) as f64 / n as f64).sin())
                .sum::<C>()
                * (2.0 / n as f64);
            c.norm_sqr()
        })
        .collect();
    ShapeAnalysis {
        line_energy,
        remainder_energy,
        sine_powers,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn real(v: Vec<f64>) -> Vec<C> {
        v.into_iter().map(|x| C::new(x, 0.0)).collect()
    }

    #[test]
    fn straight_line_is_a_pendulum() {
        let n = 10;
        let u = real((1..=n).map(|i| i as f64 / n as f64).collect());
        let s = analyze_shape(&u, 1.0, 0.0);
        assert!(s.remainder_energy < 1e-24);
        assert!(s.line_fraction() > 0.999_999);
    }

    #[test]
    fn sine_shapes_give_their_harmonic_number() {
        let n = 10;
        for k in 1..n {
            let mut u: Vec<f64> = (1..=n)
                .map(|i| (k as f64 * std::f64::consts::PI * i as f64 / n as f64).sin())
                .collect();
            u[n - 1] = 0.0;
            let s = analyze_shape(&real(u), 1.0, 0.0);
            let (found, share) = s.dominant_harmonic().unwrap();
            assert_eq!(found, k);
            assert!(share > 0.999_999);
        }
    }
}
