//! The mirror planes of the network (NETWORK.md section 3.2): vertical planes through the
//! origin at azimuth φ ∈ {0°, 60°, 120°}, each holding one winch. Radians.
//!
//! - The reflection `S = I − 2 m̂ m̂ᵀ`, normal `m̂ = (−sin φ, cos φ, 0)`, in-plane
//!   `l̂ = (cos φ, sin φ, 0)`, maps winch j onto winch σ_φ(j), `β_σ(j) ≡ 2φ − β_j`:
//!   φ = 0°, 60°, 120° swap tethers (2, 3), (1, 2), (1, 3).
//! - A configuration lies on plane φ when (θ_ze = 0 or θ_az ≡ φ mod 180°) and (U = 0 or
//!   θ_w ≡ φ mod 180°); whether its trim is symmetric too is a property of the trim, which
//!   the caller checks (a symmetric problem can have an asymmetric trim).
//!
//! Angles are compared mod 180° within [`ANGLE_TOLERANCE`].

use nalgebra::{Matrix3, Vector3};

use super::geometry::{Pointing, WINCH_AZIMUTHS_DEG};

/// The mirror-plane azimuths φ [deg].
pub const MIRROR_AZIMUTHS_DEG: [f64; 3] = [0.0, 60.0, 120.0];

/// Two angles are equal mod 180° within this [rad]: far above the rounding of a degree
/// value converted to radians (~1e-16), far below any configuration a case distinguishes.
pub const ANGLE_TOLERANCE: f64 = 1e-9;

/// One mirror plane of the layout.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MirrorPlane {
    /// φ [rad].
    pub azimuth: f64,
    /// σ_φ: winch index (0, 1, 2) → its image.
    pub image: [usize; 3],
}

impl MirrorPlane {
    /// Plane `k` of [`MIRROR_AZIMUTHS_DEG`].
    pub fn of(k: usize) -> Self {
        let phi = MIRROR_AZIMUTHS_DEG[k];
        let image = [0, 1, 2].map(|j| {
            let beta = (2.0 * phi - WINCH_AZIMUTHS_DEG[j]).rem_euclid(360.0);
            WINCH_AZIMUTHS_DEG
                .iter()
                .position(|&b| b == beta)
                .expect("the winch triangle maps onto itself")
        });
        Self {
            azimuth: phi.to_radians(),
            image,
        }
    }

    /// m̂, the plane's unit normal.
    pub fn normal(&self) -> Vector3<f64> {
        crate::model::vertical_plane::normal(self.azimuth)
    }

    /// l̂, the horizontal unit vector in the plane.
    pub fn in_plane(&self) -> Vector3<f64> {
        crate::model::vertical_plane::in_plane(self.azimuth)
    }

    /// S = I − 2 m̂ m̂ᵀ.
    pub fn reflection(&self) -> Matrix3<f64> {
        crate::model::vertical_plane::reflection(self.azimuth)
    }

    /// The swapped pair of tethers (winch indices, ascending).
    pub fn swapped(&self) -> (usize, usize) {
        let a = (0..3)
            .find(|&j| self.image[j] != j)
            .expect("each plane swaps two winches");
        let b = self.image[a];
        (a.min(b), a.max(b))
    }
}

/// Is `a ≡ b` (mod 180°) within [`ANGLE_TOLERANCE`]?
fn equal_mod_half_turn(a: f64, b: f64) -> bool {
    let r = (a - b).rem_euclid(std::f64::consts::PI);
    r < ANGLE_TOLERANCE || std::f64::consts::PI - r < ANGLE_TOLERANCE
}

/// The mirror planes the configuration (pointing, wind toward `wind_azimuth` [rad] at
/// `wind_speed` [m/s]) lies on, by its data alone (the trim's symmetry is the caller's
/// check). All three at θ_ze = 0, U = 0 (the full D3 of the sphere system).
pub fn mirror_planes(pointing: &Pointing, wind_azimuth: f64, wind_speed: f64) -> Vec<MirrorPlane> {
    (0..3)
        .map(MirrorPlane::of)
        .filter(|p| pointing.zenith.abs() < ANGLE_TOLERANCE || equal_mod_half_turn(pointing.azimuth, p.azimuth))
        .filter(|p| wind_speed == 0.0 || equal_mod_half_turn(wind_azimuth, p.azimuth))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::super::geometry::Geometry;
    use super::*;

    #[test]
    fn planes_swap_the_spec_pairs_and_map_winches() {
        let swaps: Vec<(usize, usize)> = (0..3).map(|k| MirrorPlane::of(k).swapped()).collect();
        assert_eq!(swaps, vec![(1, 2), (0, 1), (0, 2)]);
        let g = Geometry {
            focal_length: 166.7,
            winch_radius: 400.0,
        };
        for k in 0..3 {
            let p = MirrorPlane::of(k);
            let s = p.reflection();
            assert!((s * p.in_plane() - p.in_plane()).norm() < 1e-15);
            assert!((s * p.normal() + p.normal()).norm() < 1e-15);
            for j in 0..3 {
                assert!(
                    (s * g.winch(j) - g.winch(p.image[j])).norm() < 1e-12,
                    "plane {k}, winch {j}"
                );
            }
        }
    }

    #[test]
    fn configurations_on_planes() {
        let deg = f64::to_radians;
        let on = |ze: f64, az: f64, w: f64, u: f64| -> Vec<f64> {
            mirror_planes(&Pointing::from_degrees(ze, az), deg(w), u)
                .iter()
                .map(|p| p.azimuth.to_degrees().round())
                .collect()
        };
        assert_eq!(on(0.0, 0.0, 0.0, 0.0), vec![0.0, 60.0, 120.0]);
        assert_eq!(on(0.0, 0.0, 0.0, 6.0), vec![0.0]);
        assert_eq!(on(0.0, 0.0, 180.0, 6.0), vec![0.0]);
        assert_eq!(on(60.0, 60.0, 150.0, 6.0), Vec::<f64>::new());
        assert_eq!(on(60.0, 60.0, 240.0, 6.0), vec![60.0]);
        assert_eq!(on(60.0, 30.0, 30.0, 0.0), Vec::<f64>::new());
        assert_eq!(on(60.0, 180.0, 0.0, 6.0), vec![0.0]);
        assert_eq!(on(60.0, 300.0, 120.0, 6.0), vec![120.0]);
    }
}
