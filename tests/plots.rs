//! The report plots show the answer (issue 11, "Plots that show the answer"): structure read
//! from the SVG with roxmltree — data areas (filled with `DATA_AREA_FILL`), legend boxes
//! (`LEGEND_FILL` with a frame), shaded unstable regions (`UNSTABLE_FILL`), markers and text.

mod common;

use aerostab::report::plot::{hex, DATA_AREA_FILL, LEGEND_FILL, UNSTABLE_FILL};
use common::{case_path, run_binary, TempDir};

use common::svg::{attr, rects, Box4};

/// The σ > 0 shade's right edge against the zoom frame's [px]: it runs to the frame, drawn
/// inside its stroke on the whole-pixel grid. Measured 1.0 px (1629 against 1630).
const FRAME_EDGE_PX: f64 = 1.0;

/// The unstable band's ends read back from the damping plot [m/s] against README's
/// 1.37–3.34 m/s: the pixel grid (one pixel is 20 m/s over the panel width, a few
/// hundredths of m/s) plus the bisection's 0.01 m/s, a few pixels in all. Measured
/// 1.355–3.318 m/s.
const BAND_EDGE: f64 = 0.1;

/// log10 of a parsed tick label against the nearest integer: a label such as "0.01" parsed
/// and logged in f64 is a decade to a few ε. Measured exactly 0.
const DECADE_LOG10: f64 = 1e-9;

fn circles(svg: &str, fill: &str) -> Vec<(f64, f64)> {
    let doc = roxmltree::Document::parse(svg).unwrap();
    doc.descendants()
        .filter(|n| n.has_tag_name("circle") && n.attribute("fill") == Some(fill))
        .map(|n| (attr(&n, "cx"), attr(&n, "cy")))
        .collect()
}

/// (text, estimated box) of every unrotated text: width 0.55 × font size per character.
fn texts(svg: &str) -> Vec<(String, Box4)> {
    let doc = roxmltree::Document::parse(svg).unwrap();
    doc.descendants()
        .filter(|n| n.has_tag_name("text") && n.attribute("transform").is_none())
        .map(|n| {
            let s: String = n.text().unwrap_or("").trim().to_string();
            let fs = attr(&n, "font-size");
            let w = 0.55 * fs * s.chars().count() as f64;
            let (x, y) = (attr(&n, "x"), attr(&n, "y"));
            let left = match n.attribute("text-anchor") {
                Some("middle") => x - w / 2.0,
                Some("end") => x - w,
                _ => x,
            };
            let top = match n.attribute("dy") {
                Some("0.76em") => y,
                Some("0.5ex") => y - 0.5 * fs,
                Some("-0.5ex") => y - fs,
                _ => y - 0.8 * fs,
            };
            (s, (left, top, left + w, top + 0.9 * fs))
        })
        .collect()
}

fn meets(a: &Box4, b: &Box4) -> bool {
    a.0 < b.2 && b.0 < a.2 && a.1 < b.3 && b.1 < a.3
}

fn contains(a: &Box4, p: (f64, f64)) -> bool {
    p.0 >= a.0 && p.0 <= a.2 && p.1 >= a.1 && p.1 <= a.3
}

fn assert_no_text_overlap(svg: &str, what: &str) {
    let t: Vec<(String, Box4)> = texts(svg).into_iter().filter(|t| !t.0.trim().is_empty()).collect();
    for i in 0..t.len() {
        for j in i + 1..t.len() {
            assert!(
                !meets(&t[i].1, &t[j].1),
                "{what}: labels {:?} and {:?} overlap",
                t[i],
                t[j]
            );
        }
    }
}

fn assert_legends_outside(svg: &str, what: &str) {
    let data = rects(svg, &hex(&DATA_AREA_FILL));
    let legends = rects(svg, &hex(&LEGEND_FILL));
    assert!(!data.is_empty(), "{what}: no data area");
    assert!(!legends.is_empty(), "{what}: no legend box");
    for l in &legends {
        for d in &data {
            assert!(!meets(l, d), "{what}: legend {l:?} lies on data area {d:?}");
        }
    }
}

fn sweep(case: &str, extra: &[&str], dir: &TempDir) -> std::path::PathBuf {
    let out = dir.0.join("out");
    let case = case_path(case);
    let mut args = vec!["sweep", case.to_str().unwrap(), "--out", out.to_str().unwrap()];
    args.extend(extra);
    let (code, _, err) = run_binary(&args, None);
    assert_eq!(code, 0, "{err}");
    out
}

fn read(p: std::path::PathBuf) -> String {
    std::fs::read_to_string(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

#[test]
fn lateral_root_locus_zooms_on_the_unstable_pendulum() {
    let dir = TempDir::new("plots-rl");
    let out = sweep("tether-33m.json", &[], &dir);
    let svg = read(out.join("root-locus-lateral.svg"));
    let mut data = rects(&svg, &hex(&DATA_AREA_FILL));
    data.sort_by(|a, b| a.0.total_cmp(&b.0));
    assert_eq!(data.len(), 2, "two panels");
    let zoom = data[1];
    // Series order: by median ω_n; the pendulum (colour 0) is the slowest, roll is colour 2.
    let pendulum: Vec<(f64, f64)> = circles(&svg, "#1F77B4")
        .into_iter()
        .filter(|p| contains(&zoom, *p))
        .collect();
    let roll = circles(&svg, "#2CA02C")
        .into_iter()
        .filter(|p| contains(&zoom, *p))
        .count();
    assert!(pendulum.len() >= 10, "pendulum points in the zoom: {}", pendulum.len());
    assert_eq!(roll, 0, "the fast roll is outside the zoom");
    let (xs, ys): (Vec<f64>, Vec<f64>) = pendulum.iter().copied().unzip();
    let spread = |v: &[f64]| v.iter().copied().fold(f64::MIN, f64::max) - v.iter().copied().fold(f64::MAX, f64::min);
    let (w, h) = (zoom.2 - zoom.0, zoom.3 - zoom.1);
    assert!(
        spread(&xs) > 0.5 * w && spread(&ys) > 0.5 * h,
        "the branch fills the zoom"
    );
    // With margins: no point on the frame.
    for p in &pendulum {
        assert!(
            p.0 > zoom.0 + 0.05 * w && p.0 < zoom.2 - 0.05 * w && p.1 > zoom.1 + 0.05 * h && p.1 < zoom.3 - 0.05 * h
        );
    }
    // σ > 0 shaded in the zoom, and some pendulum points lie in the shaded half-plane.
    let shade: Vec<Box4> = rects(&svg, &hex(&UNSTABLE_FILL))
        .into_iter()
        .filter(|r| meets(r, &zoom))
        .collect();
    assert_eq!(shade.len(), 1);
    assert!((shade[0].2 - zoom.2).abs() <= FRAME_EDGE_PX && shade[0].0 > zoom.0);
    assert!(pendulum.iter().filter(|p| contains(&shade[0], **p)).count() >= 5);
}

#[test]
fn root_loci_labels_do_not_overlap_and_legends_are_outside() {
    let dir = TempDir::new("plots-rl-labels");
    let out = sweep("baseline.json", &[], &dir);
    for f in ["root-locus-longitudinal.svg", "root-locus-lateral.svg"] {
        let svg = read(out.join(f));
        assert_no_text_overlap(&svg, f);
        assert_legends_outside(&svg, f);
    }
}

#[test]
fn damping_and_period_plots_show_the_answer() {
    let dir = TempDir::new("plots-curves");
    let out = sweep("baseline.json", &["--all-modes"], &dir);
    let damping = read(out.join("damping.svg"));
    let period = read(out.join("period.svg"));
    let width = |svg: &str| {
        let doc = roxmltree::Document::parse(svg).unwrap();
        attr(&doc.root_element(), "width")
    };
    for (svg, what) in [(&damping, "damping.svg"), (&period, "period.svg")] {
        assert_legends_outside(svg, what);
        assert_no_text_overlap(svg, what);
        let w = width(svg);
        for (t, b) in texts(svg) {
            assert!(
                b.0 >= 0.0 && b.2 <= w,
                "{what}: label {t:?} is clipped at the edge ({b:?})"
            );
        }
        // --all-modes: (colour, marker) distinct per legend entry.
        let doc = roxmltree::Document::parse(svg).unwrap();
        for l in rects(svg, &hex(&LEGEND_FILL)) {
            let mut keys: Vec<(String, String)> = doc
                .descendants()
                .filter(|n| matches!(n.tag_name().name(), "circle" | "polygon" | "rect"))
                .filter(|n| {
                    n.attribute("fill")
                        .is_some_and(|f| f != hex(&LEGEND_FILL) && f != "none")
                })
                .filter(|n| {
                    let p = match n.tag_name().name() {
                        "circle" => (attr(n, "cx"), attr(n, "cy")),
                        "rect" => (attr(n, "x"), attr(n, "y")),
                        _ => {
                            let first = n
                                .attribute("points")
                                .unwrap()
                                .split_whitespace()
                                .next()
                                .unwrap()
                                .to_string();
                            let (x, y) = first.split_once(',').unwrap();
                            (x.parse().unwrap(), y.parse().unwrap())
                        }
                    };
                    contains(&l, p)
                })
                .map(|n| {
                    (
                        n.tag_name().name().to_string(),
                        n.attribute("fill").unwrap().to_string(),
                    )
                })
                .collect();
            let entries = keys.len();
            assert!(entries > 10, "{what}: all modes listed");
            keys.sort();
            keys.dedup();
            assert_eq!(keys.len(), entries, "{what}: a (colour, marker) pair is reused");
        }
    }
    // ζ < 0 and the unstable lateral pendulum's bisected range (1.37–3.34 m/s, as in
    // report.json) are shaded; within 0.1 m/s, about two pixels (the grid's zero crossings
    // gave 1.68–3.27).
    let mut data = rects(&damping, &hex(&DATA_AREA_FILL));
    data.sort_by(|a, b| a.0.total_cmp(&b.0));
    let lateral = data[1];
    let px_per_ms = (lateral.2 - lateral.0) / 20.0;
    let bands: Vec<Box4> = rects(&damping, &hex(&UNSTABLE_FILL))
        .into_iter()
        .filter(|r| meets(r, &lateral) && (r.3 - r.1) > 0.9 * (lateral.3 - lateral.1))
        .collect();
    assert_eq!(bands.len(), 1, "one unstable band in the lateral panel");
    let from = (bands[0].0 - lateral.0) / px_per_ms;
    let to = (bands[0].2 - lateral.0) / px_per_ms;
    assert!(
        (from - 1.37).abs() < BAND_EDGE && (to - 3.34).abs() < BAND_EDGE,
        "band {from}–{to} m/s"
    );
    // Period on a log axis: the y tick labels are decades.
    let doc = roxmltree::Document::parse(&period).unwrap();
    let y_ticks: Vec<f64> = doc
        .descendants()
        .filter(|n| {
            n.has_tag_name("text") && n.attribute("text-anchor") == Some("end") && n.attribute("dy") == Some("0.5ex")
        })
        .filter_map(|n| n.text().and_then(|t| t.trim().parse::<f64>().ok()))
        .collect();
    assert!(y_ticks.len() >= 4, "{y_ticks:?}");
    for v in &y_ticks {
        let e = v.log10();
        assert!((e - e.round()).abs() < DECADE_LOG10, "tick {v} is not a decade");
    }
}

#[test]
fn response_tick_labels_are_distinct_and_legend_is_off_the_curves() {
    let dir = TempDir::new("plots-response");
    let out = dir.0.join("out");
    let case = case_path("baseline.json");
    let args = [
        "simulate",
        case.to_str().unwrap(),
        "--wind",
        "2",
        "--perturb",
        "y=0.05",
        "--duration",
        "1500",
        "--interval",
        "0.5",
        "--out",
        out.to_str().unwrap(),
    ];
    let (code, _, err) = run_binary(&args, None);
    assert_eq!(code, 0, "{err}");
    let svg = read(out.join("response.svg"));
    assert_legends_outside(&svg, "response.svg");
    assert_eq!(rects(&svg, &hex(&DATA_AREA_FILL)).len(), 6);
    // Y tick labels per panel (grouped by their x position): consecutive labels differ.
    let doc = roxmltree::Document::parse(&svg).unwrap();
    let mut by_x: std::collections::BTreeMap<i64, Vec<String>> = Default::default();
    for n in doc.descendants().filter(|n| {
        n.has_tag_name("text") && n.attribute("text-anchor") == Some("end") && n.attribute("dy") == Some("0.5ex")
    }) {
        let key = (attr(&n, "x") as i64, attr(&n, "y") as i64 / 320);
        by_x.entry(key.0 * 10 + key.1)
            .or_default()
            .push(n.text().unwrap_or("").trim().to_string());
    }
    assert_eq!(by_x.len(), 6, "six panels of y ticks");
    for labels in by_x.values() {
        assert!(labels.len() >= 3, "{labels:?}");
        let mut d = labels.clone();
        d.sort();
        d.dedup();
        assert_eq!(d.len(), labels.len(), "repeated tick labels {labels:?}");
    }
}
