//! The two physics engines behind one interface: the native planar engine (engine 0,
//! [`crate::planar`]) and rapier3d (engine 1, [`crate::world`]).

use serde::{Deserialize, Serialize};

use crate::dynamics::{self, Inertia, Kin, Terms, NDOF};
use crate::error::ExoError;
use crate::params::Params;
use crate::planar::Planar;
use crate::world::{ContactState, ExoWorld};

// The native state is kept inline: it is the default engine's whole state, copied at every
// doStep, and boxing it would allocate.
#[allow(clippy::large_enum_variant)]
#[derive(Serialize, Deserialize)]
/// The physics engine of one instance, as the parameter `engine` selects it.
pub enum Engine {
    /// Engine 0: the native planar engine.
    Native(Planar),
    /// Engine 1: the rapier3d world.
    Rapier(Box<ExoWorld>),
}

/// What a doStep must be able to restore if it fails part-way.
#[allow(clippy::large_enum_variant)]
pub enum Checkpoint {
    /// The native engine's whole state.
    Native(Planar),
    /// The rapier world, serialized into the model's scratch buffer.
    Rapier,
}

impl Engine {
    /// The engine `p.engine` selects, at the initial state of `p`.
    pub fn new(p: &Params) -> Result<Engine, ExoError> {
        Ok(match p.engine {
            0 => Engine::Native(Planar::new(p)),
            _ => Engine::Rapier(Box::new(ExoWorld::build(p)?)),
        })
    }

    /// Joint angles, rad.
    #[inline(always)]
    pub fn q(&self) -> [f64; 6] {
        match self {
            Engine::Native(s) => s.q,
            Engine::Rapier(w) => w.q(),
        }
    }

    /// Joint velocities, rad/s.
    #[inline(always)]
    pub fn qd(&self) -> [f64; 6] {
        match self {
            Engine::Native(s) => s.v,
            Engine::Rapier(w) => w.qd(),
        }
    }

    /// Pelvis (hip axis) height and vertical velocity.
    #[inline(always)]
    pub fn pelvis_y(&self) -> (f64, f64) {
        match self {
            Engine::Native(s) => (s.y, s.vy),
            Engine::Rapier(w) => w.pelvis_y(),
        }
    }

    /// The links' poses at the current state.
    pub fn kinematics(&self, p: &Params) -> Kin {
        match self {
            Engine::Native(s) => s.kinematics(p),
            Engine::Rapier(w) => w.kinematics(),
        }
    }

    /// The kinematics the next step's forces are evaluated at: the native engine's
    /// midpoint, rapier's current state.
    #[inline(always)]
    pub fn step_kinematics(&self, p: &Params, dt: f64) -> Kin {
        match self {
            Engine::Native(s) => s.step_kinematics(p, dt),
            Engine::Rapier(w) => w.kinematics(),
        }
    }

    /// The joint velocities the next step's velocity-product terms are evaluated at.
    #[inline(always)]
    pub fn step_velocity(&self, dt: f64) -> [f64; 6] {
        match self {
            Engine::Native(s) => s.step_velocity(dt),
            Engine::Rapier(w) => w.qd(),
        }
    }

    /// One internal step under the joint torques `tau` and the upward pelvis force; `kin`
    /// and `t` are the kinematics and dynamics terms of [`Engine::step_kinematics`]. With
    /// `m_h` (native engine only) the human's mass matrix is solved with the exoskeleton's.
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
        match self {
            Engine::Native(s) => s.step(p, m, kin, t, m_h, tau, pelvis_force, dt),
            Engine::Rapier(w) => w.advance(tau, pelvis_force, dt),
        }
    }

    /// The generalized force of contacts, friction and joint limits over the step just taken,
    /// from the state before it (`t`, `v0`, `vy0`).
    pub fn constraint_force(&self, t: &Terms, v0: &[f64; 6], vy0: f64, dt: f64) -> [f64; NDOF] {
        match self {
            Engine::Native(s) => s.constraint_force,
            Engine::Rapier(w) => w.constraint_force(t, v0, vy0, dt),
        }
    }

    /// The foot spheres' contact forces and the deepest penetration, over the last step.
    pub fn contacts(&self, p: &Params) -> ContactState {
        match self {
            Engine::Native(s) => s.contacts(p),
            Engine::Rapier(w) => w.contacts(),
        }
    }

    /// Total mechanical energy of the moving links (rapier: from its body velocities).
    pub fn energy(&self, p: &Params, m: &Inertia) -> f64 {
        match self {
            Engine::Native(s) => dynamics::energy(&s.kinematics(p), m, &s.v, s.vy, s.slider),
            Engine::Rapier(w) => w.energy(),
        }
    }

    /// Saves what a failed doStep restores; the rapier world goes into `scratch`.
    pub fn checkpoint(&self, scratch: &mut Vec<u8>) -> Result<Checkpoint, ExoError> {
        match self {
            Engine::Native(s) => Ok(Checkpoint::Native(*s)),
            Engine::Rapier(w) => {
                scratch.clear();
                let buf = std::mem::take(scratch);
                *scratch = postcard::to_extend(&**w, buf).map_err(ExoError::Save)?;
                Ok(Checkpoint::Rapier)
            }
        }
    }

    /// Puts back the state of a [`Checkpoint`] (the rapier world read from `scratch`).
    pub fn restore(&mut self, c: Checkpoint, scratch: &[u8]) -> Result<(), ExoError> {
        match (self, c) {
            (Engine::Native(s), Checkpoint::Native(saved)) => *s = saved,
            (Engine::Rapier(w), Checkpoint::Rapier) => {
                **w = postcard::from_bytes(scratch).map_err(ExoError::Restore)?;
            }
            _ => return Err(ExoError::OtherEngine),
        }
        Ok(())
    }
}
