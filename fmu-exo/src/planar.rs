//! The native engine: the exoskeleton's planar reduced coordinates (six joint angles plus the
//! pelvis height on the slider), a compliant heel/toe contact against the moving belt and
//! one-sided spring–damper joint limits, advanced by a linearly implicit Euler step.
//!
//! One internal step of length dt is a drift–kick–drift (position Verlet) step whose kick is
//! linearly implicit in the stiff forces:
//!
//! ```text
//! q½ = q + dt/2 v
//! (M + dt D + dt²/2 K) v⁺ = M v + dt F(q½, v) + dt D v
//! q⁺ = q½ + dt/2 v⁺
//! ```
//!
//! with M and F (gravity, velocity products, joint torques, body-weight support, viscous
//! friction, contacts, limits) at the midpoint, K = −∂F/∂q and D = −∂F/∂v of the stiff parts
//! (contacts, limits, viscous friction): the stiff forces are taken at the end of the step
//! (q⁺ = q½ + dt/2 v⁺, v⁺), stable at the 1 ms step for any stiffness, and the smooth
//! dynamics are second order (the velocity-product terms at the velocity extrapolated to the
//! midpoint, [`Planar::step_velocity`]). The friction force is applied
//! as a damper on the slip velocity at the end of the step, F_t = −c v_t⁺ with
//! c = μ(|v_t|) F_n / max(|v_t|, v_c): it can stop a slip but never reverse it.
//!
//! Contact (Simscape Spatial Contact Force form): each sphere of radius r whose centre is
//! below r presses with F_n = s(δ/w) (k δ + b δ̇), δ the penetration, w the transition
//! width, s the cubic smoothstep, F_n ≥ 0; friction μ rises linearly from 0 at rest to μ_s at
//! the critical velocity v_c and blends (smoothstep) to μ_k at 1.5 v_c.

use serde::{Deserialize, Serialize};

use crate::dynamics::{Inertia, Kin, Mat, Terms, Vec7, NDOF};
use crate::error::ExoError;
use crate::params::Params;
use crate::world::ContactState;

/// The native engine's state: all of it is plain data, copied for the doStep rollback.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Planar {
    /// Joint angles (rad).
    pub q: [f64; 6],
    /// Joint velocities (rad/s).
    pub v: [f64; 6],
    /// Pelvis (hip axis) height (m).
    pub y: f64,
    /// Pelvis vertical velocity (m/s).
    pub vy: f64,
    /// The pelvis is on the vertical slider (`pelvis_mode` 1); otherwise it is fixed.
    pub slider: bool,
    /// Vertical force of each sphere over the last step (heel_r, toe_r, heel_l, toe_l).
    pub normal_force: [f64; 4],
    /// Generalized force of contacts and limits over the last step (slider first).
    pub constraint_force: [f64; NDOF],
    /// Joint accelerations of the last step, to extrapolate the velocity to the midpoint.
    pub acc: [f64; 6],
}

/// Contact sphere centres in the foot frame: heel, toe.
#[inline(always)]
fn sphere_centres(p: &Params) -> [[f64; 2]; 2] {
    let sole = -p.ankle_height + p.contact_radius;
    [[-p.heel_offset, sole], [p.toe_offset, sole]]
}

/// Smoothstep of x in [0, 1] and its derivative.
#[inline(always)]
fn smoothstep(x: f64) -> (f64, f64) {
    if x >= 1.0 {
        (1.0, 0.0)
    } else if x <= 0.0 {
        (0.0, 0.0)
    } else {
        (x * x * (3.0 - 2.0 * x), 6.0 * x * (1.0 - x))
    }
}

/// The friction coefficient at slip speed `s`, Simscape's smooth stick–slip shape.
#[inline(always)]
pub fn friction_coefficient(p: &Params, s: f64) -> f64 {
    let vc = p.friction_critical_velocity;
    if s <= vc {
        p.friction * s / vc
    } else {
        let (b, _) = smoothstep((s - vc) / (0.5 * vc));
        p.friction + (p.friction_dynamic - p.friction) * b
    }
}

/// The stiff linearized system of one step: matrix A = M + dt D + dt² K and right-hand side.
#[derive(Clone, Copy)]
struct System {
    a: Mat,
    rhs_force: Vec7,
    damping_v: Vec7,
}

impl System {
    /// Adds a stiffness `k` and damping `d` along the generalized direction `jac`.
    #[inline(always)]
    fn add_rank1(&mut self, jac: &[f64; NDOF], k: f64, d: f64, dt: f64, v: &Vec7) {
        let w = dt * d + 0.5 * dt * dt * k;
        let jv: f64 = (0..NDOF).map(|i| jac[i] * v[i]).sum();
        for r in 0..NDOF {
            if jac[r] == 0.0 {
                continue;
            }
            let wr = w * jac[r];
            for c in 0..NDOF {
                self.a[(r, c)] += wr * jac[c];
            }
            self.damping_v[r] += d * jac[r] * jv;
        }
    }

    #[inline(always)]
    fn add_force(&mut self, jac: &[f64; NDOF], f: f64) {
        for r in 0..NDOF {
            self.rhs_force[r] += jac[r] * f;
        }
    }
}

impl Planar {
    /// The initial state of `p`: `q0`, `qd0`, the pelvis at its initial height, at rest.
    pub fn new(p: &Params) -> Planar {
        Planar {
            q: p.q0,
            v: p.qd0,
            y: p.pelvis_height(),
            vy: 0.0,
            slider: p.pelvis_mode == 1,
            normal_force: [0.0; 4],
            constraint_force: [0.0; NDOF],
            acc: [0.0; 6],
        }
    }

    /// The joint velocities the velocity-product terms of the next step are evaluated at:
    /// extrapolated to its midpoint with the last step's acceleration (evaluated at the
    /// start of the step they would drain energy at first order: 3 % of the free triple
    /// pendulum's over 4 s at 1 ms).
    #[inline(always)]
    pub fn step_velocity(&self, dt: f64) -> [f64; 6] {
        std::array::from_fn(|j| self.v[j] + 0.5 * dt * self.acc[j])
    }

    /// The links' poses at the current state.
    pub fn kinematics(&self, p: &Params) -> Kin {
        Kin::planar(p, &self.q, self.y)
    }

    /// The midpoint q½ = q + dt/2 v of the next step: joint angles and pelvis height.
    #[inline(always)]
    pub fn midpoint(&self, dt: f64) -> ([f64; 6], f64) {
        let q = std::array::from_fn(|j| self.q[j] + 0.5 * dt * self.v[j]);
        let y = if self.slider { self.y + 0.5 * dt * self.vy } else { self.y };
        (q, y)
    }

    /// The kinematics at the midpoint of the next step, where its forces are evaluated.
    #[inline(always)]
    pub fn step_kinematics(&self, p: &Params, dt: f64) -> Kin {
        let (q, y) = self.midpoint(dt);
        Kin::planar(p, &q, y)
    }

    #[inline(always)]
    fn velocity7(&self) -> Vec7 {
        let mut v = Vec7::zeros();
        v[0] = if self.slider { self.vy } else { 0.0 };
        for j in 0..6 {
            v[1 + j] = self.v[j];
        }
        v
    }

    /// One internal step under the joint torques `tau` and the upward pelvis force, from
    /// the kinematics and dynamics terms at the step's midpoint ([`Planar::step_kinematics`]).
    /// `m_h`, the human's joint-space mass matrix (added-mass coupling), is added to the
    /// exoskeleton's, so that the contacts and limits act on both inertias at once.
    #[allow(clippy::too_many_arguments)]
    #[inline(always)]
    pub fn step(
        &mut self,
        p: &Params,
        m: &Inertia,
        kin: &Kin,
        t: &Terms,
        m_h: Option<&[[f64; 6]; 6]>,
        tau: &[f64; 6],
        pelvis_force: f64,
        dt: f64,
    ) -> Result<(), ExoError> {
        let v = self.velocity7();
        let mass = with_human_mass(t.mass, m_h);
        let (mut sys, known) = self.smooth_system(m, t, &mass, tau, pelvis_force, dt);
        if p.straps_in_use() {
            add_straps(p, &mut sys, &v, dt);
        }
        let (q_half, y_half) = self.midpoint(dt);
        let contacts =
            if p.ground_enabled { self.add_contacts(p, kin, &mut sys, &v, dt) } else { [None; 4] };
        let vplus = self.solve_with_limits(p, &q_half, sys, &mass, &v, dt)?;
        self.q = q_half;
        self.y = y_half;
        self.finish_step(m, &mass, &v, &vplus, &known, &contacts, dt);
        Ok(())
    }

    /// The step's system before contacts and limits: the mass matrix, the gravity and
    /// velocity-product terms, the joint torques, the viscous friction (implicit) and the
    /// pelvis force. Also returns the known generalized forces (all but the friction).
    #[inline(always)]
    fn smooth_system(
        &self,
        m: &Inertia,
        t: &Terms,
        mass: &Mat,
        tau: &[f64; 6],
        pelvis_force: f64,
        dt: f64,
    ) -> (System, Vec7) {
        let mut sys =
            System { a: *mass, rhs_force: t.gravity + t.velocity, damping_v: Vec7::zeros() };
        let mut known = t.gravity + t.velocity;
        for j in 0..6 {
            let c = m.viscous[j];
            sys.rhs_force[1 + j] += tau[j] - c * self.v[j];
            sys.a[(1 + j, 1 + j)] += dt * c;
            sys.damping_v[1 + j] += c * self.v[j];
            known[1 + j] += tau[j];
        }
        if self.slider {
            sys.rhs_force[0] += pelvis_force;
            known[0] += pelvis_force;
        }
        (sys, known)
    }

    /// Solves the step with the joint limits as an active set: a limit engaged for the step
    /// whose spring would pull at its end (the joint stopping short of the limit or leaving
    /// it) is released and the step solved again. Returns v⁺.
    #[inline(always)]
    fn solve_with_limits(
        &self,
        p: &Params,
        q_half: &[f64; 6],
        sys: System,
        mass: &Mat,
        v: &Vec7,
        dt: f64,
    ) -> Result<Vec7, ExoError> {
        let mut released = [false; 6];
        loop {
            let mut s = sys;
            let engaged = self.add_limits(p, q_half, &released, &mut s, v, dt);
            let vplus = self.solve(s, mass, v, dt)?;
            if !release_pulling_limits(p, q_half, &engaged, &vplus, dt, &mut released) {
                return Ok(vplus);
            }
        }
    }

    /// Solves the step's linear system for v⁺ (pinning the slider with a fixed pelvis).
    #[inline(always)]
    fn solve(&self, mut sys: System, mass: &Mat, v: &Vec7, dt: f64) -> Result<Vec7, ExoError> {
        let mut rhs = mass * v + dt * (sys.rhs_force + sys.damping_v);
        if !self.slider {
            for k in 0..NDOF {
                sys.a[(0, k)] = 0.0;
                sys.a[(k, 0)] = 0.0;
            }
            sys.a[(0, 0)] = 1.0;
            rhs[0] = 0.0;
        }
        crate::legs::solve(&sys.a, &rhs).ok_or(ExoError::StepMatrix)
    }

    /// Commits v⁺, q⁺ and the step's contact and constraint forces.
    #[allow(clippy::too_many_arguments)]
    #[inline(always)]
    fn finish_step(
        &mut self,
        m: &Inertia,
        mass: &Mat,
        v: &Vec7,
        vplus: &Vec7,
        known: &Vec7,
        contacts: &[Option<ContactLin>; 4],
        dt: f64,
    ) {
        // The constraint (contact and limit) force as linearized over the step: what the
        // step's momentum change leaves after the known forces (viscous friction at v⁺).
        let dm = mass * (vplus - v) / dt;
        for k in 0..NDOF {
            let visc = if k > 0 { m.viscous[k - 1] * vplus[k] } else { 0.0 };
            self.constraint_force[k] = dm[k] - known[k] + visc;
        }
        if !self.slider {
            self.constraint_force[0] = 0.0;
        }
        for (i, c) in contacts.iter().enumerate() {
            self.normal_force[i] = match c {
                Some(c) => {
                    let jv: f64 = (0..NDOF).map(|r| c.jy[r] * vplus[r]).sum();
                    let jv0: f64 = (0..NDOF).map(|r| c.jy[r] * v[r]).sum();
                    (c.fn0 - c.k * 0.5 * dt * jv - c.d * (jv - jv0)).max(0.0)
                }
                None => 0.0,
            };
        }
        // The second drift, from the midpoint.
        if self.slider {
            self.vy = vplus[0];
            self.y += 0.5 * dt * self.vy;
        }
        for j in 0..6 {
            self.acc[j] = (vplus[1 + j] - v[1 + j]) / dt;
            self.v[j] = vplus[1 + j];
            self.q[j] += 0.5 * dt * self.v[j];
        }
    }
}

/// The exoskeleton's mass matrix plus, in the added-mass coupling, the human's.
#[inline(always)]
fn with_human_mass(mut mass: Mat, m_h: Option<&[[f64; 6]; 6]>) -> Mat {
    if let Some(mh) = m_h {
        for j in 0..6 {
            for k in 0..6 {
                mass[(1 + j, 1 + k)] += mh[j][k];
            }
        }
    }
    mass
}

/// Marks as released every engaged limit whose spring would pull at the end of the step
/// solved to `vplus`; true when any was, so that the step must be solved again.
#[inline(always)]
fn release_pulling_limits(
    p: &Params,
    q_half: &[f64; 6],
    engaged: &[Option<f64>; 6],
    vplus: &Vec7,
    dt: f64,
    released: &mut [bool; 6],
) -> bool {
    let mut again = false;
    for j in 0..6 {
        if let Some(dir) = engaged[j] {
            let (lo, hi) = (p.limits[j % 3].min, p.limits[j % 3].max);
            let (q1, v1) = (q_half[j] + 0.5 * dt * vplus[1 + j], vplus[1 + j]);
            let push = if dir < 0.0 {
                p.limit_stiffness * (q1 - hi) + p.limit_damping * v1
            } else {
                p.limit_stiffness * (lo - q1) - p.limit_damping * v1
            };
            if push < 0.0 {
                released[j] = true;
                again = true;
            }
        }
    }
    again
}

/// A contact's linearization, kept to report its force at the end of the step.
#[derive(Clone, Copy)]
struct ContactLin {
    jy: [f64; NDOF],
    fn0: f64,
    k: f64,
    d: f64,
}

/// The compliant straps' joint stiffness and damping (`strap_stiffness_*`, `strap_damping_*`,
/// [`crate::strap`]) implicit in the step: their torque, in `tau` at the midpoint and the
/// velocity at the start of the step, is taken at the end of the step (q⁺, v⁺), as the joint
/// limits' springs are. Explicit, the hip straps' 330 N·m·s/rad on the exoskeleton's thigh
/// alone would exceed twice its inertia per 1 ms step.
#[inline(always)]
fn add_straps(p: &Params, sys: &mut System, v: &Vec7, dt: f64) {
    for j in 0..6 {
        let mut jac = [0.0; NDOF];
        jac[1 + j] = 1.0;
        sys.add_rank1(&jac, p.strap_stiffness[j], p.strap_damping[j], dt, v);
    }
}

impl Planar {
    /// One-sided spring–dampers beyond the joint limits, `q` the joint angles at the
    /// midpoint. A limit is engaged for the step when the joint would end it beyond the limit
    /// (predicted from the midpoint at the current velocity), so that a fast joint is caught
    /// within the step that crosses the limit, not one step later; its law is linear, so the
    /// implicit step takes it exactly at the end of the step. Returns the engaged limits'
    /// directions (−1 pushing down from the upper limit, +1 up from the lower one).
    #[inline(always)]
    fn add_limits(
        &self,
        p: &Params,
        q: &[f64; 6],
        released: &[bool; 6],
        sys: &mut System,
        v: &Vec7,
        dt: f64,
    ) -> [Option<f64>; 6] {
        let (kl, dl) = (p.limit_stiffness, p.limit_damping);
        let mut engaged = [None; 6];
        for j in 0..6 {
            if released[j] {
                continue;
            }
            let (lo, hi) = (p.limits[j % 3].min, p.limits[j % 3].max);
            let qd = self.v[j];
            let end = q[j] + 0.5 * dt * qd;
            // Restoring torque at the midpoint (of either sign) and at the predicted end.
            let (f, f_end, dir) = if end > hi {
                (kl * (q[j] - hi) + dl * qd, kl * (end - hi) + dl * qd, -1.0)
            } else if end < lo {
                (kl * (lo - q[j]) - dl * qd, kl * (lo - end) - dl * qd, 1.0)
            } else {
                continue;
            };
            if f_end > 0.0 {
                let mut jac = [0.0; NDOF];
                jac[1 + j] = 1.0;
                sys.add_force(&jac, dir * f);
                sys.add_rank1(&jac, kl, dl, dt, v);
                engaged[j] = Some(dir);
            }
        }
        engaged
    }

    /// Normal force and friction of each sphere below the ground surface.
    #[inline(always)]
    fn add_contacts(
        &self,
        p: &Params,
        kin: &Kin,
        sys: &mut System,
        v: &Vec7,
        dt: f64,
    ) -> [Option<ContactLin>; 4] {
        let mut out = [None; 4];
        let centres = sphere_centres(p);
        let (k, b, w, r) =
            (p.contact_stiffness, p.contact_damping, p.contact_transition_width, p.contact_radius);
        for side in 0..2 {
            let foot = 3 + 3 * side;
            for (i, local) in centres.iter().enumerate() {
                let c = kin.point(foot, *local);
                let depth = r - c[1];
                if depth <= 0.0 {
                    continue;
                }
                let (jx, jy, jw) = kin.jacobian(foot, c);
                let vy: f64 = (0..NDOF).map(|n| jy[n] * v[n]).sum();
                let (s, ds) = smoothstep(depth / w);
                let elastic = k * depth - b * vy;
                let fn0 = s * elastic;
                if fn0 <= 0.0 {
                    continue;
                }
                let kk = s * k + ds / w * elastic;
                let dd = s * b;
                sys.add_force(&jy, fn0);
                sys.add_rank1(&jy, kk, dd, dt, v);
                // Slip of the contact point (x: centre velocity plus r ω) against the belt,
                // which moves at −belt_speed.
                let jt: [f64; NDOF] = std::array::from_fn(|n| jx[n] + r * jw[n]);
                let slip = (0..NDOF).map(|n| jt[n] * v[n]).sum::<f64>() + p.belt_speed;
                let coef = fn0 * friction_coefficient(p, slip.abs())
                    / slip.abs().max(p.friction_critical_velocity);
                sys.add_force(&jt, -coef * slip);
                sys.add_rank1(&jt, 0.0, coef, dt, v);
                out[2 * side + i] = Some(ContactLin { jy, fn0, k: kk, d: dd });
            }
        }
        out
    }

    /// Contact forces of the last step and the deepest penetration now.
    pub fn contacts(&self, p: &Params) -> ContactState {
        let mut out = ContactState { normal_force: self.normal_force, penetration: 0.0 };
        if !p.ground_enabled {
            return out;
        }
        let kin = self.kinematics(p);
        for side in 0..2 {
            for local in sphere_centres(p) {
                let c = kin.point(3 + 3 * side, local);
                out.penetration = out.penetration.max(p.contact_radius - c[1]);
            }
        }
        out
    }
}
