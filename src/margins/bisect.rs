//! The search for the first stability change along one parameter (a gain factor κ or a
//! latency τ_L): step from a start whose verdict is known until the verdict changes (or the
//! limit is reached), then bisect the bracket to a relative width of [`RELATIVE_TOLERANCE`].
//! The verdict of a point is its analysis' ([`crate::analysis::Analysis::stable`]).

use super::Point;

/// Bisection stops when `|hi − lo| ≤ RELATIVE_TOLERANCE · max(|hi|, |lo|)`.
pub const RELATIVE_TOLERANCE: f64 = 1e-3;

/// Bisection steps at most (far more than the tolerance needs from any bracket here).
const MAX_BISECTIONS: usize = 60;

/// The outcome of a search.
#[derive(Debug, Clone)]
pub enum Search {
    /// The verdict changes between `stable` and `unstable` (adjacent within the tolerance).
    Crossing { stable: Point, unstable: Point },
    /// The verdict never changed up to the limit; `last` is the point at the limit.
    Unchanged { last: Point },
}

/// How the bracket is split: κ geometrically (it spans decades), τ arithmetically.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Midpoint {
    Geometric,
    Arithmetic,
}

impl Midpoint {
    fn of(self, a: f64, b: f64) -> f64 {
        match self {
            Self::Geometric => (a * b).sqrt(),
            Self::Arithmetic => 0.5 * (a + b),
        }
    }
}

/// From `start` (evaluated: `at_start`), the values `next(v)` until one's verdict differs
/// from the start's, the last value being `limit` (reached exactly); then bisection.
pub fn search<E>(
    at_start: Point,
    next: impl Fn(f64) -> f64,
    limit: f64,
    midpoint: Midpoint,
    evaluate: impl Fn(f64) -> Result<Point, E>,
) -> Result<Search, E> {
    let want = at_start.stable;
    let mut same = at_start;
    let other = loop {
        if same.value == limit {
            return Ok(Search::Unchanged { last: same });
        }
        let v = next(same.value);
        let v = if (limit - same.value) * (limit - v) <= 0.0 {
            limit
        } else {
            v
        };
        let p = evaluate(v)?;
        if p.stable != want {
            break p;
        }
        same = p;
    };
    let (mut a, mut b) = (same, other);
    for _ in 0..MAX_BISECTIONS {
        if (b.value - a.value).abs() <= RELATIVE_TOLERANCE * a.value.abs().max(b.value.abs()) {
            break;
        }
        let p = evaluate(midpoint.of(a.value, b.value))?;
        if p.stable == want {
            a = p;
        } else {
            b = p;
        }
    }
    let (stable, unstable) = if want { (a, b) } else { (b, a) };
    Ok(Search::Crossing { stable, unstable })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn point(value: f64, edge: f64) -> Result<Point, ()> {
        Ok(Point {
            value,
            stable: value < edge,
            failing: vec![],
            spectrum: vec![],
        })
    }

    #[test]
    fn brackets_and_bisects_to_the_tolerance() {
        let s = search(
            point(1.0, 7.3).unwrap(),
            |k| 2.0 * k,
            1e3,
            Midpoint::Geometric,
            |k| point(k, 7.3),
        );
        let Ok(Search::Crossing { stable, unstable }) = s else {
            panic!("a crossing")
        };
        assert!(stable.value < 7.3 && unstable.value >= 7.3);
        assert!(unstable.value / stable.value - 1.0 <= RELATIVE_TOLERANCE);
        // Downward from an unstable start: the largest stable value.
        let s = search(
            point(1.0, 0.01).unwrap(),
            |k| 0.5 * k,
            1e-3,
            Midpoint::Geometric,
            |k| point(k, 0.01),
        );
        let Ok(Search::Crossing { stable, unstable }) = s else {
            panic!("a crossing")
        };
        assert!(stable.value < 0.01 && unstable.value >= 0.01 && stable.stable && !unstable.stable);
    }

    #[test]
    fn reaches_the_limit_exactly_when_nothing_changes() {
        let s = search(
            point(1.0, 1e9).unwrap(),
            |k| 2.0 * k,
            1e3,
            Midpoint::Geometric,
            |k| point(k, 1e9),
        );
        let Ok(Search::Unchanged { last }) = s else {
            panic!("no crossing")
        };
        assert_eq!(last.value, 1e3);
    }
}
