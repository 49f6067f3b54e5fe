//! Input checks shared by the routes: shapes and finiteness, each failing with the input's
//! name and the shapes or the entry.

use nalgebra::{ComplexField, DMatrix};

use super::error::LyapunovError;

/// `Ok(n)` when `m` is n×n.
pub fn square<T: nalgebra::Scalar>(name: &'static str, m: &DMatrix<T>) -> Result<usize, LyapunovError> {
    if m.nrows() == m.ncols() {
        Ok(m.nrows())
    } else {
        Err(LyapunovError::NotSquare {
            name,
            rows: m.nrows(),
            columns: m.ncols(),
        })
    }
}

/// `m` is `rows`×`columns`.
pub fn shape<T: nalgebra::Scalar>(
    name: &'static str,
    m: &DMatrix<T>,
    rows: usize,
    columns: usize,
) -> Result<(), LyapunovError> {
    if m.nrows() == rows && m.ncols() == columns {
        Ok(())
    } else {
        Err(LyapunovError::ShapeMismatch {
            name,
            rows: m.nrows(),
            columns: m.ncols(),
            expected_rows: rows,
            expected_columns: columns,
        })
    }
}

/// Every entry of `m` is finite (real and imaginary parts).
pub fn finite<T: ComplexField<RealField = f64>>(name: &'static str, m: &DMatrix<T>) -> Result<(), LyapunovError> {
    match m
        .iter()
        .position(|v| !(v.clone().real().is_finite() && v.clone().imaginary().is_finite()))
    {
        Some(k) => Err(LyapunovError::NonFinite {
            name,
            row: k % m.nrows(),
            column: k / m.nrows(),
        }),
        None => Ok(()),
    }
}
