//! State-matrix export for NumPy/MATLAB users: `FILE.npy` holds A = ∂f/∂X at the trim
//! (float64, C order, (6n+6)×(6n+6)); `FILE.states.json` says what its rows and columns are:
//!
//! ```text
//! { "provenance": {…}, "title", "wind_speed": U [m/s],
//!   "states": [names], "units": [unit of each state: "m" | "m/s" | "rad" | "rad/s", or an auxiliary state's own],
//!   "matrix_units": "A[i][j] is in units[i] / (units[j]·s)",
//!   "frames": { "inertial": …, "body": …, "euler": … },
//!   "trim_state": [X* in the same order and units],
//!   "longitudinal": [0-based indices], "lateral": [0-based indices] }   one field per block:
//!                                        `"full"` alone for a trim without symmetry
//! ```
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

use super::block_map::BlockMap;
use super::write::{write_atomic, Delivery};
use super::ReportError;
use crate::analysis::Analysis;

use crate::model::Provenance;

#[derive(Serialize)]
struct Frames {
    inertial: &'static str,
    body: &'static str,
    euler: &'static str,
}

/// The frames of the state (MODEL.md section 1), in words.
const FRAMES: Frames = Frames {
    inertial: "origin at the anchor, x and y horizontal (the wind blows toward -x), z up; node and aerostat positions [m] and velocities [m/s]",
    body: "aerostat body axes: x to the nose, y to port, z up; body rates p, q, r [rad/s]",
    euler: "Z-Y-X Euler angles phi, theta, psi [rad] from the inertial to the body frame (positive theta is nose-down)",
};

#[derive(Serialize)]
struct Sidecar<'a> {
    provenance: &'a Provenance,
    title: String,
    wind_speed: f64,
    states: &'a [String],
    units: Vec<String>,
    matrix_units: &'static str,
    frames: Frames,
    trim_state: &'a [f64],
    /// One field per block, named by the block, in the analysis' block order.
    #[serde(flatten)]
    blocks: BlockMap<&'a [usize]>,
}

/// A matrix as the bytes of a `.npy` file (float64, C order).
pub fn npy_bytes(m: &nalgebra::DMatrix<f64>) -> Result<Vec<u8>, std::io::Error> {
    let (rows, cols) = m.shape();
    let mut bytes = vec![];
    let mut w = npyz::WriteOptions::new()
        .default_dtype()
        .shape(&[rows as u64, cols as u64])
        .writer(&mut bytes)
        .begin_nd()?;
    for i in 0..rows {
        for j in 0..cols {
            w.push(&m[(i, j)])?;
        }
    }
    w.finish()?;
    Ok(bytes)
}

/// The sidecar's path: `a.npy` → `a.states.json`.
pub fn sidecar_path(npy: &Path) -> PathBuf {
    npy.with_extension("states.json")
}

/// Write A to `path` and, when that is a regular file, the sidecar; returns the sidecar's
/// path if one was written.
/// `title` names the case ([`Provenance::title`]).
pub fn export_matrix(
    path: &Path,
    a: &Analysis,
    provenance: &Provenance,
    title: &str,
) -> Result<Option<PathBuf>, ReportError> {
    let bytes = npy_bytes(&a.state_matrix.a).map_err(|e| ReportError::Io {
        path: path.display().to_string(),
        source: e,
    })?;
    if write_atomic(path, &bytes)? == Delivery::Stream {
        return Ok(None);
    }
    let units = a.state_matrix.units.clone();
    let sidecar = Sidecar {
        provenance,
        title: title.to_string(),
        wind_speed: a.wind_speed,
        states: &a.state_matrix.names,
        units,
        matrix_units: "A[i][j] is in units[i] / (units[j]·s)",
        frames: FRAMES,
        trim_state: &a.trim.state,
        blocks: BlockMap::of(&a.blocks, |b| b.kind, |b| b.indices.as_slice()),
    };
    let text = serde_json::to_string_pretty(&sidecar).expect("sidecar serializes");
    let sidecar = sidecar_path(path);
    write_atomic(&sidecar, text.as_bytes())?;
    Ok(Some(sidecar))
}
