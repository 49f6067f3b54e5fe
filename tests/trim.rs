//! Trim (MODEL.md section 7): zero-wind limit, symmetry, no-equilibrium diagnosis.

mod common;

use aerostab::model::attachment::zero_wind_pitch;
use aerostab::model::{loads::loads, ElementDamping};
use aerostab::trim::{trim, TrimStatus, TrimSummary};
use common::baseline;
use common::tolerance::LATERAL_RESIDUAL;

/// The zero-wind trim pitch against θ₀ [rad]: x_l is solved from eq. 2.9 with the very
/// pull the trim finds, so only the trim's round-off remains. Measured 1.4e-17 rad
/// (`zero_wind_trim_is_a_vertical_tether_at_the_eq_2_9_pitch`).
const ZERO_WIND_PITCH: f64 = 1e-9;

/// x of a node or the attachment point of the zero-wind (vertical) trim [m]: zero up to the
/// round-off of positions ~L = 300 m solved by Newton (~ε L ≈ 7e-14 m per operation).
/// Measured ≤ 4.7e-15 m (nodes), 5.3e-15 m (attachment).
const ON_AXIS_X: f64 = 1e-9;

/// y of a node of the zero-wind trim [m]: the trim's unknowns lie in the x–z plane and y is
/// never moved from zero. Measured exactly 0.
const ON_AXIS_Y: f64 = 1e-12;

/// Top tension against the net lift F_b − m_a g, relative: the trim's force balance at the
/// top, to Newton's round-off. Measured 4.1e-13.
const TOP_TENSION_RELATIVE: f64 = 1e-9;

/// Tension step between adjacent elements against one node weight [N]: a difference of two
/// tensions of the order of the net lift, each to the trim's round-off (~ε T × the handful of
/// Newton terms).
/// Measured ≤ 1.7e-9 N (n = 10).
const TENSION_STEP: f64 = 1e-8;

/// MODEL.md section 2 quotes x_l = 0.766 m (three decimals, "0.766 m in the model"), so the
/// model's value is within half a unit of the last printed digit [m]. Measured 0.765903 m.
const QUOTED_ATTACHMENT_X: f64 = 5e-4;

/// eq. 2.9 evaluated at the x_l solved from it gives θ₀ back [rad]: a closed-form round
/// trip of a few ε on |θ₀| = 0.07 rad. Measured exactly 0.
const PITCH_ROUND_TRIP: f64 = 1e-14;

/// The aerostat's own loads plus the top element's pull, relative to the net lift: the
/// trim's residual (scaled, ≤ settings.trim.residual_tolerance = 1e-10) evaluated again by
/// `loads`. Measured ≤ 1.1e-12 (U = 1 … 20 m/s).
const TOP_BALANCE_RELATIVE: f64 = 1e-7;

/// Pitch of the trim from scratch against the one by continuation [deg]: the same root,
/// each polished by Newton to round-off. Measured 2.5e-14 deg.
const SAME_ROOT_PITCH_DEG: f64 = 1e-6;

/// The scaled trim residual of the run with Jacobian reuse, polished to round-off rather than
/// stopped at the tolerance: round-off of the scaled residual is ~1e-12 (settings.rs); seen
/// with reuse ≤ 2.1e-12 (without ≤ 1.5e-11, not bounded here).
const POLISHED_RESIDUAL: f64 = 1e-11;

/// Trim states with and without Jacobian reuse [m, rad]: round-off of the positions, seen
/// ≤ 7e-11 m (with 33 vs 77 Jacobians).
const SAME_TRIM_STATE: f64 = 1e-9;

/// Round-off level of the node accelerations: positions ~L carry an error of ~ε L, which
/// the element stiffness k turns into a force error k ε L on a node of mass μℓ₀; ×10 for
/// the handful of such terms per node.
fn round_off_acceleration(model: &aerostab::model::Model) -> f64 {
    let t = &model.tether();
    10.0 * t.element_stiffness * f64::EPSILON * t.length / t.node_mass
}

#[test]
fn zero_wind_trim_is_a_vertical_tether_at_the_eq_2_9_pitch() {
    let (case, model) = baseline(&[]);
    let t = trim(&model, 0.0, &case.settings.trim).unwrap();
    assert_eq!(t.status, TrimStatus::Converged, "{:?}", t.message);
    let s = TrimSummary::of(&model, &t);
    // Pitch exactly θ₀ = −4° (the attachment x_l was solved from eq. 2.9 with this pull).
    let theta0 = (-4.0f64).to_radians();
    assert!(
        (s.pitch_deg.to_radians() - theta0).abs() < ZERO_WIND_PITCH,
        "pitch {}",
        s.pitch_deg
    );
    // Tether vertical: every node and the attachment point on the z axis.
    let layout = model.layout();
    for i in 1..model.tether().elements {
        let k = layout.node(i);
        assert!(
            t.state[k].abs() < ON_AXIS_X && t.state[k + 1].abs() < ON_AXIS_Y,
            "node {i} off the axis"
        );
    }
    assert!(s.attachment_position[0].abs() < ON_AXIS_X);
    // Top tension = net lift F_b − m_a g; each element below carries one node weight less.
    assert!(
        (s.top_tension - model.net_lift()).abs() < TOP_TENSION_RELATIVE * model.net_lift(),
        "T_top {}",
        s.top_tension
    );
    let w = model.tether().node_mass * model.gravity;
    for e in 1..model.tether().elements {
        let diff = s.element_tensions[e] - s.element_tensions[e - 1];
        assert!(
            (diff - w).abs() < TENSION_STEP,
            "element {e}: tension step {diff} vs node weight {w}"
        );
    }
    assert!(t.residual <= case.settings.trim.residual_tolerance);
    assert!(
        t.state_residual <= round_off_acceleration(&model),
        "‖f‖∞ = {:e}",
        t.state_residual
    );
}

/// MODEL.md section 2: the model's own pull gives x_l = 0.766 m (to the quoted mm).
#[test]
fn attachment_point_from_the_zero_wind_pitch() {
    let (_, model) = baseline(&[]);
    let a = &model.aerostat();
    assert!(
        (a.attachment.x - 0.766).abs() < QUOTED_ATTACHMENT_X,
        "x_l = {}",
        a.attachment.x
    );
    let back = zero_wind_pitch(
        a.attachment.x,
        a.attachment.z,
        a.buoyancy,
        a.centre_of_buoyancy.x,
        a.centre_of_buoyancy.z,
        model.net_lift(),
    );
    assert!((back - (-4.0f64).to_radians()).abs() < PITCH_ROUND_TRIP);
}

#[test]
fn trims_in_wind_are_symmetric_equilibria() {
    let (case, model) = baseline(&[]);
    let mut previous_x = 0.0;
    for u in [1.0, 5.0, 10.0, 15.0, 20.0] {
        let t = trim(&model, u, &case.settings.trim).unwrap();
        assert_eq!(t.status, TrimStatus::Converged, "U = {u}: {:?}", t.message);
        assert!(
            t.state_residual <= round_off_acceleration(&model),
            "U = {u}: ‖f‖∞ = {:e}",
            t.state_residual
        );
        // Lateral residual: exactly symmetric loads, so only round-off of zero.
        assert!(
            t.lateral_residual < LATERAL_RESIDUAL,
            "U = {u}: lateral residual {:e}",
            t.lateral_residual
        );
        let s = TrimSummary::of(&model, &t);
        // Blown downwind (−x), further with more wind, tension above the net lift.
        assert!(
            s.aerostat_position[0] < previous_x,
            "U = {u}: x = {}",
            s.aerostat_position[0]
        );
        previous_x = s.aerostat_position[0];
        assert!(s.top_tension > model.net_lift());
        // Force balance at the top, independently: the tether's pull on the aerostat
        // cancels the aerostat's other loads.
        let l = loads(&model, &ElementDamping::none(model.tether().elements), u, &t.state);
        let other = l.aerostat().pose.rotation * l.aerostat().own.force;
        let tether = l.tether().elements.last().unwrap().force_on_top;
        assert!(
            (other + tether).norm() < TOP_BALANCE_RELATIVE * model.net_lift(),
            "U = {u}"
        );
    }
}

#[test]
fn no_equilibrium_is_reported_with_numbers() {
    let (case, mut model) = baseline(&[]);
    // Net lift below the tether's weight: 300 m × 0.02375 kg/m × g ≈ 70 N. At zero wind
    // nothing else holds the tether up. (In 5 m/s wind the hull's lift flies this aerostat
    // as a kite at θ ≈ −39°, fins stalled: a trim with validity warnings, not "none".)
    model.aerostat_mut().buoyancy = model.aerostat().lumped_mass * model.gravity + 40.0;
    let t = trim(&model, 0.0, &case.settings.trim).unwrap();
    assert_eq!(
        t.status,
        TrimStatus::NoEquilibrium,
        "{:?} {:?}",
        t.message,
        TrimSummary::of(&model, &t)
    );
    let msg = t.message.unwrap();
    assert!(msg.contains("slack") || msg.contains("ground"), "{msg}");
    assert!(
        msg.chars().any(|c| c.is_ascii_digit()),
        "message must carry numbers: {msg}"
    );
    assert!(t.residual.is_finite() && t.state.iter().all(|v| v.is_finite()));
}

#[test]
fn negative_wind_is_refused() {
    let (case, model) = baseline(&[]);
    assert!(trim(&model, -1.0, &case.settings.trim).is_err());
    assert!(trim(&model, f64::NAN, &case.settings.trim).is_err());
}

#[test]
fn power_law_wind_trim_converges_and_blows_down_less() {
    let (case, model) = baseline(&[]);
    let (pcase, pmodel) = baseline(&[
        "environment.wind.profile=power_law",
        "environment.wind.reference_height=311",
        "environment.wind.exponent=0.14",
    ]);
    // Same speed at the aerostat's height, less on the tether below: less blow-down.
    let uniform = TrimSummary::of(&model, &trim(&model, 10.0, &case.settings.trim).unwrap());
    let t = trim(&pmodel, 10.0, &pcase.settings.trim).unwrap();
    assert_eq!(t.status, TrimStatus::Converged, "{:?}", t.message);
    let power = TrimSummary::of(&pmodel, &t);
    assert!(power.blow_down_deg < uniform.blow_down_deg);
}

/// An aerostat that is not mirror-symmetric has no x-z plane trim: the solver must say so
/// instead of reporting the plane solution as converged (and the analysis must refuse).
#[test]
fn asymmetric_aerostat_is_not_a_converged_symmetric_trim() {
    for set in [
        "aerostat.centre_of_buoyancy.1=0.05",
        "aerostat.fins.list.1.lift_slope=2.5",
    ] {
        let (case, model) = baseline(&[set]);
        let t = trim(&model, 5.0, &case.settings.trim).unwrap();
        assert_eq!(t.status, TrimStatus::NotSymmetric, "{set}: {:?}", t.message);
        assert!(t.message.unwrap().contains("mirror-symmetric"));
        assert!(aerostab::analysis::analyze(&model, 5.0, &case.settings).is_err());
    }
}

/// Found by the property test: weak fins pitch the aerostat far nose-up at high wind. The
/// trim from scratch must find the statically stable, pulled-up pitch balance (θ ≈ −31.5°),
/// not a nearer nose-down root where the aerostat would be pushed to the ground, and it
/// must agree with the trim reached by continuation from 20 m/s.
#[test]
fn far_pitched_trim_is_found_from_scratch_and_by_continuation() {
    let (case, model) = baseline(&[
        "aerostat.mass=250",
        "tether.length=30",
        "tether.elements=2",
        "aerostat.hull.cross_flow_drag=0.2",
        "aerostat.fins.lift_slope=1",
    ]);
    let scratch = trim(&model, 23.0, &case.settings.trim).unwrap();
    assert_eq!(scratch.status, TrimStatus::Converged, "{:?}", scratch.message);
    let seed = trim(&model, 20.0, &case.settings.trim).unwrap();
    let continued = aerostab::trim::trim_from(&model, 23.0, &case.settings.trim, &seed).unwrap();
    let pitch = |t: &aerostab::trim::Trim| TrimSummary::of(&model, t).pitch_deg;
    assert!(pitch(&scratch) < -25.0, "θ = {}", pitch(&scratch));
    assert!((pitch(&scratch) - pitch(&continued)).abs() < SAME_ROOT_PITCH_DEG);
    let s = TrimSummary::of(&model, &scratch);
    assert!(
        s.validity_warnings
            .iter()
            .any(|w| w.kind == aerostab::trim::WarningKind::FinStalled && w.message.contains("stall")),
        "{:?}",
        s.validity_warnings
    );
}

/// Jacobian reuse (settings.trim.reuse_jacobian) changes the Newton path, not the trim:
/// a continuation 0 … 20 m/s with and without it reaches the same states, both polished
/// to round-off (not just under the tolerance), with half the fresh Jacobians or fewer.
#[test]
fn jacobian_reuse_gives_the_same_trims_with_fewer_jacobians() {
    let (case, model) = baseline(&[]);
    let run = |reuse: bool| {
        let mut settings = case.settings.trim.clone();
        settings.reuse_jacobian = reuse;
        let mut seed = trim(&model, 0.0, &settings).unwrap();
        let mut out = vec![];
        for u in 1..=20 {
            let t = aerostab::trim::trim_from(&model, u as f64, &settings, &seed).unwrap();
            assert!(t.converged(), "U = {u}, reuse {reuse}: {:?}", t.message);
            assert!(t.residual <= settings.residual_tolerance);
            seed = t.clone();
            out.push(t);
        }
        out
    };
    let (reused, fresh) = (run(true), run(false));
    let jacobians = |ts: &[aerostab::trim::Trim]| ts.iter().map(|t| t.newton_iterations).sum::<usize>();
    assert!(
        2 * jacobians(&reused) <= jacobians(&fresh),
        "{} vs {} Jacobians",
        jacobians(&reused),
        jacobians(&fresh)
    );
    for (a, b) in reused.iter().zip(&fresh) {
        assert!(
            a.residual < POLISHED_RESIDUAL,
            "U = {}: residual {:e} not polished",
            a.wind_speed,
            a.residual
        );
        let d = a
            .state
            .iter()
            .zip(&b.state)
            .map(|(x, y)| (x - y).abs())
            .fold(0.0, f64::max);
        assert!(d < SAME_TRIM_STATE, "U = {}: states differ by {d:e}", a.wind_speed);
    }
}

/// The trim Jacobian's column colouring (`trim::residual::residual_colouring`, from the
/// state layout's sparsity: at most 9 colours)
/// gives the plain central-difference Jacobian bit for bit, and claims no entry the plain
/// one has as non-zero outside its influence lists: n = 1, 2, 3, 4, 10, 23, uniform and
/// sheared wind, at rest and in wind, at a trim and away from one.
#[test]
fn coloured_trim_jacobian_equals_the_plain_one() {
    use aerostab::trim::newton::{jacobian, jacobian_coloured};
    use aerostab::trim::residual::{residual_colouring, static_residual, unknowns_from_state, ResidualScale};
    let sheared: &[&str] = &[
        "environment.wind.profile=power_law",
        "environment.wind.reference_height=10",
        "environment.wind.exponent=0.14",
    ];
    for n in [1usize, 2, 3, 4, 10, 23] {
        for wind in [&[][..], sheared] {
            let elements = format!("tether.elements={n}");
            let set: Vec<&str> = wind.iter().copied().chain([elements.as_str()]).collect();
            let (case, model) = baseline(&set);
            for u in [0.0, 7.0] {
                let t = trim(&model, u, &case.settings.trim).unwrap();
                assert!(t.converged(), "n = {n} U = {u}: {:?}", t.message);
                let layout = model.layout();
                assert!(residual_colouring(layout).groups.len() <= 9, "n = {n}");
                let scale = ResidualScale::of(&model);
                let r = |x: &[f64]| static_residual(&model, u, &scale, x);
                let mut x0 = unknowns_from_state(layout, &t.state);
                for shifted in [false, true] {
                    if shifted {
                        // Away from the trim: every entry differs from its value there.
                        for (k, v) in x0.iter_mut().enumerate() {
                            *v += 0.01 * ((k % 7) as f64 - 3.0);
                        }
                    }
                    let plain = jacobian(&r, &x0);
                    let coloured = jacobian_coloured(&r, &x0, &residual_colouring(layout));
                    assert_eq!(plain.shape(), coloured.shape());
                    for (k, (a, b)) in plain.iter().zip(coloured.iter()).enumerate() {
                        assert!(
                            a.to_bits() == b.to_bits(),
                            "n = {n} U = {u} {wind:?}: entry ({}, {}) plain {a:e} coloured {b:e}",
                            k % plain.nrows(),
                            k / plain.nrows()
                        );
                    }
                }
            }
        }
    }
}
