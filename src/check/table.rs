//! The text table of `check`: one row per check (case, check, expected, got, deviation,
//! tolerance, source number, PASS or FAIL with the reason), every column as wide as its
//! widest cell (counted in characters, so `τ`, `ζ` and `∈` take one), then the numbered
//! sources, the count, and the failing checks by case and name. Expected and found values
//! are [`fmt_num`]'s (6 significant digits, an exponent outside [1e-3, 1e6)); a value of a
//! mode the chain does not resolve is marked `(unresolved)`.

use super::result::CheckResult;
use crate::format::fmt_num;

fn number(v: Option<f64>) -> String {
    v.map(fmt_num).unwrap_or_else(|| "–".into())
}

/// The expected and found cells of a row.
fn values(r: &CheckResult) -> (String, String) {
    match r.kind {
        "no_unstable" => {
            let got = if r.passed {
                "none".to_string()
            } else if r.unstable_ranges.is_empty() {
                "–".to_string()
            } else {
                "unstable".to_string()
            };
            ("no unstable".into(), got)
        }
        "min_zeta" => (
            r.expected
                .map(|z| format!("≥ {}", fmt_num(z)))
                .unwrap_or_else(|| "–".into()),
            number(r.got),
        ),
        "decided" => ("decided".into(), "undetermined".into()),
        _ => {
            let mark = if r.resolved == Some(false) { " (unresolved)" } else { "" };
            (number(r.expected), format!("{}{mark}", number(r.got)))
        }
    }
}

fn width(cells: &[Vec<String>], column: usize) -> usize {
    cells.iter().map(|row| row[column].chars().count()).max().unwrap_or(0)
}

fn pad(text: &str, width: usize, right: bool) -> String {
    let fill = " ".repeat(width.saturating_sub(text.chars().count()));
    if right {
        format!("{fill}{text}")
    } else {
        format!("{text}{fill}")
    }
}

/// The whole text output.
pub fn render(results: &[CheckResult]) -> String {
    let mut sources: Vec<(String, String)> = vec![];
    let mut rows: Vec<Vec<String>> = vec![
        ["case", "check", "expected", "got", "deviation", "tol.", "src", "result"]
            .map(String::from)
            .to_vec(),
    ];
    for r in results {
        let key = (r.source.clone(), r.note.clone());
        let src = match sources.iter().position(|s| *s == key) {
            Some(k) => k + 1,
            None => {
                sources.push(key);
                sources.len()
            }
        };
        let verdict = if r.passed {
            "PASS".to_string()
        } else {
            format!(
                "FAIL{}",
                r.reason.as_ref().map(|w| format!(": {w}")).unwrap_or_default()
            )
        };
        let (expected, got) = values(r);
        rows.push(vec![
            r.case.clone(),
            r.check.clone(),
            expected,
            got,
            r.deviation
                .as_ref()
                .map(|d| d.signed_text())
                .unwrap_or_else(|| "–".into()),
            r.tolerance.as_ref().map(|t| t.text()).unwrap_or_else(|| "–".into()),
            format!("[{src}]"),
            verdict,
        ]);
    }
    let widths: Vec<usize> = (0..7).map(|c| width(&rows, c)).collect();
    let mut text = String::new();
    for row in &rows {
        let cells: Vec<String> = (0..7).map(|c| pad(&row[c], widths[c], c >= 2)).collect();
        text.push_str(&format!("{}  {}\n", cells.join("  "), row[7]));
    }
    text.push_str("sources:\n");
    for (k, (source, note)) in sources.iter().enumerate() {
        text.push_str(&format!(
            "  [{}] {source}{}\n",
            k + 1,
            if note.is_empty() {
                String::new()
            } else {
                format!(" — {note}")
            }
        ));
    }
    let failing: Vec<&CheckResult> = results.iter().filter(|r| !r.passed).collect();
    text.push_str(&format!(
        "{} passed, {} failed\n",
        results.len() - failing.len(),
        failing.len()
    ));
    if !failing.is_empty() {
        text.push_str("failed:\n");
        for r in failing {
            text.push_str(&format!("  {}: {}\n", r.case, r.check));
        }
    }
    text
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn columns_are_as_wide_as_their_widest_cell() {
        let mut long = CheckResult::new("a", "x".repeat(90), "reference", "s".into(), String::new());
        long.passed = true;
        let short = CheckResult::new("bb", "τ".into(), "reference", "s".into(), String::new());
        let text = render(&[long, short]);
        let lines: Vec<&str> = text.lines().collect();
        // The source column ends at the same character on the header and both rows.
        let end = |l: &str, cell: &str| l.find(cell).map(|b| l[..b].chars().count() + cell.chars().count());
        assert_eq!(end(lines[0], "src"), end(lines[1], "[1]"), "{text}");
        assert_eq!(end(lines[1], "[1]"), end(lines[2], "[1]"), "{text}");
        assert!(lines[1].contains(&"x".repeat(90)), "{text}");
        assert!(text.contains("1 passed, 1 failed\nfailed:\n  bb: τ\n"), "{text}");
    }

    #[test]
    fn number_cells_are_the_projects_numbers() {
        let mut r = CheckResult::new("a", "x".into(), "reference", "s".into(), String::new());
        r.expected = Some(1e300);
        r.got = Some(45.746_123);
        let mut z = CheckResult::new("a", "y".into(), "min_zeta", "s".into(), String::new());
        z.expected = Some(0.01);
        assert_eq!(values(&r), ("1e300".to_string(), "45.7461".to_string()));
        assert_eq!(values(&z).0, "≥ 0.01");
    }
}
