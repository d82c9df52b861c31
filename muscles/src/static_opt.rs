//! OpenSim 4.6's StaticOptimization problem (activation exponent 2, `use_muscle_physiology`
//! true) on given moment arms, MTU lengths and speeds:
//!
//! minimize Σ a_i² + Σ e_j²  subject to  Σ_i a_i F_i(l_i, v_i) r_ij + e_j f_j = τ_j,
//! min_control_i ≤ a_i ≤ max_control_i,
//!
//! with F_i the force per unit activation OpenSim takes
//! ([`Muscle::so_force_per_activation`]), one `CoordinateActuator` reserve per coordinate
//! (optimal force f_j, 1 N·m by default, unbounded by default) whose activation e_j is in the
//! same cost, and — as in OpenSim, where every muscle's actuation is overridden by a·F_i —
//! no passive fibre force.

use crate::so::{Qp, Solver};
use crate::{InputError, Muscle, RigidTendon};

/// The solution of one frame.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Frame {
    /// One activation per muscle.
    pub activations: Vec<f64>,
    /// Muscle (tendon) forces a_i·F_i (N).
    pub forces: Vec<f64>,
    /// Reserve torques e_j·f_j (N·m).
    pub reserves: Vec<f64>,
    /// Σ a_i² over the muscles.
    pub effort: f64,
    /// Newton iterations of the solver.
    pub iterations: usize,
    /// max_j |Σ_i a_i F_i r_ij + e_j f_j − τ_j| (N·m).
    pub residual: f64,
}

/// Static optimization over a fixed muscle set and coordinate count, warm-started across frames.
#[derive(Clone, Debug)]
pub struct StaticOptimization {
    bounds: Vec<(f64, f64)>,
    /// Optimal force of each coordinate's reserve actuator (N·m per unit activation).
    pub reserve_optimal_force: Vec<f64>,
    /// Activation bounds of each reserve (unbounded by default).
    pub reserve_bounds: Vec<(f64, f64)>,
    qp: Qp,
    force: Vec<f64>,
    solver: Solver,
}

impl StaticOptimization {
    /// The problem for `muscles` and `coordinates` driven coordinates, reserves of 1 N·m.
    pub fn new(muscles: &[Muscle], coordinates: usize) -> Self {
        StaticOptimization {
            bounds: muscles.iter().map(|m| (m.min_control, m.max_control)).collect(),
            reserve_optimal_force: vec![1.0; coordinates],
            reserve_bounds: vec![(f64::NEG_INFINITY, f64::INFINITY); coordinates],
            qp: Qp { m: coordinates, a: Vec::new(), b: Vec::new(), lb: Vec::new(), ub: Vec::new() },
            force: vec![0.0; muscles.len()],
            solver: Solver::new(),
        }
    }

    /// Forgets the warm start.
    pub fn reset(&mut self) {
        self.solver.reset();
    }

    /// The multipliers the next frame starts from (empty: a cold start), for a caller that
    /// keeps the warm start in its own saved state.
    pub fn warm_start(&self) -> &[f64] {
        self.solver.warm()
    }

    /// Starts the next frame from multipliers `y` (those of [`Self::warm_start`]).
    pub fn set_warm_start(&mut self, y: &[f64]) {
        self.solver.set_warm(y);
    }

    /// The force per unit activation of each muscle in the last frame solved (N).
    pub fn forces_per_activation(&self) -> &[f64] {
        &self.force
    }

    /// Muscle `i`'s activation bounds for the coming frames (e.g. a reflex that keeps a
    /// spastic muscle active raises the lower one).
    pub fn set_bounds(&mut self, i: usize, lower: f64, upper: f64) {
        self.bounds[i] = (lower, upper);
    }

    /// [`Self::solve_frame`] with the error as its message (for callers that only report it).
    pub fn solve(
        &mut self,
        muscles: &[Muscle],
        moment_arms: &[f64],
        tau: &[f64],
        lengths: &[f64],
        speeds: &[f64],
    ) -> Result<Frame, String> {
        self.solve_frame(muscles, moment_arms, tau, (lengths, speeds)).map_err(|e| e.to_string())
    }

    /// Solves one frame. `moment_arms[j * n_muscles + i]` is muscle i's moment arm about
    /// coordinate j (m), `tau[j]` the generalized force to produce (N·m); `mtu` holds the MTU
    /// lengths (m) and lengthening speeds (m/s).
    pub fn solve_frame(
        &mut self,
        muscles: &[Muscle],
        moment_arms: &[f64],
        tau: &[f64],
        (lengths, speeds): (&[f64], &[f64]),
    ) -> Result<Frame, InputError> {
        self.check_dimensions([
            muscles.len(),
            moment_arms.len(),
            tau.len(),
            lengths.len(),
            speeds.len(),
        ])?;
        let force = |i: usize| muscles[i].so_force_per_activation(lengths[i], speeds[i]);
        self.solve_with(muscles, moment_arms, tau, (lengths, speeds), force)
    }

    /// [`Self::solve_frame`] with each muscle's rigid-tendon fibre already computed at its MTU
    /// length and speed (`fibers[i] = muscles[i].rigid_tendon(lengths[i], speeds[i])`): the
    /// same result, without evaluating the curves again.
    pub fn solve_fibers(
        &mut self,
        muscles: &[Muscle],
        moment_arms: &[f64],
        tau: &[f64],
        (lengths, speeds): (&[f64], &[f64]),
        fibers: &[RigidTendon],
    ) -> Result<Frame, InputError> {
        // A fibre count that is not the speeds' is reported as theirs.
        let speeds_n = if fibers.len() == speeds.len() { speeds.len() } else { fibers.len() };
        self.check_dimensions([
            muscles.len(),
            moment_arms.len(),
            tau.len(),
            lengths.len(),
            speeds_n,
        ])?;
        let force = |i: usize| fibers[i].so_force_per_activation(&muscles[i]);
        self.solve_with(muscles, moment_arms, tau, (lengths, speeds), force)
    }

    /// The problem's sizes against the frame's: muscles, moment arms, torques, lengths and
    /// speeds (or fibres).
    fn check_dimensions(&self, sizes: [usize; 5]) -> Result<(), InputError> {
        let (nm, nc) = (self.bounds.len(), self.qp.m);
        let [muscles, moment_arms, torques, lengths, speeds] = sizes;
        if [muscles, moment_arms, torques, lengths, speeds] == [nm, nm * nc, nc, nm, nm] {
            return Ok(());
        }
        Err(InputError::FrameDimensions {
            muscles,
            moment_arms,
            torques,
            lengths,
            speeds,
            expected_muscles: nm,
            coordinates: nc,
        })
    }

    fn solve_with(
        &mut self,
        muscles: &[Muscle],
        moment_arms: &[f64],
        tau: &[f64],
        mtu: (&[f64], &[f64]),
        force: impl Fn(usize) -> f64,
    ) -> Result<Frame, InputError> {
        let nm = self.bounds.len();
        self.fill(muscles, moment_arms, tau, mtu, force)?;
        let sol = self.solver.solve(&self.qp)?;
        if !sol.converged {
            return Err(InputError::NotConverged { residual: sol.residual });
        }
        let activations = sol.x[..nm].to_vec();
        let forces = activations.iter().zip(&self.force).map(|(a, f)| a * f).collect();
        let reserves =
            sol.x[nm..].iter().zip(&self.reserve_optimal_force).map(|(e, f)| e * f).collect();
        let effort = activations.iter().map(|a| a * a).sum();
        Ok(Frame {
            activations,
            forces,
            reserves,
            effort,
            iterations: sol.iterations,
            residual: sol.residual,
        })
    }

    fn fill(
        &mut self,
        muscles: &[Muscle],
        r: &[f64],
        tau: &[f64],
        (lengths, speeds): (&[f64], &[f64]),
        force: impl Fn(usize) -> f64,
    ) -> Result<(), InputError> {
        let (nm, nc) = (self.bounds.len(), self.qp.m);
        let qp = &mut self.qp;
        qp.a.clear();
        qp.lb.clear();
        qp.ub.clear();
        for (i, m) in muscles.iter().enumerate() {
            let f = force(i);
            if !f.is_finite() {
                return Err(InputError::NonFiniteForce {
                    muscle: m.name.clone(),
                    force: f,
                    length: lengths[i],
                    speed: speeds[i],
                });
            }
            self.force[i] = f;
            qp.a.extend((0..nc).map(|j| f * r[j * nm + i]));
            qp.lb.push(self.bounds[i].0);
            qp.ub.push(self.bounds[i].1);
        }
        for j in 0..nc {
            qp.a.extend((0..nc).map(|k| if k == j { self.reserve_optimal_force[j] } else { 0.0 }));
            qp.lb.push(self.reserve_bounds[j].0);
            qp.ub.push(self.reserve_bounds[j].1);
        }
        qp.b.clear();
        qp.b.extend_from_slice(tau);
        Ok(())
    }
}
