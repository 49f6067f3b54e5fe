//! The physical scale of a case: every number in its `environment`, `aerostat` and
//! `tether` sections, in SI units, is 0 or has a magnitude in
//! [[`MIN_MAGNITUDE`], [`MAX_MAGNITUDE`]]. Nothing about an aerostat lies outside that
//! window (a 1e-9 m diameter, a 1e12 N break strength), while values beyond it overflow
//! when the model squares and multiplies them (a volume of 1.8e308 m³ or a nose at
//! z = 1e300 m gave 0/0 energy shares), so they are bad input, named by their dotted
//! path. The numerical `settings` and the `checks` are not physical quantities and are
//! validated field by field instead.

use serde::Serialize;
use serde_json::Value;

use super::case::Case;
use super::error::Problem;

/// Smallest non-zero magnitude of a physical quantity in a case (SI units).
pub const MIN_MAGNITUDE: f64 = 1e-9;
/// Largest magnitude of a physical quantity in a case (SI units).
pub const MAX_MAGNITUDE: f64 = 1e12;

fn walk(path: &str, v: &Value, out: &mut Vec<Problem>) {
    match v {
        Value::Number(n) => {
            let Some(x) = n.as_f64() else { return };
            if x.is_finite() && x != 0.0 && !(MIN_MAGNITUDE..=MAX_MAGNITUDE).contains(&x.abs()) {
                out.push(Problem {
                    field: path.to_string(),
                    rule: format!(
                        "must be 0 or of magnitude in [{MIN_MAGNITUDE:e}, {MAX_MAGNITUDE:e}] (SI units), got {x:e}"
                    ),
                });
            }
        }
        Value::Array(items) => {
            for (i, item) in items.iter().enumerate() {
                walk(&format!("{path}.{i}"), item, out);
            }
        }
        Value::Object(fields) => {
            for (k, item) in fields {
                walk(&format!("{path}.{k}"), item, out);
            }
        }
        _ => {}
    }
}

fn section(name: &str, s: &impl Serialize, out: &mut Vec<Problem>) {
    // Non-finite values serialize as null and are reported by the field checks.
    if let Ok(v) = serde_json::to_value(s) {
        walk(name, &v, out);
    }
}

/// Every number of the physical sections outside the window.
pub fn magnitude_problems(case: &Case) -> Vec<Problem> {
    let mut out = vec![];
    section("environment", &case.environment, &mut out);
    section("aerostat", &case.aerostat, &mut out);
    section("tether", &case.tether, &mut out);
    section("network", &case.network, &mut out);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_window_names_the_field() {
        let mut out = vec![];
        walk(
            "a",
            &serde_json::json!({"b": [1.0, 1e300, 0.0, -1e-12], "c": 5e-324}),
            &mut out,
        );
        let fields: Vec<&str> = out.iter().map(|p| p.field.as_str()).collect();
        assert_eq!(fields, ["a.b.1", "a.b.3", "a.c"]);
    }
}
