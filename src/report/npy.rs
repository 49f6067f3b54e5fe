//! State-matrix export for NumPy/MATLAB users: `FILE.npy` holds A (float64, C order,
//! (6n+6)×(6n+6)), `FILE.states.json` the state names in row/column order, the
//! longitudinal and lateral index lists (0-based) and the wind speed.
//!
//! Check in Python: `A = np.load("a.npy"); meta = json.load(open("a.states.json"))`,
//! `np.linalg.eigvals(A[np.ix_(meta["longitudinal"], meta["longitudinal"])])`.
//!
//! Both files are written by [`write_atomic`] (links followed, regular files replaced
//! atomically). When FILE is a FIFO or a device (the matrix is streamed through), no
//! sidecar is written: `/dev/null.states.json` beside a device is never what a user wants.

use std::path::{Path, PathBuf};

use npyz::WriterBuilder;
use serde::Serialize;

use super::write::{write_atomic, Delivery};
use super::ReportError;
use crate::analysis::Analysis;

#[derive(Serialize)]
struct Sidecar<'a> {
    wind_speed: f64,
    states: &'a [String],
    longitudinal: &'a [usize],
    lateral: &'a [usize],
}

/// The sidecar's path: `a.npy` → `a.states.json`.
pub fn sidecar_path(npy: &Path) -> PathBuf {
    npy.with_extension("states.json")
}

/// Write A to `path` and, when that is a regular file, the sidecar; returns the sidecar's
/// path if one was written.
pub fn export_matrix(path: &Path, a: &Analysis) -> Result<Option<PathBuf>, ReportError> {
    let m = &a.state_matrix.a;
    let (rows, cols) = m.shape();
    let mut bytes = vec![];
    let npy_error = |e: std::io::Error| ReportError::Io {
        path: path.display().to_string(),
        source: e,
    };
    {
        let mut w = npyz::WriteOptions::new()
            .default_dtype()
            .shape(&[rows as u64, cols as u64])
            .writer(&mut bytes)
            .begin_nd()
            .map_err(npy_error)?;
        for i in 0..rows {
            for j in 0..cols {
                w.push(&m[(i, j)]).map_err(npy_error)?;
            }
        }
        w.finish().map_err(npy_error)?;
    }
    if write_atomic(path, &bytes)? == Delivery::Stream {
        return Ok(None);
    }
    let sidecar = Sidecar {
        wind_speed: a.wind_speed,
        states: &a.state_matrix.names,
        longitudinal: &a.blocks[0].indices,
        lateral: &a.blocks[1].indices,
    };
    let text = serde_json::to_string_pretty(&sidecar).expect("sidecar serializes");
    let sidecar = sidecar_path(path);
    write_atomic(&sidecar, text.as_bytes())?;
    Ok(Some(sidecar))
}
