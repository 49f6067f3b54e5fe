//! The command-line interface: argument types ([`args`]), one module per command, and the
//! mapping of failures to exit codes ([`error`]). `main` only parses and calls [`run`].

pub mod analyze;
pub mod args;
pub mod bench;
pub mod check;
pub mod compare;
pub mod converge;
pub mod error;
pub mod margins;
pub mod response;
pub mod sampled_guard;
pub mod scan;
pub mod simulate;
pub mod speeds;
pub mod sweep;

pub use args::Cli;
pub use error::CliError;

/// Run a parsed command line.
pub fn run(cli: &Cli) -> Result<(), CliError> {
    match &cli.command {
        args::Command::Analyze(a) => analyze::run(a),
        args::Command::Sweep(a) => sweep::run(a),
        args::Command::Compare(a) => compare::run(a),
        args::Command::Check(a) => check::run(a),
        args::Command::Simulate(a) => simulate::run(a),
        args::Command::Converge(a) => converge::run(a),
        args::Command::Bench(a) => bench::run(a),
        args::Command::Scan(a) => scan::run(a),
        args::Command::Response(a) => response::run(a),
        args::Command::Margins(a) => margins::run(a),
    }
}

/// Print to stdout and flush. Every write error is an error ([`CliError::Stdout`], exit 1):
/// a full disk or `> /dev/full` fails the run. A closed pipe (`aerostab … | head`) does not
/// panic (Rust ignores SIGPIPE, so the write answers EPIPE): it is the same error, with a
/// one-line message, so a truncated output is never mistaken for a complete one.
pub(crate) fn out(text: &str) -> Result<(), CliError> {
    use std::io::Write;
    let mut stdout = std::io::stdout().lock();
    stdout
        .write_all(text.as_bytes())
        .and_then(|()| stdout.flush())
        .map_err(|source| CliError::Stdout { source })
}

/// More threads than this is a typo, not a machine.
pub(crate) const MAX_JOBS: usize = 256;

/// Run `f` on a rayon pool of `jobs` threads (0: one per core). Results do not depend on
/// it: every parallel step computes each item the same way on any thread.
pub(crate) fn with_jobs<T: Send>(jobs: usize, f: impl FnOnce() -> T + Send) -> Result<T, CliError> {
    if jobs > MAX_JOBS {
        return Err(CliError::BadArgument(format!(
            "--jobs: at most {MAX_JOBS} threads (0: one per core), got {jobs}"
        )));
    }
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(jobs)
        .build()
        .map_err(|e| CliError::BadArgument(format!("--jobs: {e}")))?;
    Ok(pool.install(f))
}
