//! The dihedral symmetry D3 of the winch layout (NETWORK.md section 3.2; section 13, check 2),
//! on set C (the streamlined aerostat, mirror-symmetric hull) pointed at θ_ze = 60°, in wind:
//!
//! - **rotation** `(θ_az, θ_w) → (θ_az + 120°, θ_w + 120°)` with labels `j → j+1`: every
//!   position rotates by 120° about z, tether j's tensions move to tether j+1, the leash's
//!   stay, and the eigenvalues are equal;
//! - **mirror** in the plane φ = 0: `(θ_az, θ_w) → (−θ_az, −θ_w)` with tethers 2 and 3
//!   swapped: positions reflect (y → −y), tensions swap, eigenvalues are equal.
//!
//! The configurations are off every mirror plane (θ_az = 30°, θ_w = 20°), so each A is kept
//! whole and the comparison covers every mode. Each image is a separate case run from
//! scratch: passive lengths, trim and linearisation see rotated inputs only.

use aerostab::analysis::{analyze, Analysis};
use aerostab::model::parse_case;
use aerostab::trim::system::model_of;
use nalgebra::{Complex, Matrix3, Vector3};

/// Positions, relative to the configuration's size (the focal length), and tensions,
/// relative: the passive lengths are solved to 1e-8 m and the trims to a scaled residual of
/// 1e-10, on rotated floating-point inputs (sin/cos of degrees), so images agree to the
/// solvers' tolerances. Measured (the test's output, U = 4 m/s): 6.2e-13 (rotation) and
/// 2.1e-13 (mirror); 1e-8 admits other stopping points of the solvers, while a wrong label
/// or sign is off by O(1).
const STATIC_RELATIVE: f64 = 1e-8;

/// Eigenvalues, relative to |λ| (at least 1e-3 1/s): NETWORK.md check 2 expects
/// finite-difference accuracy, ≈ 1e-8, because the FD steps (along x, y, z) are not
/// rotation-invariant. Measured (the test's output): 6.8e-9 (rotation: the steps of the
/// rotated nodes mix differently) and 6.5e-10 (mirror: y → −y only flips signs). The bound
/// is the spec's figure, not widened.
const EIGEN_RELATIVE: f64 = 1e-8;

fn analysis(azimuth_deg: f64, wind_deg: f64, wind_speed: f64) -> Analysis {
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/cases/lar-c-ze60-az30.json")).unwrap();
    let set = [
        format!("network.azimuth_deg={azimuth_deg}"),
        format!("environment.wind.direction_deg={wind_deg}"),
    ];
    let case = parse_case(&text, "lar-c-ze60-az30.json", &set).expect("parses");
    let model = model_of(&case).expect("builds");
    analyze(&model, wind_speed, &case.settings).expect("analyses")
}

fn position(a: &Analysis, body: &str) -> Vector3<f64> {
    Vector3::from(
        a.summary
            .bodies
            .iter()
            .find(|b| b.name == body)
            .expect("summarised")
            .position,
    )
}

fn tensions(a: &Analysis, line: &str) -> (f64, f64) {
    let l = a.summary.lines.iter().find(|l| l.name == line).expect("summarised");
    (l.top_tension, l.bottom_tension)
}

/// Every eigenvalue of `a` against its nearest unused one of `b`, relative; the worst.
fn eigenvalue_mismatch(a: &Analysis, b: &Analysis) -> f64 {
    let all = |x: &Analysis| -> Vec<Complex<f64>> { x.blocks.iter().flat_map(|k| k.eigenvalues.clone()).collect() };
    let (ea, mut eb) = (all(a), all(b));
    assert_eq!(ea.len(), eb.len());
    let mut worst = 0.0_f64;
    for l in ea {
        let (k, d) = eb
            .iter()
            .enumerate()
            .map(|(k, m)| (k, (m - l).norm()))
            .min_by(|x, y| x.1.total_cmp(&y.1).then(x.0.cmp(&y.0)))
            .expect("not empty");
        worst = worst.max(d / l.norm().max(1e-3));
        eb.swap_remove(k);
    }
    worst
}

/// Checks `image` against `original` mapped by `map` (positions) and `label` (tether j of
/// the original is `label(j)` in the image).
fn check_image(original: &Analysis, image: &Analysis, map: &Matrix3<f64>, label: impl Fn(usize) -> usize, what: &str) {
    assert_eq!(original.blocks.len(), 1, "{what}: off the mirror planes, A is whole");
    let mut worst_static = 0.0_f64;
    for body in ["payload", "aerostat"] {
        let (p, q) = (position(original, body), position(image, body));
        let err = (q - map * p).norm() / 166.7;
        worst_static = worst_static.max(err);
        assert!(
            err < STATIC_RELATIVE,
            "{what}: {body} at {q:?}, mapped {:?} ({err:.1e})",
            map * p
        );
    }
    for j in 1..=3 {
        let (t, u) = (
            tensions(original, &format!("tether{j}")),
            tensions(image, &format!("tether{}", label(j))),
        );
        for (a, b) in [(t.0, u.0), (t.1, u.1)] {
            let err = (a - b).abs() / a;
            worst_static = worst_static.max(err);
            assert!(
                err < STATIC_RELATIVE,
                "{what}: tether{j} {a} N, its image {b} N ({err:.1e})"
            );
        }
    }
    let (t, u) = (tensions(original, "leash"), tensions(image, "leash"));
    assert!(
        (t.0 - u.0).abs() / t.0 < STATIC_RELATIVE,
        "{what}: leash {t:?} vs {u:?}"
    );
    let worst = eigenvalue_mismatch(original, image);
    eprintln!("{what}: worst relative static mismatch {worst_static:.2e}, eigenvalue mismatch {worst:.2e}");
    assert!(
        worst < EIGEN_RELATIVE,
        "{what}: eigenvalues differ by {worst:.2e} of |λ|"
    );
}

#[test]
fn a_rotation_by_120_degrees_relabels_the_tethers_and_keeps_the_eigenvalues() {
    let u = 4.0;
    let original = analysis(30.0, 20.0, u);
    let image = analysis(150.0, 140.0, u);
    let rotation = *nalgebra::Rotation3::from_axis_angle(&Vector3::z_axis(), 120f64.to_radians()).matrix();
    check_image(
        &original,
        &image,
        &rotation,
        |j| j % 3 + 1,
        "rotation (30°, 20°) → (150°, 140°)",
    );
}

#[test]
fn a_mirror_in_the_plane_of_winch_1_swaps_tethers_2_and_3_and_keeps_the_eigenvalues() {
    let u = 4.0;
    let original = analysis(30.0, 20.0, u);
    let image = analysis(-30.0, -20.0, u);
    let reflection = Matrix3::from_diagonal(&Vector3::new(1.0, -1.0, 1.0));
    check_image(
        &original,
        &image,
        &reflection,
        |j| [1, 3, 2][j - 1],
        "mirror φ = 0: (30°, 20°) → (−30°, −20°)",
    );
}
