//! The trim's geometry as the modal analysis sees it: tether-aligned directions at every
//! node and the aerostat's attitude.
//!
//! At node i the axial direction t̂_i is the mean of its two elements' unit vectors (the
//! top element's at the attachment point), the in-plane normal n̂_i = t̂_i × ŷ, and the
//! lateral direction ŷ. At zero wind t̂ = ẑ and n̂ = −x̂.

use nalgebra::{Matrix3, Vector3};

use crate::model::frames::euler_to_body_rates;
use crate::model::loads::loads;
use crate::model::{ElementDamping, Model};
use crate::trim::Trim;

#[derive(Debug, Clone)]
pub struct TrimGeometry {
    /// (t̂, n̂, ŷ) at nodes 1 … n (node n = attachment point), entry i−1 for node i.
    pub frames: Vec<[Vector3<f64>; 3]>,
    /// R at the trim.
    pub rotation: Matrix3<f64>,
    /// E: Euler increment → body rotation vector.
    pub euler_to_rotation: Matrix3<f64>,
}

impl TrimGeometry {
    pub fn of(model: &Model, trim: &Trim) -> Self {
        let n = model.tether().elements;
        let l = loads(model, &ElementDamping::none(n), trim.wind_speed, &trim.state);
        let frame = |t: Vector3<f64>| {
            let t = t.normalize();
            [t, t.cross(&Vector3::y()), Vector3::y()]
        };
        let mut frames: Vec<[Vector3<f64>; 3]> = (1..n)
            .map(|i| frame(l.tether().elements[i - 1].tangent + l.tether().elements[i].tangent))
            .collect();
        frames.push(frame(l.tether().elements[n - 1].tangent));
        Self {
            frames,
            rotation: l.aerostat().pose.rotation,
            euler_to_rotation: euler_to_body_rates(l.aerostat().pose.euler.x, l.aerostat().pose.euler.y),
        }
    }
}
