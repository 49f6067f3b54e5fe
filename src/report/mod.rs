//! Reports: the terminal tables ([`text`]), the JSON report ([`json`]) and the state
//! matrix export ([`npy`]); every file is written atomically ([`write`]).

pub mod json;
pub mod npy;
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
}
