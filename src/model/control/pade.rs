//! State-space realisations of the Padé delay approximants (RESPONSE.md section 7(a)).
//!
//! For a delay τ [s], `ẽ = C s + D e`, `ṡ = A s + B e`, with the states in the error's own
//! unit (at rest every state equals the input: s = e, so ẽ = e):
//! - (1,1): `(1 − sτ/2)/(1 + sτ/2)`: A = −2/τ, B = 2/τ, C = 2, D = −1;
//! - (2,2): `(1 − sτ/2 + s²τ²/12)/(1 + sτ/2 + s²τ²/12)`:
//!   `A = [[0, 2/τ], [−6/τ, −6/τ]]`, `B = [0, 6/τ]`, `C = [0, −2]`, D = 1
//!   (from `H = 1 − 2as/(1 + as + bs²)`, a = τ/2, b = τ²/12, in controllable form scaled so
//!   that s₁ = e at rest and s₂ = a ẋ₁/b).

use nalgebra::{Complex, DMatrix, DVector};

type Complex64 = Complex<f64>;

/// One channel's delay realisation.
#[derive(Debug, Clone, PartialEq)]
pub struct Pade {
    /// 1 or 2.
    pub order: usize,
    /// τ [s].
    pub delay: f64,
    pub a: DMatrix<f64>,
    pub b: DVector<f64>,
    pub c: DVector<f64>,
    pub d: f64,
}

impl Pade {
    /// The (order, order) approximant of the delay `delay` > 0 [s]; None for another order
    /// or a delay that is not positive and finite.
    pub fn new(order: usize, delay: f64) -> Option<Self> {
        if !(delay.is_finite() && delay > 0.0) {
            return None;
        }
        let t = delay;
        let (a, b, c, d) = match order {
            1 => (
                DMatrix::from_element(1, 1, -2.0 / t),
                DVector::from_element(1, 2.0 / t),
                DVector::from_element(1, 2.0),
                -1.0,
            ),
            2 => (
                DMatrix::from_row_slice(2, 2, &[0.0, 2.0 / t, -6.0 / t, -6.0 / t]),
                DVector::from_row_slice(&[0.0, 6.0 / t]),
                DVector::from_row_slice(&[0.0, -2.0]),
                1.0,
            ),
            _ => return None,
        };
        Some(Self {
            order,
            delay,
            a,
            b,
            c,
            d,
        })
    }

    /// `H(s)` of the approximant's formula at the complex frequency `s` [1/s].
    pub fn formula(&self, s: Complex64) -> Complex64 {
        let x = s * self.delay;
        match self.order {
            1 => (1.0 - x / 2.0) / (1.0 + x / 2.0),
            _ => (1.0 - x / 2.0 + x * x / 12.0) / (1.0 + x / 2.0 + x * x / 12.0),
        }
    }

    /// `C (sI − A)⁻¹ B + D` of the realisation at `s` [1/s] (None at a pole).
    pub fn transfer(&self, s: Complex64) -> Option<Complex64> {
        let n = self.order;
        let m = DMatrix::from_fn(n, n, |i, j| {
            let diagonal = if i == j { s } else { 0.0.into() };
            diagonal - self.a[(i, j)]
        });
        let b = DVector::from_fn(n, |i, _| Complex64::from(self.b[i]));
        let x = m.lu().solve(&b)?;
        Some((0..n).map(|i| x[i] * self.c[i]).sum::<Complex64>() + self.d)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The realisation's transfer is the approximant's formula (RESPONSE.md section 7(a)).
    #[test]
    fn realisations_match_the_formulas() {
        for order in [1, 2] {
            for tau in [0.05, 0.15, 0.4] {
                let p = Pade::new(order, tau).expect("realisation");
                for s in [
                    Complex64::new(0.0, 0.3),
                    Complex64::new(0.0, 7.0),
                    Complex64::new(-1.0, 2.0),
                    Complex64::new(2.5, -0.5),
                    Complex64::new(0.0, 0.0),
                ] {
                    let (h, f) = (p.transfer(s).expect("not a pole"), p.formula(s));
                    assert!((h - f).norm() <= 1e-12, "order {order}, τ {tau}, s {s}: {h} vs {f}");
                }
                // All-pass on the imaginary axis.
                assert!((p.transfer(Complex64::new(0.0, 3.0)).unwrap().norm() - 1.0).abs() < 1e-12);
            }
        }
        assert!(Pade::new(3, 0.1).is_none() && Pade::new(2, 0.0).is_none());
    }
}
