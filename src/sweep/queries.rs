//! Queries on a finished [`Sweep`]: what each point's outcome is, whether a tracked mode
//! is resolved at a point, a track's points as the rankings read them ([`ModePoint`]: ζ,
//! period, stability, resolved), a named mode's whole branch ([`Branch`]), the named modes
//! of a block, the instability ranges with their open ends ([`InstabilityRange`]) and the
//! least-damped mode of each point.
//!
//! Contract: these are the only readings of a sweep that scan and compare rank with; the
//! report layer serializes and draws their answers and never recomputes them. Points are
//! addressed by their index in the sweep's speed list ([`TrackedPoint::point`]), never by
//! comparing wind speeds.

use super::InstabilityRange;

use super::{LeastDamped, PointOutcome, Sweep, SweepPoint, TrackedMode, TrackedPoint};
use crate::analysis::Analysis;
use crate::linearize::BlockKind;
use crate::modes::Stability;

impl SweepPoint {
    /// The point has an analysis (a trim and its modes).
    pub fn is_analyzed(&self) -> bool {
        matches!(self.outcome, PointOutcome::Analyzed(_))
    }

    /// Why the point has no analysis, in words; None when it has one.
    pub fn failure(&self) -> Option<String> {
        match &self.outcome {
            PointOutcome::Analyzed(_) => None,
            PointOutcome::Failed { error } => Some(error.to_string()),
        }
    }
}

/// A tracked mode at one point of the sweep, as the rankings read it.
#[derive(Debug, Clone, PartialEq)]
pub struct ModePoint {
    /// Index of the point in the sweep (and of its speed in the sweep's speed list).
    pub point: usize,
    /// [m/s]
    pub wind_speed: f64,
    /// The classifier's name at this point.
    pub name: String,
    /// None where undefined (λ in the neutral band).
    pub zeta: Option<f64>,
    /// Natural period [s]; None for λ in the neutral band or real.
    pub period_n: Option<f64>,
    pub stability: Stability,
    /// False for a mode the chain does not resolve ([`crate::modes::Mode::resolved`]).
    pub resolved: bool,
}

impl ModePoint {
    /// Whether the point counts for a worst ζ: above zero wind (at U = 0 nothing is damped
    /// aerodynamically, and a setting that acts through the air would tie there), resolved
    /// (an unresolved chain harmonic's damping is the discretization's), not neutral, ζ
    /// defined.
    pub fn rankable(&self) -> bool {
        self.wind_speed > 0.0 && self.resolved && self.stability != Stability::Neutral && self.zeta.is_some()
    }
}

/// A named mode's whole branch: its longest track of that name joined with the tracks it
/// continues and is continued by (a branch is split where its classifier name changes,
/// e.g. the relative added-mass form's pitch branch is `mixed:axial_spring+pitch` above
/// 13 m/s).
#[derive(Debug, Clone)]
pub struct Branch {
    /// The joined track: the seed's key, id, block and flags, named by the name most of its
    /// points carry (ties: the seed's), without `continues`/`continued_by`; its points are
    /// every piece's, in speed order.
    pub track: TrackedMode,
    /// `track.points` as the rankings read them, in the same order.
    pub points: Vec<ModePoint>,
}

impl Branch {
    /// The branch at sweep point `point`, if it has one there.
    pub fn at(&self, point: usize) -> Option<&ModePoint> {
        self.points.iter().find(|p| p.point == point)
    }

    /// Some point of the branch is a mode the chain does not resolve.
    pub fn unresolved_somewhere(&self) -> bool {
        self.points.iter().any(|p| !p.resolved)
    }

    /// Some point of the branch counts for a worst ζ ([`ModePoint::rankable`]).
    pub fn has_rankable_point(&self) -> bool {
        self.points.iter().any(ModePoint::rankable)
    }
}

/// The least-damped mode of one analysis: the smallest ζ over both blocks' resolved,
/// non-neutral modes with ζ defined (the first of equal ones, in block and mode order).
pub(super) fn least_damped_of(a: &Analysis) -> Option<LeastDamped> {
    a.blocks
        .iter()
        .flat_map(|b| b.modes.iter())
        .filter(|m| m.metrics.stability != Stability::Neutral && m.resolved)
        .filter_map(|m| m.metrics.zeta.map(|z| (m, z)))
        .min_by(|x, y| x.1.total_cmp(&y.1))
        .map(|(m, z)| LeastDamped {
            wind_speed: a.wind_speed,
            block: m.block,
            mode: m.name.clone(),
            zeta: z,
        })
}

impl Sweep {
    /// The blocks the analyses carry, in their order (those of the first analysed point;
    /// every point of one model has the same); none when no point was analysed.
    pub fn blocks(&self) -> Vec<BlockKind> {
        block_kinds(&self.points)
    }

    /// The sweep's wind speeds, in point order [m/s].
    pub fn speeds(&self) -> Vec<f64> {
        self.points.iter().map(|p| p.wind_speed).collect()
    }

    /// The least-damped mode at each point, by index (None: no analysis, or no resolved,
    /// non-neutral mode with ζ defined).
    pub fn least_damped_per_point(&self) -> Vec<Option<LeastDamped>> {
        self.points
            .iter()
            .map(|p| p.analysis().and_then(least_damped_of))
            .collect()
    }

    /// Whether the tracked point `p` of a track of `block` is a resolved mode (false only
    /// for a mode the chain does not resolve; a point without an analysis has no modes).
    pub fn resolved(&self, block: BlockKind, p: &TrackedPoint) -> bool {
        self.points
            .get(p.point)
            .and_then(SweepPoint::analysis)
            .and_then(|a| a.blocks.iter().find(|b| b.kind == block))
            .and_then(|b| b.modes.get(p.mode))
            .is_none_or(|m| m.resolved)
    }

    /// A track's points as the rankings read them, in the track's order.
    pub fn track_points(&self, t: &TrackedMode) -> Vec<ModePoint> {
        t.points
            .iter()
            .map(|p| ModePoint {
                point: p.point,
                wind_speed: p.wind_speed,
                name: p.name.clone(),
                zeta: p.metrics.zeta,
                period_n: p.metrics.period_n,
                stability: p.metrics.stability,
                resolved: self.resolved(t.block, p),
            })
            .collect()
    }

    /// The track with stable key `key` (`<block>.<name>[.<k>]`, unique over the sweep).
    pub fn track(&self, key: &str) -> Option<&TrackedMode> {
        self.tracks.iter().find(|t| t.key == key)
    }

    /// The longest track of `block` named `name` (of equally long ones, the last in
    /// tracking order): the seed of the name's [`Branch`].
    fn longest_named(&self, block: BlockKind, name: &str) -> Option<&TrackedMode> {
        self.tracks
            .iter()
            .filter(|t| t.block == block && t.name == name)
            .max_by_key(|t| t.points.len())
    }

    /// The names of `block`'s tracks, each once, leaving out `mixed:<a>+<b>` (a classifier
    /// mix, not a named mode: its points belong to the branch of the named mode it
    /// continues), ordered by the median ω_n of each name's longest track (the seed of its
    /// [`Branch`]), then by name.
    pub fn mode_names(&self, block: BlockKind) -> Vec<String> {
        let mut names: Vec<(f64, &str)> = vec![];
        for t in self
            .tracks
            .iter()
            .filter(|t| t.block == block && !t.name.starts_with("mixed:"))
        {
            if !names.iter().any(|(_, n)| *n == t.name) {
                let seed = self.longest_named(block, &t.name).expect("the name has a track");
                names.push((seed.median_omega(), &t.name));
            }
        }
        names.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(b.1)));
        names.into_iter().map(|(_, n)| n.to_string()).collect()
    }

    /// A named mode's branch in `block`: its longest track of that name joined with the
    /// tracks it continues and is continued by; none when no track of the block has the
    /// name.
    pub fn branch(&self, block: BlockKind, name: &str) -> Option<Branch> {
        let seed = self.longest_named(block, name)?;
        let by_key = |key: &Option<String>| {
            key.as_ref()
                .and_then(|k| self.tracks.iter().find(|t| t.block == seed.block && &t.key == k))
        };
        let mut pieces = vec![seed];
        let mut at = seed;
        while let Some(before) = by_key(&at.continues).filter(|t| !pieces.iter().any(|p| std::ptr::eq(*p, *t))) {
            pieces.insert(0, before);
            at = before;
        }
        at = seed;
        while let Some(after) = by_key(&at.continued_by).filter(|t| !pieces.iter().any(|p| std::ptr::eq(*p, *t))) {
            pieces.push(after);
            at = after;
        }
        let mut points: Vec<TrackedPoint> = pieces.iter().flat_map(|t| t.points.iter().cloned()).collect();
        points.sort_by(|a, b| a.wind_speed.total_cmp(&b.wind_speed).then(a.point.cmp(&b.point)));
        let count = |n: &str| points.iter().filter(|p| p.name == n).count();
        let name = pieces
            .iter()
            .map(|t| t.name.as_str())
            .max_by(|a, b| count(a).cmp(&count(b)).then((*a == seed.name).cmp(&(*b == seed.name))))
            .unwrap_or(&seed.name)
            .to_string();
        let track = TrackedMode {
            name,
            continues: None,
            continued_by: None,
            points,
            ..seed.clone()
        };
        let points = self.track_points(&track);
        Some(Branch { track, points })
    }

    /// The instability ranges, each with whether its ends are crossings or the ends of its
    /// branch.
    pub fn unstable_ranges(&self) -> Vec<InstabilityRange> {
        self.instability_ranges.clone()
    }
}

/// Every analysis' blocks, in order of first appearance (a network's split can differ
/// between speeds: whole at a zero-wind yaw drift, symmetric/antisymmetric in wind).
pub(crate) fn block_kinds(points: &[super::SweepPoint]) -> Vec<BlockKind> {
    let mut kinds = vec![];
    for a in points.iter().filter_map(|p| p.analysis()) {
        for b in &a.blocks {
            if !kinds.contains(&b.kind) {
                kinds.push(b.kind);
            }
        }
    }
    kinds
}
