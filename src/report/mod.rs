//! Reports: they serialize and draw what the earlier stages computed, and compute no
//! result of their own.
//!
//! - `analyze`: the terminal tables ([`text`]), the JSON report ([`json`]), the state
//!   matrix export ([`npy`]);
//! - `sweep`: the record `report.json` and `modes.csv` ([`sweep_json`]) and the report
//!   folder with its plots and page ([`sweep_files`]); both added-mass forms of a network's
//!   streamlined aerostat side by side ([`added_mass_forms`]);
//! - `compare`: [`compare_files`]; `scan`: [`scan_files`]; `simulate`: [`simulation_files`];
//!   `response --out`: [`response_files`];
//! - the pieces: one JSON object per block ([`block_map`]), SVG plots ([`plot`]), self-contained HTML pages ([`html`]);
//! - writing: every single file atomically ([`write`]), every report folder as a whole
//!   ([`folder`], with [`resolve`] (output paths), [`lock`] (the writers' lock), [`stale`]
//!   (what killed runs left), [`marker`] (what makes a folder a report) and [`swap`]
//!   (putting the new folder in place)).

pub mod added_mass_forms;
pub mod block_map;
pub mod compare_files;
pub mod folder;
pub mod html;
pub mod json;
pub mod lock;
pub mod margins_files;
pub mod marker;
pub mod npy;
pub mod plot;
pub mod resolve;
pub mod response_export;
pub mod response_files;
pub mod response_json;
pub mod response_sweep;
pub mod response_text;
pub mod scan_files;
pub mod simulation_files;
pub mod stale;
pub mod swap;
pub mod sweep_files;
pub mod sweep_json;
pub mod text;
pub mod turbulence_files;
pub mod write;

#[derive(Debug, thiserror::Error)]
pub enum ReportError {
    #[error("cannot write {path}: {source}")]
    Io {
        path: String,
        #[source]
        source: std::io::Error,
    },
    /// An existing output folder that is not (only) an aerostab report: bad input.
    #[error(
        "{path} does not look like an aerostab report ({reason}): refusing to replace it; use --force or another --out"
    )]
    NotAReport { path: String, reason: String },
    /// A folder that holds the working directory or an input of the run: bad input, with
    /// or without `--force`.
    #[error("{path} holds {what}: refusing to replace it, even with --force; choose another --out")]
    Protected { path: String, what: String },
    /// A single-file output that names something a file cannot be written to: bad input.
    #[error("{path} is {kind}: refusing to write a file there")]
    NotAFile { path: String, kind: String },
    #[error("cannot draw {plot}: {message}")]
    Plot { plot: String, message: String },
}
