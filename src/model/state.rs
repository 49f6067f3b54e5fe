//! The state layout, built from the topology ([`super::topology`]): the only source of
//! state offsets, names, kinds, owners, the mirror map (and so the block split) and the
//! sparsity pattern of `∂f/∂X` (and so the colouring of every finite-difference Jacobian).
//!
//! Order: the free nodes of every line in line order (node 1 … n−1, each
//! `x, y, z, vx, vy, vz`: inertial position [m] and velocity [m/s]), then every body in
//! body order: a point mass `x, y, z, vx, vy, vz`; a rigid body `x, y, z` (c.m.),
//! `vx, vy, vz` (c.m. inertial velocity), `phi, theta, psi` (Z-Y-X Euler angles [rad]),
//! `p, q, r` (body rates [rad/s]). Names: `node{i}.x` when the system has one line,
//! `{line}.node{i}.x` otherwise; `{body}.theta`. For the single tether of MODEL.md
//! section 6 this is the 6n + 6 layout of the thesis: `node1.x … node{n−1}.vz`, then
//! `aerostat.x … aerostat.r`.
//!
//! **Mirror map** (MODEL.md section 9): when every anchor and every line's body point lies
//! in the x–z plane, the plane y = 0 maps the system onto itself; each state maps to itself
//! with sign +1 (x, z positions and velocities, θ, q: *even*) or −1 (y, vy, φ, ψ, p, r:
//! *odd*). Linearized about a mirror-symmetric trim, A maps even states only to even
//! derivatives and odd to odd: the even block is the longitudinal one (4n + 2 states for
//! the single tether), the odd block the lateral one (2n + 4). Without the symmetry the
//! layout has one block of every state.
//!
//! **General mirror planes** (NETWORK.md section 10, [`mirror`]): a vertical plane at any
//! azimuth φ that maps the topology onto itself, swapping lines (the network's tethers 2
//! and 3 at φ = 0); its map Π is block-diagonal orthogonal, and its blocks are over
//! combined (symmetric, antisymmetric) coordinates, not over subsets of states. Which plane
//! a trim lies on (wind, trim symmetry) is decided by `crate::linearize::split`.
//!
//! **Sparsity**: every node and body is a *point*; an element joins the points at its two
//! ends (an anchor is no point). The derivative of a state of point P depends only on the
//! states of P and of the points that share an element with P (the element law is local,
//! MODEL.md section 4; a rigid body's 12 derivatives depend on all of its 12 states).

mod mirror;

pub use mirror::{MirrorMap, TopologyMirror, ANCHOR_TOLERANCE, ROPE_TOLERANCE};

use super::auxiliary::LinearAuxiliary;
use super::topology::{Body, End, Line};
use crate::jacobian::{Colouring, Pattern};

/// What a state is, for the finite-difference step and the block split.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StateKind {
    Position,
    Velocity,
    Angle,
    Rate,
    /// A state that is not mechanics ([`super::auxiliary`]): its step and unit are its own.
    Auxiliary,
}

/// Which part of the system a state belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Owner {
    /// Free node `node` (1 … n−1) of line `line`.
    Node {
        line: usize,
        node: usize,
    },
    Body(usize),
    /// State `state` of auxiliary group `group` ([`super::auxiliary`]).
    Auxiliary {
        group: usize,
        state: usize,
    },
}

/// How a state maps under the mirror plane y = 0.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Parity {
    /// Maps to itself (x, z, θ, q …).
    Even,
    /// Maps to minus itself (y, φ, ψ, p, r …).
    Odd,
}

/// The two blocks of a mirror-symmetric trim, or the one block without symmetry.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum BlockKind {
    /// The mirror-even states (plane y = 0, every point its own image).
    Longitudinal,
    /// The mirror-odd states (plane y = 0, every point its own image).
    Lateral,
    /// The symmetric coordinates of a network on a mirror plane ([`MirrorMap`]).
    Symmetric,
    /// The antisymmetric coordinates of a network on a mirror plane ([`MirrorMap`]).
    Antisymmetric,
    /// Every state (no mirror symmetry).
    Full,
}

impl BlockKind {
    pub fn as_str(&self) -> &'static str {
        match self {
            Self::Longitudinal => "longitudinal",
            Self::Lateral => "lateral",
            Self::Symmetric => "symmetric",
            Self::Antisymmetric => "antisymmetric",
            Self::Full => "full",
        }
    }
}

/// One state.
#[derive(Debug, Clone, PartialEq)]
pub struct Entry {
    pub name: String,
    pub kind: StateKind,
    pub owner: Owner,
    /// 0, 1, 2 for the x, y, z (or φ, θ, ψ; p, q, r) component of its triple.
    pub component: usize,
    pub parity: Parity,
    /// The unit of the state (m, m/s, rad, rad/s, or an auxiliary state's own).
    pub unit: String,
    /// The central-difference step of an auxiliary state (mechanical states take theirs
    /// from the linearize settings by kind).
    pub step: Option<f64>,
}

/// Offsets inside a rigid body's 12 states.
pub const POSITION: usize = 0;
pub const VELOCITY: usize = 3;
pub const EULER: usize = 6;
pub const RATES: usize = 9;

const TRIPLE_SUFFIX: [&str; 12] = ["x", "y", "z", "vx", "vy", "vz", "phi", "theta", "psi", "p", "q", "r"];
const KINDS: [StateKind; 4] = [
    StateKind::Position,
    StateKind::Velocity,
    StateKind::Angle,
    StateKind::Rate,
];
const UNITS: [&str; 4] = ["m", "m/s", "rad", "rad/s"];
/// Translations: y is odd. Rotations (about x, y, z): only the y-axis one is even.
const TRANSLATION_PARITY: [Parity; 3] = [Parity::Even, Parity::Odd, Parity::Even];
const ROTATION_PARITY: [Parity; 3] = [Parity::Odd, Parity::Even, Parity::Odd];

/// A node or a body: the unit of the sparsity pattern.
#[derive(Debug, Clone, PartialEq)]
struct Point {
    first: usize,
    len: usize,
    /// Points sharing an element with this one (itself excluded, sorted, unique).
    neighbours: Vec<usize>,
}

/// An auxiliary group's place in the layout.
#[derive(Debug, Clone, PartialEq)]
struct AuxiliaryBlock {
    first: usize,
    /// For each of its states (as a column), the group's rows that depend on it.
    rows_of_column: Vec<Vec<usize>>,
}

/// The layout of the state vector of one topology.
#[derive(Debug, Clone, PartialEq)]
pub struct StateLayout {
    entries: Vec<Entry>,
    /// Elements per line.
    line_elements: Vec<usize>,
    /// Offset of each line's node 1.
    line_offsets: Vec<usize>,
    /// Offset of each body's first state.
    body_offsets: Vec<usize>,
    /// Index of the first point of each line's nodes, then of each body.
    line_points: Vec<usize>,
    body_points: Vec<usize>,
    points: Vec<Point>,
    line_names: Vec<String>,
    body_names: Vec<String>,
    mirror_symmetric: bool,
    /// The planes through the vertical axis that map the topology onto itself.
    mirror_planes: Vec<TopologyMirror>,
    /// Per auxiliary group: its first state and its rows' dependencies on its own states.
    auxiliary: Vec<AuxiliaryBlock>,
    /// (mechanical column, auxiliary row) pairs: the auxiliary rows reading a mechanical state.
    auxiliary_reads: Vec<(usize, usize)>,
    /// (auxiliary column, mechanical row) pairs: the mechanical rows reading an auxiliary
    /// state (a gust velocity at a station, [`super::gust`]).
    mechanics_reads: Vec<(usize, usize)>,
    /// The end points of each line's elements (element e at entry e − 1; `None` for an
    /// anchor end).
    element_points: Vec<Vec<[Option<usize>; 2]>>,
    /// The colouring of `∂f/∂X` from [`Self::pattern`], computed once.
    colouring: Colouring,
    /// Auxiliary states that belong to one line (a winch controller's, [`super::control`]):
    /// under a mirror plane they follow their line.
    line_states: Vec<LineState>,
}

/// An auxiliary state owned by a line: named `{stem}{number}{tail}` (`control.delay2.s1`),
/// where `number` is its line's, so that the state of an image line is the one with the
/// same stem and tail.
#[derive(Debug, Clone, PartialEq)]
pub struct LineState {
    pub index: usize,
    pub line: usize,
    pub stem: String,
    pub number: String,
    pub tail: String,
}

impl StateLayout {
    /// The layout of a topology (assumed to pass [`super::topology::check_topology`]).
    pub fn of(bodies: &[Body], lines: &[Line]) -> Self {
        let mut entries = vec![];
        let mut line_offsets = vec![];
        let mut line_points = vec![];
        let mut points: Vec<Point> = vec![];
        let prefix = |line: &Line| {
            if lines.len() == 1 {
                String::new()
            } else {
                format!("{}.", line.name)
            }
        };
        for (l, line) in lines.iter().enumerate() {
            line_offsets.push(entries.len());
            line_points.push(points.len());
            for node in 1..line.elements() {
                points.push(Point {
                    first: entries.len(),
                    len: 6,
                    neighbours: vec![],
                });
                for k in 0..6 {
                    entries.push(Entry {
                        name: format!("{}node{node}.{}", prefix(line), TRIPLE_SUFFIX[k]),
                        kind: KINDS[k / 3],
                        owner: Owner::Node { line: l, node },
                        component: k % 3,
                        parity: TRANSLATION_PARITY[k % 3],
                        unit: UNITS[k / 3].into(),
                        step: None,
                    });
                }
            }
        }
        let mut body_offsets = vec![];
        let mut body_points = vec![];
        for (b, body) in bodies.iter().enumerate() {
            body_offsets.push(entries.len());
            body_points.push(points.len());
            let len = if body.is_rigid() { 12 } else { 6 };
            points.push(Point {
                first: entries.len(),
                len,
                neighbours: vec![],
            });
            for k in 0..len {
                entries.push(Entry {
                    name: format!("{}.{}", body.name, TRIPLE_SUFFIX[k]),
                    kind: KINDS[k / 3],
                    owner: Owner::Body(b),
                    component: k % 3,
                    parity: if k < 6 {
                        TRANSLATION_PARITY[k % 3]
                    } else {
                        ROTATION_PARITY[k % 3]
                    },
                    unit: UNITS[k / 3].into(),
                    step: None,
                });
            }
        }
        // Elements join consecutive nodes of a line, and its end nodes to body points.
        let end_point = |end: &End| match end {
            End::Anchor(_) => None,
            End::Body { body, .. } => Some(body_points[*body]),
        };
        let mut element_points = vec![];
        for (l, line) in lines.iter().enumerate() {
            let n = line.elements();
            let node_point = |i: usize| -> Option<usize> {
                match i {
                    0 => end_point(&line.bottom),
                    i if i == n => end_point(&line.top),
                    i => Some(line_points[l] + i - 1),
                }
            };
            let mut ends = vec![];
            for e in 1..=n {
                if let (Some(a), Some(b)) = (node_point(e - 1), node_point(e)) {
                    points[a].neighbours.push(b);
                    points[b].neighbours.push(a);
                }
                ends.push([node_point(e - 1), node_point(e)]);
            }
            element_points.push(ends);
        }
        for p in &mut points {
            p.neighbours.sort_unstable();
            p.neighbours.dedup();
        }
        let in_plane = |end: &End| match end {
            End::Anchor(r) | End::Body { point: r, .. } => r.y == 0.0,
        };
        let mirror_symmetric = lines.iter().all(|l| l.ends().into_iter().all(in_plane));
        let mut layout = Self {
            entries,
            line_elements: lines.iter().map(Line::elements).collect(),
            line_offsets,
            body_offsets,
            line_points,
            body_points,
            points,
            line_names: lines.iter().map(|l| l.name.clone()).collect(),
            body_names: bodies.iter().map(|b| b.name.clone()).collect(),
            mirror_symmetric,
            mirror_planes: mirror::topology_mirrors(lines),
            auxiliary: vec![],
            auxiliary_reads: vec![],
            mechanics_reads: vec![],
            element_points,
            colouring: Colouring::plain(0, 0),
            line_states: vec![],
        };
        layout.colouring = Colouring::of(Pattern::new(layout.pattern(), layout.len()));
        layout
    }

    /// The column colouring of every finite-difference `∂f/∂X` of this layout.
    pub fn colouring(&self) -> &Colouring {
        &self.colouring
    }

    pub fn len(&self) -> usize {
        self.entries.len()
    }

    pub fn is_empty(&self) -> bool {
        self.entries.is_empty()
    }

    pub fn entries(&self) -> &[Entry] {
        &self.entries
    }

    pub fn lines(&self) -> usize {
        self.line_elements.len()
    }

    pub fn bodies(&self) -> usize {
        self.body_offsets.len()
    }

    /// Elements of line `line`.
    pub fn line_elements(&self, line: usize) -> usize {
        self.line_elements[line]
    }

    /// Index of line `line`'s node 1 (its free nodes follow, 6 states each).
    #[inline]
    pub fn line_offset(&self, line: usize) -> usize {
        self.line_offsets[line]
    }

    /// Index of free node `node`'s x (1 … n−1) on line `line`; velocity starts 3 later.
    #[inline]
    pub fn line_node(&self, line: usize, node: usize) -> usize {
        debug_assert!(node >= 1 && node < self.line_elements[line]);
        self.line_offsets[line] + 6 * (node - 1)
    }

    /// Index of body `body`'s first state; add [`POSITION`], [`VELOCITY`] (and for a rigid
    /// body [`EULER`], [`RATES`]).
    pub fn body(&self, body: usize) -> usize {
        self.body_offsets[body]
    }

    /// Elements of the first line: the tether of the single-tether case.
    pub fn elements(&self) -> usize {
        self.line_elements[0]
    }

    /// [`Self::line_node`] of the first line.
    pub fn node(&self, i: usize) -> usize {
        self.line_node(0, i)
    }

    /// [`Self::body`] of the first body: the aerostat of the single-tether case.
    pub fn aerostat(&self) -> usize {
        self.body(0)
    }

    /// The name of state `index`, e.g. `node3.z` or `aerostat.theta`.
    pub fn name(&self, index: usize) -> String {
        self.entries[index].name.clone()
    }

    pub fn names(&self) -> Vec<String> {
        self.entries.iter().map(|e| e.name.clone()).collect()
    }

    /// Index of a state by name.
    pub fn index_of(&self, name: &str) -> Option<usize> {
        self.entries.iter().position(|e| e.name == name)
    }

    pub fn kind(&self, index: usize) -> StateKind {
        self.entries[index].kind
    }

    /// Does the plane y = 0 map the system onto itself?
    pub fn mirror_symmetric(&self) -> bool {
        self.mirror_symmetric
    }

    /// The blocks of a trim with the layout's symmetry, each with its states in index
    /// order: longitudinal (even) then lateral (odd), or one full block.
    pub fn blocks(&self) -> Vec<(BlockKind, Vec<usize>)> {
        if !self.mirror_symmetric {
            return vec![(BlockKind::Full, (0..self.len()).collect())];
        }
        let of = |parity| (0..self.len()).filter(|&i| self.entries[i].parity == parity).collect();
        vec![
            (BlockKind::Longitudinal, of(Parity::Even)),
            (BlockKind::Lateral, of(Parity::Odd)),
        ]
    }

    /// Does state `index` belong to the longitudinal (mirror-even) block?
    pub fn is_longitudinal(&self, index: usize) -> bool {
        self.entries[index].parity == Parity::Even
    }

    pub fn longitudinal_indices(&self) -> Vec<usize> {
        (0..self.len()).filter(|&i| self.is_longitudinal(i)).collect()
    }

    pub fn lateral_indices(&self) -> Vec<usize> {
        (0..self.len()).filter(|&i| !self.is_longitudinal(i)).collect()
    }

    /// The prefix of line `line`'s state names: empty with one line, else `{name}.`.
    fn prefix(&self, line: usize) -> String {
        if self.lines() == 1 {
            String::new()
        } else {
            format!("{}.", self.line_names[line])
        }
    }

    /// The point (node or body) of a state.
    fn point_of(&self, index: usize) -> usize {
        match self.entries[index].owner {
            Owner::Node { line, node } => self.line_points[line] + node - 1,
            Owner::Body(b) => self.body_points[b],
            Owner::Auxiliary { .. } => panic!("auxiliary state `{}` has no point", self.entries[index].name),
        }
    }

    /// The points whose states a state of point `p`'s derivative may depend on (and, the
    /// relation being symmetric, whose derivatives a state of `p` may change).
    fn reach(&self, p: usize) -> impl Iterator<Item = usize> + '_ {
        std::iter::once(p).chain(self.points[p].neighbours.iter().copied())
    }

    /// The sparsity of `∂f/∂X`: for every column (state) the rows (state derivatives) it
    /// can change, ascending.
    pub fn pattern(&self) -> Vec<Vec<usize>> {
        (0..self.len())
            .map(|j| {
                let mut rows: Vec<usize> = match self.entries[j].owner {
                    Owner::Auxiliary { group, state } => {
                        let block = &self.auxiliary[group];
                        block.rows_of_column[state].iter().map(|r| block.first + r).collect()
                    }
                    _ => self
                        .reach(self.point_of(j))
                        .flat_map(|q| self.points[q].first..self.points[q].first + self.points[q].len)
                        .collect(),
                };
                rows.extend(self.auxiliary_reads.iter().filter(|(c, _)| *c == j).map(|(_, r)| *r));
                rows.extend(self.mechanics_reads.iter().filter(|(c, _)| *c == j).map(|(_, r)| *r));
                rows.sort_unstable();
                rows.dedup();
                rows
            })
            .collect()
    }

    /// The layout with an auxiliary group appended: its states are `{group}.{suffix}`, its
    /// rows read its own states where `dynamics` is non-zero and the states `reads` (pairs
    /// of group row and layout index). The colouring is rebuilt.
    pub fn with_auxiliary(&self, group: &LinearAuxiliary, reads: &[(usize, usize)]) -> Self {
        let mut layout = self.clone();
        let first = layout.entries.len();
        let index = layout.auxiliary.len();
        for (k, s) in group.states.iter().enumerate() {
            layout.entries.push(Entry {
                name: format!("{}.{}", group.name, s.suffix),
                kind: StateKind::Auxiliary,
                owner: Owner::Auxiliary { group: index, state: k },
                component: 0,
                parity: s.parity,
                unit: s.unit.clone(),
                step: Some(s.step),
            });
        }
        let m = group.states.len();
        layout.auxiliary.push(AuxiliaryBlock {
            first,
            rows_of_column: (0..m)
                .map(|c| (0..m).filter(|&r| group.dynamics[(r, c)] != 0.0).collect())
                .collect(),
        });
        layout
            .auxiliary_reads
            .extend(reads.iter().map(|&(row, state)| (state, first + row)));
        layout.colouring = Colouring::of(Pattern::new(layout.pattern(), layout.len()));
        layout
    }

    /// The layout with the derivatives of a gust station's point(s) reading the auxiliary
    /// states `columns` ([`super::gust`]): a body station's rows are the body's states, an
    /// element station's the states of the element's two end points. The colouring is
    /// rebuilt.
    pub fn with_station_reads(&self, columns: &[usize], point: super::gust::StationPoint) -> Self {
        let mut layout = self.clone();
        let points: Vec<usize> = match point {
            super::gust::StationPoint::Body(b) => vec![self.body_points[b]],
            super::gust::StationPoint::Element { line, element } => self.element_points[line][element - 1]
                .iter()
                .flatten()
                .copied()
                .collect(),
        };
        for &c in columns {
            for &p in &points {
                let point = &self.points[p];
                layout
                    .mechanics_reads
                    .extend((point.first..point.first + point.len).map(|r| (c, r)));
            }
        }
        layout.colouring = Colouring::of(Pattern::new(layout.pattern(), layout.len()));
        layout
    }

    /// The layout with a group of auxiliary states of line `line` appended (a winch
    /// controller, [`super::control`]): the states are `{stem}{number}{tail}` for each
    /// `(stem, tail, unit, step)`, even under the plane y = 0, following their line under
    /// a mirror plane. Their rows read every state of the group and the layout states
    /// `reads`; the rows `writes` (layout indices) read every state of the group and the
    /// layout states `write_reads`. Returns the layout and the group's first index. The
    /// colouring is rebuilt.
    pub fn with_line_group(
        &self,
        line: usize,
        number: &str,
        states: &[(String, String, String, f64)],
        reads: &[usize],
        writes: &[usize],
        write_reads: &[usize],
    ) -> (Self, usize) {
        let mut layout = self.clone();
        let first = layout.entries.len();
        let index = layout.auxiliary.len();
        let m = states.len();
        for (k, (stem, tail, unit, step)) in states.iter().enumerate() {
            layout.entries.push(Entry {
                name: format!("{stem}{number}{tail}"),
                kind: StateKind::Auxiliary,
                owner: Owner::Auxiliary { group: index, state: k },
                component: 0,
                parity: Parity::Even,
                unit: unit.clone(),
                step: Some(*step),
            });
            layout.line_states.push(LineState {
                index: first + k,
                line,
                stem: stem.clone(),
                number: number.to_string(),
                tail: tail.clone(),
            });
        }
        layout.auxiliary.push(AuxiliaryBlock {
            first,
            rows_of_column: vec![(0..m).collect(); m],
        });
        for &c in reads {
            layout.auxiliary_reads.extend((0..m).map(|r| (c, first + r)));
        }
        for &r in writes {
            layout.mechanics_reads.extend((0..m).map(|c| (first + c, r)));
            layout.mechanics_reads.extend(write_reads.iter().map(|&c| (c, r)));
        }
        layout.colouring = Colouring::of(Pattern::new(layout.pattern(), layout.len()));
        (layout, first)
    }

    /// The states of the points at the ends of element `element` (1 … n) of line `line`
    /// (none for an anchor end).
    pub fn element_end_states(&self, line: usize, element: usize) -> Vec<usize> {
        self.element_points[line][element - 1]
            .iter()
            .flatten()
            .flat_map(|&p| self.points[p].first..self.points[p].first + self.points[p].len)
            .collect()
    }

    /// The auxiliary states owned by a line ([`Self::with_line_group`]).
    pub fn line_states(&self) -> &[LineState] {
        &self.line_states
    }

    /// The sparsity of a Jacobian whose columns are the states `columns` and whose rows are
    /// quantities attached to the states `rows` (one row per listed state): row k of column
    /// c is structurally non-zero when the points of `rows[k]` and `columns[c]` share an
    /// element or are one point. For the trim's static residual, whose rows are the loads
    /// dual to its unknowns. Both lists hold mechanical states only.
    pub fn pattern_between(&self, columns: &[usize], rows: &[usize]) -> Vec<Vec<usize>> {
        let mut by_point: Vec<Vec<usize>> = vec![vec![]; self.points.len()];
        for (k, &s) in rows.iter().enumerate() {
            by_point[self.point_of(s)].push(k);
        }
        columns
            .iter()
            .map(|&c| {
                let mut r: Vec<usize> = self
                    .reach(self.point_of(c))
                    .flat_map(|q| by_point[q].iter().copied())
                    .collect();
                r.sort_unstable();
                r
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{parse_case, Model};

    fn single_tether(elements: usize) -> Model {
        let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/cases/baseline.json")).unwrap();
        let n = [format!("tether.elements={elements}")];
        Model::from_case(&parse_case(&text, "baseline.json", &n).unwrap()).unwrap()
    }

    /// The thesis' layout (MODEL.md section 6) and its long/lat split (section 9).
    #[test]
    fn single_tether_sizes_and_names() {
        let model = single_tether(10);
        let s = model.layout();
        assert_eq!(s.len(), 66);
        let blocks = s.blocks();
        assert_eq!(blocks.len(), 2);
        assert_eq!((blocks[0].0, blocks[0].1.len()), (BlockKind::Longitudinal, 4 * 10 + 2));
        assert_eq!((blocks[1].0, blocks[1].1.len()), (BlockKind::Lateral, 2 * 10 + 4));
        assert_eq!(s.name(s.node(3) + 2), "node3.z");
        assert_eq!(s.name(s.aerostat() + EULER + 1), "aerostat.theta");
        assert_eq!(s.name(s.aerostat() + RATES + 1), "aerostat.q");
        assert_eq!(s.index_of("node9.vy"), Some(s.node(9) + 4));
        let lon: Vec<String> = s.longitudinal_indices().iter().map(|&i| s.name(i)).collect();
        assert!(lon.contains(&"aerostat.theta".into()) && lon.contains(&"aerostat.q".into()));
        assert!(!lon.contains(&"aerostat.phi".into()) && !lon.contains(&"node1.y".into()));
        assert_eq!(s.kind(s.aerostat() + EULER), StateKind::Angle);
        assert_eq!(s.kind(s.node(2) + 4), StateKind::Velocity);
        for (i, e) in s.entries().iter().enumerate() {
            assert_eq!(s.index_of(&e.name), Some(i), "names are unique");
        }
    }

    #[test]
    fn single_element_has_only_the_aerostat() {
        let model = single_tether(1);
        let s = model.layout();
        assert_eq!(s.len(), 12);
        assert_eq!(s.aerostat(), 0);
        assert_eq!(s.name(0), "aerostat.x");
        assert_eq!(s.pattern(), vec![(0..12).collect::<Vec<_>>(); 12]);
    }

    /// The pattern built from the topology is the chain's neighbour coupling that used to be
    /// written by hand: node i reaches nodes i − 1 … i + 1 (and the aerostat when
    /// i = n − 1); the aerostat reaches node n − 1 and itself.
    #[test]
    fn the_pattern_is_the_chain_coupling() {
        for n in [2usize, 3, 4, 10] {
            let model = single_tether(n);
            let s = model.layout();
            let node_rows = |i: usize| (s.node(i)..s.node(i) + 6).collect::<Vec<_>>();
            let aerostat_rows = (s.aerostat()..s.len()).collect::<Vec<_>>();
            let pattern = s.pattern();
            for i in 1..n {
                let mut expected = vec![];
                for j in i.saturating_sub(1).max(1)..=(i + 1).min(n - 1) {
                    expected.extend(node_rows(j));
                }
                if i == n - 1 {
                    expected.extend(&aerostat_rows);
                }
                for c in 0..6 {
                    assert_eq!(pattern[s.node(i) + c], expected, "n = {n}, node {i}");
                }
            }
            let mut expected = node_rows(n - 1);
            expected.extend(&aerostat_rows);
            assert_eq!(pattern[s.aerostat()], expected, "n = {n}");
            assert!(s.colouring().groups.len() <= 30);
        }
    }
}
