//! The outputs of a response (RESPONSE.md section 9, NETWORK.md section 12): what is
//! reported, as functions `y = h(z)` of the augmented state, and their rows `C = ∂h/∂z`
//! at the trim by central differences with the augmented layout's steps (exact for the
//! outputs that are linear in z, to O(h²) for tensions and air angles).
//!
//! Names and units:
//! - every body's c.m. `<body>.x`, `.y`, `.z` [m, inertial] and a rigid body's Euler angles
//!   `.phi`, `.theta`, `.psi` [deg];
//! - the aerostat's air data at its c.m., from its air-relative velocity
//!   `V_a = (u_a, v_a, w_a)` (body axes of MODEL.md section 1; gust included):
//!   `aerostat.airspeed` = ‖V_a‖ [m/s]; for the streamlined hull `aerostat.alpha` =
//!   atan2(w_a, u_a) and `aerostat.beta` = asin(v_a/‖V_a‖) [deg] (the fins' sign
//!   convention, MODEL.md section 5.4), and each fin's local angle of attack
//!   `aerostat.fin<k>.alpha` [deg];
//! - tensions [N]: the single tether's `tether.top_tension` (at the aerostat) and
//!   `tether.bottom_tension` (at the ground); in a network `leash.tension` (its top element,
//!   at the aerostat) and `tether<j>.tension` (element j.1, at winch j: NETWORK.md 12.4);
//! - the payload's focal-plane errors [m] (NETWORK.md 12.1): `payload.out_of_plane` =
//!   n̂ᵀe, `payload.in_plane.azimuthal` = ê_azᵀe, `payload.in_plane.zenithal` = ê_zeᵀe.
//!
//! - with a winch controller (RESPONSE.md sections 6.2 and 9), per tether j after the
//!   payload's errors: `tether<j>.payout` [m] = ΔL_j(z) (its mean the static pay-out ΔL_j*),
//!   `tether<j>.winch_speed` [m/s] = L̇_j = ∇ΔL_j·ż and `tether<j>.winch_power` [W] =
//!   T_j L̇_j (T_j the tension of element j.1, at the winch; positive paying out). At the trim
//!   both rates are 0 and their rows are exact products ([`rate_rows`]): `c_ΔL A_a` and
//!   `T̄_j c_ΔL A_a` (first order, L̇̄ = 0); [`linearize_outputs`] leaves them to it and
//!   never evaluates the nonlinear L̇ ([`evaluate`] does, for the nonlinear simulation). The speed reads white noise where `c_ΔL B_n ≠ 0`
//!   (k_d with gust inertia at P): its variance is then infinite.
//!
//! **Magnitudes** (not linear: no row of C): `payload.in_plane` = ‖e_∥‖ with rms
//! `sqrt(σ_az² + σ_ze²)`, and `payload.offset` = ‖e‖ with rms `sqrt(trace Σ_e)` (over the
//! orthonormal n̂, ê_az, ê_ze components), from the covariance of their components
//! (section 9).

use nalgebra::{DMatrix, Vector3};

use crate::analysis::payload::{FocalFrame, PAYLOAD};
use crate::linearize::fd;
use crate::model::loads::{loads_into, Loads};
use crate::model::topology::BodyDynamics;
use crate::model::{ElementDamping, Model};
use crate::settings::LinearizeSettings;

/// What an output reads.
#[derive(Debug, Clone, PartialEq)]
pub enum Quantity {
    /// State `index` times `scale` (a position in m, an angle in deg).
    State { index: usize, scale: f64 },
    /// ‖V_a‖ of body `body` [m/s].
    Airspeed { body: usize },
    /// atan2(w_a, u_a) of rigid body `body` [deg].
    Alpha { body: usize },
    /// asin(v_a/‖V_a‖) of rigid body `body` [deg].
    Beta { body: usize },
    /// Fin `fin`'s local angle of attack [deg].
    FinAlpha { body: usize, fin: usize },
    /// The tension of element `element` (1 … n) of line `line` [N].
    Tension { line: usize, element: usize },
    /// `axisᵀ (p − p_d)` of the payload position p (states `position`) [m]: a focal-plane
    /// error.
    Projection {
        position: [usize; 3],
        axis: Vector3<f64>,
        desired: Vector3<f64>,
    },
    /// The controller's pay-out ΔL of line `line` [m].
    Payout { line: usize },
    /// L̇ of line `line` [m/s]; its row is set by [`rate_rows`].
    WinchSpeed { line: usize },
    /// T L̇ of line `line` (T of its element 1) [W]; its row is set by [`rate_rows`].
    WinchPower { line: usize },
}

/// One scalar output.
#[derive(Debug, Clone, PartialEq)]
pub struct Output {
    pub name: String,
    pub unit: &'static str,
    pub quantity: Quantity,
}

/// A magnitude of a vector of outputs.
#[derive(Debug, Clone, PartialEq)]
pub struct Magnitude {
    pub name: String,
    pub unit: &'static str,
    /// Indices into the output list.
    pub components: Vec<usize>,
}

/// The outputs of `model` (an augmented model: its layout names the states).
pub fn outputs(model: &Model, focal: Option<&FocalFrame>) -> (Vec<Output>, Vec<Magnitude>) {
    let layout = model.layout();
    let single = model.is_single_tether() || model.lines().len() == 1;
    let mut out = vec![];
    for (b, body) in model.bodies().iter().enumerate() {
        let k = layout.body(b);
        for (c, axis) in ["x", "y", "z"].iter().enumerate() {
            out.push(Output {
                name: format!("{}.{axis}", body.name),
                unit: "m",
                quantity: Quantity::State {
                    index: k + c,
                    scale: 1.0,
                },
            });
        }
        if let BodyDynamics::Rigid(_) = body.dynamics {
            for (c, angle) in ["phi", "theta", "psi"].iter().enumerate() {
                out.push(Output {
                    name: format!("{}.{angle}", body.name),
                    unit: "deg",
                    quantity: Quantity::State {
                        index: k + crate::model::state::EULER + c,
                        scale: 180.0 / std::f64::consts::PI,
                    },
                });
            }
        }
    }
    if let Some(b) = model.bodies().iter().position(|b| b.name == "aerostat") {
        out.push(Output {
            name: "aerostat.airspeed".into(),
            unit: "m/s",
            quantity: Quantity::Airspeed { body: b },
        });
        if let BodyDynamics::Rigid(a) = &model.bodies()[b].dynamics {
            out.push(Output {
                name: "aerostat.alpha".into(),
                unit: "deg",
                quantity: Quantity::Alpha { body: b },
            });
            out.push(Output {
                name: "aerostat.beta".into(),
                unit: "deg",
                quantity: Quantity::Beta { body: b },
            });
            for fin in 0..a.fins.len() {
                out.push(Output {
                    name: format!("aerostat.fin{}.alpha", fin + 1),
                    unit: "deg",
                    quantity: Quantity::FinAlpha { body: b, fin },
                });
            }
        }
    }
    for (l, line) in model.lines().iter().enumerate() {
        let n = line.elements();
        if single {
            out.push(Output {
                name: format!("{}.top_tension", line.name),
                unit: "N",
                quantity: Quantity::Tension { line: l, element: n },
            });
            out.push(Output {
                name: format!("{}.bottom_tension", line.name),
                unit: "N",
                quantity: Quantity::Tension { line: l, element: 1 },
            });
        } else {
            let element = if line.name == "leash" { n } else { 1 };
            out.push(Output {
                name: format!("{}.tension", line.name),
                unit: "N",
                quantity: Quantity::Tension { line: l, element },
            });
        }
    }
    let mut magnitudes = vec![];
    let payload = model.bodies().iter().position(|b| b.name == PAYLOAD);
    if let (Some(p), Some(f)) = (payload, focal) {
        let k = layout.body(p);
        let position = [k, k + 1, k + 2];
        let first = out.len();
        for (name, axis) in [
            ("payload.out_of_plane", f.normal),
            ("payload.in_plane.azimuthal", f.azimuthal),
            ("payload.in_plane.zenithal", f.zenithal),
        ] {
            out.push(Output {
                name: name.into(),
                unit: "m",
                quantity: Quantity::Projection {
                    position,
                    axis,
                    desired: f.desired_position,
                },
            });
        }
        magnitudes.push(Magnitude {
            name: "payload.in_plane".into(),
            unit: "m",
            components: vec![first + 1, first + 2],
        });
        magnitudes.push(Magnitude {
            name: "payload.offset".into(),
            unit: "m",
            components: vec![first, first + 1, first + 2],
        });
    }
    if let Some(control) = model.control() {
        for winch in &control.winches {
            let line = winch.line;
            let name = &model.lines()[line].name;
            for (tail, unit, quantity) in [
                ("payout", "m", Quantity::Payout { line }),
                ("winch_speed", "m/s", Quantity::WinchSpeed { line }),
                ("winch_power", "W", Quantity::WinchPower { line }),
            ] {
                out.push(Output {
                    name: format!("{name}.{tail}"),
                    unit,
                    quantity,
                });
            }
        }
    }
    (out, magnitudes)
}

/// The time step [s] of the directional difference of ΔL along ż in [`evaluate`].
const RATE_STEP: f64 = 1e-6;

/// L̇ of line `line` at `z`: the central difference of ΔL along ż = f(z).
fn winch_speed(model: &Model, damping: &ElementDamping, u: f64, line: usize, z: &[f64]) -> f64 {
    let Some(control) = model.control() else {
        return 0.0;
    };
    let zdot = crate::model::state_derivative(model, damping, u, z);
    let along = |h: f64| -> Vec<f64> { z.iter().zip(&zdot).map(|(x, v)| x + h * v).collect() };
    (control.payout(line, &along(RATE_STEP)) - control.payout(line, &along(-RATE_STEP))) / (2.0 * RATE_STEP)
}

/// Set the rows and means of the winch speeds and powers from the pay-out rows: the speed's
/// row `c_ΔL A_a` (the time derivative of ΔL along the linear dynamics `ż = A_a z`) and the
/// power's `T̄ c_ΔL A_a` (T̄ the trim tension of element 1, `means` of its tension output);
/// both means 0 (a rest state). Returns, per output, whether it reads white noise
/// (`c B_n ≠ 0`, relative tolerance `tolerance` of max|B_n|·max|c_ΔL A_a|): its variance
/// is then infinite.
pub fn rate_rows(
    outputs: &[Output],
    means: &mut [f64],
    c: &mut DMatrix<f64>,
    a: &DMatrix<f64>,
    noise: Option<&DMatrix<f64>>,
    tolerance: f64,
) -> Vec<bool> {
    let find = |want: &dyn Fn(&Quantity) -> bool| outputs.iter().position(|o| want(&o.quantity));
    let mut white = vec![false; outputs.len()];
    let scale = noise.map_or(0.0, |b| crate::numeric::max_abs(b.iter().copied()));
    for (k, o) in outputs.iter().enumerate() {
        let (line, power) = match o.quantity {
            Quantity::WinchSpeed { line } => (line, false),
            Quantity::WinchPower { line } => (line, true),
            _ => continue,
        };
        let payout = find(&|q| *q == Quantity::Payout { line }).expect("a winch speed has its pay-out output");
        let factor = if power {
            let t = find(&|q| *q == Quantity::Tension { line, element: 1 })
                .expect("a winch's tether has its tension output");
            means[t]
        } else {
            1.0
        };
        let row = c.row(payout) * a;
        if let Some(b) = noise {
            let norm = crate::numeric::max_abs(row.iter().copied());
            let feed = c.row(payout) * b;
            white[k] = feed
                .iter()
                .any(|v| v.abs() > tolerance * scale * norm.max(f64::MIN_POSITIVE));
        }
        c.set_row(k, &(row * factor));
        means[k] = 0.0;
    }
    white
}

/// The values of `outputs` at state `z`.
pub fn evaluate(
    model: &Model,
    damping: &ElementDamping,
    u: f64,
    outputs: &[Output],
    z: &[f64],
    loads: &mut Loads,
) -> Vec<f64> {
    loads_into(model, damping, u, z, loads);
    let deg = 180.0 / std::f64::consts::PI;
    outputs
        .iter()
        .map(|o| match &o.quantity {
            Quantity::State { index, scale } => z[*index] * scale,
            Quantity::Airspeed { body } => loads.bodies[*body].own.v_air.norm(),
            Quantity::Alpha { body } => {
                let v = loads.bodies[*body].own.v_air;
                v.z.atan2(v.x) * deg
            }
            Quantity::Beta { body } => {
                let v = loads.bodies[*body].own.v_air;
                let speed = v.norm();
                if speed > 0.0 {
                    (v.y / speed).clamp(-1.0, 1.0).asin() * deg
                } else {
                    0.0
                }
            }
            Quantity::FinAlpha { body, fin } => loads.bodies[*body].own.fins[*fin].alpha * deg,
            Quantity::Tension { line, element } => loads.lines[*line].elements[*element - 1].tension,
            Quantity::Projection {
                position,
                axis,
                desired,
            } => (Vector3::new(z[position[0]], z[position[1]], z[position[2]]) - desired).dot(axis),
            Quantity::Payout { line } => model.control().map_or(0.0, |c| c.payout(*line, z)),
            Quantity::WinchSpeed { line } => winch_speed(model, damping, u, *line, z),
            Quantity::WinchPower { line } => {
                loads.lines[*line].elements[0].tension * winch_speed(model, damping, u, *line, z)
            }
        })
        .collect()
}

/// The trim values of the outputs and their rows C = ∂h/∂z at the trim `z0`, except the
/// winch speeds' and powers': their means and rows are left 0 for [`rate_rows`] to set
/// (`c_ΔL A_a`, `T̄ c_ΔL A_a`), so the nonlinear L̇ (a full evaluation of f per speed and
/// per power at each of the 2N + 1 points) is never computed here only to be overwritten.
/// Every other row is the same central difference of [`evaluate`] as before.
pub fn linearize_outputs(
    model: &Model,
    damping: &ElementDamping,
    u: f64,
    outputs: &[Output],
    z0: &[f64],
    settings: &LinearizeSettings,
) -> (Vec<f64>, DMatrix<f64>) {
    let steps = fd::steps(model.layout(), settings, 1.0);
    let direct: Vec<usize> = (0..outputs.len()).filter(|&k| !is_rate(&outputs[k].quantity)).collect();
    let list: Vec<Output> = direct.iter().map(|&k| outputs[k].clone()).collect();
    let mut loads = Loads::default();
    let mut mean = vec![0.0; outputs.len()];
    for (&k, v) in direct.iter().zip(evaluate(model, damping, u, &list, z0, &mut loads)) {
        mean[k] = v;
    }
    let mut c = DMatrix::zeros(outputs.len(), z0.len());
    let mut z = z0.to_vec();
    for j in 0..z0.len() {
        z[j] = z0[j] + steps[j];
        let plus = evaluate(model, damping, u, &list, &z, &mut loads);
        z[j] = z0[j] - steps[j];
        let minus = evaluate(model, damping, u, &list, &z, &mut loads);
        z[j] = z0[j];
        for (i, &k) in direct.iter().enumerate() {
            c[(k, j)] = (plus[i] - minus[i]) / (2.0 * steps[j]);
        }
    }
    (mean, c)
}

/// A winch speed or power: its row is [`rate_rows`]'.
fn is_rate(q: &Quantity) -> bool {
    matches!(q, Quantity::WinchSpeed { .. } | Quantity::WinchPower { .. })
}
