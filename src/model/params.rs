//! The physical model derived from a valid case: everything the equations of motion need,
//! in SI units and radians, with the derived quantities of MODEL.md sections 2, 4 and 5.1
//! computed once (tether area and stiffness, lumped masses, effective masses, the inertia
//! tensor, the attachment point from eq. 2.9).
//!
//! A model is a topology ([`super::topology`]: bodies and the lines between them and the
//! anchors) with the state layout built from it ([`StateLayout`]), owned here and the one
//! source of every state offset. A case file builds the single-tether system: one line
//! `tether` from the anchor at the origin to the attachment point of one rigid body
//! `aerostat` ([`Model::tether`], [`Model::aerostat`]).

use nalgebra::{Matrix3, Vector3};

use super::added_inertia::lamb_added_inertia;
use super::attachment::attachment_x_for_pitch;
use super::auxiliary::{AuxiliaryError, LinearAuxiliary, ResolvedAuxiliary};
use super::case::{AddedInertiaSpec, AddedMassForm, AerostatSpec, Case, DampingRule, DragLumping, TetherSpec};
use super::error::{clip, CaseError, Problem};
use super::gust::{GustStation, GustStations, StationPoint};
use super::state::StateLayout;
use super::topology::{check_topology, Body, BodyDynamics, End, Line, TopologyError};
use super::validate;
use super::wind::{Wind, WindProfile};

#[derive(Debug, Clone)]
pub struct Model {
    /// Air density ρ [kg/m³].
    pub rho: f64,
    /// g [m/s²].
    pub gravity: f64,
    pub wind: Wind,
    bodies: Vec<Body>,
    lines: Vec<Line>,
    auxiliary: Vec<ResolvedAuxiliary>,
    /// Where gust states enter the mechanics ([`super::gust`]); none unless added.
    gusts: GustStations,
    /// The winch controller ([`super::control`]); none unless added.
    control: Option<Box<super::control::Controller>>,
    layout: StateLayout,
}

#[derive(Debug, Clone)]
pub struct Aerostat {
    /// m: the aerostat alone [kg].
    pub mass: f64,
    /// m_a = m + μℓ₀/2: with the top half of the last tether element lumped at the c.m.
    pub lumped_mass: f64,
    /// Displaced volume V [m³].
    pub volume: f64,
    /// F_b [N].
    pub buoyancy: f64,
    /// Centre of buoyancy, body [m].
    pub centre_of_buoyancy: Vector3<f64>,
    /// Hull reference point (nose), body [m].
    pub nose: Vector3<f64>,
    /// Fluid added mass M_A = diag(k₁, k₃, k₃) ρV, body axes [kg].
    pub added_mass: Vector3<f64>,
    /// Displaced fluid mass ρV [kg]: the Froude–Krylov part of the gust inertia
    /// (RESPONSE.md section 2, `turbulence.gust_inertia`), which adds `(ρV I + M_A) ġ` in
    /// body axes at the c.m.; it enters nothing else.
    pub displaced_mass: f64,
    /// M_e = m_a + M_A, body axes [kg].
    pub effective_mass: Vector3<f64>,
    pub added_mass_form: AddedMassForm,
    /// Inertia tensor about the c.m., added inertia included [kg·m²].
    pub inertia: Matrix3<f64>,
    pub inertia_inverse: Matrix3<f64>,
    pub hull: Hull,
    pub fins: Vec<Fin>,
    /// Attachment (confluence) point r₁ = (x_l, 0, z_l), body [m].
    pub attachment: Vector3<f64>,
    pub freeze_rotation: bool,
}

impl Aerostat {
    /// The derived aerostat of a case's `aerostat` section (MODEL.md sections 2 and 5) with
    /// `top_half_element` [kg], the mass of the top half of the element it holds, lumped at
    /// its c.m. (m_a = m + that): its buoyancy, added mass and inertia, and the attachment
    /// point, x_l from `pitch_deg` by eq. 2.9 with the pull F_b − m_a g when not given.
    /// The single-tether model ([`Model::from_case`]) and the network's streamlined aerostat
    /// (`network::builder`) both derive theirs here.
    ///
    /// A rule this derivation needs that does not hold (singular inertia, no attachment x)
    /// is a [`Problem`] naming the field; the other rules are [`super::validate`]'s.
    pub fn from_spec(a: &AerostatSpec, rho: f64, g: f64, top_half_element: f64) -> Result<Self, Problem> {
        let buoyancy = a.buoyancy.unwrap_or(rho * g * a.volume);
        let lumped_mass = a.mass + top_half_element;
        let added_mass = Vector3::new(a.added_mass.k1, a.added_mass.k3, a.added_mass.k3) * rho * a.volume;
        let added_inertia = match &a.added_mass.inertia {
            None => [0.0; 3],
            Some(AddedInertiaSpec::Explicit(d)) => *d,
            Some(AddedInertiaSpec::Lamb { fineness_ratio }) => lamb_added_inertia(a.volume, rho, *fineness_ratio),
        };
        let i = &a.inertia;
        let inertia = Matrix3::new(
            i.ixx + added_inertia[0],
            0.0,
            -i.ixz,
            0.0,
            i.iyy + added_inertia[1],
            0.0,
            -i.ixz,
            0.0,
            i.izz + added_inertia[2],
        );
        let inertia_inverse = inertia.try_inverse().ok_or_else(|| Problem {
            field: "aerostat.inertia".into(),
            rule: "the inertia tensor (added inertia included) must be positive definite; it is singular".into(),
        })?;
        let centre_of_buoyancy = Vector3::from(a.centre_of_buoyancy);
        let pull = buoyancy - lumped_mass * g;
        let x_l = match (a.attachment.x, a.attachment.pitch_deg) {
            (Some(x), _) => x,
            (None, Some(p)) => attachment_x_for_pitch(
                p.to_radians(),
                a.attachment.z,
                buoyancy,
                centre_of_buoyancy.x,
                centre_of_buoyancy.z,
                pull,
            ),
            (None, None) => {
                return Err(Problem {
                    field: "aerostat.attachment".into(),
                    rule: "give exactly one of `x` (metres) and `pitch_deg` (zero-wind trim pitch)".into(),
                })
            }
        };
        let h = &a.hull;
        let f = &a.fins;
        let fins = f
            .list
            .iter()
            .map(|fin| Fin {
                name: fin.name.clone(),
                position: Vector3::from(fin.position),
                roll: fin.roll_deg.to_radians(),
                area: fin.area.unwrap_or(f.area),
                aspect_ratio: f.aspect_ratio,
                lift_slope: fin.lift_slope.unwrap_or(f.lift_slope),
                parasitic_drag: f.parasitic_drag,
                stall_angle: f.stall_angle_deg.to_radians(),
                oswald_efficiency: f.oswald_efficiency,
            })
            .collect();
        Ok(Aerostat {
            mass: a.mass,
            lumped_mass,
            volume: a.volume,
            buoyancy,
            centre_of_buoyancy,
            nose: Vector3::from(a.nose),
            added_mass,
            displaced_mass: rho * a.volume,
            effective_mass: added_mass.add_scalar(lumped_mass),
            added_mass_form: a.added_mass.form,
            inertia,
            inertia_inverse,
            hull: Hull {
                delta_k: a.added_mass.k3 - a.added_mass.k1,
                efficiency: h.efficiency,
                cross_flow_drag: h.cross_flow_drag,
                axial_drag: h.axial_drag,
                reference_area: h.reference_area,
                i1: h.i1,
                i3: h.i3,
                j1: h.j1,
                j2: h.j2,
            },
            fins,
            attachment: Vector3::new(x_l, 0.0, a.attachment.z),
            freeze_rotation: a.freeze_rotation,
        })
    }
}

/// Jones & DeLaurier hull coefficients (MODEL.md 5.3).
#[derive(Debug, Clone)]
pub struct Hull {
    /// Δk = k₃ − k₁.
    pub delta_k: f64,
    pub efficiency: f64,
    pub cross_flow_drag: f64,
    pub axial_drag: f64,
    pub reference_area: f64,
    pub i1: f64,
    pub i3: f64,
    pub j1: f64,
    pub j2: f64,
}

/// One fin (MODEL.md 5.4).
#[derive(Debug, Clone)]
pub struct Fin {
    pub name: String,
    /// Centre of pressure, body [m].
    pub position: Vector3<f64>,
    /// γ [rad].
    pub roll: f64,
    pub area: f64,
    pub aspect_ratio: f64,
    pub lift_slope: f64,
    pub parasitic_drag: f64,
    /// α_stall [rad].
    pub stall_angle: f64,
    pub oswald_efficiency: f64,
}

/// Lumped-mass tether (MODEL.md section 4).
#[derive(Debug, Clone)]
pub struct Tether {
    /// L [m].
    pub length: f64,
    /// n.
    pub elements: usize,
    /// ℓ₀ = L/n [m].
    pub element_length: f64,
    pub diameter: f64,
    /// A_t = π d²/4 [m²].
    pub area: f64,
    /// μ = ρ_t A_t [kg/m].
    pub linear_density: f64,
    /// E A_t [N].
    pub axial_stiffness: f64,
    /// k = E A_t / ℓ₀ [N/m].
    pub element_stiffness: f64,
    /// Free node mass μ ℓ₀ [kg].
    pub node_mass: f64,
    pub damping_ratio: f64,
    pub damping_rule: DampingRule,
    /// A constant damping coefficient b per element [kg/s] (NETWORK.md set B's
    /// `T_D = b l̇`), used instead of the ζ rule when given.
    pub constant_damping: Option<f64>,
    pub drag_lumping: DragLumping,
    pub normal_drag: f64,
    pub tangential_drag: f64,
    pub break_strength: f64,
    /// Strain beyond which the linear elastic law does not hold [-].
    pub strain_limit: f64,
    /// Static winch pay-out ΔL [m] of the bottom element (element 1, the winch end;
    /// NETWORK.md section 6.1): `ℓ₀,1 = L/n + ΔL`, `k₁ = EA/ℓ₀,1`, element masses fixed.
    /// 0 for every line a case builds; see [`Self::rest`].
    pub bottom_payout: f64,
}

impl Tether {
    /// The derived tether of a validated tether specification.
    pub fn from_spec(t: &TetherSpec) -> Self {
        let area = std::f64::consts::PI * t.diameter * t.diameter / 4.0;
        let element_length = t.length / t.elements as f64;
        let linear_density = t.density * area;
        Tether {
            length: t.length,
            elements: t.elements,
            element_length,
            diameter: t.diameter,
            area,
            linear_density,
            axial_stiffness: t.elastic_modulus * area,
            element_stiffness: t.elastic_modulus * area / element_length,
            node_mass: linear_density * element_length,
            damping_ratio: t.damping_ratio,
            damping_rule: t.damping_rule,
            constant_damping: None,
            drag_lumping: t.drag_lumping,
            normal_drag: t.normal_drag,
            tangential_drag: t.tangential_drag,
            break_strength: t.break_strength,
            strain_limit: t.strain_limit,
            bottom_payout: 0.0,
        }
    }

    /// Rest length ℓ₀ [m] and stiffness k [N/m] of element `e` (1 … n) with the extra
    /// pay-out `extra` [m] on element 1 on top of [`Self::bottom_payout`] (a winch
    /// controller's ΔL(x)); other elements ignore `extra`. With a total pay-out of exactly 0
    /// the stored `element_length` and `element_stiffness` (bit-identical to a line
    /// without pay-out).
    #[inline]
    pub fn rest(&self, e: usize, extra: f64) -> (f64, f64) {
        let payout = if e == 1 { self.bottom_payout + extra } else { 0.0 };
        if payout == 0.0 {
            (self.element_length, self.element_stiffness)
        } else {
            let l0 = self.element_length + payout;
            (l0, self.axial_stiffness / l0)
        }
    }

    /// ℓ₀ of element `e` (1 … n) with the static pay-out [m].
    pub fn rest_length(&self, e: usize) -> f64 {
        self.rest(e, 0.0).0
    }

    /// k of element `e` (1 … n) with the static pay-out [N/m].
    pub fn stiffness(&self, e: usize) -> f64 {
        self.rest(e, 0.0).1
    }
}

impl Model {
    /// The model of a case, validated first as a case file is: every problem of
    /// [`super::validate::problems`] (settings included), each naming its field and rule, in
    /// a [`CaseError::Invalid`] whose `path` is `case "<name>"`; a valid case is then derived.
    /// Like a solver's `build()`, this is the library's entry: bad data is an error here,
    /// never a panic later.
    pub fn from_case(case: &Case) -> Result<Self, CaseError> {
        let invalid = |problems| CaseError::Invalid {
            path: format!("case {:?}", clip(&case.name)),
            problems,
        };
        let problems = validate::problems(case);
        if !problems.is_empty() {
            return Err(invalid(problems));
        }
        Self::derive(case).map_err(|problem| invalid(vec![problem]))
    }

    /// The model of a case this crate has validated already ([`super::load_case`],
    /// [`super::parse_case`] and `scan::design_case` return only valid cases), without
    /// validating it a second time. Crate-internal: a library caller goes through
    /// [`Self::from_case`].
    ///
    /// # Panics
    /// When the case breaks a rule of [`super::validate`] that [`Self::derive`] needs (a
    /// caller's bug: the case did not come from the loaders).
    pub(crate) fn from_validated(case: &Case) -> Self {
        Self::derive(case).unwrap_or_else(|p| panic!("a validated case derives a model, but {p}"))
    }

    /// Derive the model of a case. Every step that needs a rule of [`super::validate`] to
    /// hold checks it and names the field, so an unvalidated case is an error, not a panic.
    fn derive(case: &Case) -> Result<Self, Problem> {
        let env = &case.environment;
        let rho = env.air_density;
        let g = env.gravity;
        let Some((a, tether_spec)) = case.single_tether() else {
            return Err(Problem {
                field: "network".into(),
                rule: "a network case's model needs its nominal tether lengths from a trim: build it with `trim::system::model_of`".into(),
            });
        };
        let tether = Tether::from_spec(tether_spec);

        let aerostat = Aerostat::from_spec(a, rho, g, tether.node_mass / 2.0)?;
        let attachment = aerostat.attachment;
        let bodies = vec![Body {
            name: "aerostat".into(),
            dynamics: BodyDynamics::Rigid(Box::new(aerostat)),
        }];
        let lines = vec![Line {
            name: "tether".into(),
            tether,
            bottom: End::Anchor(Vector3::zeros()),
            top: End::Body {
                body: 0,
                point: attachment,
            },
        }];
        Model::new(rho, g, WindProfile::from(&env.wind), bodies, lines).map_err(|e| Problem {
            field: "tether".into(),
            rule: e.to_string(),
        })
    }

    /// A model of any topology; its state layout is built here. `wind` is a [`Wind`] or a
    /// [`WindProfile`] (blowing toward −x, MODEL.md's frame).
    pub fn new(
        rho: f64,
        gravity: f64,
        wind: impl Into<Wind>,
        bodies: Vec<Body>,
        lines: Vec<Line>,
    ) -> Result<Self, TopologyError> {
        check_topology(&bodies, &lines)?;
        let layout = StateLayout::of(&bodies, &lines);
        let elements: Vec<usize> = lines.iter().map(|l| l.tether.elements).collect();
        Ok(Model {
            gusts: GustStations::none(bodies.len(), &elements),
            rho,
            gravity,
            wind: wind.into(),
            bodies,
            lines,
            auxiliary: vec![],
            control: None,
            layout,
        })
    }

    /// The model with the winch controller `controller` appended to its layout
    /// ([`super::control`]): one group per winch, right after the mechanics (so the model
    /// must have no auxiliary state yet); P's x at layout index `controller.payload`.
    pub fn with_controller(mut self, mut controller: super::control::Controller) -> Result<Self, AuxiliaryError> {
        let refuse = |why: &str| AuxiliaryError::Station {
            group: "control".into(),
            why: why.into(),
        };
        if self.layout.len() != controller.mechanical || self.control.is_some() {
            return Err(refuse(
                "the controller goes on the mechanical model, before any auxiliary state",
            ));
        }
        if controller.payload + 6 > controller.mechanical {
            return Err(refuse("its payload is not a point of the model"));
        }
        let payload: Vec<usize> = (controller.payload..controller.payload + 6).collect();
        let states: Vec<(String, String, String, f64)> = controller
            .slots
            .names()
            .into_iter()
            .map(|(stem, tail, unit)| (stem, tail, unit, super::control::CONTROL_STEP))
            .collect();
        for winch in &mut controller.winches {
            if winch.line >= self.lines.len() {
                return Err(refuse("a winch's line is not a line of the model"));
            }
            let writes = self.layout.element_end_states(winch.line, 1);
            let (layout, first) = self.layout.with_line_group(
                winch.line,
                &winch.number.to_string(),
                &states,
                &payload,
                &writes,
                &payload,
            );
            self.layout = layout;
            winch.first = first;
        }
        self.control = Some(Box::new(controller));
        Ok(self)
    }

    /// The model with its controller retuned (the margins' scans, `src/margins`): gains
    /// `gains`, latency τ_L = `latency` [s] (the Padé delay τ = τ_L + T_s/2 — τ_L + T_s for a
    /// sampled loop's companion, [`super::control::Controller::pade_delay`] — at the same
    /// order; without a delay model the latency is only recorded). The layout is unchanged,
    /// so None when the new loop would need other states (k_i zero where it was not, or
    /// back), without a controller, or for a delay the Padé realisation refuses.
    pub fn with_loop(&self, gains: super::control_case::Gains, latency: f64) -> Option<Model> {
        let c = self.control.as_deref()?;
        if (gains.ki != 0.0) != c.slots.integrator.is_some() {
            return None;
        }
        let delay = match &c.delay {
            None => None,
            Some(p) => Some(super::control::Pade::new(p.order, c.pade_delay(latency))?),
        };
        let mut retuned = c.clone();
        retuned.gains = gains;
        retuned.latency = latency;
        retuned.delay = delay;
        let mut model = self.clone();
        model.control = Some(Box::new(retuned));
        Some(model)
    }

    /// Sets line `line`'s static bottom pay-out [`Tether::bottom_payout`] [m] (a winch's
    /// prescribed pay-out in time: the sampled controller's run, `src/simulate/sampled.rs`).
    pub fn set_bottom_payout(&mut self, line: usize, payout: f64) {
        self.lines[line].tether.bottom_payout = payout;
    }

    /// The winch controller, if the model has one.
    pub fn control(&self) -> Option<&super::control::Controller> {
        self.control.as_deref()
    }

    /// The mechanical model without its controller (nor any auxiliary state), each line's
    /// static bottom pay-out [`Tether::bottom_payout`] set from `payouts` (per line; a
    /// missing entry keeps the line's own).
    pub fn passive(&self, payouts: &[f64]) -> Model {
        let mut lines = self.lines.clone();
        for (line, &p) in lines.iter_mut().zip(payouts) {
            line.tether.bottom_payout = p;
        }
        let elements: Vec<usize> = lines.iter().map(|l| l.tether.elements).collect();
        Model {
            rho: self.rho,
            gravity: self.gravity,
            wind: self.wind,
            gusts: GustStations::none(self.bodies.len(), &elements),
            layout: StateLayout::of(&self.bodies, &lines),
            bodies: self.bodies.clone(),
            lines,
            auxiliary: vec![],
            control: None,
        }
    }

    /// Rest length ℓ₀ [m] and stiffness k [N/m] of element `e` (1 … n) of line `line` at
    /// state `x`: the static pay-out and the controller's ΔL(x) on element 1.
    #[inline]
    pub fn element_rest(&self, line: usize, e: usize, x: &[f64]) -> (f64, f64) {
        let extra = match (&self.control, e) {
            (Some(c), 1) => c.payout(line, x),
            _ => 0.0,
        };
        self.lines[line].tether.rest(e, extra)
    }

    /// The model with an auxiliary group of states appended to its layout
    /// ([`super::auxiliary`]); the mechanics are unchanged.
    pub fn with_auxiliary(mut self, group: LinearAuxiliary) -> Result<Self, AuxiliaryError> {
        let name = || group.name.clone();
        let m = group.states.len();
        if group.dynamics.nrows() != m || group.dynamics.ncols() != m {
            return Err(AuxiliaryError::Shape {
                group: name(),
                rows: group.dynamics.nrows(),
                cols: group.dynamics.ncols(),
                states: m,
            });
        }
        let finite = group.dynamics.iter().all(|v| v.is_finite())
            && group.inputs.iter().all(|i| i.gain.is_finite())
            && group.states.iter().all(|s| s.step.is_finite() && s.step > 0.0);
        if !finite {
            return Err(AuxiliaryError::NotFinite { group: name() });
        }
        let mut reads = vec![];
        for input in &group.inputs {
            if input.row >= m {
                return Err(AuxiliaryError::NoSuchRow {
                    group: name(),
                    row: input.row,
                    states: m,
                });
            }
            let state = self
                .layout
                .index_of(&input.state)
                .ok_or_else(|| AuxiliaryError::NoSuchState {
                    group: name(),
                    state: input.state.clone(),
                })?;
            let own = &group.states[input.row];
            if self.layout.mirror_symmetric() && self.layout.entries()[state].parity != own.parity {
                return Err(AuxiliaryError::Parity {
                    group: name(),
                    suffix: own.suffix.clone(),
                    parity: own.parity,
                    state: input.state.clone(),
                });
            }
            reads.push((input.row, state, input.gain));
        }
        let pairs: Vec<(usize, usize)> = reads.iter().map(|&(row, state, _)| (row, state)).collect();
        let first = self.layout.len();
        self.layout = self.layout.with_auxiliary(&group, &pairs);
        self.auxiliary.push(ResolvedAuxiliary { group, first, reads });
        Ok(self)
    }

    /// The model with a gust station at `point` ([`super::gust`]): its shaping filter
    /// `filter` (an auxiliary group named `gust.<name>`, whose states `u1`, `v1`, `w1` are
    /// the gust velocities along û, v̂, ŵ [m/s]) is appended to the layout, and the
    /// mechanics at `point` read those three states. `axes` = (û, v̂, ŵ), inertial.
    pub fn with_gust_station(
        self,
        name: &str,
        point: StationPoint,
        axes: [Vector3<f64>; 3],
        filter: LinearAuxiliary,
    ) -> Result<Self, AuxiliaryError> {
        let group = format!("gust.{name}");
        let bad = |why: String| AuxiliaryError::Station {
            group: group.clone(),
            why,
        };
        let exists = match point {
            StationPoint::Body(b) => b < self.bodies.len(),
            StationPoint::Element { line, element } => {
                line < self.lines.len() && (1..=self.lines[line].tether.elements).contains(&element)
            }
        };
        if !exists {
            return Err(bad(format!("{point:?} is not a point of the model")));
        }
        if self.gusts.has(point) {
            return Err(bad(format!("{point:?} has a station already")));
        }
        if filter.name != group {
            return Err(bad(format!("its filter group is called `{}`", filter.name)));
        }
        let mut model = self.with_auxiliary(filter)?;
        let index = |suffix: &str| {
            model
                .layout
                .index_of(&format!("{group}.{suffix}"))
                .ok_or_else(|| bad(format!("its filter has no state `{suffix}`")))
        };
        let states = [index("u1")?, index("v1")?, index("w1")?];
        model.layout = model.layout.with_station_reads(&states, point);
        model.gusts.push(GustStation {
            name: name.to_string(),
            point,
            axes,
            states,
        });
        Ok(model)
    }

    /// The gust stations ([`super::gust`]).
    pub fn gusts(&self) -> &GustStations {
        &self.gusts
    }

    /// The auxiliary groups, in layout order.
    pub fn auxiliary(&self) -> &[ResolvedAuxiliary] {
        &self.auxiliary
    }

    /// The state layout of this model's topology.
    pub fn layout(&self) -> &StateLayout {
        &self.layout
    }

    pub fn bodies(&self) -> &[Body] {
        &self.bodies
    }

    pub fn lines(&self) -> &[Line] {
        &self.lines
    }

    /// The aerostat of the single-tether case: the first body. The stages written for that
    /// case (the convex trim stage, the mode names, the report plots) call this; every
    /// model built from a case file has it.
    ///
    /// # Panics
    /// When the first body is not rigid (a hand-built topology given to a single-tether
    /// stage).
    pub fn aerostat(&self) -> &Aerostat {
        match &self.bodies[0].dynamics {
            BodyDynamics::Rigid(a) => a,
            BodyDynamics::Point(_) => panic!("single-tether stage called on a model whose first body is a point mass"),
        }
    }

    /// Mutable [`Self::aerostat`]: for tests that perturb a parameter. Attachment-point
    /// changes must go through the case (the line end is copied from it).
    pub fn aerostat_mut(&mut self) -> &mut Aerostat {
        match &mut self.bodies[0].dynamics {
            BodyDynamics::Rigid(a) => a,
            BodyDynamics::Point(_) => panic!("single-tether stage called on a model whose first body is a point mass"),
        }
    }

    /// Elements of every line together (the length of an [`super::ElementDamping`]).
    pub fn total_elements(&self) -> usize {
        self.lines.iter().map(|l| l.tether.elements).sum()
    }

    /// One line from an anchor to one rigid body: MODEL.md's single tether, whose trim
    /// has the plane convex stage with the pitch alternation.
    pub fn is_single_tether(&self) -> bool {
        self.lines.len() == 1
            && self.bodies.len() == 1
            && self.bodies[0].is_rigid()
            && matches!(self.lines[0].bottom, End::Anchor(_))
    }

    /// Every rigid body's rotation is frozen (`freeze_rotation`, the point-mass limit), and
    /// there is one: their angle and rate states leave the modal analysis.
    pub fn frozen_rotation(&self) -> bool {
        let mut rigid = self.bodies.iter().filter_map(|b| match &b.dynamics {
            BodyDynamics::Rigid(a) => Some(a.freeze_rotation),
            BodyDynamics::Point(_) => None,
        });
        rigid.clone().next().is_some() && rigid.all(|frozen| frozen)
    }

    /// The tether of the single-tether case: the first line.
    pub fn tether(&self) -> &Tether {
        &self.lines[0].tether
    }

    /// Net static pull of every body at zero wind, Σ (F_b − m_a g) [N]; for the single
    /// tether F_b − m_a g.
    pub fn net_lift(&self) -> f64 {
        self.bodies
            .iter()
            .map(|b| b.buoyancy() - b.lumped_mass() * self.gravity)
            .sum()
    }
}
