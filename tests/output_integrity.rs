//! Output integrity (issue 10, items 2–5 and 11): where a run may write, what it may
//! replace, how a report folder is swapped in, and that every write error is an error.
//! Everything happens in fresh folders under the system temp folder, removed at the end.

use std::io::Read;
use std::os::unix::fs::FileTypeExt;
use std::path::Path;
use std::process::{Command, Stdio};

mod common;

use aerostab::report::folder::write_folder;

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

fn baseline() -> String {
    format!("{ROOT}/cases/baseline.json")
}

fn aerostab(args: &[&str], cwd: &Path) -> (i32, String, String) {
    common::run_binary(args, Some(cwd))
}

use common::TempDir as Temp;

fn foreign_folder(dir: &Path) {
    std::fs::create_dir_all(dir).unwrap();
    std::fs::write(dir.join("report.json"), r#"{"not":"aerostab"}"#).unwrap();
    std::fs::write(dir.join("thesis.tex"), "keep me").unwrap();
}

fn names(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

fn sweep(out: &Path, cwd: &Path, extra: &[&str]) -> (i32, String, String) {
    let mut args = vec!["sweep", &*Box::leak(baseline().into_boxed_str()), "--wind", "0,1"];
    args.extend(["--out", out.to_str().unwrap()]);
    args.extend(extra);
    aerostab(&args, cwd)
}

// Item 2: paths through folders that do not exist yet, links, and case names.

#[test]
fn a_dot_dot_through_a_missing_folder_does_not_bypass_the_guard() {
    let t = Temp::new("integrity-dotdot");
    let victim = t.0.join("victim");
    foreign_folder(&victim);
    let sneaky = t.0.join("nonexist").join("..").join("victim");
    let (code, _, err) = sweep(&sneaky, &t.0, &[]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("does not look like an aerostab report"), "{err}");
    assert_eq!(std::fs::read_to_string(victim.join("thesis.tex")).unwrap(), "keep me");
    assert!(!t.0.join("nonexist").exists(), "the missing folder was created");
    // Same through sweep's siblings.
    let b = baseline();
    for args in [
        vec!["simulate", &b, "--wind", "1", "--duration", "1", "--out"],
        vec![
            "scan",
            &b,
            "--param",
            "tether.length=290:300:10",
            "--wind",
            "1",
            "--out",
        ],
        vec!["compare", &b, &b, "--wind", "1", "--at", "1", "--out"],
    ] {
        let mut args = args.clone();
        args.push(sneaky.to_str().unwrap());
        let (code, _, err) = aerostab(&args, &t.0);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert_eq!(std::fs::read_to_string(victim.join("thesis.tex")).unwrap(), "keep me");
    }
}

#[test]
fn a_symbolic_link_to_a_foreign_folder_is_not_replaced() {
    let t = Temp::new("integrity-outlink");
    let victim = t.0.join("victim");
    foreign_folder(&victim);
    let link = t.0.join("link");
    std::os::unix::fs::symlink(&victim, &link).unwrap();
    let (code, _, err) = sweep(&link, &t.0, &[]);
    assert_eq!(code, 2, "{err}");
    assert_eq!(std::fs::read_to_string(victim.join("thesis.tex")).unwrap(), "keep me");
    // A link to a report folder: the link survives, the report behind it is replaced.
    let real = t.0.join("real");
    let (code, _, err) = sweep(&real, &t.0, &[]);
    assert_eq!(code, 0, "{err}");
    let to_report = t.0.join("to-report");
    std::os::unix::fs::symlink(&real, &to_report).unwrap();
    let (code, _, err) = sweep(&to_report, &t.0, &[]);
    assert_eq!(code, 0, "{err}");
    assert!(std::fs::symlink_metadata(&to_report).unwrap().file_type().is_symlink());
    assert!(real.join("report.json").is_file());
}

#[test]
fn a_case_name_cannot_point_the_default_folder_elsewhere() {
    let t = Temp::new("integrity-casename");
    let work = t.0.join("work");
    std::fs::create_dir_all(&work).unwrap();
    let victim = t.0.join("victim");
    foreign_folder(&victim);
    let text = std::fs::read_to_string(baseline()).unwrap();
    let mut case: serde_json::Value = serde_json::from_str(&text).unwrap();
    for name in [
        "../../victim",
        victim.to_str().unwrap(),
        "..",
        ".hidden",
        "a\\b",
        "tab\there",
        "",
    ] {
        case["name"] = name.into();
        let file = t.0.join("case.json");
        std::fs::write(&file, serde_json::to_string(&case).unwrap()).unwrap();
        let (code, _, err) = aerostab(&["sweep", file.to_str().unwrap(), "--wind", "1"], &work);
        assert_eq!(code, 2, "name {name:?}: {err}");
        assert!(err.contains("name:"), "name {name:?}: {err}");
        assert_eq!(names(&work), Vec::<String>::new(), "name {name:?} wrote something");
        assert_eq!(std::fs::read_to_string(victim.join("thesis.tex")).unwrap(), "keep me");
    }
    for name in ["baseline", "cross-flow-0.28", "Aeros 20 m + tether_2"] {
        assert!(aerostab::model::validate::name_rule(name).is_ok(), "{name}");
    }
    assert!(aerostab::model::validate::name_rule(&"x".repeat(65)).is_err());
}

// Item 3: only a marked folder holding only the marked files is replaced.

#[test]
fn a_folder_with_a_foreign_report_json_is_not_replaced() {
    let t = Temp::new("integrity-foreign");
    let dir = t.0.join("out");
    foreign_folder(&dir);
    let (code, _, err) = sweep(&dir, &t.0, &[]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("no .aerostab-report marker"), "{err}");
    assert_eq!(std::fs::read_to_string(dir.join("thesis.tex")).unwrap(), "keep me");
    // --force still replaces it.
    let (code, _, err) = sweep(&dir, &t.0, &["--force"]);
    assert_eq!(code, 0, "{err}");
    assert!(!dir.join("thesis.tex").exists());
}

#[test]
fn a_report_is_marked_and_an_added_user_file_protects_it() {
    let t = Temp::new("integrity-marker");
    let dir = t.0.join("out");
    let (code, _, err) = sweep(&dir, &t.0, &[]);
    assert_eq!(code, 0, "{err}");
    let marker: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join(".aerostab-report")).unwrap()).unwrap();
    assert_eq!(marker["tool"], "aerostab");
    assert_eq!(marker["format"], 1);
    let mut listed: Vec<String> = marker["files"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_str().unwrap().to_string())
        .collect();
    listed.push(".aerostab-report".into());
    listed.sort();
    assert_eq!(listed, names(&dir));
    // Replacing a report is fine, and nothing is left beside it.
    let (code, _, err) = sweep(&dir, &t.0, &[]);
    assert_eq!(code, 0, "{err}");
    assert_eq!(names(&t.0), vec!["out".to_string()]);
    // A file the user put into it makes it not (only) a report.
    std::fs::write(dir.join("notes.txt"), "mine").unwrap();
    let (code, _, err) = sweep(&dir, &t.0, &[]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("notes.txt"), "{err}");
    assert_eq!(std::fs::read_to_string(dir.join("notes.txt")).unwrap(), "mine");
    // A file where the folder should be is refused too; an empty folder is fine.
    let file = t.0.join("a-file");
    std::fs::write(&file, "x").unwrap();
    let (code, _, err) = sweep(&file, &t.0, &[]);
    assert_eq!(code, 2, "{err}");
    assert_eq!(std::fs::read_to_string(&file).unwrap(), "x");
    let empty = t.0.join("empty");
    std::fs::create_dir(&empty).unwrap();
    let (code, _, err) = sweep(&empty, &t.0, &[]);
    assert_eq!(code, 0, "{err}");
}

// Item 4: one atomic step, serialized writers, stale temporaries.

fn report(tag: &str) -> Vec<(String, Vec<u8>)> {
    vec![
        ("report.json".into(), format!("{{\"tag\": \"{tag}\"}}").into_bytes()),
        ("modes.csv".into(), tag.as_bytes().to_vec()),
    ]
}

#[test]
fn concurrent_writers_into_one_folder_all_succeed_and_leave_no_debris() {
    let t = Temp::new("integrity-concurrent");
    let dir = t.0.join("out");
    for round in 0..10 {
        let results: Vec<_> = std::thread::scope(|s| {
            let handles: Vec<_> = (0..6)
                .map(|k| {
                    let dir = &dir;
                    s.spawn(move || write_folder(dir, &report(&format!("{round}-{k}")), false))
                })
                .collect();
            handles.into_iter().map(|h| h.join().unwrap()).collect()
        });
        for r in &results {
            assert!(r.is_ok(), "round {round}: {r:?}");
        }
        assert_eq!(names(&t.0), vec!["out".to_string()], "round {round}");
        let tag = std::fs::read_to_string(dir.join("modes.csv")).unwrap();
        let json = std::fs::read_to_string(dir.join("report.json")).unwrap();
        assert_eq!(json, format!("{{\"tag\": \"{tag}\"}}"), "files of two writers mixed");
    }
    // Two processes at once.
    let spawn = || {
        common::binary_command(
            ["sweep", &baseline(), "--wind", "0,1", "--out", dir.to_str().unwrap()],
            None,
        )
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap()
    };
    let (a, b) = (spawn(), spawn());
    for c in [a, b] {
        let o = c.wait_with_output().unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    }
    assert_eq!(names(&t.0), vec!["out".to_string()]);
}

#[test]
fn the_output_folder_is_never_missing_while_it_is_replaced() {
    let t = Temp::new("integrity-never-missing");
    let dir = t.0.join("out");
    write_folder(&dir, &report("first"), false).unwrap();
    let stop = std::sync::atomic::AtomicBool::new(false);
    let missing = std::thread::scope(|s| {
        let watcher = s.spawn(|| {
            let mut missing = 0usize;
            while !stop.load(std::sync::atomic::Ordering::Relaxed) {
                if std::fs::symlink_metadata(dir.join("report.json")).is_err() {
                    missing += 1;
                }
            }
            missing
        });
        for k in 0..300 {
            write_folder(&dir, &report(&k.to_string()), false).unwrap();
        }
        stop.store(true, std::sync::atomic::Ordering::Relaxed);
        watcher.join().unwrap()
    });
    assert_eq!(missing, 0, "report.json was missing {missing} times");
}

/// The PID of a process that has exited (and been reaped).
fn dead_pid() -> u32 {
    let mut c = Command::new("true").spawn().unwrap();
    let pid = c.id();
    c.wait().unwrap();
    pid
}

#[test]
fn stale_temporaries_of_dead_runs_are_removed_and_nothing_else() {
    let t = Temp::new("integrity-stale");
    let dir = t.0.join("out");
    write_folder(&dir, &report("first"), false).unwrap();
    let dead = dead_pid();
    let alive = std::process::id();
    let marked = |name: &str| {
        let d = t.0.join(name);
        std::fs::create_dir(&d).unwrap();
        std::fs::write(
            d.join(".aerostab-report"),
            std::fs::read(dir.join(".aerostab-report")).unwrap(),
        )
        .unwrap();
        std::fs::write(d.join("report.json"), "{}").unwrap();
    };
    marked(&format!(".out.tmp-{dead}"));
    marked(&format!(".out.old-{dead}"));
    marked(&format!(".other.old-{dead}"));
    std::fs::create_dir(t.0.join(format!(".empty.tmp-{dead}"))).unwrap();
    // Not the tool's, or not dead: kept.
    let kept_alive = format!(".alive.tmp-{alive}");
    marked(&kept_alive);
    let unmarked = format!(".out.tmp-{dead}0");
    std::fs::create_dir(t.0.join(&unmarked)).unwrap();
    std::fs::write(t.0.join(&unmarked).join("thesis.tex"), "keep").unwrap();
    let not_pattern = format!(".out.tmp-x{dead}");
    marked(&not_pattern);
    let file_tmp = format!(".out.tmp-{}1", dead);
    std::fs::write(t.0.join(&file_tmp), "a file").unwrap();
    write_folder(&dir, &report("second"), false).unwrap();
    let left = names(&t.0);
    for gone in [
        format!(".out.tmp-{dead}"),
        format!(".out.old-{dead}"),
        format!(".other.old-{dead}"),
        format!(".empty.tmp-{dead}"),
    ] {
        assert!(!left.contains(&gone), "{gone} was not cleaned: {left:?}");
    }
    for kept in [kept_alive, unmarked, not_pattern, file_tmp] {
        assert!(left.contains(&kept), "{kept} was deleted: {left:?}");
    }
    assert_eq!(std::fs::read_to_string(dir.join("modes.csv")).unwrap(), "second");
}

// Item 5: single files: links followed, FIFOs and devices written through, folders refused.

fn analyze_json(target: &Path, cwd: &Path) -> (i32, String, String) {
    aerostab(
        &[
            "analyze",
            &baseline(),
            "--wind",
            "1",
            "--json",
            target.to_str().unwrap(),
        ],
        cwd,
    )
}

#[test]
fn json_through_a_symbolic_link_keeps_the_link() {
    let t = Temp::new("integrity-jsonlink");
    let target = t.0.join("target.json");
    std::fs::write(&target, "old").unwrap();
    let link = t.0.join("link.json");
    std::os::unix::fs::symlink("target.json", &link).unwrap();
    let (code, _, err) = analyze_json(&link, &t.0);
    assert_eq!(code, 0, "{err}");
    assert!(std::fs::symlink_metadata(&link).unwrap().file_type().is_symlink());
    let v: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&target).unwrap()).unwrap();
    assert_eq!(v["wind_speed"], 1.0);
    // The matrix export too (its sidecar goes beside the name given).
    let npy_target = t.0.join("a-real.npy");
    std::fs::write(&npy_target, "old").unwrap();
    let npy_link = t.0.join("a.npy");
    std::os::unix::fs::symlink(&npy_target, &npy_link).unwrap();
    let (code, _, err) = aerostab(
        &[
            "analyze",
            &baseline(),
            "--wind",
            "1",
            "--export-matrix",
            npy_link.to_str().unwrap(),
        ],
        &t.0,
    );
    assert_eq!(code, 0, "{err}");
    assert!(std::fs::symlink_metadata(&npy_link).unwrap().file_type().is_symlink());
    assert!(std::fs::read(&npy_target).unwrap().starts_with(b"\x93NUMPY"));
    assert!(t.0.join("a.states.json").is_file());
}

#[test]
fn json_into_a_fifo_is_written_through_and_the_fifo_stays() {
    let t = Temp::new("integrity-fifo");
    let fifo = t.0.join("pipe");
    let c = std::ffi::CString::new(fifo.to_str().unwrap()).unwrap();
    // SAFETY: a NUL-terminated path.
    assert_eq!(unsafe { libc::mkfifo(c.as_ptr(), 0o600) }, 0);
    // Hold both ends, so that neither the run's open nor our reader blocks for ever,
    // whatever the implementation does.
    use std::os::unix::fs::OpenOptionsExt;
    let mut reader = std::fs::OpenOptions::new()
        .read(true)
        .custom_flags(libc::O_NONBLOCK)
        .open(&fifo)
        .unwrap();
    let writer = std::fs::OpenOptions::new().write(true).open(&fifo).unwrap();
    {
        use std::os::fd::AsRawFd;
        // SAFETY: fcntl on a descriptor we own: back to blocking reads.
        unsafe { libc::fcntl(reader.as_raw_fd(), libc::F_SETFL, 0) };
    }
    let read = std::thread::spawn(move || {
        let mut bytes = vec![];
        reader.read_to_end(&mut bytes).unwrap();
        bytes
    });
    let (code, _, err) = analyze_json(&fifo, &t.0);
    drop(writer);
    let bytes = read.join().unwrap();
    assert_eq!(code, 0, "{err}");
    assert!(std::fs::symlink_metadata(&fifo).unwrap().file_type().is_fifo());
    let v: serde_json::Value = serde_json::from_slice(&bytes).unwrap();
    assert_eq!(v["wind_speed"], 1.0);
    assert_eq!(names(&t.0), vec!["pipe".to_string()], "temporaries left");
}

#[test]
fn devices_are_written_through_and_folders_refused() {
    let t = Temp::new("integrity-devices");
    // Safe to run as root only because the implementation writes through: /dev/null
    // stays a character device, and nothing is created in /dev.
    let before = names(Path::new("/dev"));
    let (code, _, err) = analyze_json(Path::new("/dev/null"), &t.0);
    assert_eq!(code, 0, "{err}");
    assert!(std::fs::metadata("/dev/null").unwrap().file_type().is_char_device());
    let (code, _, err) = analyze_json(Path::new("/dev/full"), &t.0);
    assert_eq!(code, 1, "{err}");
    assert!(err.contains("/dev/full"), "{err}");
    assert!(std::fs::metadata("/dev/full").unwrap().file_type().is_char_device());
    let (code, out, err) = aerostab(
        &["analyze", &baseline(), "--wind", "1", "--export-matrix", "/dev/null"],
        &t.0,
    );
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("no names file"), "{out}");
    assert_eq!(names(Path::new("/dev")), before, "files appeared in /dev");
    // A folder is refused as bad input and left alone.
    let folder = t.0.join("folder");
    std::fs::create_dir(&folder).unwrap();
    std::fs::write(folder.join("keep"), "x").unwrap();
    let (code, _, err) = analyze_json(&folder, &t.0);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("is a folder"), "{err}");
    assert!(folder.join("keep").is_file());
}

// Item 11: stdout.

#[test]
fn a_stdout_that_cannot_be_written_fails_the_run() {
    let full = std::fs::OpenOptions::new().write(true).open("/dev/full").unwrap();
    let o = common::binary_command(["check", &baseline()], None)
        .stdout(full)
        .stderr(Stdio::piped())
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(err.contains("cannot write to stdout"), "{err}");
}

#[test]
fn a_closed_pipe_exits_1_with_a_short_message_and_no_panic() {
    let mut c = common::binary_command(["analyze", &baseline(), "--wind", "1"], None)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    drop(c.stdout.take());
    let o = c.wait_with_output().unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(err.contains("broken pipe") && !err.contains("panicked"), "{err}");
    assert_eq!(err.lines().count(), 1, "{err}");
}

/// Attack finding B5: `--out . --force` replaced the working directory, deleting the case
/// file it had just read. A folder holding the working directory or an input of the run is
/// never replaced, not even with `--force`.
#[test]
fn force_never_replaces_the_working_directory_or_an_input() {
    let t = Temp::new("integrity-protected");
    let case = t.0.join("case.json");
    std::fs::copy(baseline(), &case).unwrap();
    let (code, _, err) = aerostab(
        &["sweep", "case.json", "--wind", "0:2:1", "--out", ".", "--force"],
        &t.0,
    );
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("holds the working directory"), "{err}");
    assert!(case.is_file(), "the case file survives");
    let sub = t.0.join("sub");
    std::fs::create_dir(&sub).unwrap();
    std::fs::copy(baseline(), sub.join("case.json")).unwrap();
    let (code, _, err) = aerostab(
        &["sweep", "sub/case.json", "--wind", "0:2:1", "--out", "sub", "--force"],
        &t.0,
    );
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("this run read") || err.contains("case file"), "{err}");
    assert!(sub.join("case.json").is_file());
}

/// `--json` (and every single-file output) never overwrites the case file the run read,
/// by any path: the file keeps its bytes and the run exits 2 naming it.
#[test]
fn a_file_output_never_overwrites_the_case_it_read() {
    let tmp = Temp::new("json-onto-case");
    let case = tmp.0.join("case.json");
    std::fs::copy(baseline(), &case).unwrap();
    let before = std::fs::read(&case).unwrap();
    let link = tmp.0.join("link.json");
    std::os::unix::fs::symlink(&case, &link).unwrap();
    for target in [case.to_str().unwrap(), link.to_str().unwrap(), "./case.json"] {
        for flag in ["--json", "--export-matrix"] {
            let (code, _, err) = aerostab(&["analyze", "case.json", "--wind", "1", flag, target], &tmp.0);
            assert_eq!(code, 2, "{flag} {target}: {err}");
            assert!(err.contains("case file"), "{flag} {target}: {err}");
            assert_eq!(
                std::fs::read(&case).unwrap(),
                before,
                "{flag} {target} replaced the case"
            );
        }
    }
}
