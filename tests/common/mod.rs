//! Shared helpers for the integration tests.
#![allow(dead_code)]

pub mod network;
pub mod svg;
pub mod tolerance;

use std::ffi::OsStr;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use aerostab::analysis::{analyze, Analysis};
use aerostab::linearize::BlockKind;
use aerostab::model::{load_case, Case, Model};
use aerostab::modes::Mode;

pub fn case_path(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("cases").join(name)
}

/// The baseline case with `--set` style overrides.
pub fn baseline(overrides: &[&str]) -> (Case, Model) {
    let overrides: Vec<String> = overrides.iter().map(|s| s.to_string()).collect();
    let case = load_case(&case_path("baseline.json"), &overrides).expect("baseline case loads");
    let model = Model::from_case(&case).expect("baseline model builds");
    (case, model)
}

pub fn analysis(wind: f64, overrides: &[&str]) -> Analysis {
    let (case, model) = baseline(overrides);
    analyze(&model, wind, &case.settings).expect("analysis completes")
}

/// The single mode of a block with this name (panics, listing the block, if not exactly one).
pub fn mode<'a>(a: &'a Analysis, block: BlockKind, name: &'a str) -> &'a Mode {
    let b = a.block(block);
    let found: Vec<&Mode> = b.named(name).collect();
    assert_eq!(
        found.len(),
        1,
        "expected one `{name}` mode in the {block:?} block at U = {}, got {}; block modes: {:?}",
        a.wind_speed,
        found.len(),
        b.modes
            .iter()
            .map(|m| (&m.name, m.metrics.period_n))
            .collect::<Vec<_>>()
    );
    found[0]
}

pub fn period(m: &Mode) -> f64 {
    m.metrics.period_n.expect("oscillatory mode has a period")
}

pub fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// The binary under test: `AEROSTAB_BIN` when set (to confirm a test fails on an old
/// build), else the one cargo built for these tests.
pub fn binary() -> PathBuf {
    std::env::var_os("AEROSTAB_BIN")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_BIN_EXE_aerostab")))
}

/// The one way the tests start the binary: a [`Command`] for it with `args`, in `cwd` when
/// given; the caller adds stdin/stdout/stderr, a pre-exec hook, or spawns it. Runs to
/// completion: [`run_binary_output`], [`run_binary`].
pub fn binary_command<I, S>(args: I, cwd: Option<&Path>) -> Command
where
    I: IntoIterator<Item = S>,
    S: AsRef<OsStr>,
{
    let mut cmd = Command::new(binary());
    cmd.args(args);
    if let Some(dir) = cwd {
        cmd.current_dir(dir);
    }
    cmd
}

/// Run the binary to completion (in `cwd` when given): its [`Output`].
pub fn run_binary_output<I, S>(args: I, cwd: Option<&Path>) -> Output
where
    I: IntoIterator<Item = S>,
    S: AsRef<OsStr>,
{
    binary_command(args, cwd).output().expect("binary runs")
}

/// Run the `aerostab` binary (in `cwd` when given): (exit code, stdout, stderr).
pub fn run_binary(args: &[&str], cwd: Option<&Path>) -> (i32, String, String) {
    let out = run_binary_output(args, cwd);
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// The crate's root, where `cases/` is: the working directory of runs that name
/// `cases/…` relatively.
pub fn manifest_dir() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// A fresh folder under the system temp dir (`aerostab-<tag>-<pid>`), removed on drop.
pub struct TempDir(pub PathBuf);

impl TempDir {
    pub fn new(tag: &str) -> Self {
        let dir = std::env::temp_dir().join(format!("aerostab-{tag}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        TempDir(dir)
    }

    /// `name` inside the folder, as a string for a command line.
    pub fn path(&self, name: &str) -> String {
        self.0.join(name).to_string_lossy().into_owned()
    }
}

impl Drop for TempDir {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

/// A seeded xorshift64 generator of uniform numbers in [−1, 1): reproducible random
/// inputs for property checks without a dependency.
pub fn uniform(seed: u64) -> impl FnMut() -> f64 {
    let mut state = seed | 1;
    move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    }
}
