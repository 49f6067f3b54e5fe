//! The sampled-data closed loop `s_{k+1} = Φ_cl s_k` (RESPONSE.md section 7(b)) on the
//! entries of [`DiscreteLayout`], per winch j, at t_k:
//! - measured error `e_k = C_e δx_k` [m] (P's true position, sampled);
//! - delayed error `ẽ_k = e_{k−d}` (the register's last entry; d = 0: e_k);
//! - command `ΔL^cmd_k = k_p ẽ_k + k_i z_k + k_d (ẽ_k − ẽ_{k−1})/T_s` [m];
//! - speed held over the period `u_k = (ΔL^cmd_k − ΔL^cmd_{k−1})/T_s`, with
//!   `ΔL^cmd_{k−1} = ΔL_k` (see [`super::layout`]), so `ΔL_{k+1} = ΔL^cmd_k`;
//! - `[δx; ΔL]_{k+1} = Φ [δx; ΔL]_k + Γ u_k` ([`super::zoh`]);
//! - `z_{k+1} = z_k + T_s ẽ_k`; register `e_{k+1−1} = e_k`, shifted; `ẽ_{k} → previous`.
//!
//! Every row is linear in s_k: ẽ_k and ΔL^cmd_k are rows (w × N) built once.

use nalgebra::DMatrix;

use super::layout::DiscreteLayout;
use super::zoh::Hold;
use crate::model::control_case::Gains;

/// Φ_cl (N × N, N = the layout's length).
pub fn transition(layout: &DiscreteLayout, hold: &Hold, c_e: &DMatrix<f64>, gains: Gains, period: f64) -> DMatrix<f64> {
    let (n, w, size) = (layout.plant, layout.winches(), layout.len());
    // e_k = C_e δx_k.
    let mut measured = DMatrix::zeros(w, size);
    measured.view_mut((0, 0), (w, n)).copy_from(c_e);
    // ẽ_k.
    let delayed = match layout.register.last() {
        None => measured.clone(),
        Some(last) => selector(last, size),
    };
    // ΔL^cmd_k.
    let mut command = &delayed * gains.kp;
    if let Some(z) = &layout.integrator {
        command += selector(z, size) * gains.ki;
    }
    if let Some(p) = &layout.previous {
        command += (&delayed - selector(p, size)) * (gains.kd / period);
    }
    // u_k = (ΔL^cmd_k − ΔL_k)/T_s.
    let speed = (&command - selector(&layout.payout, size)) / period;
    let mut phi = DMatrix::zeros(size, size);
    let m = n + w;
    debug_assert!(layout.payout.iter().enumerate().all(|(j, &o)| o == n + j));
    phi.view_mut((0, 0), (m, m)).copy_from(&hold.phi);
    let driven = &hold.gamma * &speed;
    for i in 0..m {
        for k in 0..size {
            phi[(i, k)] += driven[(i, k)];
        }
    }
    let mut write = |row: usize, from: DMatrix<f64>, r: usize| {
        for k in 0..size {
            phi[(row, k)] = from[(r, k)];
        }
    };
    for j in 0..w {
        if let Some(z) = &layout.integrator {
            let mut next = selector(&z[j..=j], size);
            next += delayed.rows(j, 1) * period;
            write(z[j], next, 0);
        }
        for (i, entries) in layout.register.iter().enumerate() {
            let source = if i == 0 {
                measured.rows(j, 1).into_owned()
            } else {
                selector(&layout.register[i - 1][j..=j], size)
            };
            write(entries[j], source, 0);
        }
        if let Some(p) = &layout.previous {
            write(p[j], delayed.rows(j, 1).into_owned(), 0);
        }
    }
    phi
}

/// The rows that pick the entries `at` (one row per entry).
fn selector(at: &[usize], size: usize) -> DMatrix<f64> {
    let mut s = DMatrix::zeros(at.len(), size);
    for (r, &k) in at.iter().enumerate() {
        s[(r, k)] = 1.0;
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A scalar plant ẋ = 0 read directly (C_e = 1, B_u = 0): the controller's own
    /// recursion, d = 1, every gain on: the rows against the law written out.
    #[test]
    fn rows_follow_the_law() {
        let layout = DiscreteLayout::new(vec!["x".into()], &[1], 1, true, true);
        let hold = super::super::zoh::hold(&DMatrix::zeros(1, 1), &DMatrix::zeros(1, 1), 0.5).expect("hold");
        let g = Gains {
            kp: 2.0,
            ki: 3.0,
            kd: 4.0,
        };
        let phi = transition(&layout, &hold, &DMatrix::from_element(1, 1, 1.0), g, 0.5);
        // s = [x, ΔL, z, e1, prev].
        let s = nalgebra::DVector::from_row_slice(&[0.7, 0.1, 0.2, 0.3, 0.4]);
        let next = &phi * &s;
        let command = 2.0 * 0.3 + 3.0 * 0.2 + 4.0 * (0.3 - 0.4) / 0.5;
        let expected = [0.7, command, 0.2 + 0.5 * 0.3, 0.7, 0.3];
        for (k, e) in expected.iter().enumerate() {
            assert!((next[k] - e).abs() < 1e-14, "entry {k}: {} vs {e}", next[k]);
        }
    }
}
