//! Reports: the terminal tables ([`text`]), the JSON report ([`json`]) and the state
//! matrix export ([`npy`]); every file is written atomically ([`write`]).

pub mod compare_files;
pub mod folder;
pub mod html;
pub mod json;
pub mod npy;
pub mod plot;
pub mod scan_files;
pub mod simulation_files;
pub mod sweep_files;
pub mod sweep_json;
pub mod text;
pub mod write;

#[derive(Debug, thiserror::Error)]
pub enum ReportError {
    #[error("cannot write {path}: {source}")]
    Io {
        path: String,
        #[source]
        source: std::io::Error,
    },
    #[error("{path} exists and does not look like an aerostab report (no report.json): refusing to replace it; use --force or another --out")]
    NotAReport { path: String },
    #[error("cannot draw {plot}: {message}")]
    Plot { plot: String, message: String },
}
