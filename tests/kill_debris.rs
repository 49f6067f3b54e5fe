//! What runs killed with `kill -9` leave behind is cleaned by the next run (issue 15's kill
//! attack): a single file's temporaries `.<file>.tmp-<PID>` of dead runs are removed by the
//! next write of that same file (`report::write`), nothing else beside it; a report folder
//! whose deletion was interrupted still carries its marker (deleted last,
//! `report::folder`) and the next folder write removes it.

use std::path::{Path, PathBuf};
use std::process::Command;

use aerostab::report::folder::write_folder;
use aerostab::report::write::write_atomic;

struct Temp(PathBuf);

impl Temp {
    fn new(tag: &str) -> Self {
        let p = std::env::temp_dir().join(format!("aerostab-{tag}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&p);
        std::fs::create_dir_all(&p).unwrap();
        Self(p)
    }
}

impl Drop for Temp {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

/// A PID that is certainly dead: a child that has been waited for.
fn dead_pid() -> u32 {
    let mut c = Command::new("true").spawn().unwrap();
    let pid = c.id();
    c.wait().unwrap();
    pid
}

fn names(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

#[test]
fn a_files_dead_temporaries_go_with_its_next_write_and_nothing_else() {
    let t = Temp::new("debris-file");
    let target = t.0.join("m.json");
    let dead = dead_pid();
    let write = |name: &str| std::fs::write(t.0.join(name), "partial").unwrap();
    let gone = [format!(".m.json.tmp-{dead}")];
    let kept = [
        ".m.json.tmp-1".to_string(),       // PID 1 is alive: its write may be under way
        format!(".other.json.tmp-{dead}"), // another file's: its own next write removes it
        format!(".m.json.tmp-{dead}x"),    // not the pattern
        format!(".m.json.tmp-x{dead}"),
        format!("m.json.tmp-{dead}"),
    ];
    for n in gone.iter().chain(&kept) {
        write(n);
    }
    // A folder of the pattern is not a file's temporary.
    let folder = format!(".m.json.tmp-{}", dead_pid());
    std::fs::create_dir(t.0.join(&folder)).unwrap();
    write_atomic(&target, b"{\"new\": true}").unwrap();
    let left = names(&t.0);
    for n in &gone {
        assert!(!left.contains(n), "{n} was not cleaned: {left:?}");
    }
    for n in kept.iter().chain([&folder]) {
        assert!(left.contains(n), "{n} was deleted: {left:?}");
    }
    assert_eq!(std::fs::read_to_string(&target).unwrap(), "{\"new\": true}");
}

#[test]
fn an_interrupted_deletion_of_a_previous_report_is_finished_by_the_next_run() {
    let t = Temp::new("debris-folder");
    let dir = t.0.join("out");
    let files = |tag: &str| {
        vec![
            ("a.json".to_string(), tag.as_bytes().to_vec()),
            ("b.csv".to_string(), tag.as_bytes().to_vec()),
        ]
    };
    write_folder(&dir, &files("first"), false).unwrap();
    // A run killed while deleting its swapped-out previous report, marker last: the marker
    // and some of the files it lists remain.
    let dead = dead_pid();
    let debris = t.0.join(format!(".out.tmp-{dead}"));
    std::fs::create_dir(&debris).unwrap();
    std::fs::copy(dir.join(".aerostab-report"), debris.join(".aerostab-report")).unwrap();
    std::fs::write(debris.join("b.csv"), "old").unwrap();
    write_folder(&dir, &files("second"), false).unwrap();
    assert_eq!(names(&t.0), vec!["out".to_string()], "only the report is left");
    assert_eq!(names(&dir), vec![".aerostab-report", "a.json", "b.csv"]);
    assert_eq!(std::fs::read_to_string(dir.join("a.json")).unwrap(), "second");
}
