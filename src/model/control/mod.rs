//! The winch controller as part of the model (RESPONSE.md sections 6–7): its law, its
//! states in the layout, and the pay-out it commands on each ground tether's bottom element.
//!
//! Per winch j (tether j, winch at `p_wj`, chord `d_j = ‖p_d − p_wj‖`), from P's position p
//! and velocity ṗ (states of the model), inertial frame, metres and seconds:
//! - error `e_j = d_j − ‖p − p_wj‖` [m], rate `ė_j = −ĉ_j(p)ᵀ ṗ` [m/s],
//!   `ĉ_j = (p − p_wj)/‖p − p_wj‖` (exact, nonlinear);
//! - delayed error ẽ_j: the Padé realisation of τ = τ_L + T_s/2 ([`pade`]; states
//!   `control.delay<j>.s<k>`), `ẽ = C s + D e`, `ẽ̇ = C(A s + B e) + D ė`; with
//!   `delay_model: none`, ẽ = e; with `delay_model: sampled` the model carries the
//!   Padé(2) loop at the sampled loop's effective delay τ = τ_L + T_s ([`Controller::pade_delay`])
//!   as its continuous companion (trim, continuous modes), and the verdict is the discrete
//!   loop's ([`crate::margins::sampled`]);
//! - integrator `control.int<j>` [m·s]: `ż = ẽ`;
//! - derivative term: `k_d ẽ̇` (T_f = 0), or `k_d s/(1 + T_f s)` on ẽ with the filter state
//!   `control.filter<j>` [m]: `q̇ = (ẽ − q)/T_f`, term `(k_d/T_f)(ẽ − q)`;
//! - command `ΔL_cmd = k_p ẽ + k_i z + D-term` [m], pay-out positive (the corrected sign of
//!   RESPONSE.md section 6.1);
//! - winch lag τ_w > 0: `control.lag<j>` [m], `τ_w ℓ̇ + ℓ = ΔL_cmd`, ΔL = ℓ; else ΔL = ΔL_cmd.
//!
//! The pay-out ΔL_j(x) lengthens element 1 of tether j (`ℓ₀ = L_j/n_t + ΔL_j`, `k = EA/ℓ₀`,
//! [`super::params::Tether::rest`]). With every gain zero ΔL ≡ 0 exactly, and the mechanics
//! are bit for bit the passive ones.
//!
//! **Layout**: each winch's states are one group appended after the mechanics
//! ([`super::StateLayout::with_line_group`]), owned by tether j (so that a mirror plane maps
//! them with their tether). Its rows read P's position and velocity; the rows of the states
//! at the ends of tether j's element 1 read the group and P's position and velocity.
//! **Steps**: every control state's rows are linear in it, and the mechanics see it through
//! ΔL (a gain times it) like a position: the position step 1e-5 (m, or m·s for the
//! integrator) keeps the pay-out change ≤ 1.35e-4 m (k_i ≤ 13.5 in the presets), far below
//! an element's 20 m, as the position steps do.

pub mod pade;

use nalgebra::Vector3;

use super::control_case::{ControlSpec, DelayModel, Gains};
pub use pade::Pade;

/// The central-difference step of every control state (see the module doc).
pub const CONTROL_STEP: f64 = 1e-5;

/// One winch's loop.
#[derive(Debug, Clone, PartialEq)]
pub struct Winch {
    /// The line (tether) it pays out.
    pub line: usize,
    /// Its label j (1, 2, 3).
    pub number: usize,
    /// p_wj, inertial [m].
    pub position: Vector3<f64>,
    /// d_j = ‖p_d − p_wj‖ [m].
    pub chord: f64,
    /// Layout index of its first state.
    pub first: usize,
}

/// Offsets of a winch's states inside its group.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Slots {
    /// Padé states (count = order; none without delay).
    pub delay: usize,
    /// None when k_i = 0 (a free integrator that nothing reads would only add λ = 0 and
    /// keep drifting at a rest state with e ≠ 0).
    pub integrator: Option<usize>,
    pub filter: Option<usize>,
    pub lag: Option<usize>,
    pub len: usize,
}

/// The controller of a model.
#[derive(Debug, Clone, PartialEq)]
pub struct Controller {
    pub gains: Gains,
    /// None: `delay_model: none`.
    pub delay: Option<Pade>,
    /// T_f [s] (0: ideal derivative).
    pub derivative_filter: f64,
    /// τ_w [s] (0: ideal winch).
    pub winch_lag: f64,
    /// τ_L [s] and T_s [s], for reports.
    pub latency: f64,
    pub sample_period: f64,
    /// `delay_model: sampled`: `delay` is the Padé(2) companion of the sampled-data loop
    /// ([`crate::margins::sampled`]), which decides the stability.
    pub sampled: bool,
    /// p_d, inertial [m].
    pub desired: Vector3<f64>,
    /// Layout index of P's x (its velocity follows 3 later).
    pub payload: usize,
    pub winches: Vec<Winch>,
    pub slots: Slots,
    /// Per line: its winch, if any.
    winch_of_line: Vec<Option<usize>>,
    /// Number of mechanical states (the layout before the controller).
    pub mechanical: usize,
}

/// A winch's signals at one state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Signals {
    pub error: f64,
    pub error_rate: f64,
    pub delayed: f64,
    pub delayed_rate: f64,
    pub command: f64,
    pub payout: f64,
}

impl Slots {
    fn of(delay: Option<&Pade>, integrator: bool, filter: bool, lag: bool) -> Self {
        let delay_len = delay.map_or(0, |p| p.order);
        let mut next = delay_len;
        let mut take = |on: bool| {
            on.then(|| {
                next += 1;
                next - 1
            })
        };
        let integrator = take(integrator);
        let filter = take(filter);
        let lag = take(lag);
        Self {
            delay: delay_len,
            integrator,
            filter,
            lag,
            len: next,
        }
    }

    /// (stem, tail, unit) of each state of a group, in order.
    pub fn names(&self) -> Vec<(String, String, String)> {
        let mut out: Vec<(String, String, String)> = (1..=self.delay)
            .map(|k| ("control.delay".into(), format!(".s{k}"), "m".into()))
            .collect();
        if self.integrator.is_some() {
            out.push(("control.int".into(), String::new(), "m·s".into()));
        }
        if self.filter.is_some() {
            out.push(("control.filter".into(), String::new(), "m".into()));
        }
        if self.lag.is_some() {
            out.push(("control.lag".into(), String::new(), "m".into()));
        }
        out
    }
}

impl Controller {
    /// The controller of a validated spec for a model whose layout has `mechanical` states,
    /// P's x at `payload`, the winches `(line, p_wj)` and the desired position `desired`;
    /// the winches' first states are set by the caller as the groups are appended
    /// ([`super::Model::with_controller`]). None when the spec is disabled or its gains or
    /// delay do not resolve (the validation refuses both).
    pub fn new(
        spec: &ControlSpec,
        mechanical: usize,
        lines: usize,
        payload: usize,
        winches: &[(usize, Vector3<f64>)],
        desired: Vector3<f64>,
    ) -> Option<Self> {
        if !spec.enabled {
            return None;
        }
        let gains = spec.resolved_gains()?;
        let delay = match spec.delay_model {
            DelayModel::None => None,
            DelayModel::Pade => Some(Pade::new(spec.pade_order, spec.pade_delay())?),
            DelayModel::Sampled => Some(Pade::new(2, sampled_delay(spec.latency, spec.sample_period()))?),
        };
        let slots = Slots::of(
            delay.as_ref(),
            gains.ki != 0.0,
            spec.derivative_filter > 0.0,
            spec.winch_lag > 0.0,
        );
        let mut winch_of_line = vec![None; lines];
        let winches = winches
            .iter()
            .enumerate()
            .map(|(k, &(line, position))| {
                winch_of_line[line] = Some(k);
                Winch {
                    line,
                    number: k + 1,
                    position,
                    chord: (desired - position).norm(),
                    first: usize::MAX,
                }
            })
            .collect();
        Some(Self {
            gains,
            delay,
            derivative_filter: spec.derivative_filter,
            winch_lag: spec.winch_lag,
            latency: spec.latency,
            sample_period: spec.sample_period(),
            sampled: spec.delay_model == DelayModel::Sampled,
            desired,
            payload,
            winches,
            slots,
            winch_of_line,
            mechanical,
        })
    }

    /// The Padé delay τ [s] at latency `latency` [s]: τ_L + T_s/2, or for the sampled loop's
    /// companion τ_L + T_s (its effective delay with the speed command: [`crate::margins::sampled`]).
    pub fn pade_delay(&self, latency: f64) -> f64 {
        if self.sampled {
            sampled_delay(latency, self.sample_period)
        } else {
            latency + 0.5 * self.sample_period
        }
    }

    /// The winch of line `line`, if it has one.
    pub fn winch_of_line(&self, line: usize) -> Option<usize> {
        self.winch_of_line.get(line).copied().flatten()
    }

    /// P's position and velocity at `x`.
    fn payload(&self, x: &[f64]) -> (Vector3<f64>, Vector3<f64>) {
        let k = self.payload;
        (
            Vector3::new(x[k], x[k + 1], x[k + 2]),
            Vector3::new(x[k + 3], x[k + 4], x[k + 5]),
        )
    }

    /// `(e_j, ė_j)` of winch `w` at `x` [m, m/s].
    pub fn error(&self, w: usize, x: &[f64]) -> (f64, f64) {
        let winch = &self.winches[w];
        let (p, v) = self.payload(x);
        let r = p - winch.position;
        let distance = r.norm();
        (winch.chord - distance, -(r / distance).dot(&v))
    }

    /// Every signal of winch `w` at `x`, and (when `xdot` is given) its group's rows.
    fn evaluate(&self, w: usize, x: &[f64], xdot: Option<&mut [f64]>) -> Signals {
        let first = self.winches[w].first;
        let (error, error_rate) = self.error(w, x);
        let mut delay_rates = [0.0; 2];
        let (delayed, delayed_rate) = match &self.delay {
            None => (error, error_rate),
            Some(p) => {
                let n = p.order;
                let s = &x[first..first + n];
                let mut out = p.d * error;
                let mut rate = p.d * error_rate;
                for i in 0..n {
                    let si = (0..n).map(|j| p.a[(i, j)] * s[j]).sum::<f64>() + p.b[i] * error;
                    delay_rates[i] = si;
                    out += p.c[i] * s[i];
                    rate += p.c[i] * si;
                }
                (out, rate)
            }
        };
        let g = &self.gains;
        let z = self.slots.integrator.map_or(0.0, |i| x[first + i]);
        let derivative = match self.slots.filter {
            None => g.kd * delayed_rate,
            Some(f) => g.kd / self.derivative_filter * (delayed - x[first + f]),
        };
        let command = g.kp * delayed + g.ki * z + derivative;
        let payout = match self.slots.lag {
            None => command,
            Some(l) => x[first + l],
        };
        if let Some(xdot) = xdot {
            for (i, rate) in delay_rates.iter().enumerate().take(self.slots.delay) {
                xdot[first + i] = *rate;
            }
            if let Some(i) = self.slots.integrator {
                xdot[first + i] = delayed;
            }
            if let Some(f) = self.slots.filter {
                xdot[first + f] = (delayed - x[first + f]) / self.derivative_filter;
            }
            if let Some(l) = self.slots.lag {
                xdot[first + l] = (command - x[first + l]) / self.winch_lag;
            }
        }
        Signals {
            error,
            error_rate,
            delayed,
            delayed_rate,
            command,
            payout,
        }
    }

    /// The signals of winch `w` at `x`.
    pub fn signals(&self, w: usize, x: &[f64]) -> Signals {
        self.evaluate(w, x, None)
    }

    /// ΔL of line `line` at `x` [m] (0 for a line without a winch).
    #[inline]
    pub fn payout(&self, line: usize, x: &[f64]) -> f64 {
        match self.winch_of_line(line) {
            Some(w) => self.evaluate(w, x, None).payout,
            None => 0.0,
        }
    }

    /// The controller's rows of `ẋ`, written into `xdot`.
    pub fn derivative_into(&self, x: &[f64], xdot: &mut [f64]) {
        for w in 0..self.winches.len() {
            self.evaluate(w, x, Some(&mut *xdot));
        }
    }

    /// The controller's rest states for the static pay-outs `payouts` (per winch) with P at
    /// rest at zero delayed error's equilibrium: delay states at e, filter at ẽ = e, the
    /// integrator at `(ΔL − k_p e)/k_i` (none when k_i = 0), the lag at ΔL; written into `x`
    /// (whose mechanical part is set).
    pub fn settle(&self, payouts: &[f64], x: &mut [f64]) {
        for (w, winch) in self.winches.iter().enumerate() {
            let (e, _) = self.error(w, x);
            let first = winch.first;
            for i in 0..self.slots.delay {
                // At rest ṡ = 0: s₁ = e, s₂ = 0 (order 2); s = e (order 1).
                x[first + i] = if i == 0 { e } else { 0.0 };
            }
            let g = &self.gains;
            if let Some(i) = self.slots.integrator {
                x[first + i] = (payouts[w] - g.kp * e) / g.ki;
            }
            if let Some(f) = self.slots.filter {
                x[first + f] = e;
            }
            if let Some(l) = self.slots.lag {
                x[first + l] = payouts[w];
            }
        }
    }

    /// "closed loop: k_p … k_i … k_d …, delay pade(2) τ = … s" (reports).
    pub fn describe(&self) -> String {
        use crate::format::fmt_num;
        let g = &self.gains;
        let delay = match &self.delay {
            None => "delay none".to_string(),
            Some(p) if self.sampled => format!(
                "delay sampled T_s = {} s, τ_L = {} s (continuous companion pade({}) τ = τ_L + T_s = {} s)",
                fmt_num(self.sample_period),
                fmt_num(self.latency),
                p.order,
                fmt_num(p.delay)
            ),
            Some(p) => format!("delay pade({}) τ = {} s", p.order, fmt_num(p.delay)),
        };
        let mut out = format!(
            "closed loop: k_p {} k_i {} 1/s k_d {} s, {delay}",
            fmt_num(g.kp),
            fmt_num(g.ki),
            fmt_num(g.kd)
        );
        if self.derivative_filter > 0.0 {
            out.push_str(&format!(", T_f = {} s", fmt_num(self.derivative_filter)));
        }
        if self.winch_lag > 0.0 {
            out.push_str(&format!(", τ_w = {} s", fmt_num(self.winch_lag)));
        }
        out
    }
}

/// The effective delay of the sampled loop with the speed command, τ_L + T_s [s]
/// ([`crate::margins::sampled`]).
fn sampled_delay(latency: f64, period: f64) -> f64 {
    latency + period
}

/// The network `network` with the controller of `spec` (disabled: unchanged): winch j on
/// tether j at its anchor, P's position and velocity the payload body's, p_d the spec's.
pub fn attach(
    mut network: super::network::Network,
    spec: &ControlSpec,
) -> Result<super::network::Network, super::auxiliary::AuxiliaryError> {
    use super::network::builder::{PAYLOAD, TETHERS};
    let model = &network.model;
    let winches: Vec<(usize, Vector3<f64>)> = TETHERS
        .iter()
        .map(|&l| match model.lines()[l].bottom {
            super::topology::End::Anchor(r) => (l, r),
            super::topology::End::Body { .. } => (l, network.spec.geometry.winch(l)),
        })
        .collect();
    let Some(controller) = Controller::new(
        spec,
        model.layout().len(),
        model.lines().len(),
        model.layout().body(PAYLOAD),
        &winches,
        network.spec.desired_position(),
    ) else {
        return Ok(network);
    };
    network.model = network.model.with_controller(controller)?;
    Ok(network)
}
