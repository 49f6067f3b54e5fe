//! The network's geometry (NETWORK.md sections 1 and 3.1), inertial frame N, metres and
//! radians.
//!
//! - N's origin is the centre of the winch circle (also the reflector's), `z` up; the
//!   winches are at z = 0 [inferred, NETWORK.md section 1].
//! - Winch j (1, 2, 3; index `j − 1` here): `p_wj = R_w (cos β_j, sin β_j, 0)`,
//!   β = 0°, 120°, 240°, counter-clockwise seen from above from `+x`.
//! - Desired payload position on the focal hemisphere of radius R (the focal length):
//!   `p_d = R (sin θ_ze cos θ_az, sin θ_ze sin θ_az, cos θ_ze)`, θ_ze from the zenith.
//! - Chord of winch j to a point p: `d_j = ‖p − p_wj‖`, unit direction
//!   `ĉ_j = (p − p_wj)/d_j` (winch → p), elevation `asin(p_z/d_j)` (the winches at z = 0).

use nalgebra::Vector3;

/// Winch azimuths β_j [deg], winch 1 first.
pub const WINCH_AZIMUTHS_DEG: [f64; 3] = [0.0, 120.0, 240.0];

/// The layout of a network: focal length and winch-circle radius.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Geometry {
    /// R [m].
    pub focal_length: f64,
    /// R_w [m].
    pub winch_radius: f64,
}

/// Where the receiver points: zenith and azimuth angles [rad].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pointing {
    /// θ_ze, 0 at the zenith [rad].
    pub zenith: f64,
    /// θ_az, counter-clockwise from +x seen from above [rad].
    pub azimuth: f64,
}

impl Pointing {
    /// From degrees.
    pub fn from_degrees(zenith_deg: f64, azimuth_deg: f64) -> Self {
        Self {
            zenith: zenith_deg.to_radians(),
            azimuth: azimuth_deg.to_radians(),
        }
    }

    /// The symmetric configuration θ_ze = θ_az = 0.
    pub fn zenith() -> Self {
        Self {
            zenith: 0.0,
            azimuth: 0.0,
        }
    }
}

/// The straight line from a winch to a point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Chord {
    /// d_j [m].
    pub length: f64,
    /// ĉ_j, winch → point (unit).
    pub direction: Vector3<f64>,
    /// asin(p_z/d_j) [rad].
    pub elevation: f64,
}

impl Geometry {
    /// p_wj of winch `j` (0, 1, 2 for winches 1, 2, 3) [m].
    pub fn winch(&self, j: usize) -> Vector3<f64> {
        let beta = WINCH_AZIMUTHS_DEG[j].to_radians();
        self.winch_radius * Vector3::new(beta.cos(), beta.sin(), 0.0)
    }

    /// The three winch positions [m].
    pub fn winches(&self) -> [Vector3<f64>; 3] {
        [0, 1, 2].map(|j| self.winch(j))
    }

    /// p_d [m].
    pub fn desired_position(&self, pointing: &Pointing) -> Vector3<f64> {
        let (s, c) = pointing.zenith.sin_cos();
        self.focal_length * Vector3::new(s * pointing.azimuth.cos(), s * pointing.azimuth.sin(), c)
    }

    /// The focal line n̂ = p_d/R (unit).
    pub fn focal_line(&self, pointing: &Pointing) -> Vector3<f64> {
        self.desired_position(pointing) / self.focal_length
    }

    /// The chords of the three winches to `p` [m, rad].
    pub fn chords(&self, p: &Vector3<f64>) -> [Chord; 3] {
        [0, 1, 2].map(|j| {
            let d = p - self.winch(j);
            let length = d.norm();
            Chord {
                length,
                direction: d / length,
                elevation: (p.z / length).asin(),
            }
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// NETWORK.md section 3.1's table (R = 166.7 m, R_w = 400 m), to its printed digits:
    /// p_d and chords to 0.1 m, elevations to 0.1°.
    #[test]
    fn the_section_3_1_table() {
        let g = Geometry {
            focal_length: 166.7,
            winch_radius: 400.0,
        };
        #[allow(clippy::type_complexity)]
        let rows: [((f64, f64), [f64; 3], [f64; 3], [f64; 3]); 5] = [
            ((0.0, 0.0), [0.0, 0.0, 166.7], [433.3; 3], [22.6; 3]),
            ((0.0, 77.0), [0.0, 0.0, 166.7], [433.3; 3], [22.6; 3]),
            ((60.0, 0.0), [144.4, 0.0, 83.4], [268.9, 495.5, 495.5], [18.1, 9.7, 9.7]),
            (
                (60.0, 30.0),
                [125.0, 72.2, 83.4],
                [296.3, 433.3, 536.5],
                [16.3, 11.1, 8.9],
            ),
            (
                (60.0, 60.0),
                [72.2, 125.0, 83.4],
                [360.6, 360.6, 550.7],
                [13.4, 13.4, 8.7],
            ),
        ];
        let printed = |got: f64, want: f64| (got - want).abs() <= 0.05 + 1e-9;
        for ((ze, az), p_d, chords, elevations) in rows {
            let p = g.desired_position(&Pointing::from_degrees(ze, az));
            for k in 0..3 {
                assert!(printed(p[k], p_d[k]), "({ze}, {az}): p_d = {p:?}");
            }
            for (j, c) in g.chords(&p).iter().enumerate() {
                assert!(
                    printed(c.length, chords[j]),
                    "({ze}, {az}) chord {}: {}",
                    j + 1,
                    c.length
                );
                assert!(
                    printed(c.elevation.to_degrees(), elevations[j]),
                    "({ze}, {az}) elevation {}: {}",
                    j + 1,
                    c.elevation.to_degrees()
                );
                assert!((c.direction.norm() - 1.0).abs() < 1e-15);
                assert!((g.winch(j) + c.length * c.direction - p).norm() < 1e-12);
            }
        }
        // The winches: an equilateral triangle on the circle.
        let w = g.winches();
        assert_eq!(w[0], Vector3::new(400.0, 0.0, 0.0));
        for j in 0..3 {
            assert!((w[j].norm() - 400.0).abs() < 1e-12 && w[j].z == 0.0);
            assert!(((w[j] - w[(j + 1) % 3]).norm() - 400.0 * 3f64.sqrt()).abs() < 1e-9);
        }
        assert!(w[1].y > 0.0, "counter-clockwise: winch 2 at +y");
    }
}
