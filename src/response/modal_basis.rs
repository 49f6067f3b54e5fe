//! The mechanical eigen-decomposition `A = V Λ V⁻¹` of an analysis, over the full state:
//! every block's modes mapped back by its basis (`v = Q v_b`), a complex mode with its
//! conjugate. The blocks are the analysis' (the coupling blocks, finite-difference noise at
//! a symmetric trim, are left out: the Lyapunov residual measures them against the whole
//! A_a).
//!
//! Column k of V carries the name of its mode (a conjugate pair's two columns the same),
//! so that the response's modal shares are named as the stability report names the modes.

use nalgebra::{Complex, DMatrix};

use crate::analysis::Analysis;

/// V, Λ and the mode of each column.
#[derive(Debug, Clone)]
pub struct ModalBasis {
    pub eigenvalues: Vec<Complex<f64>>,
    /// Unit columns, full state.
    pub eigenvectors: DMatrix<Complex<f64>>,
    /// Per column: (block index, mode index within the block).
    pub mode_of: Vec<(usize, usize)>,
}

/// The modal basis of `analysis`, or None when its modes do not span the state (frozen
/// rotation drops states from the blocks).
pub fn modal_basis(analysis: &Analysis) -> Option<ModalBasis> {
    let n = analysis.state_matrix.a.nrows();
    let mut eigenvalues = vec![];
    let mut columns = vec![];
    let mut mode_of = vec![];
    for (b, block) in analysis.blocks.iter().enumerate() {
        for (m, mode) in block.modes.iter().enumerate() {
            let v = block.basis.to_full(&mode.vector, n);
            let lambda = Complex::new(mode.eigenvalue[0], mode.eigenvalue[1]);
            let complex = lambda.im != 0.0;
            eigenvalues.push(lambda);
            columns.push(v.clone());
            mode_of.push((b, m));
            if complex {
                eigenvalues.push(lambda.conj());
                columns.push(v.map(|c| c.conj()));
                mode_of.push((b, m));
            }
        }
    }
    if columns.len() != n {
        return None;
    }
    Some(ModalBasis {
        eigenvalues,
        eigenvectors: DMatrix::from_columns(&columns),
        mode_of,
    })
}
