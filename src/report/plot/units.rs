//! Axis labels for case fields: the dotted path with the field's unit, read from the
//! case-format reference `docs/case-format.md` (compiled in), whose tables list each
//! field's unit under a `## \`section\`` heading. A scalar unit is used as is ("m", "deg",
//! "kg·m²"); "–" (dimensionless) is written [–]; sections, lists, vectors and fields the
//! reference does not list get the path alone. List indices in a path (`fins.list.1.area`)
//! match the reference's `list[]`.

const REFERENCE: &str = include_str!("../../../docs/case-format.md");

/// The unit of the case field at a dotted path, when the reference gives a scalar one.
pub fn unit_of(path: &str) -> Option<String> {
    let key: Vec<String> = path
        .split('.')
        .map(|s| {
            if s.chars().all(|c| c.is_ascii_digit()) {
                "[]".into()
            } else {
                s.to_string()
            }
        })
        .collect();
    let key = key.join(".").replace(".[]", "[]");
    let mut section = String::new();
    for line in REFERENCE.lines() {
        if let Some(h) = line.strip_prefix("## ") {
            section = h.trim().trim_matches('`').to_string();
            if !h.trim().starts_with('`') {
                section.clear();
            }
            continue;
        }
        let cells: Vec<&str> = line.split('|').map(str::trim).collect();
        if cells.len() < 4 || !cells[1].starts_with('`') {
            continue;
        }
        let field = cells[1].trim_matches('`');
        let full = if section.is_empty() {
            field.to_string()
        } else {
            format!("{section}.{field}")
        };
        if full == key {
            let unit = cells[2];
            let scalar = !unit.is_empty()
                && !unit.contains(',')
                && !unit.contains("section")
                && !unit.contains("list")
                && !unit.contains(" or ");
            return scalar.then(|| {
                if unit.starts_with('–') {
                    "–".into()
                } else {
                    unit.to_string()
                }
            });
        }
    }
    None
}

/// `path [unit]`, or the path alone.
pub fn label(path: &str) -> String {
    match unit_of(path) {
        Some(u) => format!("{path} [{u}]"),
        None => path.to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::{label, unit_of};

    #[test]
    fn units_come_from_the_case_reference() {
        assert_eq!(unit_of("aerostat.attachment.pitch_deg").as_deref(), Some("deg"));
        assert_eq!(unit_of("tether.length").as_deref(), Some("m"));
        assert_eq!(unit_of("aerostat.inertia.iyy").as_deref(), Some("kg·m²"));
        assert_eq!(unit_of("aerostat.fins.list.1.area").as_deref(), Some("m²"));
        assert_eq!(unit_of("aerostat.hull.cross_flow_drag").as_deref(), Some("–"));
        assert_eq!(label("tether.elastic_modulus"), "tether.elastic_modulus [Pa]");
        assert_eq!(label("aerostat.nose.0"), "aerostat.nose.0");
        assert_eq!(label("no.such.field"), "no.such.field");
    }
}
