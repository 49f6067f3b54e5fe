//! The topology of a tethered system: bodies, lines and where the lines' ends are.
//!
//! - A **body** is a rigid 6-DOF body (the streamlined aerostat, MODEL.md section 5) or a
//!   point mass (3 translational DOF: a payload, a confluence ring, a test mass).
//! - A **line** is a lumped-mass tether of `elements` equal elements (MODEL.md section 4)
//!   with n − 1 free nodes between its two ends. Each end is a fixed point (an anchor,
//!   inertial [m]) or a point on a body (body frame [m]; the c.m. of a point mass).
//!
//! The single-tether case (MODEL.md) is one line `tether` from an anchor at the origin to
//! the attachment point `r₁` of one rigid body `aerostat`. The state layout
//! ([`super::state::StateLayout`]), the load assembly ([`super::loads`]), the state
//! derivative ([`super::rhs`]) and the finite-difference sparsity are all built from this
//! description, so nothing downstream assumes one chain with one body on top.

use nalgebra::Vector3;

use super::params::{Aerostat, Tether};
use super::point_drag::PointDrag;

/// Where one end of a line is.
#[derive(Debug, Clone, PartialEq)]
pub enum End {
    /// A fixed point, inertial [m].
    Anchor(Vector3<f64>),
    /// A point on body `body`, body frame [m] (for a point mass, its position: zero).
    Body { body: usize, point: Vector3<f64> },
}

/// A point mass: translation only, loaded by gravity, buoyancy, its lines and, when it has
/// one, its drag ([`super::point_drag`]; NETWORK.md section 6.2).
///
/// Its translation equation is `(m_lumped + m_added) p̈ = F` (NETWORK.md section 5.3: the
/// sphere's `m_e = m + 0.5ρV` plus its lumped half-elements); its weight is `m_lumped g`.
/// With `added_mass = 0` and no drag it is the plain point mass of issue 12.
///
/// `displaced_mass` ρV is the fluid its volume displaces: the Froude–Krylov part of the gust
/// inertia (RESPONSE.md section 2, `turbulence.gust_inertia`), which pushes it with
/// `(ρV + m_added) ġ`; it enters nothing else (the buoyancy is its own field).
#[derive(Debug, Clone, PartialEq)]
pub struct PointMass {
    /// Its own mass [kg].
    pub mass: f64,
    /// Own mass plus half of the end element of every line attached to it [kg]
    /// (the lumping of MODEL.md section 4, as for the aerostat's `m_a`).
    pub lumped_mass: f64,
    /// Upward static force (buoyancy) [N].
    pub buoyancy: f64,
    /// Fluid added mass [kg], in the inertia only (a sphere's 0.5ρV); 0 for none.
    pub added_mass: f64,
    /// Displaced fluid mass ρV [kg], for the gust inertia only; 0 for none.
    pub displaced_mass: f64,
    /// Aerodynamic drag, `None` for none.
    pub drag: Option<PointDrag>,
}

impl PointMass {
    /// The mass its translation equation divides by: lumped plus added [kg].
    pub fn inertial_mass(&self) -> f64 {
        self.lumped_mass + self.added_mass
    }

    /// The mass a gust acceleration ġ pushes with, `ρV + m_added` (Froude–Krylov plus added
    /// mass, RESPONSE.md section 2) [kg].
    pub fn gust_inertia_mass(&self) -> f64 {
        self.displaced_mass + self.added_mass
    }
}

/// How a body moves.
#[derive(Debug, Clone)]
pub enum BodyDynamics {
    /// The streamlined aerostat of MODEL.md section 5: 12 states.
    Rigid(Box<Aerostat>),
    /// 6 states: position and velocity.
    Point(PointMass),
}

/// One body of the system.
#[derive(Debug, Clone)]
pub struct Body {
    /// The prefix of its state names (`aerostat` in the single-tether case).
    pub name: String,
    pub dynamics: BodyDynamics,
}

impl Body {
    pub fn is_rigid(&self) -> bool {
        matches!(self.dynamics, BodyDynamics::Rigid(_))
    }

    /// The mass its translation equation uses without fluid added mass [kg].
    pub fn lumped_mass(&self) -> f64 {
        match &self.dynamics {
            BodyDynamics::Rigid(a) => a.lumped_mass,
            BodyDynamics::Point(p) => p.lumped_mass,
        }
    }

    /// Upward static force [N].
    pub fn buoyancy(&self) -> f64 {
        match &self.dynamics {
            BodyDynamics::Rigid(a) => a.buoyancy,
            BodyDynamics::Point(p) => p.buoyancy,
        }
    }
}

/// One line: a lumped-mass tether between two ends.
#[derive(Debug, Clone)]
pub struct Line {
    /// The prefix of its node names when the system has more than one line.
    pub name: String,
    pub tether: Tether,
    /// Node 0.
    pub bottom: End,
    /// Node n.
    pub top: End,
}

impl Line {
    pub fn elements(&self) -> usize {
        self.tether.elements
    }

    /// The ends as (bottom, top).
    pub fn ends(&self) -> [&End; 2] {
        [&self.bottom, &self.top]
    }
}

/// Why a set of bodies and lines is not a topology the model can use.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum TopologyError {
    #[error("line `{line}`: its {end} end names body {body}, but there are {bodies} bodies")]
    NoSuchBody {
        line: String,
        end: &'static str,
        body: usize,
        bodies: usize,
    },
    #[error("line `{line}` joins body {body} to itself")]
    SelfLoop { line: String, body: usize },
    #[error("line `{line}` has no elements")]
    NoElements { line: String },
    #[error("body `{body}` has no line attached: it is not held by the system")]
    Unattached { body: String },
    #[error("the name `{name}` is used twice")]
    DuplicateName { name: String },
    #[error("the system has no body")]
    NoBody,
}

/// Check that every end names an existing body, no line joins a body to itself, every body
/// is held by a line and names are unique.
pub fn check_topology(bodies: &[Body], lines: &[Line]) -> Result<(), TopologyError> {
    if bodies.is_empty() {
        return Err(TopologyError::NoBody);
    }
    let mut names: Vec<&str> = bodies.iter().map(|b| b.name.as_str()).collect();
    names.extend(lines.iter().map(|l| l.name.as_str()));
    names.sort_unstable();
    if let Some(w) = names.windows(2).find(|w| w[0] == w[1]) {
        return Err(TopologyError::DuplicateName { name: w[0].to_string() });
    }
    let mut held = vec![false; bodies.len()];
    for line in lines {
        if line.elements() == 0 {
            return Err(TopologyError::NoElements {
                line: line.name.clone(),
            });
        }
        let mut ends = vec![];
        for (end, label) in line.ends().into_iter().zip(["bottom", "top"]) {
            if let End::Body { body, .. } = end {
                if *body >= bodies.len() {
                    return Err(TopologyError::NoSuchBody {
                        line: line.name.clone(),
                        end: label,
                        body: *body,
                        bodies: bodies.len(),
                    });
                }
                held[*body] = true;
                ends.push(*body);
            }
        }
        if ends.len() == 2 && ends[0] == ends[1] {
            return Err(TopologyError::SelfLoop {
                line: line.name.clone(),
                body: ends[0],
            });
        }
    }
    match held.iter().position(|h| !h) {
        Some(b) => Err(TopologyError::Unattached {
            body: bodies[b].name.clone(),
        }),
        None => Ok(()),
    }
}
