//! The exo FMU's model: joint controllers and actuators around the physics engine.

use fmi2_export::declare::check_finite;
use fmi2_export::{Env, Log, Model, ModelError, ModelResult, ModelSpec, Values};
use serde::{Deserialize, Serialize};

use crate::dynamics::{self, Inertia, Terms, Vec7, NDOF};
use crate::engine::Engine;
use crate::params::{Params, COUPLING_RIGID, COUPLING_TORQUE, DT_INTERNAL, JOINTS};
use crate::strap;
use crate::tunnel;
use crate::variables::{
    mass_matrix_entries, name, spec, vars, Calculated, InputValues, OutputValues,
};
use fmi2_export::InternalStep;

/// Inputs held over one communication step.
#[derive(Clone, Copy, Debug, Default)]
pub struct Inputs {
    /// Position reference per joint (rad).
    pub q_ref: [f64; 6],
    /// Velocity reference per joint (rad/s).
    pub qd_ref: [f64; 6],
    /// Torque command or feed-forward per joint (N·m).
    pub tau_cmd: [f64; 6],
    /// Torque of the exoskeleton on the human per joint (N·m); the device feels its negative.
    pub tau_int: [f64; 6],
    /// The human's own joint torque (applied with the rigid coupling only).
    pub tau_cns: [f64; 6],
    /// The human's joint-space mass matrix (block diagonal per leg), when given.
    pub m_h: Option<[[f64; 6]; 6]>,
    /// The qdd outputs at the start of the communication step (what the human's tau_int was
    /// computed from).
    pub qdd_comm: [f64; 6],
    /// The joint angles and velocities at the communication point, where the person's
    /// undelayed impedance in tau_cns was evaluated (rigid coupling with person_* set).
    pub person_anchor: Option<strap::Anchor>,
    /// The exoskeleton's state at the communication point, from which the human in compliant
    /// straps extrapolated its motion (couplings 0 and 1 with strap_* set).
    pub strap_anchor: Option<strap::Anchor>,
}

impl Inputs {
    /// The generalized torque that M_h contributes at joint j for accelerations `a`.
    #[inline(always)]
    fn m_h_times(&self, a: &[f64; 6]) -> [f64; 6] {
        match &self.m_h {
            Some(m) => std::array::from_fn(|j| (0..6).map(|k| m[j][k] * a[k]).sum()),
            None => [0.0; 6],
        }
    }
}

/// The controller's state carried from one internal step to the next.
#[derive(Clone, Copy, Debug, Default, Serialize, Deserialize)]
pub struct Controller {
    /// Actuator torque (after saturation and rate limit, before the disturbance) of the last
    /// internal step: the start of the rate limit.
    pub tau_act: [f64; 6],
    /// Delivered torque of the last internal step.
    pub tau_motor: [f64; 6],
    /// Joint accelerations of the last internal step (velocity difference over the step).
    pub qdd: [f64; 6],
    /// Generalized force of the contact, friction and joint-limit forces of the last internal
    /// step (index 0 the pelvis slider, 1..=6 the joints), N·m: what the engine's contacts
    /// and limits added to the unconstrained step. Only tracked with the added-mass coupling.
    pub constraint_force: [f64; NDOF],
}

/// Everything that evolves after initialization.
#[derive(Serialize, Deserialize)]
pub struct Running {
    /// The parameters, as read and checked at initialization.
    pub params: Params,
    /// The links' mass properties the dynamics use, derived from the parameters.
    pub inertia: Inertia,
    /// The physics engine with the device's state.
    pub engine: Engine,
    /// The controller's state between internal steps.
    pub ctrl: Controller,
}

impl Running {
    /// The device at its initial state for `params`, with its engine built.
    pub fn new(params: Params) -> ModelResult<Running> {
        let engine = Engine::new(&params).map_err(ModelError::error)?;
        Ok(Running { inertia: Inertia::new(&params), params, engine, ctrl: Controller::default() })
    }

    fn slider(&self) -> bool {
        self.params.pelvis_mode == 1
    }

    /// Total mechanical energy of the moving links.
    pub fn energy(&self) -> f64 {
        self.engine.energy(&self.params, &self.inertia)
    }

    /// The dynamics terms at the current state.
    pub fn terms(&self) -> Terms {
        let kin = self.engine.kinematics(&self.params);
        dynamics::terms(&kin, &self.inertia, &self.engine.qd())
    }

    #[inline(always)]
    fn disturbance(&self, t: f64) -> [f64; 6] {
        let p = &self.params;
        let mut d = [0.0; 6];
        if p.disturbance_joint > 0 && t >= p.disturbance_start && t < p.disturbance_stop {
            d[(p.disturbance_joint - 1) as usize] = p.disturbance_torque;
        }
        d
    }

    /// The actuator torque for the next internal step, before saturation.
    #[inline(always)]
    fn command(
        &self,
        u: &Inputs,
        q: &[f64; 6],
        v: &[f64; 6],
        other: &[f64; 6],
        t: &Terms,
        dt: f64,
    ) -> [f64; 6] {
        let p = &self.params;
        if p.control_mode == 0 {
            return u.tau_cmd;
        }
        if p.control_mode == tunnel::CONTROL_TUNNEL {
            let path = tunnel::Path { q_ref: &u.q_ref, qd_ref: &u.qd_ref, tau_cmd: &u.tau_cmd };
            return tunnel::command(p, &path, q, v, &t.gravity_own);
        }
        // Torque terms known at the start of the step.
        let mut tau0 = [0.0; 6];
        for j in 0..6 {
            tau0[j] = p.kp[j] * (u.q_ref[j] - q[j]) + p.kd[j] * u.qd_ref[j] + u.tau_cmd[j];
            if p.gravity_compensation {
                tau0[j] -= t.gravity_own[1 + j];
            }
        }
        if !p.pd_implicit {
            return std::array::from_fn(|j| tau0[j] - p.kd[j] * v[j]);
        }
        // τ = τ0 − D v⁺ with v⁺ from (M + dt D) v⁺ = M v + dt (f + τ0): the PD evaluated at
        // the end of the step, q⁺ = q + dt v⁺.
        let d: [f64; 6] = std::array::from_fn(|j| p.kd[j] + dt * p.kp[j]);
        let forces: [f64; 6] = std::array::from_fn(|j| other[j] + tau0[j]);
        match self.predict(t, u, v, &forces, &[0.0; NDOF], &d, dt) {
            Some(vplus) => std::array::from_fn(|j| tau0[j] - d[j] * vplus[j]),
            None => std::array::from_fn(|j| tau0[j] - p.kd[j] * v[j]),
        }
    }

    /// The joint velocities at the end of an internal step under the joint torques `forces`
    /// plus gravity (and the body-weight support), with an implicit joint damping `d` and the
    /// human's mass matrix added to the exoskeleton's: (M + M_h + dt D) v⁺ = (M + M_h) v +
    /// dt (f + forces), f being gravity and the velocity-product terms of the exoskeleton
    /// (M includes the armature, D the viscous friction), plus the generalized constraint
    /// force `constraint` (slider first) taken as known.
    /// Contacts and joint limits are not solved in the prediction.
    #[allow(clippy::too_many_arguments)]
    #[inline(always)]
    fn predict(
        &self,
        t: &Terms,
        u: &Inputs,
        v: &[f64; 6],
        forces: &[f64; 6],
        constraint: &[f64; NDOF],
        d: &[f64; 6],
        dt: f64,
    ) -> Option<[f64; 6]> {
        let p = &self.params;
        let mut a = t.mass;
        if let Some(m) = &u.m_h {
            for j in 0..6 {
                for k in 0..6 {
                    a[(1 + j, 1 + k)] += m[j][k];
                }
            }
        }
        let mut vel = Vec7::zeros();
        let mut f = t.gravity + t.velocity;
        if self.slider() {
            vel[0] = self.engine.pelvis_y().1;
            f[0] += p.bws_fraction * self.inertia.total_mass() * p.gravity + constraint[0];
        } else {
            pin_pelvis(&mut a);
            f[0] = 0.0;
        }
        for j in 0..6 {
            vel[1 + j] = v[j];
            f[1 + j] += forces[j] + constraint[1 + j];
        }
        let mut rhs = a * vel + f * dt;
        if !self.slider() {
            rhs[0] = 0.0;
        }
        for j in 0..6 {
            // The viscous friction is implicit in both engines (−c v⁺).
            a[(1 + j, 1 + j)] += dt * (d[j] + self.inertia.viscous[j]);
        }
        let vplus = crate::legs::solve(&a, &rhs)?;
        Some(std::array::from_fn(|j| vplus[1 + j]))
    }

    /// The actuator torques of this step after saturation and rate limit, plus the
    /// disturbance; updates the controller state. Returns the total joint torques the
    /// exoskeleton feels (actuator minus tau_int).
    #[inline(always)]
    fn actuate(&mut self, raw: &[f64; 6], dist: &[f64; 6], u: &Inputs, dt: f64) -> [f64; 6] {
        let p = &self.params;
        let c = &mut self.ctrl;
        let mut total = [0.0; 6];
        for j in 0..6 {
            let mut tau = raw[j].clamp(-p.tau_max, p.tau_max);
            if p.tau_rate_max > 0.0 {
                let step = p.tau_rate_max * dt;
                tau = tau.clamp(c.tau_act[j] - step, c.tau_act[j] + step);
            }
            c.tau_act[j] = tau;
            c.tau_motor[j] = tau + dist[j];
            total[j] = c.tau_motor[j] - u.tau_int[j];
        }
        total
    }

    /// −M_h q̈ over this step in place of the held M_h q̈_comm, with q̈ predicted from the
    /// torques now known and from the constraint (contact, friction, joint-limit) force of
    /// the last internal step: the human's inertia has to take its share of the ground
    /// reaction, or its predicted unobstructed fall would cancel part of its weight during
    /// stance.
    #[allow(clippy::too_many_arguments)]
    fn added_mass_correction(
        &self,
        terms: &Terms,
        u: &Inputs,
        v: &[f64; 6],
        total: &mut [f64; 6],
        held_inertia: &[f64; 6],
        t: f64,
        dt: f64,
    ) -> ModelResult {
        let forces: [f64; 6] = std::array::from_fn(|j| total[j] + held_inertia[j]);
        let vplus = self
            .predict(terms, u, v, &forces, &self.ctrl.constraint_force, &[0.0; 6], dt)
            .ok_or_else(|| {
                ModelError::error(format!(
                    "t = {t} s: the exoskeleton's mass matrix plus the human's (M_h_* inputs) is not positive definite"
                ))
            })?;
        let acc: [f64; 6] = std::array::from_fn(|j| (vplus[j] - v[j]) / dt);
        let inertial = u.m_h_times(&acc);
        for j in 0..6 {
            total[j] += held_inertia[j] - inertial[j];
        }
        Ok(())
    }

    /// One internal step at time `t`.
    #[inline(always)]
    pub fn internal_step(&mut self, u: &Inputs, t: f64, dt: f64) -> ModelResult {
        let q = self.engine.q();
        let v = self.engine.qd();
        let shifted = person_impedance(u, &self.params, &q, &v)
            .or_else(|| strap_response(u, &self.params, &self.engine, &v, dt));
        let u = shifted.as_ref().unwrap_or(u);
        let vy0 = self.engine.pelvis_y().1;
        // The controller's prediction and the engine's step share one evaluation of the
        // dynamics terms (the native engine's at the midpoint of the step).
        let kin = self.engine.step_kinematics(&self.params, dt);
        let terms = dynamics::terms(&kin, &self.inertia, &self.engine.step_velocity(dt));
        let dist = self.disturbance(t);
        // With the human's mass matrix given, the inertial part of tau_int that the human
        // computed from the accelerations at the communication point is replaced by the same
        // matrix times the accelerations over this step (added-mass coupling).
        let held_inertia = u.m_h_times(&u.qdd_comm);
        // Torques on the joints besides the actuator's own: the human's reaction and the
        // disturbance.
        let other: [f64; 6] = std::array::from_fn(|j| dist[j] - u.tau_int[j] + held_inertia[j]);
        let raw = self.command(u, &q, &v, &other, &terms, dt);
        let mut total = self.actuate(&raw, &dist, u, dt);
        // Added-mass coupling: the native engine solves the human's inertia with its own
        // (and with the contacts and limits) in the step; for rapier it is predicted.
        let mut m_h = None;
        if u.m_h.is_some() {
            if matches!(self.engine, Engine::Native(_)) {
                m_h = u.m_h.as_ref();
                for j in 0..6 {
                    total[j] += held_inertia[j];
                }
            } else {
                self.added_mass_correction(&terms, u, &v, &mut total, &held_inertia, t, dt)?;
            }
        }
        let p = &self.params;
        let pelvis_force = p.bws_fraction * self.inertia.total_mass() * p.gravity;
        self.engine.step(p, &self.inertia, &kin, &terms, m_h, &total, pelvis_force, dt).map_err(
            |e| ModelError::error(format!("the exoskeleton physics failed at t = {t} s: {e}")),
        )?;
        let v1 = self.engine.qd();
        for j in 0..6 {
            self.ctrl.qdd[j] = (v1[j] - v[j]) / dt;
        }
        if u.m_h.is_some() {
            self.ctrl.constraint_force = self.engine.constraint_force(&terms, &v, vy0, dt);
        }
        check_diverged(&self.engine.q(), &v1, t)
    }

    /// An explicit PD is unstable where kd·dt exceeds twice the joint's apparent inertia (the
    /// other joints free); say so at initialization.
    fn warn_unstable_explicit_pd(&self, log: &mut dyn Log) {
        let p = &self.params;
        let explicit =
            (p.control_mode == 1 && !p.pd_implicit) || p.control_mode == tunnel::CONTROL_TUNNEL;
        if !explicit {
            return;
        }
        let kin = self.engine.kinematics(p);
        let mut m = dynamics::terms(&kin, &self.inertia, &[0.0; 6]).mass;
        if !self.slider() {
            pin_pelvis(&mut m);
        }
        let Some(inv) = m.try_inverse() else { return };
        // The tunnel's flow adds at most tunnel_flow / FLOW_SLIP of damping along the path.
        let flow = if p.control_mode == tunnel::CONTROL_TUNNEL {
            p.tunnel_flow / tunnel::FLOW_SLIP
        } else {
            0.0
        };
        for j in 0..6 {
            let inertia = 1.0 / inv[(1 + j, 1 + j)];
            if (p.kd[j] + flow) * p.dt_internal > 2.0 * inertia {
                log.log(
                    "logStatusWarning",
                    &format!(
                        "kd_{} (in the tunnel plus tunnel_flow / {} rad/s) * dt_internal = {:.3} exceeds \
                         twice the joint's apparent inertia ({:.4} kg.m2): the explicit PD (pd_implicit = \
                         false, or the tunnel's wall and flow) will oscillate there",
                        JOINTS[j],
                        tunnel::FLOW_SLIP,
                        (p.kd[j] + flow) * p.dt_internal,
                        inertia
                    ),
                );
            }
        }
    }

    /// Writes every output.
    pub fn write_outputs(&self, values: &mut Values) {
        let q = self.engine.q();
        let qd = self.engine.qd();
        let c = self.engine.contacts(&self.params);
        let outputs = OutputValues {
            q,
            qd,
            qdd: self.ctrl.qdd,
            tau_motor: self.ctrl.tau_motor,
            grf: [c.normal_force[0] + c.normal_force[1], c.normal_force[2] + c.normal_force[3]],
            switches: c.normal_force.map(|f| f > self.params.switch_threshold),
            pelvis_y: self.engine.pelvis_y().0,
            penetration: c.penetration,
        };
        outputs.write(values, &vars().outputs);
    }
}

/// An error naming the first joint whose angle `q1` or speed `v1` after the step at `t` is not
/// finite.
#[inline(always)]
fn check_diverged(q1: &[f64; 6], v1: &[f64; 6], t: f64) -> ModelResult {
    for j in 0..6 {
        if !(q1[j].is_finite() && v1[j].is_finite()) {
            let o = &vars().outputs;
            return Err(ModelError::error(format!(
                "the exoskeleton physics diverged at t = {t} s: {} = {}, {} = {}",
                name(o.q[j]),
                q1[j],
                name(o.qd[j]),
                v1[j]
            )));
        }
    }
    Ok(())
}

/// Replaces the pelvis slider's row and column by the identity (fixed pelvis).
#[inline(always)]
fn pin_pelvis(a: &mut dynamics::Mat) {
    for k in 0..NDOF {
        a[(0, k)] = 0.0;
        a[(k, 0)] = 0.0;
    }
    a[(0, 0)] = 1.0;
}

/// The inputs held over one communication step, checked to be finite.
pub fn read_inputs(values: &Values) -> ModelResult<Inputs> {
    let vrs = &vars().inputs;
    let x = InputValues::read(values, vrs);
    check_finite(&x, vrs, spec())?;
    let mut m = [[0.0; 6]; 6];
    for ((a, b), v) in mass_matrix_entries().zip(x.m_h) {
        m[a][b] = v;
        m[b][a] = v;
    }
    Ok(Inputs {
        q_ref: x.q_ref,
        qd_ref: x.qd_ref,
        tau_cmd: x.tau_cmd,
        tau_int: x.tau_int,
        tau_cns: x.tau_cns,
        m_h: x.m_h.iter().any(|&v| v != 0.0).then_some(m),
        ..Inputs::default()
    })
}

/// The rigid coupling's person torque inside the step. tau_cns_* was evaluated at the
/// communication point (q_k, qd_k); its undelayed impedance share (person_stiffness_*,
/// person_damping_*) follows the joint over the step instead of being held, so the exoskeleton
/// feels tau_int = -(tau_cns - K (q - q_k) - B (qd - qd_k)). A held stiffness is a sampled
/// feedback loop, unstable once the joint's natural frequency nears the exchange's Nyquist
/// frequency (the ankle's ~45 rad/s at 0.1 s); inside the step it is continuous. `None` when
/// not in use: the held torque, bit for bit.
#[inline(always)]
fn person_impedance(u: &Inputs, p: &Params, q: &[f64; 6], v: &[f64; 6]) -> Option<Inputs> {
    let a = u.person_anchor.as_ref()?;
    let mut shifted = *u;
    strap::spring_about(a, &p.person_stiffness, &p.person_damping, q, v, &mut shifted.tau_int);
    Some(shifted)
}

/// The compliant straps' response inside the step ([`strap`]) at the native engine's midpoint
/// of the step, where it evaluates its forces (it then takes the straps' torque implicitly to
/// the end of the step, `planar::add_straps`). `None` when not in use: the held tau_int, bit
/// for bit.
#[inline(always)]
fn strap_response(
    u: &Inputs,
    p: &Params,
    engine: &Engine,
    v: &[f64; 6],
    dt: f64,
) -> Option<Inputs> {
    let a = u.strap_anchor.as_ref()?;
    let Engine::Native(s) = engine else { return None };
    let mut shifted = *u;
    strap::respond(a, p, &s.midpoint(dt).0, v, &mut shifted.tau_int);
    Some(shifted)
}

/// The communication point's joint state, when the rigid coupling applies the person's
/// undelayed impedance inside the step ([`person_impedance`]).
fn person_anchor(run: &Running) -> Option<strap::Anchor> {
    let p = &run.params;
    let used = p.person_stiffness.iter().chain(&p.person_damping).any(|&x| x != 0.0);
    (used && p.coupling == COUPLING_RIGID).then(|| (run.engine.q(), run.engine.qd()))
}

/// Takes the tunable parameters (`kp_*`, `kd_*`, `gravity_compensation`) from the variable
/// table, where an importer may have set them since the last step (fmi2Set* in step-complete
/// mode); true when one changed. Every other parameter stays as initialization read it. With
/// nothing set the values are the ones already held, so a run is bit for bit what it was; the
/// new values are part of `Running::params`, so an FMU state taken after the change keeps them.
fn retune(p: &mut Params, values: &Values) -> bool {
    let pv = &vars().params;
    let mut changed = false;
    for j in 0..6 {
        let (kp, kd) = (values.real(pv.kp[j]), values.real(pv.kd[j]));
        changed |= kp.to_bits() != p.kp[j].to_bits() || kd.to_bits() != p.kd[j].to_bits();
        (p.kp[j], p.kd[j]) = (kp, kd);
    }
    let gc = values.boolean(pv.gravity_compensation);
    changed |= gc != p.gravity_compensation;
    p.gravity_compensation = gc;
    changed
}

/// Warnings logged once per instance (bits of `ExoModel::warned`).
const WARN_TORQUE_SMALL_STEP: u8 = 1;
const WARN_RIGID_TAU_INT: u8 = 2;
const WARN_ADDED_MASS_NO_M_H: u8 = 4;

/// Keeps the inputs the coupling uses and warns, once each, about a way of running that is
/// known to go wrong.
fn apply_coupling(u: &mut Inputs, coupling: i32, h: f64, warned: &mut u8, log: &mut dyn Log) {
    // The message is made only when it is logged: no allocation in the steady-state step.
    let mut warn = |bit: u8, msg: &dyn Fn() -> String| {
        if *warned & bit == 0 {
            *warned |= bit;
            log.log("logStatusWarning", &msg());
        }
    };
    match coupling {
        COUPLING_RIGID => {
            if u.tau_int.iter().any(|&x| x != 0.0) {
                warn(WARN_RIGID_TAU_INT, &|| {
                    "tau_int_* inputs are not applied with coupling = 2 (rigid): the human's \
                     segments (add_*) are attached. Connect the human's tau_int_* to the \
                     controller only, or set coupling = 0 for the paper's torque exchange"
                        .to_string()
                });
            }
            // The human's segments are part of the tree: what remains of the human is its own
            // joint torque, which the exoskeleton's joints carry (it feels -tau_int = tau_cns).
            u.tau_int = u.tau_cns.map(|x| -x);
            u.m_h = None;
        }
        COUPLING_TORQUE => {
            if h < 0.05 {
                warn(WARN_TORQUE_SMALL_STEP, &|| {
                    format!(
                        "coupling = 0 (torque exchange) at a communication step of {h} s: this \
                         exchange returns the human's inertia one step late and diverges below \
                         about 0.05 s. Use coupling = 2 (rigid, the default: bind add_* to the \
                         human's seg_*), or coupling = 1 with the human's M_* outputs \
                         (mass_matrix_outputs = true) connected to M_h_*"
                    )
                });
            }
            u.m_h = None;
        }
        _ => {
            if u.m_h.is_none() {
                warn(WARN_ADDED_MASS_NO_M_H, &|| {
                    "coupling = 1 (added mass) but every M_h_* input is 0: connect the human's \
                     M_* outputs (mass_matrix_outputs = true) to M_h_*; until then this is the \
                     plain torque exchange"
                        .to_string()
                });
            }
        }
    }
}

/// The exo FMU.
#[derive(Serialize, Deserialize)]
pub struct ExoModel {
    /// The running device, from initialization on (`None` before).
    pub running: Option<Running>,
    /// Warnings already logged (`WARN_*` bits; a log matter, not model state).
    #[serde(skip)]
    warned: u8,
    /// Scratch buffer for the rapier world's checkpoint at each doStep (not model state).
    #[serde(skip)]
    scratch: Vec<u8>,
}

impl ExoModel {
    /// The internal steps of one doStep; on failure the state is left as it was.
    fn advance(&mut self, u: &Inputs, t: f64, h: f64) -> ModelResult {
        let Some(run) = self.running.as_mut() else {
            return Err(ModelError::error("doStep before initialization"));
        };
        DT_INTERNAL.check_steps(run.params.dt_internal, h)?;
        let (n, dt) = InternalStep::split(h, run.params.dt_internal);
        let ctrl = run.ctrl;
        let saved = run.engine.checkpoint(&mut self.scratch).map_err(ModelError::error)?;
        let steps = Steps { run: &mut *run, u, t, n, dt };
        if let Err(e) = fmi2_export::simd::with_avx(steps) {
            run.ctrl = ctrl;
            run.engine.restore(saved, &self.scratch).map_err(ModelError::error)?;
            return Err(e);
        }
        Ok(())
    }
}

/// `n` internal steps of length `dt` from `t`, up to the first that fails, as a kernel: in an
/// AVX build when the processor has AVX (`internal_step` and what it calls where the time
/// goes are `inline(always)`), bit for bit the SSE2 build.
pub(crate) struct Steps<'a> {
    pub(crate) run: &'a mut Running,
    pub(crate) u: &'a Inputs,
    pub(crate) t: f64,
    pub(crate) n: u64,
    pub(crate) dt: f64,
}

impl fmi2_export::simd::Kernel for Steps<'_> {
    type Output = ModelResult;
    #[inline(always)]
    fn run(self) -> ModelResult {
        for i in 0..self.n {
            self.run.internal_step(self.u, self.t + i as f64 * self.dt, self.dt)?;
        }
        Ok(())
    }
}

impl Model for ExoModel {
    fn spec() -> &'static ModelSpec {
        spec()
    }

    fn new(_env: &Env) -> ModelResult<Self> {
        Ok(ExoModel { running: None, scratch: Vec::new(), warned: 0 })
    }

    fn initialize(&mut self, values: &mut Values, _env: &Env, log: &mut dyn Log) -> ModelResult {
        let params = Params::from_values(values)?;
        Calculated { pelvis_height: params.pelvis_height() }.write(values, &vars().calculated);
        let running = Running::new(params)?;
        running.warn_unstable_explicit_pd(log);
        running.write_outputs(values);
        self.running = Some(running);
        Ok(())
    }

    fn do_step(&mut self, values: &mut Values, t: f64, h: f64, log: &mut dyn Log) -> ModelResult {
        let mut u = read_inputs(values)?;
        if let Some(run) = self.running.as_mut() {
            if retune(&mut run.params, values) {
                run.warn_unstable_explicit_pd(log);
            }
        }
        if let Some(run) = &self.running {
            u.qdd_comm = run.ctrl.qdd;
            apply_coupling(&mut u, run.params.coupling, h, &mut self.warned, log);
            u.person_anchor = person_anchor(run);
            u.strap_anchor = strap::anchor(&run.params, run.engine.q(), run.engine.qd());
        }
        self.advance(&u, t, h)?;
        if let Some(run) = &self.running {
            run.write_outputs(values);
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use fmi2_export::simd::{with_avx, without_avx};

    /// The internal steps' AVX build (on a processor with AVX) against the SSE2 build: 2 s of
    /// gait-like references with the soles on the belt (contacts, friction), state and
    /// controller bit for bit after every 10 ms.
    #[test]
    fn the_avx_build_of_the_steps_is_the_sse2_build_bit_for_bit() {
        let mut params = Params::from_values(&Values::from_spec(spec())).unwrap();
        params.pelvis_clearance = 0.0;
        let mut runs = [Running::new(params.clone()).unwrap(), Running::new(params).unwrap()];
        let (h, n) = (0.01, 10);
        let dt = h / n as f64;
        for k in 0..200 {
            let t = k as f64 * h;
            let mut u = Inputs::default();
            for j in 0..6 {
                let ph = 2.0 * std::f64::consts::PI * 0.9 * t + (j / 3) as f64 * 3.1 + j as f64;
                (u.q_ref[j], u.qd_ref[j]) = (0.4 * ph.sin(), 2.3 * ph.cos());
            }
            let [a, b] = &mut runs;
            with_avx(Steps { run: a, u: &u, t, n, dt }).unwrap();
            without_avx(Steps { run: b, u: &u, t, n, dt }).unwrap();
            let bits = |r: &Running| {
                let (y, vy) = r.engine.pelvis_y();
                let c = r.ctrl;
                let all = [r.engine.q(), r.engine.qd(), c.tau_act, c.tau_motor, c.qdd];
                let mut b: Vec<u64> = all.iter().flatten().map(|x| x.to_bits()).collect();
                b.extend([y.to_bits(), vy.to_bits()]);
                b
            };
            assert_eq!(bits(&runs[0]), bits(&runs[1]), "t = {t}");
        }
    }
}
