//! The trim's geometry as the modal analysis sees it: a local frame at every node of every
//! line, each rigid body's attitude and the wind frame.
//!
//! Line frames (MODEL.md section 11; NETWORK.md section 1): at node i the axial direction
//! t̂_i is the mean of its two elements' unit vectors (the end element's at nodes 0 and n);
//! the out-of-plane direction is the line's ê = ẑ × chord/‖ẑ × chord‖ (ŷ for a vertical
//! chord), signed so that ê·ŷ ≥ 0, made normal to t̂_i; the in-plane direction is
//! n̂_i = t̂_i × ê_i. For the single tether in the x-z plane ê = ŷ exactly, so the frame is
//! MODEL.md's (t̂, t̂ × ŷ, ŷ); at zero wind t̂ = ẑ and n̂ = −x̂.
//!
//! Wind frame W (NETWORK.md section 1): û the direction the mean wind blows toward (−x̂
//! in MODEL.md's frame), v̂ = ẑ × û, ŵ = ẑ.

use nalgebra::{Matrix3, Vector3};

use crate::model::frames::euler_to_body_rates;
use crate::model::loads::loads;
use crate::model::{ElementDamping, Model};
use crate::trim::Trim;

/// A rigid body's attitude at the trim.
#[derive(Debug, Clone)]
pub struct Attitude {
    /// R, body → inertial.
    pub rotation: Matrix3<f64>,
    /// E: Euler increment → body rotation vector.
    pub euler_to_rotation: Matrix3<f64>,
}

#[derive(Debug, Clone)]
pub struct TrimGeometry {
    /// Per line, (t̂, n̂, ê) at nodes 0 … n (entry i for node i).
    pub lines: Vec<Vec<[Vector3<f64>; 3]>>,
    /// Per body: its attitude (rigid bodies) or None (point masses).
    pub bodies: Vec<Option<Attitude>>,
    /// (û, v̂, ŵ).
    pub wind_frame: [Vector3<f64>; 3],
}

/// The out-of-plane direction of a line with chord `chord` (bottom → top).
fn out_of_plane(chord: &Vector3<f64>) -> Vector3<f64> {
    let e = Vector3::z().cross(chord);
    let horizontal = e.norm();
    if horizontal.is_nan() || horizontal <= 1e-9 * chord.norm() {
        return Vector3::y();
    }
    let e = e / horizontal;
    let e = if e.y < 0.0 || (e.y == 0.0 && e.x < 0.0) { -e } else { e };
    if e.x == 0.0 && e.z == 0.0 {
        // A line in a vertical plane through x (the single tether): exactly ŷ.
        return Vector3::y();
    }
    e
}

fn frame(t: Vector3<f64>, e: &Vector3<f64>) -> [Vector3<f64>; 3] {
    let t = t.normalize();
    let lateral = (e - t * e.dot(&t)).normalize();
    [t, t.cross(&lateral), lateral]
}

impl TrimGeometry {
    pub fn of(model: &Model, trim: &Trim) -> Self {
        let l = loads(
            model,
            &ElementDamping::none(model.total_elements()),
            trim.wind_speed,
            &trim.state,
        );
        let lines = l
            .lines
            .iter()
            .map(|line| {
                let tangents: Vec<Vector3<f64>> = line.elements.iter().map(|e| e.tangent).collect();
                let n = tangents.len();
                let chord: Vector3<f64> = line.elements.iter().map(|e| e.tangent * e.length).sum();
                let e = out_of_plane(&chord);
                let mut frames = vec![frame(tangents[0], &e)];
                frames.extend((1..n).map(|i| frame(tangents[i - 1] + tangents[i], &e)));
                frames.push(frame(tangents[n - 1], &e));
                frames
            })
            .collect();
        let bodies = model
            .bodies()
            .iter()
            .zip(&l.bodies)
            .map(|(body, loads)| {
                body.is_rigid().then(|| Attitude {
                    rotation: loads.pose.rotation,
                    euler_to_rotation: euler_to_body_rates(loads.pose.euler.x, loads.pose.euler.y),
                })
            })
            .collect();
        let along = model.wind.direction();
        Self {
            lines,
            bodies,
            wind_frame: [along, Vector3::z().cross(&along), Vector3::z()],
        }
    }

    /// The frame at the top of line `line` (node n).
    pub fn top_frame(&self, line: usize) -> &[Vector3<f64>; 3] {
        self.lines[line].last().expect("a line has nodes 0 and n")
    }

    /// The attitude of rigid body `body`.
    pub fn attitude(&self, body: usize) -> &Attitude {
        self.bodies[body].as_ref().expect("a rigid body has an attitude")
    }
}
