//! The sweep report page in a real browser: headless Chromium (Debian package
//! `chromium`, installed by `.ci/run`) opens `index.html` from disk. Ignored by default
//! because it needs the browser: `cargo test --release --test browser -- --ignored`.

mod common;

use std::path::{Path, PathBuf};
use std::process::Command;

use aerostab::report::folder::write_folder;
use aerostab::report::sweep_files::sweep_files;
use aerostab::report::sweep_json::SweepReport;
use aerostab::sweep::{default_speeds, run_sweep};

fn chromium() -> PathBuf {
    for name in ["chromium", "chromium-browser", "google-chrome"] {
        if let Ok(out) = Command::new("which").arg(name).output() {
            if out.status.success() {
                return PathBuf::from(String::from_utf8_lossy(&out.stdout).trim());
            }
        }
    }
    panic!("no chromium on PATH: `apt-get install chromium` (this test is run by .ci/run)");
}

fn headless(browser: &Path, profile: &Path, args: &[String]) -> (String, String) {
    let out = Command::new(browser)
        .args([
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--disable-quic",
            "--no-first-run",
            "--disable-background-networking",
            "--disable-component-update",
            "--disable-sync",
            "--enable-logging=stderr",
            "--v=0",
        ])
        .arg(format!("--user-data-dir={}", profile.display()))
        .args(args)
        .output()
        .expect("chromium runs");
    (
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
#[ignore = "needs Debian's chromium (installed and run by .ci/run)"]
fn the_report_page_loads_every_plot_in_headless_chromium() {
    let browser = chromium();
    let dir = std::env::temp_dir().join(format!("aerostab-browser-{}", std::process::id()));
    let report_dir = dir.join("baseline");
    let (case, model) = common::baseline(&[]);
    let sweep = run_sweep(&model, &default_speeds(), &case.settings);
    let report = SweepReport::new(&case, &sweep);
    write_folder(&report_dir, &sweep_files(&report, false).unwrap(), false).unwrap();
    let page = report_dir.join("index.html");

    // A test copy of the page with a probe script (the report itself has no JavaScript):
    // every inlined SVG figure must be laid out with a non-zero size, and no image may fail.
    let probe = "<script>window.addEventListener('load',function(){var s=Array.prototype.slice.call(document.querySelectorAll('figure svg'));\
var bad=s.filter(function(x){var r=x.getBoundingClientRect();return !(r.width>0&&r.height>0);}).length;\
var img=Array.prototype.slice.call(document.images).filter(function(x){return !(x.complete&&x.naturalWidth>0);}).length;\
document.title='PROBE svgs='+s.length+' failed='+(bad+img);});</script></body>";
    let html = std::fs::read_to_string(&page).unwrap();
    let probed = report_dir.join("probe.html");
    std::fs::write(&probed, html.replace("</body>", probe)).unwrap();
    let (dom, log) = headless(
        &browser,
        &dir.join("profile-probe"),
        &[
            "--virtual-time-budget=10000".into(),
            "--dump-dom".into(),
            format!("file://{}", probed.display()),
        ],
    );
    let title = dom
        .split("<title>")
        .nth(1)
        .and_then(|t| t.split("</title>").next())
        .unwrap_or("");
    assert!(title.starts_with("PROBE svgs=6 failed=0"), "probe: {title}\n{log}");

    // The page itself: no failed resource in the browser log, and a screenshot to look at.
    let shot = dir.join("index.png");
    let (_, log) = headless(
        &browser,
        &dir.join("profile-shot"),
        &[
            "--window-size=1280,6000".into(),
            format!("--screenshot={}", shot.display()),
            format!("file://{}", page.display()),
        ],
    );
    assert!(
        !log.contains("Failed to load resource") && !log.contains("ERR_FILE_NOT_FOUND"),
        "{log}"
    );
    let size = std::fs::metadata(&shot).map(|m| m.len()).unwrap_or(0);
    assert!(size > 10_000, "screenshot {} is {size} bytes\n{log}", shot.display());
    println!("screenshot: {}", shot.display());
}
