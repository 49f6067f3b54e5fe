//! The lumped chain's expected discretization error for its harmonics (MODEL.md sections 4
//! and 12), from which a mode is called resolved or not.
//!
//! For harmonic k of an n-element chain, with x = kπ/2n and s = sin x / x:
//! - ω: the chain's frequency is s times the continuum's (uniform string or rod), so the
//!   relative error is `1 − s` (≈ x²/6), for transverse and axial harmonics alike;
//! - ζ of a transverse harmonic, whose damping is the tether's drag (linearized about the
//!   trim's relative wind): σ is the drag damping over twice the modal mass, ζ = −σ/ω.
//!   - `element_mean`: the element's mean velocity on the sine shape is cos x times the
//!     nodes', so the chain keeps cos²x of the drag damping and ζ is `cos²x / s` times the
//!     continuum's: error `|cos²x/s − 1|` (≈ 5x²/6; 8.1 % for k = 2, 17.6 % for k = 3 at
//!     n = 10);
//!   - `node`: the drag is lumped like the masses, so σ is the continuum's and only ω
//!     errs: ζ is `1/s` times the continuum's, error `1/s − 1` (≈ x²/6; 1.7 %, 3.8 %);
//!
//!   Both are checked against the Richardson limit by `tests/drag_lumping.rs`
//!   (baseline, U = 10 m/s, n = 10 … 80).
//! - ζ of an axial harmonic: no bound. Its damping is the elements' structural damping,
//!   whose coefficient depends on n itself under the per-element damping rules
//!   (`tether.rs`), so the chain has no n-independent limit to err from.
//!
//! The bound is the larger of the two; a harmonic is resolved when it is at most
//! `settings.modes.max_discretization_error`. A mode that mixes a harmonic with anything
//! but another harmonic (a body mode, the pendulum, the axial spring) has no bound and is
//! not resolved; a mix of two harmonics takes the larger bound of the two.

use serde::Serialize;

use super::groups::Groups;
use crate::model::case::DragLumping;

/// Expected relative errors of a mode's ω and ζ against the continuum limit.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct DiscretizationError {
    pub omega: f64,
    /// None where there is no bound (axial harmonics).
    pub zeta: Option<f64>,
}

impl DiscretizationError {
    /// The larger of the two.
    pub fn bound(&self) -> f64 {
        self.zeta.map_or(self.omega, |z| z.max(self.omega))
    }
}

/// Which chain harmonic a mode name is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Harmonic {
    Transverse(usize),
    Axial(usize),
}

impl Harmonic {
    /// The expected error at `n` elements with drag lumping `lumping`.
    pub fn error(self, n: usize, lumping: DragLumping) -> DiscretizationError {
        let k = match self {
            Self::Transverse(k) | Self::Axial(k) => k,
        };
        let x = k as f64 * std::f64::consts::PI / (2.0 * n as f64);
        let s = x.sin() / x;
        let zeta = match (self, lumping) {
            (Self::Axial(_), _) => None,
            (Self::Transverse(_), DragLumping::ElementMean) => Some((x.cos().powi(2) / s - 1.0).abs()),
            (Self::Transverse(_), DragLumping::Node) => Some(1.0 / s - 1.0),
        };
        DiscretizationError { omega: 1.0 - s, zeta }
    }
}

/// The error of one name part, if it is a line's harmonic ([`Groups::harmonic`]).
fn part_error(part: &str, groups: &Groups) -> Option<DiscretizationError> {
    let (line, transverse, k) = groups.harmonic(part)?;
    let g = &groups.lines[line];
    let h = if transverse {
        Harmonic::Transverse(k)
    } else {
        Harmonic::Axial(k)
    };
    Some(h.error(g.elements, g.drag_lumping))
}

/// A mode's expected error and whether it is resolved, from its name: (bound, resolved),
/// each harmonic at its own line's element count and drag lumping. Modes that are no chain
/// harmonic and mix none are resolved without a bound.
pub fn assess(name: &str, groups: &Groups, max_error: f64) -> (Option<DiscretizationError>, bool) {
    let within = |e: &DiscretizationError| e.bound() <= max_error;
    if let Some(e) = part_error(name, groups) {
        return (Some(e), within(&e));
    }
    let Some(parts) = name.strip_prefix("mixed:") else {
        return (None, true);
    };
    let errors: Vec<Option<DiscretizationError>> = super::groups::split_mixed(parts)
        .into_iter()
        .map(|p| part_error(p, groups))
        .collect();
    match errors.as_slice() {
        _ if errors.iter().all(Option::is_none) => (None, true),
        [Some(ea), Some(eb)] => {
            let e = if ea.bound() >= eb.bound() { *ea } else { *eb };
            (Some(e), within(ea) && within(eb))
        }
        // A harmonic mixed with a body mode (or a name of another form): not resolved.
        _ => (None, false),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_issue_numbers_at_ten_elements() {
        let mean = |k| Harmonic::Transverse(k).error(10, DragLumping::ElementMean);
        let node = |k| Harmonic::Transverse(k).error(10, DragLumping::Node);
        assert!((mean(2).zeta.unwrap() - 0.0804).abs() < 5e-4, "{:?}", mean(2));
        assert!((mean(3).zeta.unwrap() - 0.1757).abs() < 5e-4, "{:?}", mean(3));
        assert!((node(2).zeta.unwrap() - 0.0167).abs() < 5e-4, "{:?}", node(2));
        assert!((node(3).zeta.unwrap() - 0.0380).abs() < 5e-4, "{:?}", node(3));
        assert!((mean(2).omega - 0.0164).abs() < 5e-4);
    }

    /// The baseline's groups with `elements` elements and drag lumping `lumping`.
    fn groups(elements: usize, lumping: &str) -> Groups {
        let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/cases/baseline.json")).unwrap();
        let set = [
            format!("tether.elements={elements}"),
            format!("tether.drag_lumping={lumping}"),
        ];
        let case = crate::model::parse_case(&text, "baseline.json", &set).unwrap();
        Groups::of(&crate::model::Model::from_case(&case).unwrap())
    }

    #[test]
    fn mixed_harmonics_and_body_modes_are_not_resolved() {
        let (ten, eighty) = (groups(10, "element_mean"), groups(80, "element_mean"));
        assert_eq!(assess("mixed:tether_harmonic_9+roll", &ten, 0.05), (None, false));
        assert_eq!(assess("mixed:roll+tether_harmonic_1", &eighty, 0.05), (None, false));
        assert!(assess("mixed:tether_harmonic_1+tether_harmonic_2", &eighty, 0.05).1);
        assert!(!assess("mixed:tether_harmonic_1+tether_harmonic_9", &ten, 0.05).1);
        assert_eq!(assess("mixed:yaw+roll", &ten, 0.05), (None, true));
        assert_eq!(assess("pendulum", &ten, 0.05), (None, true));
        assert!(assess("tether_harmonic_1", &ten, 0.05).1);
        assert!(!assess("tether_harmonic_2", &ten, 0.05).1);
        assert!(assess("tether_harmonic_2", &groups(10, "node"), 0.05).1);
        assert!(assess("axial_harmonic_3", &ten, 0.05).1);
        // Names of other topologies' form are no single-tether harmonics.
        assert_eq!(assess("tether.inplane.h2", &ten, 0.05), (None, true));
    }
}
