//! A line's mode shape along its length (MODEL.md section 11).
//!
//! For one displacement component u(s) along a chain of n elements (s_i = iℓ₀, node 0
//! the bottom end, node n the top end; an anchored end is at rest): remove the straight
//! line through the two ends, `r_i = u_i − u_0 − (u_n − u_0) s_i/L`, then project the
//! remainder on the discrete sine modes, `c_k = (2/n) Σ_{i=1}^{n−1} r_i sin(kπ i/n)`
//! (exactly orthogonal on the nodes, k = 1 … n−1). The mass-weighted energy of the line
//! (the nodes' straight-line part plus the carried body's share in that direction)
//! against the remainder tells a pendulum-like mode (the line) from a harmonic; the
//! largest |c_k| gives the harmonic number.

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

/// The discrete sine modes of an n-element chain, `sin(kπi/n)` for k, i = 1 … n−1, computed
/// once per block and shared by every mode's shape analysis.
pub struct SineBasis {
    n: usize,
    /// Row k − 1 holds `sin(kπi/n)`, i = 1 … n−1.
    rows: Vec<f64>,
}

impl SineBasis {
    pub fn new(n: usize) -> Self {
        let m = n.saturating_sub(1);
        let rows = (1..=m)
            .flat_map(|k| (1..=m).map(move |i| (std::f64::consts::PI * ((k * i) % (2 * n)) as f64 / n as f64).sin()))
            .collect();
        Self { n, rows }
    }
}

/// Shape of component values `u` at nodes 0 … n (`u[0]` at the bottom end, `u[n]` at the
/// top end), node mass `node_mass`, and `body_energy` (the carried body's energy in this
/// direction, 0 without one); `basis` is [`SineBasis::new`]`(n)`.
pub fn analyze_shape(u: &[C], node_mass: f64, body_energy: f64, basis: &SineBasis) -> ShapeAnalysis {
    let n = u.len() - 1;
    assert_eq!(basis.n, n, "sine basis for {} elements, shape of {n}", basis.n);
    let (bottom, top) = (u[0], u[n]);
    let mut line_energy = body_energy.max(0.0);
    let mut remainder_energy = 0.0;
    let remainder: Vec<C> = (1..n)
        .map(|i| {
            let line = bottom + (top - bottom) * (i as f64 / n as f64);
            line_energy += node_mass * line.norm_sqr();
            let r = u[i] - line;
            remainder_energy += node_mass * r.norm_sqr();
            r
        })
        .collect();
    let (re, im): (Vec<f64>, Vec<f64>) = remainder.iter().map(|r| (r.re, r.im)).unzip();
    let sine_powers = basis
        .rows
        .chunks_exact(n.saturating_sub(1).max(1))
        .take(n.saturating_sub(1))
        .map(|row| {
            let dot = |x: &[f64]| row.iter().zip(x).map(|(s, v)| s * v).sum::<f64>();
            C::new(dot(&re), dot(&im)).norm_sqr() * (2.0 / n as f64).powi(2)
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
        let u = real((0..=n).map(|i| i as f64 / n as f64).collect());
        let s = analyze_shape(&u, 1.0, 0.0, &SineBasis::new(n));
        assert!(s.remainder_energy < 1e-24);
        assert!(s.line_fraction() > 0.999_999);
    }

    /// A line with both ends moving (a tether between two bodies): the chord between the
    /// ends is the line part, whatever the ends do.
    #[test]
    fn chord_between_moving_ends_is_the_line() {
        let n = 8;
        let u = real((0..=n).map(|i| 0.3 + 0.5 * i as f64 / n as f64).collect());
        let s = analyze_shape(&u, 1.0, 0.0, &SineBasis::new(n));
        assert!(s.remainder_energy < 1e-24, "{}", s.remainder_energy);
        let mut v: Vec<f64> = (0..=n)
            .map(|i| (2.0 * std::f64::consts::PI * i as f64 / n as f64).sin())
            .collect();
        v.iter_mut()
            .enumerate()
            .for_each(|(i, x)| *x += 0.7 - 0.2 * i as f64 / n as f64);
        let s = analyze_shape(&real(v), 1.0, 0.0, &SineBasis::new(n));
        assert_eq!(s.dominant_harmonic().map(|h| h.0), Some(2));
        assert!(s.dominant_harmonic().unwrap().1 > 0.999_999);
    }

    #[test]
    fn sine_shapes_give_their_harmonic_number() {
        let n = 10;
        for k in 1..n {
            let mut u: Vec<f64> = (0..=n)
                .map(|i| (k as f64 * std::f64::consts::PI * i as f64 / n as f64).sin())
                .collect();
            u[n] = 0.0;
            let s = analyze_shape(&real(u), 1.0, 0.0, &SineBasis::new(n));
            let (found, share) = s.dominant_harmonic().unwrap();
            assert_eq!(found, k);
            assert!(share > 0.999_999);
        }
    }
}
