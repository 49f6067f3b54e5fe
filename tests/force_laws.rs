//! Force laws of the Rust model against an independent reference.
//!
//! # Provenance
//!
//! `tests/data/force_law_vectors.json` is written by `tests/reference/force_laws.py`, a
//! Python/numpy implementation of the force laws written only from
//! `/work/shared/spec/MODEL.md` (sections 1, 2, 4, 5), without reading the Rust sources:
//!
//! - gravity and buoyancy (MODEL.md 5.2), with `R = Rz(ψ) Ry(θ) Rx(φ)` (section 1);
//! - hull, Jones & DeLaurier (5.3), `α` evaluated as `atan2(sqrt(v²+w²), u)`;
//! - fins (5.4), per fin and summed;
//! - one lumped-mass tether element (4), uniform wind `w = (−U, 0, 0)`.
//!
//! All vectors are in body components (tether: inertial) and every moment is `r × F` about
//! the c.m. The script's "params" block records the baseline parameters of MODEL.md
//! section 2; each test first checks that the Rust baseline case (`cases/baseline.json`)
//! carries the same parameters, so that a mismatch is attributed to the force law and not
//! to the inputs. The vectors follow MODEL.md literally, including the hull's axial drag
//! `−(Cd_h)₀ S_h cos²α q₀` for reverse flow (the script's `HULL_AXIAL_DRAG_OPPOSES_U`
//! switch is off).
//!
//! Regenerate with `python3 tests/reference/force_laws.py` (needs numpy; it runs its own
//! self-checks before writing the JSON).
//!
//! # Tolerance
//!
//! Both sides are double-precision evaluations of the same closed-form formulas from the
//! same JSON inputs (Python writes shortest round-trip decimals, serde_json reads them back
//! to within an ULP); they differ only in the order of floating-point
//! operations (nalgebra vs numpy matrix products, `atan2` on both sides for the hull and
//! fin angles), i.e. by a few ULPs of the largest intermediate. Each component is therefore
//! compared as `|got − expected| ≤ REL · |expected vector| + ABS` with `REL = ABS = 1e-9`:
//! the relative part is scaled by the magnitude of the whole vector (not of the component)
//! so that components that are round-off crumbs in one implementation (e.g. the hull's
//! `F_x ≈ 2e-14 N` at α = 90°, where `cos α` is not exactly zero) are not held to a
//! relative standard they cannot meet; the absolute part covers the all-zero cases. 1e-9
//! is ~10⁶–10⁷ ULPs, far above round-off, and far below any modelling error (a sign, a factor
//! of 2, a swapped angle shows up at the 1e-2 … 1 level). The worst conditioned quantity is
//! the tether tension `k (l − ℓ₀)`, where `l − ℓ₀ ≈ 0.08 m` is a difference of ~30 m
//! lengths: the cancellation costs ~3 digits, still ~1e-13 relative. Fin angles α_i are
//! compared with `1e-9 |α| + 1e-12` rad.

use std::path::Path;

use aerostab::model::fins::fin_load;
use aerostab::model::frames::body_to_inertial;
use aerostab::model::hull::hull_load;
use aerostab::model::statics;
use aerostab::model::tether::element_load;
use aerostab::model::Model;
use nalgebra::Vector3;
use serde_json::Value;

/// Relative tolerance, scaled by the magnitude of the expected vector (see module docs).
const REL: f64 = 1e-9;
/// Absolute tolerance [N, N·m].
const ABS: f64 = 1e-9;
/// Absolute tolerance on angles [rad] (plus `REL` relative).
const ABS_ANGLE: f64 = 1e-12;
/// Parameters of the JSON against the Rust baseline: both are the same decimal numbers
/// of MODEL.md section 2, possibly combined differently (e.g. degrees → radians).
const PARAM_REL: f64 = 1e-12;

fn vectors() -> Value {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/force_law_vectors.json");
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("reading {}: {e}", path.display()));
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("parsing {}: {e}", path.display()))
}

fn baseline() -> Model {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("cases/baseline.json");
    let case = aerostab::model::load_case(&path, &[]).unwrap_or_else(|e| panic!("loading {}: {e}", path.display()));
    Model::from_case(&case).expect("baseline model builds")
}

fn num(v: &Value, key: &str) -> f64 {
    v[key]
        .as_f64()
        .unwrap_or_else(|| panic!("JSON field {key:?} is not a number: {v}"))
}

fn vec3(v: &Value, key: &str) -> Vector3<f64> {
    let a = v[key]
        .as_array()
        .unwrap_or_else(|| panic!("JSON field {key:?} is not an array: {v}"));
    assert_eq!(a.len(), 3, "JSON field {key:?} must have 3 components");
    Vector3::from_iterator(a.iter().map(|x| x.as_f64().expect("vector component is a number")))
}

fn cases<'a>(data: &'a Value, section: &str) -> &'a Vec<Value> {
    let list = data[section]
        .as_array()
        .unwrap_or_else(|| panic!("JSON section {section:?} missing"));
    assert!(!list.is_empty(), "JSON section {section:?} is empty");
    list
}

/// Collects mismatches so that one run reports all of them.
#[derive(Default)]
struct Report {
    failures: Vec<String>,
    checked: usize,
}

impl Report {
    fn vector(&mut self, label: &str, got: &Vector3<f64>, expected: &Vector3<f64>) {
        self.checked += 1;
        let tol = REL * expected.norm() + ABS;
        let err = got - expected;
        // Written so that a NaN on either side fails.
        if err.iter().any(|e| e.is_nan() || e.abs() > tol) {
            self.failures.push(format!(
                "{label}:\n    expected [{:.17e}, {:.17e}, {:.17e}]\n    got      [{:.17e}, {:.17e}, {:.17e}]\n    \
                 diff     [{:.3e}, {:.3e}, {:.3e}]  (tol {tol:.3e})",
                expected.x, expected.y, expected.z, got.x, got.y, got.z, err.x, err.y, err.z
            ));
        }
    }

    fn scalar(&mut self, label: &str, got: f64, expected: f64, abs: f64) {
        self.checked += 1;
        let tol = REL * expected.abs() + abs;
        let diff = got - expected;
        if diff.is_nan() || diff.abs() > tol {
            self.failures.push(format!(
                "{label}: expected {expected:.17e}, got {got:.17e}, diff {:.3e} (tol {tol:.3e})",
                got - expected
            ));
        }
    }

    fn truth(&mut self, label: &str, got: bool, expected: bool) {
        self.checked += 1;
        if got != expected {
            self.failures.push(format!("{label}: expected {expected}, got {got}"));
        }
    }

    fn finish(self, section: &str) {
        assert!(
            self.failures.is_empty(),
            "{section}: {} of {} checks failed against tests/data/force_law_vectors.json:\n{}",
            self.failures.len(),
            self.checked,
            self.failures.join("\n")
        );
        eprintln!("{section}: {} checks passed", self.checked);
    }
}

fn param(label: &str, rust: f64, json: f64) {
    assert!(
        (rust - json).abs() <= PARAM_REL * json.abs(),
        "parameter {label}: Rust baseline {rust:.17e} vs JSON params {json:.17e}: the vectors \
         were generated for different inputs"
    );
}

fn param_vec(label: &str, rust: &Vector3<f64>, json: &Vector3<f64>) {
    for i in 0..3 {
        param(&format!("{label}[{i}]"), rust[i], json[i]);
    }
}

#[test]
fn hull() {
    let data = vectors();
    let model = baseline();
    let p = &data["params"];
    let ph = &p["hull"];
    let h = &model.aerostat().hull;
    param("rho", model.rho, num(p, "rho"));
    param("hull delta_k", h.delta_k, num(ph, "k3") - num(ph, "k1"));
    param("hull eta_k", h.efficiency, num(ph, "eta_k"));
    param("hull (Cd_c)_h", h.cross_flow_drag, num(ph, "cdc_h"));
    param("hull (Cd_h)_0", h.axial_drag, num(ph, "cdh0"));
    param("hull S_h", h.reference_area, num(ph, "s_h"));
    param("hull I1", h.i1, num(ph, "i1"));
    param("hull I3", h.i3, num(ph, "i3"));
    param("hull J1", h.j1, num(ph, "j1"));
    param("hull J2", h.j2, num(ph, "j2"));
    param_vec("nose", &model.aerostat().nose, &vec3(ph, "r_nose"));
    assert_eq!(
        ph["axial_drag_opposes_u"].as_bool(),
        Some(false),
        "vectors must follow MODEL.md 5.3 literally"
    );

    let mut report = Report::default();
    for (i, c) in cases(&data, "hull").iter().enumerate() {
        let v_air = vec3(c, "v_air_body");
        let (force, moment) = hull_load(&model.aerostat().hull, model.rho, &model.aerostat().nose, &v_air);
        let label = format!("hull case {i}, v_air_body = {:?}", v_air.as_slice());
        report.vector(&format!("{label}, force_body"), &force, &vec3(c, "force_body"));
        report.vector(&format!("{label}, moment_body"), &moment, &vec3(c, "moment_body"));
    }
    report.finish("hull");
}

#[test]
fn fins() {
    let data = vectors();
    let model = baseline();
    let p = &data["params"];
    let pf = &p["fins"];
    param("rho", model.rho, num(p, "rho"));
    let json_fins = pf["fins"].as_array().expect("params.fins.fins");
    assert_eq!(model.aerostat().fins.len(), json_fins.len(), "number of fins");
    for (fin, jf) in model.aerostat().fins.iter().zip(json_fins) {
        assert_eq!(fin.name, jf["name"].as_str().unwrap(), "fin order");
        param_vec(&format!("fin {} position", fin.name), &fin.position, &vec3(jf, "r"));
        param(&format!("fin {} gamma", fin.name), fin.roll, num(jf, "gamma"));
        param(&format!("fin {} area", fin.name), fin.area, num(pf, "area"));
        param(
            &format!("fin {} aspect ratio", fin.name),
            fin.aspect_ratio,
            num(pf, "aspect_ratio"),
        );
        param(&format!("fin {} C_La", fin.name), fin.lift_slope, num(pf, "cl_alpha"));
        param(&format!("fin {} C_D0", fin.name), fin.parasitic_drag, num(pf, "cd0"));
        param(
            &format!("fin {} alpha_stall", fin.name),
            fin.stall_angle,
            num(pf, "alpha_stall"),
        );
        param(
            &format!("fin {} e", fin.name),
            fin.oswald_efficiency,
            num(pf, "oswald_e"),
        );
    }
    let alpha_stall = num(pf, "alpha_stall");

    let mut report = Report::default();
    for (i, c) in cases(&data, "fins").iter().enumerate() {
        let v_air = vec3(c, "v_air_body");
        let omega = vec3(c, "omega_body");
        let label = format!(
            "fins case {i}, v_air_body = {:?}, omega_body = {:?}",
            v_air.as_slice(),
            omega.as_slice()
        );
        let per_fin = c["per_fin"].as_array().expect("per_fin");
        assert_eq!(per_fin.len(), model.aerostat().fins.len(), "{label}: number of fins");
        let mut force_total = Vector3::zeros();
        let mut moment_total = Vector3::zeros();
        for (fin, expected) in model.aerostat().fins.iter().zip(per_fin) {
            assert_eq!(fin.name, expected["name"].as_str().unwrap(), "{label}: fin order");
            let load = fin_load(fin, model.rho, &v_air, &omega);
            let fin_label = format!("{label}, fin {}", fin.name);
            let alpha = num(expected, "alpha_local");
            report.scalar(&format!("{fin_label}, alpha_local [rad]"), load.alpha, alpha, ABS_ANGLE);
            report.truth(
                &format!("{fin_label}, stalled (alpha_local = {alpha:.6})"),
                load.stalled,
                alpha.abs() > alpha_stall,
            );
            report.vector(
                &format!("{fin_label}, force_body"),
                &load.force,
                &vec3(expected, "force_body"),
            );
            report.vector(
                &format!("{fin_label}, moment_body"),
                &load.moment,
                &vec3(expected, "moment_body"),
            );
            force_total += load.force;
            moment_total += load.moment;
        }
        report.vector(
            &format!("{label}, total force_body"),
            &force_total,
            &vec3(c, "force_body"),
        );
        report.vector(
            &format!("{label}, total moment_body"),
            &moment_total,
            &vec3(c, "moment_body"),
        );
    }
    report.finish("fins");
}

#[test]
fn gravity_buoyancy() {
    let data = vectors();
    let model = baseline();
    let p = &data["params"];
    let a = &model.aerostat();
    param("g", model.gravity, num(p, "g"));
    param("aerostat mass m", a.mass, num(p, "mass"));
    param(
        "lumped mass m_a = m + mu l0/2",
        a.lumped_mass,
        num(p, "mass_with_tether_lump"),
    );
    param("buoyancy F_b", a.buoyancy, num(p, "buoyancy"));
    param_vec("centre of buoyancy", &a.centre_of_buoyancy, &vec3(p, "r_cb"));

    let mut report = Report::default();
    for (i, c) in cases(&data, "gravity_buoyancy").iter().enumerate() {
        let euler = vec3(c, "euler");
        let label = format!(
            "gravity_buoyancy case {i}, euler [phi, theta, psi] = {:?} rad",
            euler.as_slice()
        );
        // The mass the vector was generated with must be the model's lumped mass m_a.
        report.scalar(
            &format!("{label}, mass (JSON) vs model.aerostat().lumped_mass"),
            a.lumped_mass,
            num(c, "mass"),
            0.0,
        );
        let rotation = body_to_inertial(euler.x, euler.y, euler.z);
        let (force, moment) = statics::gravity_buoyancy(a, model.gravity, &rotation);
        report.vector(&format!("{label}, force_body"), &force, &vec3(c, "force_body"));
        report.vector(&format!("{label}, moment_body"), &moment, &vec3(c, "moment_body"));
    }
    report.finish("gravity_buoyancy");
}

#[test]
fn tether_element() {
    let data = vectors();
    let model = baseline();
    let p = &data["params"];
    let pt = &p["tether"];
    param("rho", model.rho, num(p, "rho"));
    param("tether diameter", model.tether().diameter, num(pt, "diameter"));
    param("tether area", model.tether().area, num(pt, "area"));
    param(
        "tether E A_t",
        model.tether().axial_stiffness,
        num(pt, "elastic_modulus") * num(pt, "area"),
    );

    let mut report = Report::default();
    for (i, c) in cases(&data, "tether_element").iter().enumerate() {
        let l0 = num(c, "unstretched_length");
        let mut tether = model.tether().clone();
        tether.element_length = l0;
        tether.element_stiffness = tether.axial_stiffness / l0;
        tether.normal_drag = num(c, "normal_drag");
        tether.tangential_drag = num(c, "tangential_drag");
        let damping = num(c, "damping_coefficient");
        let (r_bot, r_top) = (vec3(c, "r_bottom"), vec3(c, "r_top"));
        let (v_bot, v_top) = (vec3(c, "v_bottom"), vec3(c, "v_top"));
        let wind_mid = Vector3::new(-num(c, "wind_speed"), 0.0, 0.0);
        let load = element_load(
            &tether,
            damping,
            model.rho,
            (&r_bot, &r_top),
            (&v_bot, &v_top),
            &wind_mid,
        );
        let label = format!(
            "tether_element case {i} (l0 = {l0}, b = {damping}, C_dn = {}, C_dt = {}, U = {}, r_bottom = {:?}, \
             r_top = {:?}, v_bottom = {:?}, v_top = {:?}; Rust l = {:.17e})",
            tether.normal_drag,
            tether.tangential_drag,
            -wind_mid.x,
            r_bot.as_slice(),
            r_top.as_slice(),
            v_bot.as_slice(),
            v_top.as_slice(),
            load.length
        );
        report.scalar(&format!("{label}, tension"), load.tension, num(c, "tension"), ABS);
        report.vector(
            &format!("{label}, force_on_top"),
            &load.force_on_top,
            &vec3(c, "force_on_top"),
        );
        report.vector(
            &format!("{label}, force_on_bottom"),
            &load.force_on_bottom,
            &vec3(c, "force_on_bottom"),
        );
    }
    report.finish("tether_element");
}
