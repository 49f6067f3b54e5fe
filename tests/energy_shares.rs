//! What the modal kinetic-energy shares are (issue 10, item 9; energy.rs): exact in sum,
//! the tether's in [0, 1], the aerostat's within [−split_excess, 1 + split_excess] where
//! `split_excess` is the sum of the negative shares' magnitudes, and the
//! classifier's confidence at most 1/(1 + split_excess) — checked on random modal vectors at
//! trims in wind (both added-mass forms, frozen rotation) and on the baseline's modes at
//! 20 m/s, where the roll mode's split is roll 1.33, attachment lateral −0.43.

mod common;

use aerostab::modes::energy::{energy_shares, modal_displacement, EnergyShares};
use aerostab::modes::geometry::TrimGeometry;
use aerostab::modes::groups::Groups;
use aerostab::trim::trim;
use nalgebra::{Complex, DVector};

/// Sums of 9 shares and the bounds: round-off of O(1) terms. Measured |Σ − 1| ≤ 2.6e-15 over
/// the 1834 share sets of this file's tests.
const ROUND_OFF: f64 = 1e-12;

fn values(s: &EnergyShares) -> [f64; 9] {
    [
        s.tether_axial,
        s.tether_normal,
        s.tether_lateral,
        s.aerostat_axial,
        s.aerostat_normal,
        s.aerostat_lateral,
        s.roll,
        s.pitch,
        s.yaw,
    ]
}

fn assert_documented_bounds(s: &EnergyShares, what: &str) {
    let v = values(s);
    for x in &v[..3] {
        assert!(
            (0.0..=1.0).contains(x),
            "{what}: tether share {x} outside [0, 1]: {s:?}"
        );
    }
    assert!(s.split_excess >= 0.0, "{what}: {s:?}");
    for x in &v[3..] {
        assert!(
            *x >= -s.split_excess - ROUND_OFF && *x <= 1.0 + s.split_excess + ROUND_OFF,
            "{what}: aerostat share {x} outside [−split_excess, 1 + split_excess]: {s:?}"
        );
    }
    let sum: f64 = v.iter().sum();
    assert!((sum - 1.0).abs() < ROUND_OFF, "{what}: shares sum to {sum}");
}

#[test]
fn random_modal_vectors_obey_the_documented_bounds() {
    let mut next = common::uniform(0x2545f4914f6cdd1du64);
    let mut largest_split_excess = 0.0f64;
    for overrides in [
        vec![],
        vec!["aerostat.added_mass.form=relative"],
        vec!["aerostat.freeze_rotation=true"],
    ] {
        let (case, model) = common::baseline(&overrides);
        for u in [0.0, 5.0, 20.0] {
            let t = trim(&model, u, &case.settings.trim).expect("trim starts");
            let g = TrimGeometry::of(&model, &t);
            let groups = Groups::of(&model);
            let n = model.layout().len();
            for _ in 0..200 {
                let x = DVector::from_fn(n, |_, _| Complex::new(next(), next()));
                let d = modal_displacement(&model, &groups, &g, &x);
                let (s, total) = energy_shares(&model, &groups, &g, &d);
                assert!(total > 0.0);
                assert_documented_bounds(&s, &format!("{overrides:?} U = {u}"));
                largest_split_excess = largest_split_excess.max(s.split_excess);
            }
        }
    }
    assert!(largest_split_excess > 0.0, "random vectors exercise the cross terms");
}

#[test]
fn a_coupled_split_is_never_named_with_full_confidence() {
    let a = common::analysis(20.0, &[]);
    for m in a.modes() {
        assert_documented_bounds(&m.energy_shares, &m.name);
        let ceiling = 1.0 / (1.0 + m.energy_shares.split_excess);
        assert!(
            m.confidence <= ceiling + ROUND_OFF,
            "{}: confidence {} above 1/(1 + split_excess) = {ceiling}",
            m.name,
            m.confidence
        );
    }
    // The known split (roll 1.33, attachment lateral −0.43 in the lateral 4.6 rad/s
    // mode): shares outside [0, 1] come with their split_excess and a lowered confidence.
    let outside: Vec<_> = a
        .modes()
        .filter(|m| values(&m.energy_shares).iter().any(|x| !(0.0..=1.0).contains(x)))
        .collect();
    let split = outside
        .iter()
        .find(|m| m.energy_shares.roll > 1.2 && m.energy_shares.aerostat_lateral < -0.3)
        .expect("the roll/lateral split of issue 10 is present at 20 m/s");
    // At most 1/(1 + 0.43) = 0.70: the split is not called certain.
    assert!(
        split.confidence < 0.75,
        "{}: confidence {}",
        split.name,
        split.confidence
    );
}
