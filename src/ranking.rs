//! Rankings by damping ratio that are not decided by noise: values closer than a
//! resolution Δζ (`settings.report.zeta_resolution`, [`crate::settings::ReportSettings`])
//! are a tie.
//!
//! Contract: of the ranked values, `top` holds every one within Δζ of the largest and
//! `bottom` every one within Δζ of the smallest (each in decreasing order, ties in the
//! order given); `tied` is true when all of them lie within Δζ of one another (then there
//! is no most or least damped one). "Within" means a difference below Δζ, or none at all
//! (so Δζ = 0 still ties equal values). Non-finite values are never passed (ζ is finite
//! where it is defined; undefined ζ is left out by the callers).

use serde::{Deserialize, Serialize};

/// A tie-aware ranking of labelled values.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Ranking {
    /// Labels within Δζ of the largest value (the most damped).
    pub top: Vec<String>,
    /// Labels within Δζ of the smallest value (the least damped).
    pub bottom: Vec<String>,
    /// Every value within Δζ of every other: no ranking.
    pub tied: bool,
    /// Δζ used.
    pub resolution: f64,
}

/// What [`Ranking::describe`] says when no value was ranked.
pub const NOTHING_RANKED: &str =
    "– (nothing to rank: no configuration has the mode resolved and damped at the compared speeds)";

fn within(a: f64, b: f64, resolution: f64) -> bool {
    (a - b).abs() < resolution || a == b
}

/// Rank `(label, value)` pairs with resolution `resolution`.
pub fn rank(values: &[(String, f64)], resolution: f64) -> Ranking {
    let mut sorted: Vec<(usize, &(String, f64))> = values.iter().enumerate().collect();
    // Decreasing value, then the order given: a total order.
    sorted.sort_by(|(i, a), (j, b)| b.1.total_cmp(&a.1).then(i.cmp(j)));
    let (Some(max), Some(min)) = (sorted.first().map(|x| x.1 .1), sorted.last().map(|x| x.1 .1)) else {
        return Ranking {
            top: vec![],
            bottom: vec![],
            tied: false,
            resolution,
        };
    };
    let pick = |reference: f64| {
        sorted
            .iter()
            .filter(|(_, (_, v))| within(*v, reference, resolution))
            .map(|(_, (l, _))| l.clone())
            .collect()
    };
    Ranking {
        top: pick(max),
        bottom: pick(min),
        tied: values.len() >= 2 && within(max, min, resolution),
        resolution,
    }
}

impl Ranking {
    /// "most damped: a · least damped: c", "most damped: a, b (tied within Δζ = 0.001) ·
    /// least damped: c", "tied within Δζ = 0.001: a, b, c", "only in a: nothing to
    /// compare" (one configuration has it), or "– (nothing to rank: no
    /// configuration has the mode resolved and damped at the compared speeds)".
    pub fn describe(&self) -> String {
        let res = crate::format::fmt_num(self.resolution);
        if self.top.is_empty() {
            return NOTHING_RANKED.into();
        }
        if self.tied {
            return format!("tied within Δζ = {res}: {}", self.top.join(", "));
        }
        if self.top == self.bottom {
            // One configuration only (two or more would be tied or apart).
            return format!("only in {}: nothing to compare", self.top.join(", "));
        }
        let side = |labels: &[String]| {
            if labels.len() > 1 {
                format!("{} (tied within Δζ = {res})", labels.join(", "))
            } else {
                labels.join(", ")
            }
        };
        format!(
            "most damped: {} · least damped: {}",
            side(&self.top),
            side(&self.bottom)
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pairs(v: &[(&str, f64)]) -> Vec<(String, f64)> {
        v.iter().map(|(l, x)| (l.to_string(), *x)).collect()
    }

    #[test]
    fn differences_below_the_resolution_are_ties() {
        let r = rank(
            &pairs(&[("baseline", 0.0493), ("pitch-7", 0.04932), ("pitch-1", 0.04929)]),
            1e-3,
        );
        assert!(r.tied);
        assert_eq!(r.describe(), "tied within Δζ = 0.001: pitch-7, baseline, pitch-1");
        let r = rank(&pairs(&[("a", 0.05), ("b", 0.0504), ("c", 0.02)]), 1e-3);
        assert!(!r.tied);
        assert_eq!(r.top, ["b", "a"]);
        assert_eq!(r.bottom, ["c"]);
        assert_eq!(
            r.describe(),
            "most damped: b, a (tied within Δζ = 0.001) · least damped: c"
        );
    }

    #[test]
    fn a_zero_resolution_still_ties_equal_values_and_one_value_is_no_tie() {
        let r = rank(&pairs(&[("a", 0.1), ("b", 0.1)]), 0.0);
        assert!(r.tied);
        let r = rank(&pairs(&[("a", 0.1)]), 1e-3);
        assert!(!r.tied);
        assert_eq!(r.describe(), "only in a: nothing to compare");
        assert_eq!(rank(&[], 1e-3).describe(), NOTHING_RANKED);
    }
}
