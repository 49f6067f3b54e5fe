//! Shaded x ranges ([`Bands`]) from flagged x values: each flagged value's band reaches
//! half-way to its neighbours (a value at the end of the axis: the band stops there), and
//! touching bands merge. Used where a line has no value (a failed or unstable point).

use super::lines::Bands;

/// The bands of the flagged values among `xs` ((x, flagged); any order, a value listed
/// more than once is flagged when any of its entries is); None when none is flagged.
pub fn flag_bands(xs: &[(f64, bool)], label: &str) -> Option<Bands> {
    let mut merged: Vec<(f64, bool)> = vec![];
    for &(x, flagged) in xs {
        match merged.iter_mut().find(|(v, _)| *v == x) {
            Some(entry) => entry.1 |= flagged,
            None => merged.push((x, flagged)),
        }
    }
    merged.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut ranges: Vec<(f64, f64)> = vec![];
    for (k, &(x, flagged)) in merged.iter().enumerate() {
        if !flagged {
            continue;
        }
        let from = if k > 0 { 0.5 * (merged[k - 1].0 + x) } else { x };
        let to = merged.get(k + 1).map_or(x, |next| 0.5 * (x + next.0));
        match ranges.last_mut() {
            Some(last) if last.1 >= from => last.1 = to,
            _ => ranges.push((from, to)),
        }
    }
    (!ranges.is_empty()).then(|| Bands {
        ranges,
        label: label.to_string(),
    })
}
