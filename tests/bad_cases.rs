//! The bad-input corpus (`tests/bad_cases/`): every file (or argument) with the exit code
//! and message fragments it must produce. `expected.json` lists them; the case files were
//! made from the baseline with one fault each (`several-problems.json` has three, all of
//! which must be reported at once). Nothing may panic, and nothing may be written: every
//! command runs in a fresh temporary folder (`{tmp}` in an argument is that folder),
//! which must still be empty afterwards.

mod common;

use std::ffi::OsStr;

#[test]
fn every_bad_input_is_rejected_with_a_clear_message() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/bad_cases");
    let manifest: Vec<serde_json::Value> =
        serde_json::from_str(&std::fs::read_to_string(format!("{dir}/expected.json")).unwrap()).unwrap();
    assert!(manifest.len() >= 40, "corpus has {} entries", manifest.len());
    let tmp = std::env::temp_dir().join(format!("aerostab-bad-cases-{}", std::process::id()));
    std::fs::create_dir_all(&tmp).unwrap();
    let tmp_text = tmp.to_str().unwrap().to_string();
    let mut failures = vec![];
    for entry in &manifest {
        let file = format!("{dir}/{}", entry["file"].as_str().unwrap());
        let command: Vec<&str> = entry["command"]
            .as_array()
            .unwrap()
            .iter()
            .map(|v| v.as_str().unwrap())
            .collect();
        let args: Vec<String> = entry["args"]
            .as_array()
            .unwrap()
            .iter()
            .map(|v| v.as_str().unwrap().replace("{tmp}", &tmp_text))
            .collect();
        let mut argv: Vec<&OsStr> = vec![OsStr::new(command[0]), file.as_ref()];
        argv.extend(command[1..].iter().map(OsStr::new));
        argv.extend(args.iter().map(OsStr::new));
        let out = common::run_binary_output(argv, Some(&tmp));
        let stderr = String::from_utf8_lossy(&out.stderr);
        let code = out.status.code().unwrap_or(-1);
        let expected = entry["exit"].as_i64().unwrap() as i32;
        let missing: Vec<&str> = entry["fragments"]
            .as_array()
            .unwrap()
            .iter()
            .map(|f| f.as_str().unwrap())
            .filter(|f| !stderr.contains(f))
            .collect();
        if code != expected || !missing.is_empty() || stderr.contains("panicked") {
            failures.push(format!(
                "{file} {command:?} {args:?}: exit {code} (want {expected}), missing {missing:?}\n  {stderr}"
            ));
        }
    }
    let written: Vec<_> = std::fs::read_dir(&tmp).unwrap().map(|e| e.unwrap().path()).collect();
    std::fs::remove_dir_all(&tmp).unwrap();
    assert!(written.is_empty(), "bad inputs wrote {written:?}");
    assert!(
        failures.is_empty(),
        "{} of {} bad inputs mishandled:\n{}",
        failures.len(),
        manifest.len(),
        failures.join("\n")
    );
}
