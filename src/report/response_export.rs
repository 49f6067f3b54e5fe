//! `response --export-matrix a.npy`: the linear system behind every rms, for NumPy/SciPy.
//!
//! - `a.npy` and `a.states.json`: the mechanical state matrix A, as `analyze` writes it
//!   ([`super::npy`]);
//! - `a.aug.npy`: A_a, the augmented state matrix (the mechanics, then every station's
//!   shaping filter: [`crate::response::augmented`]);
//! - `a.b.npy`: B_n, its white-noise input matrix ((n + m) × k);
//! - `a.c.npy`: C, the output matrix, one row per entry of `response.outputs`, in order;
//! - `a.response.json`:
//!
//! ```text
//! { "provenance", "title", "wind_speed",
//!   "states": [augmented state names], "units": [their units],
//!   "outputs": [{ "name", "unit", "rms" (this tool's) }],   rows of C, in order
//!   "magnitudes": [{ "name", "components": [output names] }], rms = sqrt(Σ component variances)
//!   "noise_inputs": [names of the columns of B_n], "W": k × k noise intensity (identity),
//!   "recipe": "…" }
//! ```
//!
//! Recipe (Python): `A = np.load("a.aug.npy"); B = np.load("a.b.npy"); C = np.load("a.c.npy");
//! W = np.array(meta["W"]); P = scipy.linalg.solve_continuous_lyapunov(A, -B @ W @ B.T);
//! rms = np.sqrt(np.diag(C @ P @ C.T))`.

use std::path::{Path, PathBuf};

use nalgebra::DMatrix;
use serde::Serialize;

use super::npy::npy_bytes;
use super::write::write_atomic;
use super::ReportError;
use crate::model::Provenance;
use crate::response::{Response, System};

/// The recipe written into the sidecar.
pub const RECIPE: &str = "A = np.load('<name>.aug.npy'); B = np.load('<name>.b.npy'); C = np.load('<name>.c.npy'); W = np.array(meta['W']); P = scipy.linalg.solve_continuous_lyapunov(A, -B @ W @ B.T); rms = np.sqrt(np.diag(C @ P @ C.T)) (rows of C: meta['outputs'], in order)";

#[derive(Serialize)]
struct OutputRow<'a> {
    name: &'a str,
    unit: &'a str,
    rms: f64,
}

#[derive(Serialize)]
struct MagnitudeRow<'a> {
    name: &'a str,
    components: &'a [String],
}

#[derive(Serialize)]
struct Sidecar<'a> {
    provenance: &'a Provenance,
    title: &'a str,
    wind_speed: f64,
    states: Vec<String>,
    units: Vec<String>,
    outputs: Vec<OutputRow<'a>>,
    magnitudes: Vec<MagnitudeRow<'a>>,
    noise_inputs: &'a [String],
    #[serde(rename = "W")]
    w: Vec<Vec<f64>>,
    recipe: &'static str,
}

/// `a.npy` → `a.<suffix>` (`aug.npy`, `response.json`).
pub fn companion(path: &Path, suffix: &str) -> PathBuf {
    path.with_extension(suffix)
}

fn write_npy(path: &Path, m: &DMatrix<f64>) -> Result<(), ReportError> {
    let bytes = npy_bytes(m).map_err(|e| ReportError::Io {
        path: path.display().to_string(),
        source: e,
    })?;
    write_atomic(path, &bytes)?;
    Ok(())
}

/// Write `a.aug.npy`, `a.b.npy`, `a.c.npy` and `a.response.json` beside `path`; returns
/// the paths written.
pub fn export_response(
    path: &Path,
    response: &Response,
    system: &System,
    provenance: &Provenance,
    title: &str,
) -> Result<Vec<PathBuf>, ReportError> {
    let aug = &system.augmented;
    let files = [
        (companion(path, "aug.npy"), &aug.a),
        (companion(path, "b.npy"), &aug.noise),
        (companion(path, "c.npy"), &system.c),
    ];
    let mut written = vec![];
    for (p, m) in &files {
        write_npy(p, m)?;
        written.push(p.clone());
    }
    let k = aug.noise.ncols();
    let layout = aug.model.layout();
    let sidecar = Sidecar {
        provenance,
        title,
        wind_speed: response.wind_speed,
        states: layout.names(),
        units: layout.entries().iter().map(|e| e.unit.clone()).collect(),
        outputs: response
            .outputs
            .iter()
            .map(|o| OutputRow {
                name: &o.name,
                unit: o.unit,
                rms: o.rms,
            })
            .collect(),
        magnitudes: response
            .magnitudes
            .iter()
            .map(|m| MagnitudeRow {
                name: &m.name,
                components: &m.components,
            })
            .collect(),
        noise_inputs: &aug.noise_names,
        w: (0..k)
            .map(|i| (0..k).map(|j| if i == j { 1.0 } else { 0.0 }).collect())
            .collect(),
        recipe: RECIPE,
    };
    let text = serde_json::to_string_pretty(&sidecar).expect("the response sidecar serializes");
    let json = companion(path, "response.json");
    write_atomic(&json, text.as_bytes())?;
    written.push(json);
    Ok(written)
}
