//! The coordinates of a block of A: a selection of states (the single tether's long/lat
//! split, MODEL.md section 9) or orthonormal columns Q over the full state (a network's
//! symmetric/antisymmetric coordinates, NETWORK.md section 10). Block coordinates are
//! `q = QᵀX`, the block is `QᵀAQ`, and a block eigenvector v maps back to the full state
//! as `Qv`. A selection is Q made of identity columns, applied by indexing so that its
//! blocks are A's entries bit for bit.

use nalgebra::{Complex, DMatrix, DVector};

/// How a block's coordinates sit in the full state.
#[derive(Debug, Clone, PartialEq)]
pub enum Basis {
    /// Coordinate k is full state `states[k]` (ascending).
    Selection(Vec<usize>),
    /// Coordinate k is `Q[:, k]ᵀ X`; Q has orthonormal columns; `names[k]` names it.
    /// `nonzeros[k]`: column k's nonzero entries (state, weight), ascending: Q is sparse
    /// (a mirror pair's (e_i ± e_j)/√2), and products with it skip its zeros.
    Orthonormal {
        columns: DMatrix<f64>,
        names: Vec<String>,
        nonzeros: Vec<Vec<(usize, f64)>>,
    },
}

impl Basis {
    /// Orthonormal columns Q with their coordinates' names.
    pub fn orthonormal(columns: DMatrix<f64>, names: Vec<String>) -> Self {
        let nonzeros = (0..columns.ncols())
            .map(|k| {
                columns
                    .column(k)
                    .iter()
                    .enumerate()
                    .filter_map(|(i, &w)| (w != 0.0).then_some((i, w)))
                    .collect()
            })
            .collect();
        Self::Orthonormal {
            columns,
            names,
            nonzeros,
        }
    }

    /// The number of block coordinates.
    pub fn len(&self) -> usize {
        match self {
            Self::Selection(states) => states.len(),
            Self::Orthonormal { names, .. } => names.len(),
        }
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The full-state indices of a selection; `None` for combined coordinates.
    pub fn selection(&self) -> Option<&[usize]> {
        match self {
            Self::Selection(states) => Some(states),
            Self::Orthonormal { .. } => None,
        }
    }

    /// The coordinates' names; a selection's are the states' (`names`, the layout's).
    pub fn names(&self, names: &[String]) -> Vec<String> {
        match self {
            Self::Selection(states) => states.iter().map(|&i| names[i].clone()).collect(),
            Self::Orthonormal { names, .. } => names.clone(),
        }
    }

    /// `rowsᵀ A cols`: the block of A from the coordinates `cols` to the derivatives of
    /// the coordinates `rows`.
    pub fn between(rows: &Self, a: &DMatrix<f64>, cols: &Self) -> DMatrix<f64> {
        match (rows, cols) {
            (Self::Selection(r), Self::Selection(c)) => DMatrix::from_fn(r.len(), c.len(), |i, j| a[(r[i], c[j])]),
            // Q is sparse (a mirror pair's (e_i ± e_j)/√2, a few entries per column):
            // Σ over the nonzeros only, not two dense products.
            _ => {
                let (r, c) = (rows.nonzeros(), cols.nonzeros());
                DMatrix::from_fn(r.len(), c.len(), |i, j| {
                    let mut sum = 0.0;
                    for &(p, wp) in &r[i] {
                        for &(q, wq) in &c[j] {
                            sum += wp * a[(p, q)] * wq;
                        }
                    }
                    sum
                })
            }
        }
    }

    /// The nonzero entries (state, weight) of each coordinate's column of Q.
    fn nonzeros(&self) -> Vec<Vec<(usize, f64)>> {
        match self {
            Self::Selection(states) => states.iter().map(|&i| vec![(i, 1.0)]).collect(),
            Self::Orthonormal { nonzeros, .. } => nonzeros.clone(),
        }
    }

    /// `QᵀAQ`.
    pub fn project(&self, a: &DMatrix<f64>) -> DMatrix<f64> {
        Self::between(self, a, self)
    }

    /// Q as a matrix with `len` rows (a selection's identity columns).
    pub fn columns(&self, len: usize) -> DMatrix<f64> {
        match self {
            Self::Selection(states) => {
                let mut q = DMatrix::zeros(len, states.len());
                for (k, &i) in states.iter().enumerate() {
                    q[(i, k)] = 1.0;
                }
                q
            }
            Self::Orthonormal { columns, .. } => columns.clone(),
        }
    }

    /// Qv over the `len` full states: a block eigenvector as a full-state one.
    pub fn to_full(&self, v: &DVector<Complex<f64>>, len: usize) -> DVector<Complex<f64>> {
        let mut full = DVector::from_element(len, Complex::new(0.0, 0.0));
        match self {
            Self::Selection(states) => {
                for (k, &i) in states.iter().enumerate() {
                    full[i] = v[k];
                }
            }
            Self::Orthonormal { nonzeros, .. } => {
                // Q's zeros add nothing: only its nonzeros, in the order of the dense sum.
                for (k, vk) in v.iter().enumerate() {
                    for &(i, q) in &nonzeros[k] {
                        if i < len {
                            full[i] += *vk * q;
                        }
                    }
                }
            }
        }
        full
    }
}
