//! State vector layout and names (MODEL.md section 6).
//!
//! For n elements the state has 6n + 6 entries:
//! - free tether nodes i = 1 … n−1, each `node{i}.x, .y, .z` (inertial position [m]) then
//!   `node{i}.vx, .vy, .vz` (inertial velocity [m/s]);
//! - the aerostat: `aerostat.x, .y, .z` (c.m. position), `aerostat.vx, .vy, .vz` (c.m.
//!   inertial velocity), `aerostat.phi, .theta, .psi` (Z-Y-X Euler angles [rad]),
//!   `aerostat.p, .q, .r` (body rates [rad/s]).
//!
//! Longitudinal states (MODEL.md section 9): every x and z position and velocity, θ and q
//! (4n + 2). Lateral: every y position and velocity, φ, ψ, p and r (2n + 4).

use serde::{Deserialize, Serialize};

/// The two decoupled blocks of a symmetric trim (MODEL.md section 9).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum BlockKind {
    Longitudinal,
    Lateral,
}

impl BlockKind {
    pub fn as_str(&self) -> &'static str {
        match self {
            Self::Longitudinal => "longitudinal",
            Self::Lateral => "lateral",
        }
    }
}

/// What a state is, for the finite-difference step and the block split.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StateKind {
    Position,
    Velocity,
    Angle,
    Rate,
}

/// Index arithmetic of the state vector for a chain of `elements` elements.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct StateLayout {
    pub elements: usize,
}

/// Offsets inside the aerostat's 12 states.
pub const POSITION: usize = 0;
pub const VELOCITY: usize = 3;
pub const EULER: usize = 6;
pub const RATES: usize = 9;

const NODE_SUFFIX: [&str; 6] = ["x", "y", "z", "vx", "vy", "vz"];
const AEROSTAT_SUFFIX: [&str; 12] = ["x", "y", "z", "vx", "vy", "vz", "phi", "theta", "psi", "p", "q", "r"];
/// Per node and per aerostat triple: is component k (x, y, z) longitudinal?
const LONGITUDINAL_XYZ: [bool; 3] = [true, false, true];

impl StateLayout {
    pub fn new(elements: usize) -> Self {
        Self { elements }
    }

    /// Number of free tether nodes, n − 1.
    pub fn free_nodes(&self) -> usize {
        self.elements - 1
    }

    pub fn len(&self) -> usize {
        6 * self.elements + 6
    }

    pub fn is_empty(&self) -> bool {
        false
    }

    /// Index of free node i's position x (i in 1 … n−1); velocity starts 3 later.
    pub fn node(&self, i: usize) -> usize {
        debug_assert!(i >= 1 && i < self.elements);
        6 * (i - 1)
    }

    /// Index of the aerostat's first state; add [`POSITION`], [`VELOCITY`], [`EULER`] or
    /// [`RATES`].
    pub fn aerostat(&self) -> usize {
        6 * self.free_nodes()
    }

    /// The name of state `index`, e.g. `node3.z` or `aerostat.theta`.
    pub fn name(&self, index: usize) -> String {
        let a = self.aerostat();
        if index < a {
            format!("node{}.{}", index / 6 + 1, NODE_SUFFIX[index % 6])
        } else {
            format!("aerostat.{}", AEROSTAT_SUFFIX[index - a])
        }
    }

    pub fn names(&self) -> Vec<String> {
        (0..self.len()).map(|i| self.name(i)).collect()
    }

    /// Index of a state by name.
    pub fn index_of(&self, name: &str) -> Option<usize> {
        (0..self.len()).find(|&i| self.name(i) == name)
    }

    pub fn kind(&self, index: usize) -> StateKind {
        let a = self.aerostat();
        if index < a {
            if index % 6 < 3 {
                StateKind::Position
            } else {
                StateKind::Velocity
            }
        } else {
            match (index - a) / 3 {
                0 => StateKind::Position,
                1 => StateKind::Velocity,
                2 => StateKind::Angle,
                _ => StateKind::Rate,
            }
        }
    }

    /// Does state `index` belong to the longitudinal block?
    pub fn is_longitudinal(&self, index: usize) -> bool {
        let a = self.aerostat();
        if index < a {
            LONGITUDINAL_XYZ[index % 3]
        } else {
            match index - a {
                // θ and q are the middle (y-axis) components of their triples.
                k if k >= EULER => k % 3 == 1,
                k => LONGITUDINAL_XYZ[k % 3],
            }
        }
    }

    pub fn longitudinal_indices(&self) -> Vec<usize> {
        (0..self.len()).filter(|&i| self.is_longitudinal(i)).collect()
    }

    pub fn lateral_indices(&self) -> Vec<usize> {
        (0..self.len()).filter(|&i| !self.is_longitudinal(i)).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sizes_and_names() {
        let s = StateLayout::new(10);
        assert_eq!(s.len(), 66);
        assert_eq!(s.longitudinal_indices().len(), 4 * 10 + 2);
        assert_eq!(s.lateral_indices().len(), 2 * 10 + 4);
        assert_eq!(s.name(s.node(3) + 2), "node3.z");
        assert_eq!(s.name(s.aerostat() + EULER + 1), "aerostat.theta");
        assert_eq!(s.name(s.aerostat() + RATES + 1), "aerostat.q");
        assert_eq!(s.index_of("node9.vy"), Some(s.node(9) + 4));
        let lon: Vec<String> = s.longitudinal_indices().iter().map(|&i| s.name(i)).collect();
        assert!(lon.contains(&"aerostat.theta".into()) && lon.contains(&"aerostat.q".into()));
        assert!(!lon.contains(&"aerostat.phi".into()) && !lon.contains(&"node1.y".into()));
        assert_eq!(s.kind(s.aerostat() + EULER), StateKind::Angle);
        assert_eq!(s.kind(s.node(2) + 4), StateKind::Velocity);
    }

    #[test]
    fn single_element_has_only_the_aerostat() {
        let s = StateLayout::new(1);
        assert_eq!(s.len(), 12);
        assert_eq!(s.aerostat(), 0);
        assert_eq!(s.name(0), "aerostat.x");
    }
}
