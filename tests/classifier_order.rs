//! The duplicate-name resolution of the mode classifier on random claimant sets
//! (issue 10, item 1): its sort must be a total order for any values (NaN, ∞, ties), so
//! it never panics, leaves every kept name unique, and does not depend on the order the
//! modes arrive in when no two claimants tie.

mod common;

use aerostab::model::state::BlockKind;
use aerostab::modes::classify::{classify, resolve_duplicates, Classification, ModeEvidence};
use aerostab::modes::energy::{modal_displacement, modal_energy, shares_of};
use aerostab::modes::geometry::TrimGeometry;
use aerostab::modes::groups::Groups;
use nalgebra::{Complex, DVector};
use proptest::prelude::*;

const NAMES: [&str; 6] = ["pendulum", "roll", "yaw", "pitch", "tether_harmonic_1", "axial_spring"];

fn value() -> impl Strategy<Value = f64> {
    prop_oneof![
        4 => 0.0f64..1.0,
        1 => Just(f64::NAN),
        1 => Just(f64::INFINITY),
        1 => Just(0.5),
        1 => Just(0.0),
    ]
}

fn claimant() -> impl Strategy<Value = Classification> {
    (0..NAMES.len(), value(), value(), any::<bool>(), 0..NAMES.len()).prop_map(
        |(n, confidence, heading, oscillatory, r)| Classification {
            name: NAMES[n].to_string(),
            confidence,
            harmonic: None,
            runner_up: NAMES[r].to_string(),
            heading_participation: heading,
            oscillatory,
            rate: confidence,
            yaw_share: heading,
            pendulum: NAMES[n] == "pendulum",
            out_of_plane: true,
            weathervane: Some("yaw".into()),
        },
    )
}

/// Names that must be unique after resolution: all but the renamed `mixed:` and the
/// weathervane `yaw` (a yaw renamed from a pendulum claimant may meet a genuine yaw).
fn kept(names: &[String]) -> Vec<&String> {
    let mut v: Vec<&String> = names
        .iter()
        .filter(|n| !n.starts_with("mixed:") && *n != "yaw")
        .collect();
    v.sort();
    v
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 2000, .. ProptestConfig::default() })]

    #[test]
    fn any_claimants_resolve_without_panic_to_unique_names(
        classes in prop::collection::vec(claimant(), 0..24),
        block in prop_oneof![Just(BlockKind::Longitudinal), Just(BlockKind::Lateral), Just(BlockKind::Full)],
    ) {
        let mut c = classes.clone();
        resolve_duplicates(&mut c, block);
        let names: Vec<String> = c.iter().map(|c| c.name.clone()).collect();
        let k = kept(&names);
        let mut dedup = k.clone();
        dedup.dedup();
        prop_assert_eq!(k.len(), dedup.len(), "duplicate kept names: {:?}", names);
    }

    #[test]
    fn resolution_does_not_depend_on_arrival_order(
        classes in prop::collection::vec(claimant(), 1..16),
        block in prop_oneof![Just(BlockKind::Longitudinal), Just(BlockKind::Lateral), Just(BlockKind::Full)],
        seed in any::<u64>(),
    ) {
        // Distinct, finite keys: no ties for the index tie-break to settle.
        let classes: Vec<Classification> = classes
            .into_iter()
            .enumerate()
            .map(|(i, mut c)| {
                c.confidence = (i as f64 + 1.0) / 100.0;
                c.heading_participation = (i as f64 + 1.0) * 0.37;
                c
            })
            .collect();
        let mut forward = classes.clone();
        resolve_duplicates(&mut forward, block);
        // A seeded permutation (Fisher–Yates with a small LCG).
        let mut perm: Vec<usize> = (0..classes.len()).collect();
        let mut s = seed | 1;
        for i in (1..perm.len()).rev() {
            s = s.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            perm.swap(i, (s >> 33) as usize % (i + 1));
        }
        let mut shuffled: Vec<Classification> = perm.iter().map(|&i| classes[i].clone()).collect();
        resolve_duplicates(&mut shuffled, block);
        for (k, &i) in perm.iter().enumerate() {
            prop_assert_eq!(&shuffled[k].name, &forward[i].name);
        }
    }
}

/// Random eigenvector sets, through the whole classifier: energy shares of random modal
/// vectors at a trim in wind, their names, then the duplicate resolution of the block.
#[test]
fn random_eigenvector_sets_classify_and_resolve_without_panic() {
    let (case, model) = common::baseline(&[]);
    let trim = aerostab::trim::trim(&model, 5.0, &case.settings.trim).expect("trim starts");
    let geometry = TrimGeometry::of(&model, &trim);
    let groups = Groups::of(&model);
    let n = model.layout().len();
    let mut next = common::uniform(0x9e3779b97f4a7c15u64);
    for set in 0..200 {
        let size = 1 + set % 24;
        let mut classes = vec![];
        for _ in 0..size {
            // Sparse vectors too: a few states only, so that ties and pure motions occur.
            let density = next().abs();
            let x = DVector::from_fn(n, |_, _| {
                if next().abs() < density {
                    Complex::new(next(), next())
                } else {
                    Complex::new(0.0, 0.0)
                }
            });
            let d = modal_displacement(&model, &groups, &geometry, &x);
            let energy = modal_energy(&model, &groups, &geometry, &d);
            let shares = shares_of(&groups, &energy);
            if energy.total <= 0.0 {
                continue;
            }
            let eigenvalue = Complex::new(next(), if next() > 0.0 { next().abs() } else { 0.0 });
            classes.push(classify(
                &ModeEvidence {
                    eigenvalue,
                    shares: &shares,
                    energy: &energy,
                    displacement: &d,
                    groups: &groups,
                    block: BlockKind::Full,
                },
                0.5,
            ));
        }
        for block in [BlockKind::Longitudinal, BlockKind::Lateral, BlockKind::Full] {
            let mut c = classes.clone();
            resolve_duplicates(&mut c, block);
            let names: Vec<String> = c.iter().map(|c| c.name.clone()).collect();
            let k = kept(&names);
            let mut dedup = k.clone();
            dedup.dedup();
            assert_eq!(k.len(), dedup.len(), "duplicate kept names: {names:?}");
            assert!(c.iter().all(|c| (0.0..=1.0).contains(&c.confidence)), "{c:?}");
        }
    }
}
