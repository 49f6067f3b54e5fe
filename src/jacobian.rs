//! The one central-difference Jacobian routine, plain or column-coloured from a sparsity
//! pattern (MODEL.md section 8).
//!
//! Column j: `(f(x + h_j e_j) − f(x − h_j e_j)) / (2 h_j)`. With a [`Colouring`] the
//! columns of each group, which reach disjoint rows by the [`Pattern`], are perturbed
//! together: two evaluations per group instead of per column. Every entry comes from the
//! same arithmetic on the same function values as column by column (the other columns of
//! its group do not reach its row), so the matrix is bit-for-bit the plain one; the plain
//! routine ([`Colouring::plain`]: every column alone, every row read) is kept as the oracle.
//!
//! The pattern of the state matrix comes from the state layout (`model::state`), the trim
//! residual's from the same layout restricted to the trim's unknowns: no pattern is
//! written by hand. [`Colouring::of`] colours greedily (each column takes the first group
//! none of whose columns shares a row with it): for a chain of nodes that is the nodes
//! i mod 3 per component, about 30 groups at any n.

use nalgebra::DMatrix;

/// Which rows each column of a Jacobian can change (each list ascending).
#[derive(Debug, Clone, PartialEq)]
pub struct Pattern {
    rows: Vec<Vec<usize>>,
    nrows: usize,
}

impl Pattern {
    /// From per-column row lists over `nrows` rows. Rows out of range are a caller bug.
    pub fn new(rows: Vec<Vec<usize>>, nrows: usize) -> Self {
        debug_assert!(rows.iter().flatten().all(|&r| r < nrows));
        Self { rows, nrows }
    }

    /// Every column reaches every row.
    pub fn dense(nrows: usize, ncols: usize) -> Self {
        Self {
            rows: vec![(0..nrows).collect(); ncols],
            nrows,
        }
    }

    pub fn ncols(&self) -> usize {
        self.rows.len()
    }

    pub fn nrows(&self) -> usize {
        self.nrows
    }

    /// The rows column `column` can change.
    pub fn rows(&self, column: usize) -> &[usize] {
        &self.rows[column]
    }

    /// Largest `row − column` and `column − row` over every listed entry: the band a
    /// square Jacobian of this pattern fits in.
    pub fn bandwidths(&self) -> (usize, usize) {
        self.rows
            .iter()
            .enumerate()
            .flat_map(|(c, rows)| rows.iter().map(move |&r| (r.saturating_sub(c), c.saturating_sub(r))))
            .fold((0, 0), |(kl, ku), (l, u)| (kl.max(l), ku.max(u)))
    }
}

/// Columns grouped so that no two columns of a group reach a common row.
#[derive(Debug, Clone, PartialEq)]
pub struct Colouring {
    pub pattern: Pattern,
    pub groups: Vec<Vec<usize>>,
}

impl Colouring {
    /// Greedy colouring of `pattern`, columns in index order.
    pub fn of(pattern: Pattern) -> Self {
        let mut groups: Vec<Vec<usize>> = vec![];
        // used[g][row]: does a column of group g reach `row`?
        let mut used: Vec<Vec<bool>> = vec![];
        for c in 0..pattern.ncols() {
            let rows = pattern.rows(c);
            let g = match (0..groups.len()).find(|&g| rows.iter().all(|&r| !used[g][r])) {
                Some(g) => g,
                None => {
                    groups.push(vec![]);
                    used.push(vec![false; pattern.nrows()]);
                    groups.len() - 1
                }
            };
            groups[g].push(c);
            for &r in rows {
                used[g][r] = true;
            }
        }
        Self { pattern, groups }
    }

    /// Every column alone, every row read: the plain column-by-column Jacobian.
    pub fn plain(nrows: usize, ncols: usize) -> Self {
        Self {
            pattern: Pattern::dense(nrows, ncols),
            groups: (0..ncols).map(|c| vec![c]).collect(),
        }
    }
}

/// Where the entries of a Jacobian go (a dense matrix, or a band).
pub trait JacobianSink {
    fn set(&mut self, row: usize, column: usize, value: f64);
}

impl JacobianSink for DMatrix<f64> {
    fn set(&mut self, row: usize, column: usize, value: f64) {
        self[(row, column)] = value;
    }
}

/// Central differences of `f` at `x0` with per-column steps `steps`, written into `out`
/// (which must start at zero outside the pattern). `f(x, values)` writes its
/// `colouring.pattern.nrows()` values.
pub fn central_differences(
    f: &mut dyn FnMut(&[f64], &mut [f64]),
    x0: &[f64],
    steps: &[f64],
    colouring: &Colouring,
    out: &mut dyn JacobianSink,
) {
    let m = colouring.pattern.nrows();
    let mut x = x0.to_vec();
    let mut fp = vec![0.0; m];
    let mut fm = vec![0.0; m];
    for group in &colouring.groups {
        for &j in group {
            x[j] = x0[j] + steps[j];
        }
        f(&x, &mut fp);
        for &j in group {
            x[j] = x0[j] - steps[j];
        }
        f(&x, &mut fm);
        for &j in group {
            x[j] = x0[j];
            for &i in colouring.pattern.rows(j) {
                out.set(i, j, (fp[i] - fm[i]) / (2.0 * steps[j]));
            }
        }
    }
}

/// [`central_differences`] into a new dense matrix.
pub fn dense_jacobian(
    f: &mut dyn FnMut(&[f64], &mut [f64]),
    x0: &[f64],
    steps: &[f64],
    colouring: &Colouring,
) -> DMatrix<f64> {
    let mut a = DMatrix::zeros(colouring.pattern.nrows(), x0.len());
    central_differences(f, x0, steps, colouring, &mut a);
    a
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A tridiagonal pattern colours into 3 groups, and the coloured Jacobian of a chain
    /// function equals the plain one bit for bit.
    #[test]
    fn coloured_equals_plain_on_a_chain() {
        let m = 17;
        let mut f = |x: &[f64], out: &mut [f64]| {
            for i in 0..m {
                let left = if i > 0 { x[i - 1] } else { 0.0 };
                let right = if i + 1 < m { x[i + 1] } else { 0.0 };
                out[i] = left * x[i].sin() - 3.0 * x[i].powi(3) + right * right;
            }
        };
        let rows = (0..m)
            .map(|c| (c.saturating_sub(1)..(c + 2).min(m)).collect())
            .collect();
        let colouring = Colouring::of(Pattern::new(rows, m));
        assert_eq!(colouring.groups.len(), 3);
        assert_eq!(colouring.pattern.bandwidths(), (1, 1));
        let x0: Vec<f64> = (0..m).map(|i| 0.1 * i as f64 - 0.4).collect();
        let h = vec![1e-6; m];
        let coloured = dense_jacobian(&mut f, &x0, &h, &colouring);
        let plain = dense_jacobian(&mut f, &x0, &h, &Colouring::plain(m, m));
        assert!(coloured == plain);
        // And it is the derivative: d out_i / d x_i = left cos x_i − 9 x_i².
        let i = 5;
        let exact = x0[i - 1] * x0[i].cos() - 9.0 * x0[i] * x0[i];
        assert!((plain[(i, i)] - exact).abs() < 1e-8, "{} vs {exact}", plain[(i, i)]);
    }

    /// Groups never share a row, and every column is in exactly one group.
    #[test]
    fn greedy_groups_are_disjoint_and_complete() {
        let rows = vec![vec![0, 1], vec![1, 2], vec![3], vec![0, 3], vec![2]];
        let c = Colouring::of(Pattern::new(rows.clone(), 4));
        let mut seen = vec![0; rows.len()];
        for g in &c.groups {
            let mut hit = [false; 4];
            for &col in g {
                seen[col] += 1;
                for &r in &rows[col] {
                    assert!(!hit[r], "group {g:?} shares row {r}");
                    hit[r] = true;
                }
            }
        }
        assert!(seen.iter().all(|&k| k == 1));
    }
}
