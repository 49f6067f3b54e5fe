//! The gust-response report (issue 14): the spectra plots (`src/report/plot/spectra.rs`)
//! and the folder of `aerostab response --out` (`src/report/response_files.rs`).

mod common;

use aerostab::analysis::{analyze, Analysis};
use aerostab::model::{load_case, Provenance};
use aerostab::report::plot::spectra::{self, grid, Spectra, MARKER_COLOR, MARKER_SHARE, MAX_POINTS};
use aerostab::report::plot::{hex, DATA_AREA_FILL, LEGEND_FILL};
use aerostab::report::response_files::{response_files, FILES};
use aerostab::response::{respond, Response, Status};
use aerostab::trim::system::model_of;
use common::svg::{rects, Box4};
use common::{run_binary, TempDir};

fn response(name: &str, wind: f64) -> (aerostab::model::Case, Analysis, Response) {
    let case = load_case(&common::case_path(name), &[]).expect("case loads");
    let model = model_of(&case).expect("model builds");
    let a = analyze(&model, wind, &case.settings).expect("analysis");
    let r = respond(&case, &model, &a).expect("response");
    (case, a, r)
}

fn trapezoid(f: &[f64], s: &[f64]) -> f64 {
    f.windows(2)
        .zip(s.windows(2))
        .map(|(f, s)| 0.5 * (f[1] - f[0]) * (s[0] + s[1]))
        .sum()
}

/// The per-Hz PSD on the plotted grid integrates (trapezoid) to every output's rms² to
/// 2 %, on the single tether and on a network. What the grid leaves out is its two tails:
/// below its first point (1e-3 × the slowest mode that matters) the PSD is flat, so the
/// missing part is S(f₀)·f₀ (measured up to 0.6 %, set B's payload, whose slow modes and
/// long τ = L/V put more of the variance low); above its last (10 × the fastest) a PSD
/// falls at least as f⁻², its tail at most S(f_N)·f_N (1.4 % for the sideslip and fin 1's
/// angle, which read the lateral gust v directly, Dryden's v spectrum falling as f⁻² only;
/// ~0 for the mechanical outputs). With both tails added back the integral matches to
/// 0.3 % (measured ≤ 0.03 %: the trapezoid on the 3.9 %-spaced base and the ζω_n/4
/// refinement at the light poles is that accurate).
#[test]
fn the_psd_integrates_to_the_variance() {
    for (name, wind) in [("baseline.json", 10.0), ("lar-b-symmetric.json", 6.0)] {
        let (_, a, r) = response(name, wind);
        let s = spectra::spectra(&r, &a).expect("a stationary response has spectra");
        assert!(s.frequencies.len() <= MAX_POINTS);
        assert!(s.frequencies.windows(2).all(|w| w[1] > w[0]));
        let f = &s.frequencies;
        let n = f.len();
        let mut worst = (0.0_f64, String::new());
        for (o, stat) in s.outputs.iter().zip(&r.outputs) {
            assert_eq!(o.name, stat.name);
            let integral = trapezoid(f, &o.psd);
            let variance = stat.rms * stat.rms;
            let e = (integral - variance).abs() / variance;
            if e > worst.0 {
                worst = (e, o.name.clone());
            }
            assert!(e < 0.02, "{name} {}: ∫S df = {integral} vs rms² = {variance}", o.name);
            let tails = o.psd[0] * f[0] + o.psd[n - 1] * f[n - 1];
            let corrected = (integral + tails - variance).abs() / variance;
            assert!(corrected < 0.003, "{name} {}: with the tails {corrected}", o.name);
        }
        println!("{name}: worst {:.3} % ({})", 100.0 * worst.0, worst.1);
    }
}

/// The grid holds ζω_n/4-spaced points over ω_n ± 4ζω_n at a light pole, spans 1e-3 × the
/// slowest to 10 × the fastest pole, and never exceeds its cap, even with many poles.
#[test]
fn the_grid_refines_at_light_poles() {
    let w = grid(&[(0.2, Some(0.3)), (2.0, Some(0.01))], &[]);
    assert!((w[0] - 2e-4).abs() < 1e-12 && (w.last().unwrap() - 20.0).abs() < 1e-9);
    let near: Vec<f64> = w.iter().copied().filter(|x| (x - 2.0).abs() <= 0.08 + 1e-12).collect();
    assert!(near.len() >= 33, "{near:?}");
    assert!(near.windows(2).all(|p| p[1] - p[0] <= 0.25 * 0.02 + 1e-12));
    let many: Vec<(f64, Option<f64>)> = (1..200).map(|k| (0.1 * k as f64, Some(0.02))).collect();
    let w = grid(&many, &[0.03]);
    assert!(w.len() <= MAX_POINTS && w.len() > 300, "{}", w.len());
    assert!(w[0] <= 1e-4 * (1.0 + 1e-12), "{}", w[0]);
}

/// The data areas of a plot ([`DATA_AREA_FILL`] boxes) and that its legends lie beside them.
fn check_conventions(svg: &str, panels: usize) -> Vec<Box4> {
    roxmltree::Document::parse(svg).expect("the SVG parses");
    let areas = rects(svg, &hex(&DATA_AREA_FILL));
    assert_eq!(areas.len(), panels, "one data area per panel");
    let legends = rects(svg, &hex(&LEGEND_FILL));
    assert_eq!(legends.len(), panels, "one legend per panel");
    for l in &legends {
        for d in &areas {
            let meets = l.0 < d.2 && d.0 < l.2 && l.1 < d.3 && d.1 < l.3;
            assert!(!meets, "legend {l:?} on data area {d:?}");
        }
    }
    areas
}

/// The text of every `<text>` element.
fn texts(svg: &str) -> Vec<String> {
    let doc = roxmltree::Document::parse(svg).unwrap();
    doc.descendants()
        .filter(|n| n.has_tag_name("text"))
        .map(|n| n.text().unwrap_or("").trim().to_string())
        .collect()
}

/// The x of every vertical grey mode line, with its data area.
fn mode_lines(svg: &str) -> Vec<f64> {
    let doc = roxmltree::Document::parse(svg).unwrap();
    doc.descendants()
        .filter(|n| n.has_tag_name("polyline") && n.attribute("stroke") == Some(hex(&MARKER_COLOR).as_str()))
        .filter_map(|n| {
            let pts: Vec<(f64, f64)> = n
                .attribute("points")?
                .split_whitespace()
                .filter_map(|p| p.split_once(',').map(|(x, y)| (x.parse().unwrap(), y.parse().unwrap())))
                .collect();
            (pts.len() == 2 && pts[0].0 == pts[1].0 && pts[0].1 != pts[1].1).then_some(pts[0].0)
        })
        .collect()
}

/// Both SVGs parse, keep the conventions (a data-area fill per panel, legends off them), and
/// the PSD plot marks with a labelled vertical line, inside its panel, every mode carrying
/// ≥ 5 % of the variance of one of the panel's outputs — the single tether's two pendulums
/// told apart by their blocks.
#[test]
fn the_plots_mark_the_dominant_modes() {
    for (name, wind) in [("baseline.json", 10.0), ("lar-b-symmetric.json", 6.0)] {
        let (case, a, r) = response(name, wind);
        let s: Spectra = spectra::spectra(&r, &a).unwrap();
        let psd = spectra::draw_psd("psd", &s).expect("draws");
        let transfer = spectra::draw_transfer("transfer", &s).expect("draws");
        let areas = check_conventions(&psd, s.panels.len());
        check_conventions(&transfer, s.transfers.len());
        let labels = texts(&psd);
        let lines = mode_lines(&psd);
        let mut marked = 0;
        for p in &s.panels {
            for &k in &p.outputs {
                for share in r.outputs[k].shares.iter().filter(|x| x.fraction.abs() >= MARKER_SHARE) {
                    if share.block.is_none() {
                        continue;
                    }
                    assert!(
                        p.markers.iter().any(|m| m.label.starts_with(&share.mode)),
                        "{name}: panel {} has no marker for {} ({:.0} % of {})",
                        p.title,
                        share.mode,
                        100.0 * share.fraction,
                        r.outputs[k].name
                    );
                }
            }
            for m in &p.markers {
                assert!(labels.contains(&m.label), "{name}: label {} not drawn", m.label);
            }
            marked += p.markers.len();
        }
        assert!(marked > 0);
        assert_eq!(lines.len(), marked, "{name}: one line per marker");
        assert!(lines.iter().all(|x| areas.iter().any(|d| *x >= d.0 && *x <= d.2)));
        if case.network.is_none() {
            let all: Vec<&str> = s
                .panels
                .iter()
                .flat_map(|p| p.markers.iter().map(|m| m.label.as_str()))
                .collect();
            assert!(
                all.contains(&"pendulum (lateral)") && all.contains(&"pendulum (longitudinal)"),
                "{all:?}"
            );
        }
        // The transfer plot: u, v, w at each body station.
        let stations = if case.network.is_some() { 2 } else { 1 };
        assert!(s.transfers.iter().all(|t| t.curves.len() == 3 * stations));
    }
}

/// The files in a report folder, the marker left out.
fn listing(dir: &std::path::Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n != ".aerostab-report")
        .collect();
    names.sort();
    names
}

/// `response --out DIR` writes exactly the five files; the page is self-contained (no
/// script, no URL, both SVGs inlined) and carries the rms table with units and the shares;
/// the JSON and CSV are the other reports' bytes; a folder that is not a report is refused
/// (exit 2) and left alone.
#[test]
fn the_folder_holds_the_report() {
    let tmp = TempDir::new("response-report");
    let dir = tmp.path("out");
    let case = common::case_path("baseline.json");
    let case = case.to_str().unwrap();
    let json = tmp.path("r.json");
    let csv = tmp.path("r.csv");
    let (code, out, err) = run_binary(
        &[
            "response", case, "--wind", "10", "--out", &dir, "--json", &json, "--csv", &csv,
        ],
        None,
    );
    assert_eq!(code, 0, "{out}\n{err}");
    let mut expected: Vec<String> = FILES.iter().map(|s| s.to_string()).collect();
    expected.sort();
    assert_eq!(listing(std::path::Path::new(&dir)), expected);
    let read = |f: &str| std::fs::read_to_string(std::path::Path::new(&dir).join(f)).unwrap();
    let page = read("index.html");
    assert!(!page.contains("<script") && !page.contains("http://") && !page.contains("https://"));
    assert_eq!(page.matches("<svg").count(), 2);
    for needle in [
        "aerostat.x",
        "tether.top_tension",
        "<th>rms</th>",
        "pendulum",
        "station",
        "dryden",
    ] {
        assert!(page.contains(needle), "page lacks {needle}");
    }
    assert!(
        page.contains("<td>N</td>") && page.contains("<td>deg</td>"),
        "units in the table"
    );
    assert_eq!(read("outputs.csv"), std::fs::read_to_string(&csv).unwrap());
    let folder_json: serde_json::Value = serde_json::from_str(&read("response.json")).unwrap();
    let file_json: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    assert_eq!(folder_json, file_json);
    // Run again: the report is replaced. A user's folder is refused.
    assert_eq!(
        run_binary(&["response", case, "--wind", "10", "--out", &dir], None).0,
        0
    );
    let user = tmp.path("mine");
    std::fs::create_dir_all(&user).unwrap();
    std::fs::write(std::path::Path::new(&user).join("notes.txt"), "keep").unwrap();
    let (code, _, err) = run_binary(&["response", case, "--wind", "10", "--out", &user], None);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("does not look like an aerostab report"), "{err}");
    assert_eq!(listing(std::path::Path::new(&user)), vec!["notes.txt".to_string()]);
}

/// An unstable point (tether-100m at 6 m/s: the lateral pendulum) gets a page that says so
/// with the status message and draws no spectra; the command still exits 1. At U = 0 the
/// page says there is no turbulence.
#[test]
fn a_point_without_statistics_says_so() {
    let (case, a, r) = response("tether-100m.json", 6.0);
    assert!(matches!(r.status, Status::NotStationary { .. }));
    let message = r.status.message(6.0).unwrap();
    let files = response_files(&case, &Provenance::in_memory(), &a, &r).expect("files");
    let names: Vec<&str> = files.iter().map(|f| f.0.as_str()).collect();
    assert_eq!(names, ["index.html", "response.json", "outputs.csv"]);
    let page = String::from_utf8(files[0].1.clone()).unwrap();
    assert!(page.contains(&message), "{page}");
    assert!(!page.contains("<svg"));
    let tmp = TempDir::new("response-unstable");
    let dir = tmp.path("out");
    let path = common::case_path("tether-100m.json");
    let (code, _, err) = run_binary(
        &["response", path.to_str().unwrap(), "--wind", "6", "--out", &dir],
        None,
    );
    assert_eq!(code, 1, "{err}");
    assert_eq!(
        listing(std::path::Path::new(&dir)),
        ["index.html", "outputs.csv", "response.json"]
    );
    let (case, a, calm) = response("baseline.json", 0.0);
    let files = response_files(&case, &Provenance::in_memory(), &a, &calm).unwrap();
    let page = String::from_utf8(files[0].1.clone()).unwrap();
    assert!(page.contains("no turbulence at U = 0 m/s"), "{page}");
    assert_eq!(files.len(), 3);
}

/// The polylines of the first line of the first panel of an rms plot (series colour 0,
/// inside the first data area: the legend's samples are outside it).
fn first_series_pieces(svg: &str) -> usize {
    let area = rects(svg, &hex(&DATA_AREA_FILL))[0];
    let stroke = hex(&aerostab::report::plot::color(0));
    let doc = roxmltree::Document::parse(svg).unwrap();
    doc.descendants()
        .filter(|n| n.has_tag_name("polyline") && n.attribute("stroke") == Some(stroke.as_str()))
        .filter(|n| {
            n.attribute("points").is_some_and(|p| {
                p.split_whitespace().all(|xy| {
                    let (x, y) = xy.split_once(',').unwrap();
                    let (x, y): (f64, f64) = (x.parse().unwrap(), y.parse().unwrap());
                    x >= area.0 && x <= area.2 && y >= area.1 && y <= area.3
                })
            })
        })
        .count()
}

/// `sweep --response`'s rms plot breaks every line at a speed without a stationary
/// response: with the middle one of five speeds unstable, the first series is two pieces
/// (one without it), and the speed is shaded ([`UNSTABLE_FILL`]) with a legend entry; the
/// bands run halfway to the neighbouring speeds.
#[test]
fn the_rms_plot_breaks_at_an_unstable_speed() {
    use aerostab::linearize::BlockKind;
    use aerostab::modes::Stability;
    use aerostab::report::plot::UNSTABLE_FILL;
    use aerostab::report::response_sweep::{missing_bands, rms_plot};
    use aerostab::sweep::responses::SweepResponse;
    let (_, _, r) = response("baseline.json", 10.0);
    let at = |u: f64, unstable: bool| {
        let mut r = r.clone();
        r.wind_speed = u;
        for o in &mut r.outputs {
            o.rms *= u / 10.0;
        }
        if unstable {
            r.status = Status::NotStationary {
                mode: "pendulum".into(),
                block: BlockKind::Lateral,
                stability: Stability::Unstable,
                sigma: 0.01,
                omega: 0.3,
            };
            r.outputs.clear();
            r.magnitudes.clear();
        }
        SweepResponse {
            wind_speed: u,
            response: Some(r),
            reason: None,
        }
    };
    let gapped: Vec<SweepResponse> = (6..=10).map(|u| at(u as f64, u == 8)).collect();
    let whole: Vec<SweepResponse> = (6..=10).map(|u| at(u as f64, false)).collect();
    let svg = rms_plot("gapped", &gapped).unwrap();
    assert_eq!(first_series_pieces(&svg), 2, "two pieces around the unstable speed");
    assert_eq!(first_series_pieces(&rms_plot("whole", &whole).unwrap()), 1);
    assert!(
        !rects(&svg, &hex(&UNSTABLE_FILL)).is_empty(),
        "the unstable speed is shaded"
    );
    assert!(texts(&svg).iter().any(|t| t == "no response: a mode not damped"));
    let bands = missing_bands(&gapped).unwrap();
    assert_eq!(bands.ranges, [(7.5, 8.5)]);
    assert!(missing_bands(&whole).is_none());
    // An unstable last speed, and a failed one beside it: one band, to the last speed.
    let mut end = whole.clone();
    end[3] = at(9.0, true);
    end[4].response = None;
    let bands = missing_bands(&end).unwrap();
    assert_eq!(bands.ranges, [(8.5, 10.0)]);
    assert_eq!(bands.label, "no response: unstable, or no trim");
}

/// `sweep --response --out DIR`: the sweep's page shows rms.svg (inlined, with its link),
/// and the folder holds it with response.json and response.csv.
#[test]
fn the_sweep_page_shows_the_rms_plot() {
    let tmp = TempDir::new("response-sweep-index");
    let dir = tmp.path("out");
    let case = common::case_path("baseline.json");
    let (code, out, err) = run_binary(
        &[
            "sweep",
            case.to_str().unwrap(),
            "--wind",
            "8,10",
            "--response",
            "--out",
            &dir,
        ],
        None,
    );
    assert_eq!(code, 0, "{out}\n{err}");
    let dir = std::path::Path::new(&dir);
    let files = listing(dir);
    for f in ["rms.svg", "response.json", "response.csv", "index.html"] {
        assert!(files.contains(&f.to_string()), "{files:?}");
    }
    let page = std::fs::read_to_string(dir.join("index.html")).unwrap();
    assert!(
        page.contains("id=\"fig-rms\"") && page.contains("href=\"rms.svg\""),
        "the page lacks rms.svg"
    );
    assert!(page.contains("Gust response against wind speed"));
}
