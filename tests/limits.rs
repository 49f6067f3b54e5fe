//! Resource limits: the work and memory budget before long jobs (`src/budget.rs`), scan
//! grids, `--jobs` under an address-space limit (`src/modes/gate.rs`), deep or long `--set`
//! keys and values, and bounded echoes of user input in messages. No timing assertions:
//! each refusal is checked by its exit code and message.

use std::os::unix::process::CommandExt;
use std::process::Output;

mod common;

/// The binary ([`common::binary`]: `AEROSTAB_BIN` when set) in the crate's root.
fn run(args: &[&str]) -> Output {
    common::run_binary_output(args, Some(common::manifest_dir()))
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn temp(name: &str) -> std::path::PathBuf {
    std::env::temp_dir().join(format!("aerostab-limits-{name}-{}", std::process::id()))
}

#[test]
fn analysis_at_2000_elements_is_refused_past_the_time_limit() {
    let o = run(&[
        "analyze",
        "cases/baseline.json",
        "--wind",
        "5",
        "--set",
        "tether.elements=2000",
    ]);
    let e = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{e}");
    assert!(
        e.contains("analyze: estimated run time") && e.contains("exceeds the limit of 10.0 min"),
        "{e}"
    );
    assert!(e.contains("--allow-long"), "{e}");
}

#[test]
fn a_sweep_at_2000_elements_is_refused_for_memory_even_with_allow_long() {
    let o = run(&[
        "sweep",
        "cases/baseline.json",
        "--allow-long",
        "--set",
        "tether.elements=2000",
        "--out",
        temp("never").to_str().unwrap(),
    ]);
    let e = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{e}");
    assert!(
        e.contains("sweep: estimated memory") && e.contains("not lifted by --allow-long"),
        "{e}"
    );
    assert!(!temp("never").exists());
}

#[test]
fn the_other_commands_check_the_budget() {
    let n = "tether.elements=2000";
    for args in [
        vec![
            "converge",
            "cases/baseline.json",
            "--wind",
            "5",
            "--elements",
            "1000,2000",
        ],
        vec!["simulate", "cases/baseline.json", "--wind", "5", "--set", n],
        vec!["check", "cases/baseline.json", "--set", n],
        vec!["compare", "cases/baseline.json", "cases/tether-100m.json", "--set", n],
        vec!["bench", "cases/baseline.json", "--elements", "2000"],
    ] {
        let o = run(&args);
        let e = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {e}");
        assert!(e.contains(&format!("{}: estimated", args[0])), "{args:?}: {e}");
    }
}

#[test]
fn big_scan_grids_are_refused_before_any_work() {
    let out = temp("scan");
    let scan = |pitch: &str, allow_long: bool| {
        let mut args = vec![
            "scan",
            "cases/baseline.json",
            "--param",
            "tether.length=100:299:1",
            "--param",
            pitch,
            "--out",
            out.to_str().unwrap(),
        ];
        if allow_long {
            args.push("--allow-long");
        }
        run(&args)
    };
    // 200 × 1000 cells × 21 speeds: past the time limit.
    let o = scan("aerostat.attachment.pitch_deg=-9.99:0:0.01", false);
    let e = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{e}");
    assert!(e.contains("scan: estimated run time"), "{e}");
    // 200 × 10 000 (it aborted at 7.6 GB): refused for its memory, even with --allow-long.
    let o = scan("aerostat.attachment.pitch_deg=-9.999:0:0.001", true);
    let e = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{e}");
    assert!(e.contains("scan: estimated memory"), "{e}");
    assert!(!out.exists());
}

#[test]
fn scan_ranges_count_without_overflow() {
    for range in ["0:1e300:1e-300", "-1e308:1e308:1e307"] {
        let p = format!("tether.length={range}");
        let o = run(&["scan", "cases/baseline.json", "--param", &p]);
        let e = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{range}: {e}");
        assert!(e.contains("--param") && e.contains("limit of 10000"), "{range}: {e}");
        assert!(!e.contains("inf"), "{range}: {e}");
    }
}

#[test]
fn a_sweep_with_4_jobs_runs_within_a_4_gib_address_space() {
    let out = temp("rlimit");
    let mut cmd = common::binary_command(
        ["sweep", "cases/baseline.json", "--jobs", "4", "--out"]
            .map(std::ffi::OsStr::new)
            .into_iter()
            .chain([out.as_os_str()]),
        Some(common::manifest_dir()),
    );
    // SAFETY: setrlimit is async-signal-safe; nothing else runs between fork and exec.
    unsafe {
        cmd.pre_exec(|| {
            let limit = libc::rlimit {
                rlim_cur: 4 << 30,
                rlim_max: 4 << 30,
            };
            if libc::setrlimit(libc::RLIMIT_AS, &limit) == 0 {
                Ok(())
            } else {
                Err(std::io::Error::last_os_error())
            }
        });
    }
    let o = cmd.output().expect("the binary runs");
    let e = stderr(&o);
    let _ = std::fs::remove_dir_all(&out);
    assert_eq!(o.status.code(), Some(0), "{e}");
}

#[test]
fn deep_set_keys_are_refused_not_a_stack_overflow() {
    let deep = format!("{}b=1", "a.".repeat(60_000));
    let o = run(&["analyze", "cases/baseline.json", "--wind", "5", "--set", &deep]);
    let e = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{}", &e[..e.len().min(500)]);
    assert!(e.contains("at most 256"), "{}", &e[..e.len().min(500)]);
    assert!(e.len() < 400, "{} bytes of stderr", e.len());
    // 40 short components: under the byte limit, over the component limit.
    let many = format!("{}b=1", "a.".repeat(40));
    let o = run(&["analyze", "cases/baseline.json", "--wind", "5", "--set", &many]);
    let e = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{e}");
    assert!(e.contains("41 components, at most 32"), "{e}");
}

#[test]
fn long_or_deeply_nested_set_values_are_refused() {
    let nested = format!("{}1{}", "[".repeat(3000), "]".repeat(3000));
    let o = run(&[
        "analyze",
        "cases/baseline.json",
        "--wind",
        "5",
        "--set",
        &format!("tether.length={nested}"),
    ]);
    let e = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{e}");
    assert!(e.contains("the value is 6001 bytes long, at most 4096"), "{e}");
    assert!(e.len() < 400, "{} bytes of stderr", e.len());
}

#[test]
fn echoed_input_is_truncated() {
    let x = "x".repeat(4000);
    for set in [format!("environment.wind.profile={x}"), format!("tether.length={x}")] {
        let o = run(&["analyze", "cases/baseline.json", "--wind", "5", "--set", &set]);
        let e = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{e}");
        assert!(e.contains("… (4000 bytes)"), "{e}");
        assert!(e.len() < 600, "{} bytes of stderr: {e}", e.len());
    }
    let big = "x".repeat(100_000);
    let o = run(&[
        "analyze",
        "cases/baseline.json",
        "--wind",
        "5",
        "--set",
        &format!("environment.wind.profile={big}"),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).len() < 600, "{} bytes of stderr", stderr(&o).len());
    let wind = "1".repeat(3000);
    let o = run(&["sweep", "cases/baseline.json", "--wind", &wind]);
    let e = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{e}");
    assert!(e.contains("… (3000 bytes): must be a finite wind speed"), "{e}");
    assert!(e.len() < 600, "{e}");
}
