//! Gust stations: where a gust velocity enters the mechanics (RESPONSE.md section 2).
//!
//! A station is a point of the system that sees one gust vector `g = (u, v, w)` in the wind
//! frame W of NETWORK.md section 1: û the direction the mean wind blows toward, `v̂ = ẑ × û`,
//! `ŵ = ẑ` (for the single tether, û = −x̂, v̂ = −ŷ). The station's air velocity is
//! `w̄(z) + u û + v v̂ + w ŵ` [m/s, inertial], and it enters every relative velocity evaluated
//! there:
//! - a **body** station (the aerostat, the payload P): the body's own air-relative velocity —
//!   the hull's V_a and so the fins, or a point mass's drag — taken at the c.m. (a uniform
//!   gust: no gradients or rotational gusts [choice of RESPONSE.md section 2]);
//! - an **element** station (a line element's midpoint): that element's drag (all of its
//!   wind samples, so that both drag lumpings see the same uniform gust on the element).
//!
//! The three gust velocities are states of the layout (the first state of each shaping
//! filter, `gust.<station>.u1`, `….v1`, `….w1`, [`super::auxiliary`]): the mechanics read
//! them here and nowhere else, by the layout indices resolved when the station is added
//! ([`super::Model::with_gust_station`]).

use nalgebra::Vector3;

/// The point a station's gust acts on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StationPoint {
    /// Body `body` (its c.m.).
    Body(usize),
    /// Element `element` (1 … n) of line `line`.
    Element { line: usize, element: usize },
}

/// One station, resolved against a model's layout.
#[derive(Debug, Clone, PartialEq)]
pub struct GustStation {
    /// The station's name: `aerostat`, `payload`, `tether1.e3` …
    pub name: String,
    pub point: StationPoint,
    /// û, v̂, ŵ, inertial unit vectors.
    pub axes: [Vector3<f64>; 3],
    /// Layout indices of the u, v, w gust velocity states [m/s].
    pub states: [usize; 3],
}

impl GustStation {
    /// The station's gust velocity `u û + v v̂ + w ŵ` at state `x`, inertial [m/s].
    #[inline]
    pub fn velocity(&self, x: &[f64]) -> Vector3<f64> {
        self.axes[0] * x[self.states[0]] + self.axes[1] * x[self.states[1]] + self.axes[2] * x[self.states[2]]
    }
}

/// The wind-frame axes (û, v̂, ŵ) of a mean wind blowing toward the horizontal unit vector
/// `toward`: `v̂ = ẑ × û`, `ŵ = ẑ`.
pub fn wind_axes(toward: &Vector3<f64>) -> [Vector3<f64>; 3] {
    let z = Vector3::z();
    [*toward, z.cross(toward), z]
}

/// The stations of a model, with a lookup per body and per element (so that the loads find
/// a point's station without searching).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct GustStations {
    pub stations: Vec<GustStation>,
    /// Per body: its station, if any.
    body: Vec<Option<usize>>,
    /// Per line, per element (entry e − 1): its station, if any.
    element: Vec<Vec<Option<usize>>>,
}

impl GustStations {
    /// No station, for a model of `bodies` bodies and the given elements per line.
    pub fn none(bodies: usize, line_elements: &[usize]) -> Self {
        Self {
            stations: vec![],
            body: vec![None; bodies],
            element: line_elements.iter().map(|&n| vec![None; n]).collect(),
        }
    }

    pub fn is_empty(&self) -> bool {
        self.stations.is_empty()
    }

    /// Is `point` a station already?
    pub fn has(&self, point: StationPoint) -> bool {
        self.stations.iter().any(|s| s.point == point)
    }

    /// Add a station (its point must be a point of the model and not a station yet: the
    /// caller checks).
    pub fn push(&mut self, station: GustStation) {
        let k = self.stations.len();
        match station.point {
            StationPoint::Body(b) => self.body[b] = Some(k),
            StationPoint::Element { line, element } => self.element[line][element - 1] = Some(k),
        }
        self.stations.push(station);
    }

    /// The gust velocity at body `body`, zero when it is not a station.
    #[inline]
    pub fn at_body(&self, body: usize, x: &[f64]) -> Vector3<f64> {
        match self.body.get(body).copied().flatten() {
            Some(k) => self.stations[k].velocity(x),
            None => Vector3::zeros(),
        }
    }

    /// The gust velocity on element `element` (1 … n) of line `line`, if it is a station.
    #[inline]
    pub fn at_element(&self, line: usize, element: usize, x: &[f64]) -> Option<Vector3<f64>> {
        let k = self.element.get(line)?.get(element - 1).copied().flatten()?;
        Some(self.stations[k].velocity(x))
    }
}
