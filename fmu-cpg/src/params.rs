//! The CPG's parameters (read once at initialization and checked there), its state layout,
//! the inputs held over a communication step and the laws its equations share: what the model
//! (`crate::model`) and its RK4 step (`crate::rk4`) both build on.

use fmi2_export::declare::check_finite;
use fmi2_export::{ModelError, ModelResult, ModelSpec, Values, Vr};
use serde::{Deserialize, Serialize};

use crate::barrier::Barrier;
use crate::variables::{self, coupled, ParameterVrs, Parameters, NETA, NJ};

/// State layout: omega, omega', then per joint [phi, z_rho, z_rho', z_xi, z_xi', E, T].
pub const NX: usize = 2 + 7 * NJ;
pub(crate) const OM: usize = 0;
pub(crate) const OMD: usize = 1;
pub(crate) const PHI: usize = 0;
pub(crate) const ZR: usize = 1;
pub(crate) const ZRD: usize = 2;
pub(crate) const ZX: usize = 3;
pub(crate) const ZXD: usize = 4;
pub(crate) const EE: usize = 5;
pub(crate) const TT: usize = 6;

pub(crate) fn ix(j: usize, k: usize) -> usize {
    2 + 7 * j + k
}

pub(crate) type X = [f64; NX];

pub use crate::variables::DT_INTERNAL;

/// Continuous dead zone: sign(tau) max(|tau| - threshold, 0).
pub fn dead_zone(tau: f64, threshold: f64) -> f64 {
    let m = (tau.abs() - threshold).max(0.0);
    if tau < 0.0 {
        -m
    } else {
        m
    }
}

/// Every parameter, read once at initialization, with what the model derives from them: the
/// declared [`Parameters`] (reachable as fields of `Params`, through `Deref`), the barriers and
/// the coupling matrix.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Params {
    /// The parameters as the variable table holds them.
    pub declared: Parameters,
    pub rho_barrier: Barrier,
    pub xi_barrier: [Barrier; NJ],
    /// The phase couplings as a matrix: `coupling[j][k]` is eta_j_k, 0 on the diagonal.
    pub coupling: [[f64; NJ]; NJ],
}

impl std::ops::Deref for Params {
    type Target = Parameters;
    fn deref(&self) -> &Parameters {
        &self.declared
    }
}

impl std::ops::DerefMut for Params {
    fn deref_mut(&mut self) -> &mut Parameters {
        &mut self.declared
    }
}

impl Params {
    /// Reads and checks the parameters; errors name the offending variable.
    pub fn read(values: &Values, v: &ParameterVrs, spec: &ModelSpec) -> ModelResult<Params> {
        let p = Parameters::read(values, v);
        check_finite(&p, v, spec)?;
        DT_INTERNAL.check(p.dt_internal)?;
        let name = |vr: Vr| spec.var(vr).map_or("?", |d| d.name.as_str());
        let rho_barrier = Self::rho_bounds(&p, v, name)?;
        let xi_barrier = Self::xi_bounds(&p, v, name)?;
        Ok(Params { coupling: Self::coupling(&p.eta), rho_barrier, xi_barrier, declared: p })
    }

    /// Checks parameters decoded from an FMU state against the state's own parameter values
    /// (which the layer has checked against their declared ranges): they must be exactly what
    /// [`Params::read`] gives for those values, so every check of `read` (ranges, ordered
    /// barriers, the internal step) holds for them, and a state holding anything else is
    /// refused.
    pub(crate) fn check_against(&self, values: &Values) -> Result<(), String> {
        let read = Params::read(values, &variables::vars().params, variables::spec())
            .map_err(|e| format!("the CPG state's parameter values: {}", e.message))?;
        if read != *self {
            return Err("the CPG state's parameters are not those its parameter values give".into());
        }
        Ok(())
    }

    /// The amplitude barrier; the nominal amplitudes must lie inside it.
    fn rho_bounds<'a>(
        p: &Parameters,
        v: &ParameterVrs,
        name: impl Fn(Vr) -> &'a str,
    ) -> ModelResult<Barrier> {
        let ([upper, lower], [v_upper, v_lower]) = (&p.rho_barriers, &v.rho_barriers);
        let (lo, th_lo, th_hi, hi) = (lower.bound, lower.th, upper.th, upper.bound);
        if !(lo < th_lo && th_lo <= th_hi && th_hi < hi) {
            let [n_lo, n_th_lo, n_th_hi, n_hi] =
                [v_lower.bound, v_lower.th, v_upper.th, v_upper.bound].map(&name);
            return Err(ModelError::error(format!(
                "parameters must satisfy {n_lo} < {n_th_lo} <= {n_th_hi} < {n_hi}, got \
                 {lo} < {th_lo} <= {th_hi} < {hi}"
            )));
        }
        for (x, vr) in p.a_rho.iter().zip(&v.a_rho) {
            if !(*x > lo && *x < hi) {
                return Err(ModelError::error(format!(
                    "parameter {} = {x} must lie strictly between {} = {lo} and {} = {hi}",
                    name(*vr),
                    name(v_lower.bound),
                    name(v_upper.bound)
                )));
            }
        }
        Ok(Barrier::new(lo, th_lo, lower.k, th_hi, hi, upper.k))
    }

    /// The offset barrier of each joint around its nominal offset.
    fn xi_bounds<'a>(
        p: &Parameters,
        v: &ParameterVrs,
        name: impl Fn(Vr) -> &'a str,
    ) -> ModelResult<[Barrier; NJ]> {
        let (th, max) = (p.xi_th, p.xi_dev_max);
        if !(th >= 0.0 && th < max) {
            let (n_th, n_max) = (name(v.xi_th), name(v.xi_dev_max));
            return Err(ModelError::error(format!(
                "parameters must satisfy 0 <= {n_th} < {n_max}, got {n_th} = {th}, {n_max} = {max}"
            )));
        }
        Ok(p.a_xi.map(|a| Barrier::new(a - max, a - th, p.k_xi_lo, a + th, a + max, p.k_xi_hi)))
    }

    /// The phase couplings eta_j_k as a matrix (zero where there is none).
    fn coupling(eta: &[f64; NETA]) -> [[f64; NJ]; NJ] {
        let mut m = [[0.0; NJ]; NJ];
        let mut next = eta.iter();
        for j in 0..NJ {
            for k in 0..NJ {
                if coupled(j, k) {
                    m[j][k] = *next.next().expect("one eta per coupled pair");
                }
            }
        }
        m
    }
}

/// Inputs as the laws use them, fixed over a communication step.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Held {
    pub(crate) qd: [f64; NJ],
    /// dz(-tau_int): the human's torque on the exoskeleton, dead-zoned.
    pub(crate) tau_h: [f64; NJ],
}

/// Everything eq. 9 needs at one instant, for one joint.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointRef {
    pub q: f64,
    pub qd: f64,
    pub qdd: f64,
    pub rho: f64,
    pub xi: f64,
}

/// Critically damped second-order law: x'' = g ((g/4)(target - x) - x').
#[inline(always)]
pub(crate) fn law(g: f64, target: f64, x: f64, xd: f64) -> f64 {
    g * (0.25 * g * (target - x) - xd)
}
