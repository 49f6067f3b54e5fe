//! Transfer functions of the augmented system (RESPONSE.md sections 4, 5.3), evaluated
//! through the modal decomposition `A = V Λ V⁻¹` of the mechanics and the filters' own small
//! blocks (never diagonalized):
//!
//! ```text
//! (jωI − A_a)⁻¹ = [[R_A, R_A M R_F], [0, R_F]],   R_A = V (jωI − Λ)⁻¹ V⁻¹,   R_F = (jωI − F)⁻¹
//! ```
//!
//! - from the noise: `H_n(jω) = C_x R_A (B_x + M R_F B_ξ) + C_ξ R_F B_ξ`, so the one-sided
//!   output PSD per rad/s is `Φ_y = H_n H_nᴴ / π` (unit-intensity noise);
//! - from the gust velocities at the stations (section 4's `H_yg`):
//!   `H_g(jω) = C_x R_A (B_g + jω B_ġ) + C_g` — B_g = ∂f/∂g, B_ġ the gust inertia's input
//!   (zero without it; [`super::augmented`]), C_g the outputs' direct reading of a gust,
//!   e.g. the airspeed. As ω → ∞, `H_g → C_x B_ġ + C_g`;
//! - from a force (the vortex input B_F, mechanical rows only): `C_x R_A B_F`.
//!
//! Per frequency this costs O(n k) after an O(n³) set-up (V⁻¹ and the products with it),
//! so a spectrum of hundreds of frequencies costs less than one dense solve.

use nalgebra::{Complex, DMatrix};

use super::augmented::Augmented;

type C64 = Complex<f64>;

fn complex(m: &DMatrix<f64>) -> DMatrix<C64> {
    m.map(|v| C64::new(v, 0.0))
}

/// The precomputed pieces of the modal resolvent.
#[derive(Debug, Clone)]
pub struct ModalTransfer {
    eigenvalues: Vec<C64>,
    /// C_x V, outputs × n.
    cv: DMatrix<C64>,
    /// V⁻¹ M, n × m.
    vm: DMatrix<C64>,
    /// V⁻¹ B_x, n × k.
    vb: DMatrix<C64>,
    /// C_ξ, outputs × m.
    c_filter: DMatrix<f64>,
    /// B_ξ, m × k.
    b_filter: DMatrix<f64>,
    /// F, m × m (block diagonal).
    f: DMatrix<f64>,
    /// (block start, length) of F's blocks, relative to the filter states.
    blocks: Vec<(usize, usize)>,
    /// V⁻¹ B_g and C_g (the gust columns).
    gust: (DMatrix<C64>, DMatrix<f64>),
    /// V⁻¹ B_ġ (the gust inertia's columns; zero without it).
    gust_rate: DMatrix<C64>,
}

/// Why a transfer function cannot be set up.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("the eigenvector matrix V is singular: no modal transfer function")]
pub struct SingularBasis;

impl ModalTransfer {
    /// Set up for the outputs `c` ((n + m) wide) of `aug`, with A's eigenvalues and unit
    /// eigenvectors V (n × n).
    pub fn new(
        aug: &Augmented,
        c: &DMatrix<f64>,
        eigenvalues: &[C64],
        eigenvectors: &DMatrix<C64>,
    ) -> Result<Self, SingularBasis> {
        let n = aug.mechanical;
        let total = aug.a.nrows();
        let m = total - n;
        let v_inv = eigenvectors.clone().lu().try_inverse().ok_or(SingularBasis)?;
        let c_x = c.columns(0, n).clone_owned();
        let gust_columns: Vec<usize> = aug.gust_states.iter().flat_map(|(_, s)| s.iter().copied()).collect();
        let c_g = DMatrix::from_fn(c.nrows(), gust_columns.len(), |i, j| c[(i, gust_columns[j])]);
        Ok(Self {
            eigenvalues: eigenvalues.to_vec(),
            cv: complex(&c_x) * eigenvectors,
            vm: &v_inv * complex(&aug.a.view((0, n), (n, m)).clone_owned()),
            vb: &v_inv * complex(&aug.noise.rows(0, n).clone_owned()),
            c_filter: c.columns(n, m).clone_owned(),
            b_filter: aug.noise.rows(n, m).clone_owned(),
            f: aug.a.view((n, n), (m, m)).clone_owned(),
            blocks: aug.filter_blocks.iter().map(|r| (r.start - n, r.len())).collect(),
            gust: (&v_inv * complex(&aug.gust_input), c_g),
            gust_rate: &v_inv * complex(&aug.gust_acceleration_input),
        })
    }

    /// `(jωI − F)⁻¹ B_ξ`, block by block.
    fn filter_resolvent(&self, omega: f64) -> DMatrix<C64> {
        let k = self.b_filter.ncols();
        let mut out = DMatrix::zeros(self.f.nrows(), k);
        for &(start, len) in &self.blocks {
            let block = DMatrix::from_fn(len, len, |i, j| {
                let d = if i == j {
                    C64::new(0.0, omega)
                } else {
                    C64::new(0.0, 0.0)
                };
                d - C64::new(self.f[(start + i, start + j)], 0.0)
            });
            let rhs = complex(&self.b_filter.rows(start, len).clone_owned());
            if let Some(x) = block.lu().solve(&rhs) {
                out.rows_mut(start, len).copy_from(&x);
            }
        }
        out
    }

    /// Scale row i of `g` by 1/(jω − λ_i), then apply C_x V.
    fn through_modes(&self, omega: f64, mut g: DMatrix<C64>) -> DMatrix<C64> {
        let jw = C64::new(0.0, omega);
        for (i, l) in self.eigenvalues.iter().enumerate() {
            let s = C64::new(1.0, 0.0) / (jw - l);
            for v in g.row_mut(i).iter_mut() {
                *v *= s;
            }
        }
        &self.cv * g
    }

    /// H_n(jω): outputs × noise inputs.
    pub fn from_noise(&self, omega: f64) -> DMatrix<C64> {
        let rf = self.filter_resolvent(omega);
        let g = &self.vb + &self.vm * &rf;
        self.through_modes(omega, g) + complex(&self.c_filter) * rf
    }

    /// H_g(jω): outputs × gust velocities (each station's u, v, w in station order).
    pub fn from_gusts(&self, omega: f64) -> DMatrix<C64> {
        let input = &self.gust.0 + &self.gust_rate * C64::new(0.0, omega);
        self.through_modes(omega, input) + complex(&self.gust.1)
    }

    /// One-sided PSD per rad/s of every output at ω: `diag(H_n H_nᴴ)/π`.
    pub fn output_psd(&self, omega: f64) -> Vec<f64> {
        let h = self.from_noise(omega);
        (0..h.nrows())
            .map(|i| h.row(i).iter().map(|c| c.norm_sqr()).sum::<f64>() / std::f64::consts::PI)
            .collect()
    }
}
