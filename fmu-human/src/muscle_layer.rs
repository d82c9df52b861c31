//! The muscle layer (`muscles` >= 1): the muscles of the loaded `.osim` model at the human's
//! pose, as OpenSim computes them. Path lengths, speeds and moment arms come from the path
//! geometry (`exo_osim::muscle_path`), the mechanics (rigid-tendon state, static optimization,
//! activation dynamics, metabolic rate) from `exo_muscles`. Mode 1 and 2 solve OpenSim's
//! StaticOptimization problem for the person's own torque or the motion's net torque on the
//! six driven coordinates (every other coordinate at its default); mode 3 integrates the
//! activations from the `excitation_<muscle>` inputs and their torque becomes the person's.
//! The layer knows nothing of the FMU's other parts beyond the engine's coordinate map.

use std::path::Path;

use exo_muscles::activation::{stretch_reflex, ActivationDynamics};
use exo_muscles::metabolics::{
    self, Bhargava2004, MuscleConstants, MuscleState, Recruitment, Umberger2010,
};
use exo_muscles::static_opt::StaticOptimization;
use exo_muscles::{FiberState, Muscle, MuscleSet, RigidTendon};
use fmi2_export::{Log, ModelError, ModelResult, Values};
use serde::{Deserialize, Serialize};

use crate::engine::Engine;
use crate::muscle_vars::{MuscleVrs, MUSCLES};
use crate::osim::{self, MuscleOptions, PathSurrogate, PathWorkspace, SurrogateValues};
use crate::variables::model_file;
use crate::variables::{self, NJ};

/// The internal step of the activation dynamics (mode 3), at most; a communication step is
/// split into equal RK4 steps no longer than this.
pub const ACTIVATION_DT: f64 = 1e-3;

/// What the layer computes (the `muscles` enumeration without `off`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Mode {
    /// Static optimization for the person's own torque τ_CNS (`own_torque`).
    OwnTorque,
    /// Static optimization for the motion's net joint torque (`net_torque`).
    NetTorque,
    /// Activation dynamics from the `excitation_<m>` inputs; the muscles' torque is τ_CNS
    /// (`emg`).
    Emg,
}

/// The muscles of one model, their impairment and the layer's state.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct MuscleLayer {
    /// What the layer computes.
    pub mode: Mode,
    paths: osim::Muscles,
    /// `muscle_paths = 1`: the paths fitted over the driven coordinates (None: exact paths).
    surrogate: Option<PathSurrogate>,
    /// The model's muscles (impairment applied), each with its path and its variables' slot
    /// in [`MUSCLES`] (None: the model's muscle has no variables of its own).
    muscles: Vec<Muscle>,
    path_of: Vec<usize>,
    slot: Vec<Option<usize>>,
    dynamics: Vec<ActivationDynamics>,
    /// Per muscle: (stretch-reflex gain, threshold).
    reflex: Vec<(f64, f64)>,
    constants: Vec<MuscleConstants>,
    /// The tree coordinate each joint drives and its sign (the engine's map).
    coords: [usize; NJ],
    signs: [f64; NJ],
    /// The model's total mass (the probes' basal rate).
    body_mass: f64,
    /// Mode 3: the activations (the layer's state, advanced at each doStep).
    activation: Vec<f64>,
    /// Modes 1-2: the multipliers of the last step's solution (the warm start of the next).
    warm: Vec<f64>,
    #[serde(skip)]
    scratch: Scratch,
}

/// Buffers reused between evaluations; rebuilt on first use after a restored state.
#[derive(Clone, Debug, Default)]
struct Scratch {
    ws: PathWorkspace,
    /// The fitted paths' values (`muscle_paths = 1`).
    fitted: SurrogateValues,
    /// The model and driven coordinates the surrogate was fitted to in this instance (None
    /// after a restored state: a later initialization then fits again).
    fitted_to: Option<Box<(osim::OsimModel, [usize; NJ])>>,
    /// Each muscle's path length and lengthening speed at the pose.
    length: Vec<f64>,
    speed: Vec<f64>,
    /// Every coordinate's default value (the model's), and the full q, qd, qdd of a pose.
    q0: Vec<f64>,
    q: Vec<f64>,
    qd: Vec<f64>,
    qdd: Vec<f64>,
    arms: Vec<f64>,
    /// Each muscle's rigid-tendon fibre at the geometry's lengths and speeds (its curves
    /// evaluated once per frame, for the optimization, the probes and the reflex alike).
    fibers: Vec<RigidTendon>,
    so: Option<StaticOptimization>,
    /// The multipliers of the last solution, committed at the end of a doStep.
    last_warm: Vec<f64>,
    /// The joints' q and qd (bits) that `ws` holds the geometry of.
    kin: Option<[u64; 2 * NJ]>,
    /// Modes 1-2: the frame solved since the last doStep, with the q, qd and torque (bits) it
    /// was solved for (the doStep after an evaluation at the same inputs takes it).
    frame: Option<([u64; 3 * NJ], Frame)>,
}

/// What the layer computed at one evaluation.
#[derive(Clone, Debug, Default)]
pub struct Frame {
    /// Activation per muscle of the model.
    pub activation: Vec<f64>,
    /// Tendon force per muscle (N).
    pub force: Vec<f64>,
    /// MTU path length per muscle (m).
    pub length: Vec<f64>,
    /// MTU lengthening speed per muscle (m/s).
    pub speed: Vec<f64>,
    /// Mode 3: the muscles' torque at each joint (joint convention, N.m; 0 in modes 1-2).
    pub torque: [f64; NJ],
    /// The reserve on each joint's coordinate (coordinate convention, N.m).
    pub reserve: [f64; NJ],
    /// Σ a² over the muscles.
    pub effort: f64,
    /// Whole-body metabolic rate, Umberger 2010 (W).
    pub umberger: f64,
    /// Whole-body metabolic rate, Bhargava 2004 (W).
    pub bhargava: f64,
}

fn error(message: impl std::fmt::Display) -> ModelError {
    ModelError::error(message.to_string())
}

impl MuscleLayer {
    /// The layer the parameters ask for (None with `muscles = 0`), on the muscles of the model
    /// file at `path` (None: the built-in model, which has none). `previous`, the layer this
    /// one replaces, lends its fitted paths when they were fitted to the same model, paths and
    /// coordinates (an initialization that runs again after a value changed).
    pub fn build(
        values: &Values,
        engine: &Engine,
        path: Option<&Path>,
        previous: Option<MuscleLayer>,
        log: &mut dyn Log,
    ) -> ModelResult<Option<MuscleLayer>> {
        let v = &variables::vars().muscles;
        let mode = match values.integer(v.mode) {
            0 => return Ok(None),
            1 => Mode::OwnTorque,
            2 => Mode::NetTorque,
            _ => Mode::Emg,
        };
        let Some(path) = path else {
            return Err(error(format!(
                "muscles >= 1 needs a {} with muscles; the built-in model has none",
                model_file()
            )));
        };
        let skip = values.boolean(v.skip_unsupported);
        let options = MuscleOptions { skip_unsupported: skip };
        // One parse of the file serves the paths and the mechanics.
        let file_error = |e: &dyn std::fmt::Display| error(format!("{}: {e}", model_file()));
        let (file, root) = osim::read_tree(path).map_err(|e| file_error(&e))?;
        let kinematics = osim::Kinematics::OpenSim;
        let (_, paths) = osim::tree_with_muscles(&root, &file, kinematics, options)
            .map_err(|e| file_error(&e))?;
        let set = MuscleSet::from_tree(&root, &file, skip).map_err(|e| file_error(&e))?;
        drop(root);
        for s in &paths.skipped {
            log.log("logStatusWarning", &format!("muscles: left out: {s}"));
        }
        for (name, class) in &set.skipped {
            log.log("logStatusWarning", &format!("muscles: left out {name}: class {class}"));
        }
        let mut layer = Self::assemble(values, v, engine, mode, paths, set.muscles)?;
        if values.integer(v.paths) == 1 {
            layer.fit_paths(engine, previous, log)?;
        }
        log.log(
            "logEvents",
            &format!(
                "muscles: {} muscles, {} with their own variables, mode {mode:?}",
                layer.muscles.len(),
                layer.slot.iter().flatten().count()
            ),
        );
        Ok(Some(layer))
    }

    fn assemble(
        values: &Values,
        v: &MuscleVrs,
        engine: &Engine,
        mode: Mode,
        paths: osim::Muscles,
        model_muscles: Vec<Muscle>,
    ) -> ModelResult<MuscleLayer> {
        if model_muscles.is_empty() {
            return Err(error("muscles >= 1: the model file has no supported muscle"));
        }
        let tree = &engine.model().tree;
        let (mut muscles, mut path_of, mut slot) = (Vec::new(), Vec::new(), Vec::new());
        let (mut dynamics, mut reflex) = (Vec::new(), Vec::new());
        let start = Values::from_spec(variables::spec());
        for m in &model_muscles {
            let Some(p) = paths.index(&m.name) else {
                // Its path had an unsupported element and was skipped (listed in the log).
                continue;
            };
            let k = MUSCLES.iter().position(|n| *n == m.name);
            let [strength, fibre_scale, ta, td, gain, threshold] = v.impairment(values, &start, k);
            let impaired = m.impaired(strength, fibre_scale).map_err(error)?;
            let mut d = ActivationDynamics::of(&impaired);
            if ta > 0.0 {
                d.activation_time_constant = ta;
            }
            if td > 0.0 {
                d.deactivation_time_constant = td;
            }
            dynamics.push(d);
            reflex.push((gain, threshold));
            muscles.push(impaired);
            path_of.push(p);
            slot.push(k);
        }
        check_unused_impairment(values, v, &slot)?;
        let constants = muscles.iter().map(MuscleConstants::of).collect();
        let excitation: Vec<f64> =
            slot.iter().map(|k| k.map_or(0.0, |k| values.real(v.excitation[k]))).collect();
        let activation =
            muscles.iter().zip(&excitation).map(|(m, u)| m.clamp_activation(*u)).collect();
        let signs = engine.signs();
        Ok(MuscleLayer {
            mode,
            paths,
            surrogate: None,
            muscles,
            path_of,
            slot,
            dynamics,
            reflex,
            constants,
            coords: engine.map(),
            signs,
            body_mass: tree.bodies().iter().map(|b| b.mass.mass).sum(),
            activation,
            warm: Vec::new(),
            scratch: Scratch::default(),
        })
    }

    /// Lengths, speeds and moment arms at the joints' q, qd (every other coordinate at its
    /// default, coupled ones following their couplers); the moment arms about the driven
    /// coordinates into `scratch.arms`.
    fn geometry(&mut self, engine: &Engine, q: &[f64; NJ], qd: &[f64; NJ]) -> ModelResult {
        // A doStep after an evaluation at the same inputs reuses the evaluation's geometry.
        let key: [u64; 2 * NJ] =
            std::array::from_fn(|k| if k < NJ { q[k] } else { qd[k - NJ] }.to_bits());
        if self.scratch.kin == Some(key) {
            return Ok(());
        }
        self.scratch.kin = None;
        if self.surrogate.is_some() {
            self.fill_fitted(q, qd);
            self.fill_fibers();
            self.scratch.kin = Some(key);
            return Ok(());
        }
        let model = engine.model();
        let n = model.tree.nq();
        let s = &mut self.scratch;
        if s.q0.len() != n {
            s.q0 = model.tree.default_q();
        }
        s.q.clone_from(&s.q0);
        s.qd.clear();
        s.qd.resize(n, 0.0);
        s.qdd.clear();
        s.qdd.resize(n, 0.0);
        for j in 0..NJ {
            s.q[self.coords[j]] = self.signs[j] * q[j];
            s.qd[self.coords[j]] = self.signs[j] * qd[j];
        }
        model.apply_couplers(&mut s.q, &mut s.qd, &mut s.qdd);
        // Moment arms about the six driven coordinates only (and the coordinates coupled to
        // them): the same numbers as about all of them.
        let r = self.paths.compute_for(model, &s.q, &s.qd, &self.coords, &mut s.ws);
        r.map_err(|e| error(format!("muscles: {e}")))?;
        self.fill_exact(n);
        self.fill_fibers();
        self.scratch.kin = Some(key);
        Ok(())
    }

    /// The muscles at the joints' state: static optimization of `own` (mode 1) or `net`
    /// (mode 2), the joint torques of the current activations (mode 3). Writes the outputs;
    /// returns the muscles' torque in mode 3 (the person's torque), None otherwise.
    pub fn evaluate(
        &mut self,
        engine: &Engine,
        values: &mut Values,
        kin: (&[f64; NJ], &[f64; NJ]),
        net: &[f64; NJ],
        own: &[f64; NJ],
    ) -> ModelResult<Option<[f64; NJ]>> {
        let tau = if self.mode == Mode::OwnTorque { own } else { net };
        let key: [u64; 3 * NJ] =
            std::array::from_fn(|k| [kin.0, kin.1, tau][k / NJ][k % NJ].to_bits());
        if self.mode != Mode::Emg {
            if let Some((_, frame)) = self.scratch.frame.as_ref().filter(|(k, _)| *k == key) {
                self.write(values, frame);
                return Ok(None);
            }
        }
        self.geometry(engine, kin.0, kin.1)?;
        let frame = match self.mode {
            Mode::Emg => self.driven(values)?,
            _ => self.optimize(tau)?,
        };
        self.write(values, &frame);
        if self.mode == Mode::Emg {
            return Ok(Some(frame.torque));
        }
        self.scratch.frame = Some((key, frame));
        Ok(None)
    }

    /// From the exact paths: each muscle's length and speed, and its moment arm about joint
    /// j's coordinate at `arms[j * n + i]`.
    fn fill_exact(&mut self, nq: usize) {
        let Scratch { ws, length, speed, arms, .. } = &mut self.scratch;
        let arm = |p: usize, j: usize| ws.moment_arm[p * nq + self.coords[j]];
        gather(&self.path_of, (&ws.length, &ws.speed, arm), (length, speed, arms));
    }

    /// [`Self::fill_exact`] from the fitted paths, at the joints' q and qd.
    fn fill_fitted(&mut self, q: &[f64; NJ], qd: &[f64; NJ]) {
        let Some(sur) = &self.surrogate else { return };
        let x: [f64; NJ] = std::array::from_fn(|j| self.signs[j] * q[j]);
        let xd: [f64; NJ] = std::array::from_fn(|j| self.signs[j] * qd[j]);
        let Scratch { fitted, length, speed, arms, .. } = &mut self.scratch;
        sur.evaluate(&x, &xd, fitted);
        let arm = |p: usize, j: usize| fitted.moment_arm[p * NJ + j];
        gather(&self.path_of, (&fitted.length, &fitted.speed, arm), (length, speed, arms));
    }

    /// `muscle_paths = 1`: fits every path over the driven coordinates (the time it took and
    /// the exact evaluations in the log), or takes `previous`' fit of the same model, paths
    /// and coordinates (the fit is a function of these alone), or the cache's
    /// ([`crate::fit_cache`]).
    fn fit_paths(
        &mut self,
        engine: &Engine,
        previous: Option<MuscleLayer>,
        log: &mut dyn Log,
    ) -> ModelResult {
        let source = (engine.model().clone(), self.coords);
        if let Some(p) = previous.filter(|p| p.paths == self.paths) {
            if let (Some(sur), Some(s)) = (p.surrogate, p.scratch.fitted_to) {
                if *s == source {
                    log.log("logEvents", "muscles: the paths fitted before are reused");
                    (self.surrogate, self.scratch.fitted_to) = (Some(sur), Some(s));
                    return Ok(());
                }
            }
        }
        let start = std::time::Instant::now();
        let spacing = osim::surrogate::DEFAULT_SPACING;
        let cache = crate::model_cache::settings().map_err(error)?;
        let (sur, outcome) =
            crate::fit_cache::fit(engine.model(), &self.paths, &self.coords, spacing, cache)
                .map_err(|e| error(format!("muscles: {e}")))?;
        let ms = start.elapsed().as_secs_f64() * 1e3;
        if !matches!(outcome, crate::model_cache::Outcome::Hit(_)) {
            let count = sur.evaluations;
            log.log(
                "logEvents",
                &format!("muscles: paths fitted ({count} exact paths, {ms:.0} ms)"),
            );
        }
        log.log("logEvents", &crate::fit_cache::describe(&outcome));
        self.surrogate = Some(sur);
        self.scratch.fitted_to = Some(Box::new(source));
        Ok(())
    }

    fn fill_fibers(&mut self) {
        let s = &mut self.scratch;
        s.fibers.clear();
        for (i, m) in self.muscles.iter().enumerate() {
            s.fibers.push(m.rigid_tendon(s.length[i], s.speed[i]));
        }
    }

    fn lengths_speeds(&self) -> (Vec<f64>, Vec<f64>) {
        (self.scratch.length.clone(), self.scratch.speed.clone())
    }

    /// Static optimization of the joint torques `tau` (joint convention).
    fn optimize(&mut self, tau: &[f64; NJ]) -> ModelResult<Frame> {
        let (length, speed) = self.lengths_speeds();
        let reflex = self.reflex_excitations();
        let tau_c: Vec<f64> = (0..NJ).map(|j| self.signs[j] * tau[j]).collect();
        let muscles = &self.muscles;
        let so = self.scratch.so.get_or_insert_with(|| StaticOptimization::new(muscles, NJ));
        for (i, m) in muscles.iter().enumerate() {
            let lower = m.min_control.max(reflex[i].min(m.max_control));
            so.set_bounds(i, lower, m.max_control);
        }
        so.set_warm_start(&self.warm);
        let (arms, fibers) = (&self.scratch.arms, &self.scratch.fibers);
        let sol = so
            .solve_fibers(muscles, arms, &tau_c, (&length, &speed), fibers)
            .map_err(|e| error(format!("muscles: {e}")))?;
        self.scratch.last_warm = so.warm_start().to_vec();
        let f_so = so.forces_per_activation().to_vec();
        let a = sol.activations.clone();
        let mut frame = self.frame(a, &sol.activations, length, speed, &f_so);
        frame.reserve = std::array::from_fn(|j| sol.reserves[j]);
        Ok(frame)
    }

    /// Mode 3: the rigid-tendon forces of the current activations and their joint torques.
    fn driven(&mut self, values: &Values) -> ModelResult<Frame> {
        let (length, speed) = self.lengths_speeds();
        let u = self.excitations(values)?;
        let a = self.activation.clone();
        let fibers = self.muscles.iter().zip(&self.scratch.fibers);
        let f_so: Vec<f64> = fibers.map(|(m, f)| f.so_force_per_activation(m)).collect();
        let mut frame = self.frame(a, &u, length, speed, &f_so);
        frame.torque = self.joint_torques(&frame.force);
        Ok(frame)
    }

    /// A frame at activations `a` and excitations `u`: the forces as StaticOptimization counts
    /// them (a times the active force per activation, passive fibre force left out), effort,
    /// metabolic rates from the rigid-tendon state (basal rate included).
    fn frame(
        &self,
        a: Vec<f64>,
        u: &[f64],
        length: Vec<f64>,
        speed: Vec<f64>,
        f_so: &[f64],
    ) -> Frame {
        let (umb, bha) = (Umberger2010::default(), Bhargava2004::default());
        let basal = metabolics::basal_rate(self.body_mass);
        let force = Vec::with_capacity(self.muscles.len());
        let mut frame = Frame { umberger: basal, bhargava: basal, force, ..Frame::default() };
        for (i, m) in self.muscles.iter().enumerate() {
            let fiber: FiberState = self.scratch.fibers[i].state(m, a[i]);
            let state = MuscleState::of(&fiber, u[i], a[i]);
            // Both probes' recruitment terms, computed once.
            let r = Recruitment::of(u[i]);
            frame.umberger += umb.rate_with(&self.constants[i], &state, r);
            frame.bhargava += bha.rate_with(&self.constants[i], &state, r);
            frame.effort += a[i] * a[i];
            // StaticOptimization's force: active, along the tendon, no passive fibre force.
            frame.force.push(a[i] * f_so[i]);
        }
        frame.activation = a;
        frame.length = length;
        frame.speed = speed;
        frame
    }

    /// The joint torques (joint convention) of tendon forces `force`.
    fn joint_torques(&self, force: &[f64]) -> [f64; NJ] {
        let n = self.muscles.len();
        let arms = &self.scratch.arms;
        std::array::from_fn(|j| {
            self.signs[j] * (0..n).map(|i| force[i] * arms[j * n + i]).sum::<f64>()
        })
    }

    /// Each muscle's stretch-reflex excitation at the geometry's fibres (0 without a gain).
    fn reflex_excitations(&self) -> Vec<f64> {
        let mut out = vec![0.0; self.muscles.len()];
        for (i, f) in self.scratch.fibers.iter().enumerate() {
            let (gain, threshold) = self.reflex[i];
            if gain > 0.0 {
                out[i] = stretch_reflex(gain, threshold, f.norm_fiber_velocity());
            }
        }
        out
    }

    /// Mode 3: the excitations, input plus reflex, clamped to [0, 1]; a non-finite input is
    /// an error naming it.
    fn excitations(&self, values: &Values) -> ModelResult<Vec<f64>> {
        let v = &variables::vars().muscles;
        let reflex = self.reflex_excitations();
        let mut u = reflex;
        for (i, k) in self.slot.iter().enumerate() {
            if let Some(k) = *k {
                let x = values.real(v.excitation[k]);
                if !x.is_finite() {
                    return Err(error(format!("excitation_{} = {x} is not finite", MUSCLES[k])));
                }
                u[i] += x;
            }
            u[i] = u[i].clamp(0.0, 1.0);
        }
        Ok(u)
    }

    /// Mode 3, at a doStep of `h`: the activations after the step under the excitations at
    /// its start (inputs held, reflex at the current pose). The state is not changed.
    pub fn step_activations(
        &mut self,
        engine: &Engine,
        values: &Values,
        kin: (&[f64; NJ], &[f64; NJ]),
        h: f64,
    ) -> ModelResult<Vec<f64>> {
        self.geometry(engine, kin.0, kin.1)?;
        let u = self.excitations(values)?;
        let substeps = (h / ACTIVATION_DT).ceil().max(1.0) as usize;
        let step = |(d, a): (&ActivationDynamics, &f64), u: f64| d.step(*a, u, h, substeps);
        let pairs = self.dynamics.iter().zip(&self.activation);
        pairs.zip(u).map(|(p, u)| step(p, u).map_err(error)).collect()
    }

    /// Takes activations `a` as the state; returns those it replaced.
    pub fn replace_activations(&mut self, a: Vec<f64>) -> Vec<f64> {
        std::mem::replace(&mut self.activation, a)
    }

    /// At the end of a doStep: the last solution's multipliers start the next step's solve
    /// (so that a frame's result depends on the steps taken, never on extra evaluations).
    pub fn commit(&mut self) {
        if self.mode != Mode::Emg {
            self.warm = std::mem::take(&mut self.scratch.last_warm);
        }
        // The next solve starts from the new warm start, as it would after a restored state.
        self.scratch.frame = None;
    }

    /// Whether the layer's state is finite (a restored FMU state is checked).
    pub fn is_finite(&self) -> bool {
        self.activation.iter().chain(&self.warm).all(|x| x.is_finite())
    }

    fn write(&self, values: &mut Values, f: &Frame) {
        if self.written(values, f) {
            return;
        }
        let v = &variables::vars().muscles;
        for (i, k) in self.slot.iter().enumerate() {
            if let Some(k) = *k {
                values.set_real(v.activation[k], f.activation[i]);
                values.set_real(v.force[k], f.force[i]);
                values.set_real(v.mtu_length[k], f.length[i]);
                values.set_real(v.mtu_speed[k], f.speed[i]);
            }
        }
        values.set_real(v.effort, f.effort);
        values.set_real(v.metabolic_rate, f.umberger);
        values.set_real(v.metabolic_rate_bhargava, f.bhargava);
        for j in 0..NJ {
            values.set_real(v.reserve[j], f.reserve[j]);
        }
    }
}

impl MuscleLayer {
    /// Whether the table holds frame `f`'s outputs already, bit for bit (the doStep after an
    /// evaluation at the same inputs): then nothing is written again, nor journaled.
    fn written(&self, values: &Values, f: &Frame) -> bool {
        let v = &variables::vars().muscles;
        let same = |vr, x: f64| values.real(vr).to_bits() == x.to_bits();
        let muscle = |(i, k): (usize, &Option<usize>)| {
            k.is_none_or(|k| {
                same(v.activation[k], f.activation[i])
                    && same(v.force[k], f.force[i])
                    && same(v.mtu_length[k], f.length[i])
                    && same(v.mtu_speed[k], f.speed[i])
            })
        };
        same(v.effort, f.effort)
            && same(v.metabolic_rate, f.umberger)
            && same(v.metabolic_rate_bhargava, f.bhargava)
            && (0..NJ).all(|j| same(v.reserve[j], f.reserve[j]))
            && self.slot.iter().enumerate().all(muscle)
    }
}

/// Each muscle's length, speed and moment arm about joint j's coordinate (at `arms[j * n + i]`,
/// n muscles) from the values of the paths `path_of` names: per path, its length and speed, and
/// `arm(path, j)`.
type PerPath<'a, F> = (&'a [f64], &'a [f64], F);
fn gather<F: Fn(usize, usize) -> f64>(
    path_of: &[usize],
    (length, speed, arm): PerPath<F>,
    to: (&mut Vec<f64>, &mut Vec<f64>, &mut Vec<f64>),
) {
    to.0.clear();
    to.0.extend(path_of.iter().map(|&p| length[p]));
    to.1.clear();
    to.1.extend(path_of.iter().map(|&p| speed[p]));
    to.2.clear();
    for j in 0..NJ {
        to.2.extend(path_of.iter().map(|&p| arm(p, j)));
    }
}

/// A per-muscle parameter set away from its default for a muscle the model does not have is
/// an error naming it (it would otherwise be ignored without a word).
fn check_unused_impairment(values: &Values, v: &MuscleVrs, slot: &[Option<usize>]) -> ModelResult {
    let start = Values::from_spec(variables::spec());
    for (k, name) in MUSCLES.iter().enumerate().filter(|(k, _)| !slot.contains(&Some(*k))) {
        if let Some(vr) = v.set_impairment(values, &start, k) {
            return Err(error(format!(
                "{} is set, but the model has no muscle {name} (or it was left out)",
                variables::name(vr)
            )));
        }
    }
    Ok(())
}
