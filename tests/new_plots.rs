//! The plots an engineer expects (issue 11): Campbell diagram, trim against U, tether and
//! mode shapes, warnings and inlined SVGs on the sweep page; the scan's colour bar, robust
//! scale, units, × best design and open-ended ranges. Structure read from the SVG/HTML.

mod common;

use aerostab::linearize::BlockKind;
use aerostab::report::html::inline_svg;
use aerostab::report::plot::heatmap::{self, zeta_colour, Map, Scale};
use aerostab::report::plot::shapes::SweepShapes;
use aerostab::report::plot::{hex, DATA_AREA_FILL, LEGEND_FILL, UNSTABLE_FILL};
use aerostab::sweep::run_sweep;
use common::{case_path, run_binary, TempDir};

use common::svg::{rects, Box4};

/// The largest amplitude of a normalized shape against 1: the envelope is divided by its own
/// maximum, which then is exactly 1. Measured exactly 0.
const NORMALIZED_MAX: f64 = 1e-12;

/// Position along the tether (0 anchor, 1 top) of harmonic 1's largest amplitude against ½:
/// the chain's sin(π s) shape peaks mid-tether; ±0.2 is two node spacings at n = 10, room
/// for the aerostat's coupling to move it. Measured 0.5.
const HARMONIC_1_PEAK_POSITION: f64 = 0.2;

/// Harmonic 1's peak amplitude: the tether carries the normalized maximum (1), not the
/// aerostat. Measured 1.0.
const HARMONIC_1_PEAK_VALUE: f64 = 0.99;

/// Amplitudes of x, z and θ in a lateral mode: not states of the lateral block, so exactly
/// zero after the block split. Measured exactly 0 (roll at U = 5 m/s).
const NOT_IN_BLOCK: f64 = 1e-9;

fn texts(svg: &str) -> Vec<String> {
    let doc = roxmltree::Document::parse(svg).unwrap();
    doc.descendants()
        .filter(|n| n.has_tag_name("text"))
        .map(|n| n.text().unwrap_or("").trim().to_string())
        .collect()
}

fn meets(a: &Box4, b: &Box4) -> bool {
    a.0 < b.2 && b.0 < a.2 && a.1 < b.3 && b.1 < a.3
}

fn legends_outside(svg: &str, what: &str) {
    let data = rects(svg, &hex(&DATA_AREA_FILL));
    let legends = rects(svg, &hex(&LEGEND_FILL));
    assert!(!data.is_empty() && !legends.is_empty(), "{what}: data area and legend");
    for l in &legends {
        assert!(data.iter().all(|d| !meets(l, d)), "{what}: legend {l:?} on the data");
    }
}

fn read(p: std::path::PathBuf) -> String {
    std::fs::read_to_string(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

fn run(args: &[&str]) {
    let (code, _, err) = run_binary(args, None);
    assert_eq!(code, 0, "{err}");
}

#[test]
fn sweep_page_has_the_new_plots_inlined_and_the_warnings() {
    let dir = TempDir::new("new-plots-sweep");
    let out = dir.0.join("out");
    let case = case_path("baseline.json");
    // A weak tether: overload warnings at the high speeds (SF < 1).
    run(&[
        "sweep",
        case.to_str().unwrap(),
        "--wind",
        "0:20:5",
        "--set",
        "tether.break_strength=4000",
        "--out",
        out.to_str().unwrap(),
    ]);
    let files = [
        "root-locus-longitudinal.svg",
        "root-locus-lateral.svg",
        "damping.svg",
        "period.svg",
        "campbell.svg",
        "trim.svg",
        "tether-shapes.svg",
        "mode-shapes-longitudinal.svg",
        "mode-shapes-lateral.svg",
    ];
    let html = read(out.join("index.html"));
    // Self-contained: every SVG inlined (no <img>, no XML prolog), the files still written.
    assert!(!html.contains("<img") && !html.contains("<?xml") && !html.contains("http://"));
    assert_eq!(html.matches("<svg").count(), files.len());
    assert_eq!(html.matches("<figcaption>").count(), files.len());
    for f in files {
        let svg = read(out.join(f));
        roxmltree::Document::parse(&svg).unwrap();
        assert!(
            html.contains(&inline_svg(&svg, f.trim_end_matches(".svg"))),
            "{f} is not inlined"
        );
    }
    // Warnings near the top, with their kind, before the first figure.
    let w = html.find("Validity warnings").expect("a warnings section");
    assert!(w < html.find("<figure").unwrap());
    assert!(html[w..].contains("<code>overload</code>"));
    assert_eq!(html.matches("<code>overload</code>").count(), 2, "U = 15 and 20 m/s");

    // Campbell: ω_n on a log axis, legends outside.
    let campbell = read(out.join("campbell.svg"));
    assert!(texts(&campbell).iter().any(|t| t.contains("ω_n [rad/s]")));
    legends_outside(&campbell, "campbell");

    // Trim: six panels (x and z apart), SF = 1 and the region below shaded, the quantities with units.
    let trim = read(out.join("trim.svg"));
    assert_eq!(rects(&trim, &hex(&DATA_AREA_FILL)).len(), 6);
    assert_eq!(rects(&trim, &hex(&UNSTABLE_FILL)).len(), 1);
    let t = texts(&trim);
    for label in [
        "pitch θ [deg] (+ nose-down)",
        "blow-down [deg]",
        "top tension [N]",
        "SF = 1 (break)",
    ] {
        assert!(t.iter().any(|x| x == label), "trim: no `{label}`");
    }
    legends_outside(&trim, "trim");

    // Tether shapes: one legend row per speed, anchor and aerostat marked.
    let tether = texts(&read(out.join("tether-shapes.svg")));
    for u in [0, 5, 10, 15, 20] {
        assert!(tether.iter().any(|x| *x == format!("U = {u} m/s")));
    }
    assert!(tether.iter().any(|x| x == "anchor (ground point)"));
    assert!(tether.iter().any(|x| x == "aerostat c.m."));

    // Mode shapes: the named modes at the lowest, middle and highest speed.
    let lateral = texts(&read(out.join("mode-shapes-lateral.svg")));
    // The weathervane (yaw) root exists up to about 14 m/s in the baseline; above, the
    // classifier names no lateral mode `yaw` (the yaw motion is in `mixed:roll+yaw`).
    for (name, speeds) in [
        ("pendulum", [0, 10, 20].as_slice()),
        ("roll", &[0, 10, 20]),
        ("yaw", &[0, 10]),
    ] {
        for &u in speeds {
            let title = format!(", U = {u} m/s");
            assert!(
                lateral.iter().any(|x| x.contains(name) && x.ends_with(&title)),
                "lateral {name} at {u} m/s"
            );
        }
    }
}

#[test]
fn mode_shapes_are_the_physical_ones() {
    let (case, model) = common::baseline(&[]);
    let sweep = run_sweep(&model, &[0.0, 5.0, 10.0], &case.settings);
    let shapes = SweepShapes::of(&model, &sweep);
    assert_eq!(shapes.tethers.len(), 3);
    assert_eq!(shapes.mode_speeds, vec![0.0, 5.0, 10.0]);
    let n = model.tether().elements;
    for t in &shapes.tethers {
        assert_eq!(t.nodes.len(), n + 1);
        assert_eq!(t.nodes[0], (0.0, 0.0));
        // The aerostat floats above the attachment point, near the tether length up.
        assert!(t.aerostat.1 > t.nodes[n].1 && t.aerostat.1 > 0.9 * model.tether().length);
    }
    let shape = |block, name: &str, u: f64| {
        shapes
            .modes
            .iter()
            .find(|m| m.block == block && m.name == name && m.wind_speed == u)
            .unwrap_or_else(|| panic!("{name} at {u}"))
    };
    for m in &shapes.modes {
        let max = m.envelope.iter().map(|p| p.1).chain(m.aerostat).fold(0.0, f64::max);
        assert!((max - 1.0).abs() < NORMALIZED_MAX, "normalized: {max}");
        assert_eq!(m.envelope[0], (0.0, 0.0), "the anchor does not move");
    }
    // The pendulum swings the line about the anchor: amplitude grows along the tether.
    let p = shape(BlockKind::Longitudinal, "pendulum", 5.0);
    assert!(p.envelope.windows(2).all(|w| w[1].1 > w[0].1));
    assert!(p.envelope[n].1 > 0.9);
    // The first harmonic bulges in the middle of the tether, the aerostat nearly still.
    let h = shape(BlockKind::Lateral, "tether_harmonic_1", 5.0);
    let peak = h.envelope.iter().max_by(|a, b| a.1.total_cmp(&b.1)).unwrap();
    assert!(
        (peak.0 - 0.5).abs() <= HARMONIC_1_PEAK_POSITION && peak.1 > HARMONIC_1_PEAK_VALUE,
        "{peak:?}"
    );
    assert!(h.envelope[n].1 < 0.3 && h.aerostat.iter().all(|v| *v < 0.3));
    // Roll: the aerostat's roll dominates its motion; lateral modes have no x, z, θ.
    let r = shape(BlockKind::Lateral, "roll", 5.0);
    assert!(r.aerostat[3] > r.aerostat[0] && r.aerostat[3] > r.aerostat[5]);
    assert!(r.aerostat[0] < NOT_IN_BLOCK && r.aerostat[2] < NOT_IN_BLOCK && r.aerostat[4] < NOT_IN_BLOCK);
}

#[test]
fn scan_map_scale_is_robust_to_one_divergent_cell() {
    let xs = [1.0, 2.0, 3.0, 4.0, 5.0];
    let ys = [0.0, 1.0, 2.0, 3.0, 4.0];
    let mut cells: Vec<Vec<Option<f64>>> = (0..5)
        .map(|i| (0..5).map(|j| Some(0.01 + 0.002 * (5 * i + j) as f64)).collect())
        .collect();
    cells[0][0] = Some(-1.0);
    let svg = heatmap::draw(&Map {
        title: "t".into(),
        x_label: "x [m]".into(),
        y_label: "wind speed U [m/s]".into(),
        colour_label: "smallest ζ [–]".into(),
        xs: &xs,
        ys: &ys,
        cells: cells.clone(),
        boundary: vec![],
        best: Some((3.0, 2.0)),
    })
    .unwrap();
    let scale = Scale::robust(cells.iter().flatten().flatten().copied());
    assert!(scale.hi < 0.06, "{scale:?}");
    // The most damped cell is deep blue (not washed out by the −1 cell).
    let deep = zeta_colour(Some(0.058), scale);
    assert!(deep.0 < 60, "{deep:?}");
    assert!(!rects(&svg, &hex(&deep)).is_empty());
    let t = texts(&svg);
    assert!(t.iter().any(|x| x == "smallest ζ [–]"), "colour-bar title");
    assert!(t.iter().any(|x| x.starts_with("≥ ")) && t.iter().any(|x| x.starts_with("≤ ")));
    // The divergent cell and the top 5 % are marked as clipped.
    assert!(t.iter().filter(|x| *x == "≤").count() == 1);
    assert!(t.iter().any(|x| x == "≥"));
}

#[test]
fn one_parameter_scan_marks_the_best_and_words_open_ranges() {
    let dir = TempDir::new("new-plots-scan");
    let out = dir.0.join("out");
    let case = case_path("baseline.json");
    run(&[
        "scan",
        case.to_str().unwrap(),
        "--param",
        "aerostat.attachment.pitch_deg=-7:-5:1",
        "--wind",
        "0:2:1",
        "--out",
        out.to_str().unwrap(),
    ]);
    let map = read(out.join("stability-map.svg"));
    let t = texts(&map);
    assert!(t.iter().any(|x| x == "aerostat.attachment.pitch_deg [deg]"));
    assert!(t.iter().any(|x| x == "wind speed U [m/s]"));
    // × best design in the 1-D map: two crossing lines (black over white).
    let doc = roxmltree::Document::parse(&map).unwrap();
    let black_lines = doc
        .descendants()
        .filter(|n| n.has_tag_name("line") || n.has_tag_name("polyline"))
        .filter(|n| n.attribute("stroke") == Some("#000000") && n.attribute("stroke-width") == Some("3"))
        .count();
    assert!(black_lines >= 2, "no × on the map");
    let worst = read(out.join("worst-zeta.svg"));
    assert!(texts(&worst).iter().any(|x| x == "best design"));
    assert!(texts(&worst).iter().any(|x| x == "aerostat.attachment.pitch_deg [deg]"));
    let html = read(out.join("index.html"));
    assert!(!html.contains("<img") && html.matches("<svg").count() == 2);
    // The pendulum is unstable from ≈ 1.4 m/s to the end of this short sweep.
    assert!(
        html.contains("m/s, to the end of the sweep"),
        "open-ended range not worded"
    );
}

#[test]
fn inlined_svg_ids_are_made_unique() {
    let svg = "<?xml version=\"1.0\"?>\n<svg><defs><clipPath id=\"c\"/></defs><g clip-path=\"url(#c)\"/><use href=\"#c\"/></svg>\n";
    let a = inline_svg(svg, "damping");
    assert!(a.starts_with("<svg") && !a.contains("<?xml"));
    assert!(a.contains("id=\"damping-c\"") && a.contains("url(#damping-c)") && a.contains("href=\"#damping-c\""));
    assert!(!a.contains("id=\"c\""));
}

/// Plots mark the tracks the chain does not resolve: at n = 10 with the element-mean drag
/// lumping the 2nd harmonic's ζ errs by 8 % (> 5 %), so its legend entry says so; the
/// pendulum's does not.
#[test]
fn plot_legends_mark_unresolved_tracks() {
    let (case, model) = common::baseline(&[]);
    let sweep = aerostab::sweep::run_sweep(&model, &[1.0, 5.0], &case.settings);
    let report = aerostab::report::sweep_json::SweepReport::new(&case, &sweep);
    let files = aerostab::report::sweep_files::sweep_files(&report, false).unwrap();
    let svg = files
        .iter()
        .find(|(name, _)| name == "root-locus-longitudinal.svg")
        .map(|(_, bytes)| String::from_utf8(bytes.clone()).unwrap())
        .unwrap();
    assert!(svg.contains("longitudinal.tether_harmonic_2 (unresolved)"), "{svg}");
    assert!(!svg.contains("longitudinal.pendulum (unresolved"));
}

/// The report of a case whose weathervane branch the classifier names in several ways
/// (θ₀ = −1°: split into short pieces): the long tracks (roll, the tether harmonics) are
/// still plotted; the root-locus zoom never picks an unresolved branch as the critical
/// one; the page's mode table and the mode shapes show stable keys and mark unresolved
/// modes.
#[test]
fn short_split_pieces_do_not_hide_tracks_and_unresolved_modes_are_never_critical() {
    let dir = TempDir::new("new-plots-pieces");
    for (case, name) in [("pitch-1deg.json", "p1"), ("baseline.json", "base")] {
        let out = dir.0.join(name);
        run(&[
            "sweep",
            case_path(case).to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ]);
        let damping = read(out.join("damping.svg"));
        for key in ["lateral.pendulum", "lateral.roll", "lateral.tether_harmonic_1"] {
            assert!(damping.lines().any(|l| l.trim() == key), "{case}: {key} not plotted");
        }
        for block in ["longitudinal", "lateral"] {
            let locus = read(out.join(format!("root-locus-{block}.svg")));
            let zoom = locus
                .lines()
                .skip_while(|l| !l.contains("zoom: critical branch"))
                .take(1)
                .collect::<String>();
            assert!(!zoom.contains("unresolved"), "{case} {block}: {zoom}");
        }
        let html = read(out.join("index.html"));
        assert!(
            html.contains("tether_harmonic_2 (unresolved) ζ [-]"),
            "{case}: the mode table marks unresolved modes"
        );
        let shapes = read(out.join("mode-shapes-lateral.svg"));
        assert!(
            shapes.contains("lateral.pendulum, U = 0 m/s"),
            "{case}: mode shapes titled by key"
        );
        assert!(
            !shapes
                .lines()
                .any(|l| l.starts_with('#') && l[1..].starts_with(|c: char| c.is_ascii_digit())),
            "{case}: no internal ids (#35) in mode-shape titles"
        );
    }
}
