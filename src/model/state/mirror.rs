//! Mirror planes of a topology and the mirror map of the state (NETWORK.md sections 3.2
//! and 10). Inertial frame, metres and radians.
//!
//! **Planes**: a vertical plane through the origin at azimuth φ, normal
//! `m̂ = (−sin φ, cos φ, 0)`, in-plane `l̂ = (cos φ, sin φ, 0)`, reflection
//! `S = I − 2m̂m̂ᵀ`. It maps the topology onto itself when every line l has an image line
//! σ(l) (σ an involution) of the same rope (element count, length, section, damping and
//! drag within [`ROPE_TOLERANCE`]) whose ends are the reflected ends: an anchor `r` ↔ the
//! anchor `Sr` (within [`ANCHOR_TOLERANCE`] of the anchors' scale), a body end ↔ the same
//! body at the same body-frame point, which lies in the body's x–z plane. Bodies map to
//! themselves. Candidate azimuths are the anchors' own (mod 180°) and the bisectors of
//! anchor pairs at equal radius; anchors on the vertical axis give none. Whether the wind
//! and the trim share the plane is the caller's check ([`crate::linearize::split`]).
//!
//! **Map** Π (acting on deviations from a symmetric state; f(ΠX) = Πf(X)): a self-mapped
//! node or body c.m. `r → Sr`, `v → Sv`; node k of line j ↔ node k of line σ(j),
//! reflected; a rigid body `(φ, θ, ψ − ψ₀) → (−φ, θ, −(ψ − ψ₀))`, `(p, q, r) → (−p, q, −r)`
//! (its heading ψ₀ in the plane). S is not a signed permutation for general φ: Π is
//! block-diagonal orthogonal, one 3×3 block per triple (or per swapped pair of triples).
//!
//! **Bases** (orthonormal columns over the full state, Π Q_s = Q_s, Π Q_a = −Q_a):
//! symmetric: the l̂ and z components of self-mapped points (names `.l`, `.z`, `.vl`,
//! `.vz`), `(x_j + S x_σ(j))/√2` per inertial component of swapped pairs
//! (`tethers2+3.node7.y.sym`), θ and q; antisymmetric: the m̂ components (`.m`, `.vm`),
//! `(x_j − S x_σ(j))/√2`, φ, ψ, p and r. Every name ends in `.sym` or `.anti`.

use nalgebra::{DMatrix, Matrix3, Vector3};

use super::{StateKind, StateLayout};
use crate::model::params::Tether;
use crate::model::topology::{End, Line};

/// Reflected anchors match within this fraction of the largest anchor radius (1 for
/// anchors at the origin): far above the rounding of `R(cos β, sin β, 0)` (~1e-16), far
/// below any distinct winch layout.
pub const ANCHOR_TOLERANCE: f64 = 1e-9;

/// Swapped ropes match within this relative difference per property: the nominal lengths
/// come from a Newton solve (`crate::trim::network_lengths`, 1e-8 m on 433 m ≈ 2e-11), so
/// equal lengths differ by far less; a configuration off the plane differs by far more.
/// The trim's symmetry is checked sharply by the caller.
pub const ROPE_TOLERANCE: f64 = 1e-9;

/// A plane that maps the topology onto itself.
#[derive(Debug, Clone, PartialEq)]
pub struct TopologyMirror {
    /// φ in [0, π) [rad].
    pub azimuth: f64,
    /// σ: line index → its image line.
    pub line_image: Vec<usize>,
}

impl TopologyMirror {
    /// m̂ = (−sin φ, cos φ, 0).
    pub fn normal(&self) -> Vector3<f64> {
        crate::model::vertical_plane::normal(self.azimuth)
    }

    /// l̂ = (cos φ, sin φ, 0).
    pub fn in_plane(&self) -> Vector3<f64> {
        crate::model::vertical_plane::in_plane(self.azimuth)
    }

    /// S = I − 2m̂m̂ᵀ.
    pub fn reflection(&self) -> Matrix3<f64> {
        crate::model::vertical_plane::reflection(self.azimuth)
    }
}

/// The mirror map of a layout for one plane, with its symmetric and antisymmetric bases.
#[derive(Debug, Clone)]
pub struct MirrorMap {
    pub plane: TopologyMirror,
    /// Π (len × len), on deviations from a symmetric state.
    pub matrix: DMatrix<f64>,
    /// Q_s (len × n_s), orthonormal columns.
    pub symmetric: DMatrix<f64>,
    pub symmetric_names: Vec<String>,
    /// Q_a (len × n_a), orthonormal columns.
    pub antisymmetric: DMatrix<f64>,
    pub antisymmetric_names: Vec<String>,
}

fn close(a: f64, b: f64, tolerance: f64) -> bool {
    (a - b).abs() <= tolerance * a.abs().max(b.abs())
}

/// Do two ropes match property by property ([`ROPE_TOLERANCE`])?
fn same_rope(a: &Tether, b: &Tether) -> bool {
    let t = ROPE_TOLERANCE;
    a.elements == b.elements
        && a.damping_rule == b.damping_rule
        && a.drag_lumping == b.drag_lumping
        && [
            (a.length, b.length),
            (a.diameter, b.diameter),
            (a.linear_density, b.linear_density),
            (a.axial_stiffness, b.axial_stiffness),
            (a.damping_ratio, b.damping_ratio),
            (a.normal_drag, b.normal_drag),
            (a.tangential_drag, b.tangential_drag),
            (
                a.constant_damping.unwrap_or(f64::NAN),
                b.constant_damping.unwrap_or(f64::NAN),
            ),
        ]
        .iter()
        .all(|&(x, y)| (x.is_nan() && y.is_nan()) || close(x, y, t))
}

/// Is end `b` the image of end `a` under `s` (anchors within `tolerance` [m])?
fn image_end(a: &End, b: &End, s: &Matrix3<f64>, tolerance: f64) -> bool {
    match (a, b) {
        (End::Anchor(r), End::Anchor(q)) => (s * r - q).norm() <= tolerance,
        (End::Body { body: i, point: p }, End::Body { body: j, point: q }) => i == j && p == q && p.y == 0.0,
        _ => false,
    }
}

/// The image lines of plane `phi`, if it maps the topology onto itself.
fn line_images(lines: &[Line], phi: f64, tolerance: f64) -> Option<Vec<usize>> {
    let plane = TopologyMirror {
        azimuth: phi,
        line_image: vec![],
    };
    let s = plane.reflection();
    let image: Vec<usize> = lines
        .iter()
        .map(|a| {
            lines.iter().position(|b| {
                same_rope(&a.tether, &b.tether)
                    && image_end(&a.bottom, &b.bottom, &s, tolerance)
                    && image_end(&a.top, &b.top, &s, tolerance)
            })
        })
        .collect::<Option<_>>()?;
    image.iter().enumerate().all(|(l, &k)| image[k] == l).then_some(image)
}

/// The planes through the vertical axis that map the topology onto itself, by increasing
/// azimuth (see the module doc). Bodies are their own images.
pub(super) fn topology_mirrors(lines: &[Line]) -> Vec<TopologyMirror> {
    let anchors: Vec<Vector3<f64>> = lines
        .iter()
        .flat_map(|l| l.ends())
        .filter_map(|e| match e {
            End::Anchor(r) => Some(*r),
            End::Body { .. } => None,
        })
        .collect();
    let scale = anchors.iter().map(|r| r.xy().norm()).fold(0.0, f64::max);
    let tolerance = ANCHOR_TOLERANCE * scale.max(1.0);
    let half_turn = std::f64::consts::PI;
    let off_axis: Vec<&Vector3<f64>> = anchors.iter().filter(|r| r.xy().norm() > tolerance).collect();
    let mut candidates: Vec<f64> = off_axis.iter().map(|r| r.y.atan2(r.x).rem_euclid(half_turn)).collect();
    for (i, a) in off_axis.iter().enumerate() {
        for b in &off_axis[i + 1..] {
            if (a.xy().norm() - b.xy().norm()).abs() <= tolerance {
                let mid = 0.5 * (a.y.atan2(a.x) + b.y.atan2(b.x));
                candidates.push(mid.rem_euclid(half_turn));
            }
        }
    }
    // Fold φ ≈ π onto 0, sort (total order), merge candidates equal within the tolerance.
    let mut candidates: Vec<f64> = candidates
        .into_iter()
        .map(|phi| if half_turn - phi <= ANCHOR_TOLERANCE { 0.0 } else { phi })
        .collect();
    candidates.sort_by(f64::total_cmp);
    candidates.dedup_by(|b, a| *b - *a <= ANCHOR_TOLERANCE);
    candidates
        .into_iter()
        .filter_map(|phi| {
            line_images(lines, phi, tolerance).map(|line_image| TopologyMirror {
                azimuth: phi,
                line_image,
            })
        })
        .collect()
}

/// The combined name of swapped lines: `tether2` + `tether3` → `tethers2+3` (a shared
/// stem then digits), else `a+b`.
fn pair_name(a: &str, b: &str) -> String {
    let stem = |s: &str| s.trim_end_matches(|c: char| c.is_ascii_digit()).len();
    let (sa, sb) = (stem(a), stem(b));
    if sa == sb && sa < a.len() && sb < b.len() && a[..sa] == b[..sb] {
        format!("{}s{}+{}", &a[..sa], &a[sa..], &b[sb..])
    } else {
        format!("{a}+{b}")
    }
}

/// Columns of a basis under construction.
#[derive(Default)]
struct Columns {
    entries: Vec<Vec<(usize, f64)>>,
    names: Vec<String>,
}

impl Columns {
    fn push(&mut self, name: String, entries: Vec<(usize, f64)>) {
        self.names.push(name);
        self.entries.push(entries);
    }

    fn matrix(&self, len: usize) -> DMatrix<f64> {
        let mut q = DMatrix::zeros(len, self.entries.len());
        for (k, column) in self.entries.iter().enumerate() {
            for &(i, v) in column {
                q[(i, k)] += v;
            }
        }
        q
    }
}

/// A vector's entries at the triple starting at `first`.
fn at(first: usize, v: &Vector3<f64>) -> Vec<(usize, f64)> {
    (0..3).map(|c| (first + c, v[c])).collect()
}

const TRANSLATION: [&str; 2] = ["", "v"];
const AXES: [&str; 3] = ["x", "y", "z"];
/// A rigid body's Euler angles and rates: (offset, name, symmetric?).
const ROTATION: [(usize, &str, bool); 6] = [
    (super::EULER, "phi", false),
    (super::EULER + 1, "theta", true),
    (super::EULER + 2, "psi", false),
    (super::RATES, "p", false),
    (super::RATES + 1, "q", true),
    (super::RATES + 2, "r", false),
];

impl StateLayout {
    /// The planes that map this topology onto itself ([`topology_mirrors`]).
    pub fn mirror_planes(&self) -> &[TopologyMirror] {
        &self.mirror_planes
    }

    /// The mirror map and bases of `plane`; `None` when the layout has auxiliary states
    /// that no line owns (their parity is defined for the plane y = 0 only). A line's
    /// states ([`StateLayout::line_states`], scalars) follow the line: a self-mapped line's
    /// are symmetric, a swapped pair's combine to `(c_j ± c_σ(j))/√2`.
    pub fn mirror_map(&self, plane: &TopologyMirror) -> Option<MirrorMap> {
        let owned = |i: usize| self.line_states.iter().any(|s| s.index == i);
        if (0..self.len()).any(|i| self.entries[i].kind == StateKind::Auxiliary && !owned(i)) {
            return None;
        }
        let n = self.len();
        let s = plane.reflection();
        let (l_hat, m_hat, z_hat) = (plane.in_plane(), plane.normal(), Vector3::z());
        let mut pi = DMatrix::zeros(n, n);
        let (mut sym, mut anti) = (Columns::default(), Columns::default());
        let r = std::f64::consts::FRAC_1_SQRT_2;
        let put = |pi: &mut DMatrix<f64>, to: usize, from: usize| {
            for i in 0..3 {
                for j in 0..3 {
                    pi[(to + i, from + j)] = s[(i, j)];
                }
            }
        };
        for (l, &image) in plane.line_image.iter().enumerate() {
            if image < l {
                continue;
            }
            for node in 1..self.line_elements[l] {
                let (a, b) = (self.line_node(l, node), self.line_node(image, node));
                for t in 0..2 {
                    put(&mut pi, a + 3 * t, b + 3 * t);
                    put(&mut pi, b + 3 * t, a + 3 * t);
                }
                if image == l {
                    let point = format!("{}node{node}", self.prefix(l));
                    for (t, v) in TRANSLATION.iter().enumerate() {
                        let first = a + 3 * t;
                        sym.push(format!("{point}.{v}l.sym"), at(first, &l_hat));
                        sym.push(format!("{point}.{v}z.sym"), at(first, &z_hat));
                        anti.push(format!("{point}.{v}m.anti"), at(first, &m_hat));
                    }
                } else {
                    let point = format!("{}.node{node}", pair_name(&self.line_names[l], &self.line_names[image]));
                    for (t, v) in TRANSLATION.iter().enumerate() {
                        for (c, axis) in AXES.iter().enumerate() {
                            let e = Vector3::ith(c, 1.0);
                            let mut plus = vec![(a + 3 * t + c, r)];
                            plus.extend(at(b + 3 * t, &(s * e * r)));
                            let mut minus = vec![(a + 3 * t + c, r)];
                            minus.extend(at(b + 3 * t, &(-s * e * r)));
                            sym.push(format!("{point}.{v}{axis}.sym"), plus);
                            anti.push(format!("{point}.{v}{axis}.anti"), minus);
                        }
                    }
                }
            }
        }
        for (b, name) in self.body_names.iter().enumerate() {
            let first = self.body(b);
            for (t, v) in TRANSLATION.iter().enumerate() {
                let k = first + 3 * t;
                put(&mut pi, k, k);
                sym.push(format!("{name}.{v}l.sym"), at(k, &l_hat));
                sym.push(format!("{name}.{v}z.sym"), at(k, &z_hat));
                anti.push(format!("{name}.{v}m.anti"), at(k, &m_hat));
            }
            if self.points[self.body_points[b]].len == 12 {
                for (offset, state, even) in ROTATION {
                    let k = first + offset;
                    pi[(k, k)] = if even { 1.0 } else { -1.0 };
                    let (columns, suffix) = if even { (&mut sym, "sym") } else { (&mut anti, "anti") };
                    columns.push(format!("{name}.{state}.{suffix}"), vec![(k, 1.0)]);
                }
            }
        }
        for a in &self.line_states {
            let image = plane.line_image[a.line];
            if image < a.line {
                continue;
            }
            let b = self
                .line_states
                .iter()
                .find(|b| b.line == image && b.stem == a.stem && b.tail == a.tail)?;
            pi[(a.index, b.index)] = 1.0;
            pi[(b.index, a.index)] = 1.0;
            if image == a.line {
                sym.push(format!("{}.sym", self.entries[a.index].name), vec![(a.index, 1.0)]);
            } else {
                let name = format!("{}{}+{}{}", a.stem, a.number, b.number, a.tail);
                sym.push(format!("{name}.sym"), vec![(a.index, r), (b.index, r)]);
                anti.push(format!("{name}.anti"), vec![(a.index, r), (b.index, -r)]);
            }
        }
        Some(MirrorMap {
            plane: plane.clone(),
            matrix: pi,
            symmetric: sym.matrix(n),
            symmetric_names: sym.names,
            antisymmetric: anti.matrix(n),
            antisymmetric_names: anti.names,
        })
    }
}
