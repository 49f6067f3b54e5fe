//! Zero-order-hold discretisation of the plant augmented with the winches' pay-outs
//! (RESPONSE.md section 7(b)): over one period [t_k, t_k + T_s) the winch speed u_k = ΔL̇ is
//! held, so with `ẋ = A_p x + B_u ΔL`, `ΔL̇ = u`:
//!
//! ```text
//! [x; ΔL]_{k+1} = Φ [x; ΔL]_k + Γ u_k,   exp(T_s [[A_p, B_u, 0], [0, 0, I], [0, 0, 0]])
//!                                         = [[Φ, Γ], [0, I]]
//! ```
//!
//! one matrix exponential of size n + 2w ([`crate::response::monte_carlo::expm`]), exact
//! for the linear plant (no quadrature). Units: x the plant's, ΔL [m], u [m/s], T_s [s].

use nalgebra::DMatrix;

use super::SampledError;

/// Φ ((n + w)²) and Γ ((n + w) × w) of the held-speed plant.
#[derive(Debug, Clone)]
pub struct Hold {
    pub phi: DMatrix<f64>,
    pub gamma: DMatrix<f64>,
}

/// The ZOH of `a` (n × n) and `b_u` (n × w) at the period `period` [s].
pub fn hold(a: &DMatrix<f64>, b_u: &DMatrix<f64>, period: f64) -> Result<Hold, SampledError> {
    let (n, w) = (a.nrows(), b_u.ncols());
    let size = n + 2 * w;
    let mut m = DMatrix::zeros(size, size);
    m.view_mut((0, 0), (n, n)).copy_from(&(a * period));
    m.view_mut((0, n), (n, w)).copy_from(&(b_u * period));
    for j in 0..w {
        m[(n + j, n + w + j)] = period;
    }
    let e = crate::response::monte_carlo::expm(&m).map_err(|e| SampledError::Exponential(e.to_string()))?;
    Ok(Hold {
        phi: e.view((0, 0), (n + w, n + w)).into_owned(),
        gamma: e.view((0, n + w), (n + w, w)).into_owned(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A mass on a spring driven through its spring's rest length: Φ and Γ against the
    /// closed forms of ẍ = −ω²(x − ΔL), ΔL̇ = u.
    #[test]
    fn spring_against_closed_form() {
        let (w2, t) = (4.0_f64, 0.3_f64);
        let a = DMatrix::from_row_slice(2, 2, &[0.0, 1.0, -w2, 0.0]);
        let b = DMatrix::from_row_slice(2, 1, &[0.0, w2]);
        let h = hold(&a, &b, t).expect("hold");
        let w = w2.sqrt();
        let (c, s) = ((w * t).cos(), (w * t).sin());
        // x(T) from x0 = 0, v0 = 0, ΔL0 = 0, u = 1: ΔL = t, x = t − sin(ωt)/ω.
        assert!((h.gamma[(0, 0)] - (t - s / w)).abs() < 1e-14);
        assert!((h.gamma[(1, 0)] - (1.0 - c)).abs() < 1e-14);
        assert!((h.gamma[(2, 0)] - t).abs() < 1e-14);
        // x from x0 = 1: cos(ωt); from ΔL0 = 1: 1 − cos(ωt).
        assert!((h.phi[(0, 0)] - c).abs() < 1e-14 && (h.phi[(0, 2)] - (1.0 - c)).abs() < 1e-14);
        assert!((h.phi[(2, 2)] - 1.0).abs() < 1e-15 && h.phi[(2, 0)] == 0.0);
    }
}
