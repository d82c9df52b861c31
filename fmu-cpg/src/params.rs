//! The CPG's parameters (read once at initialization and checked there), its state layout,
//! the inputs held over a communication step and the laws its equations share: what the model
//! (`crate::model`) and its RK4 step (`crate::rk4`) both build on.

use fmi2_export::{ModelError, ModelResult, ModelSpec, Values};
use serde::{Deserialize, Serialize};

use crate::barrier::Barrier;
use crate::variables::{self, Vars, NJ, S};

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

/// Every parameter, read once at initialization.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Params {
    pub adaptation: bool,
    pub omega0: f64,
    pub gamma_omega: f64,
    pub gamma_rho: f64,
    pub gamma_xi: f64,
    pub psi: [f64; NJ],
    pub lambda: [f64; NJ],
    pub beta: [f64; NJ],
    pub a_rho: [f64; NJ],
    pub a_xi: [f64; NJ],
    pub tau_dz: [f64; NJ],
    pub phi0: [f64; NJ],
    pub dphi: [f64; NJ],
    pub eta: [[f64; NJ]; NJ],
    pub rho_barrier: Barrier,
    pub xi_barrier: [Barrier; NJ],
    pub c: [[f64; S]; NJ],
    pub d: [[f64; S]; NJ],
    pub dt: f64,
}

impl Params {
    /// Reads and checks the parameters; errors name the offending variable.
    pub fn read(values: &Values, v: &Vars, spec: &ModelSpec) -> ModelResult<Params> {
        let r = Reader { values, spec };
        let dt = DT_INTERNAL.check(values.real(v.dt_internal))?;
        let tau_dz = r.joints(&v.tau_dz, |vr| r.real(vr))?;
        let (rho_barrier, a_rho) = Self::rho_bounds(&r, v)?;
        let (a_xi, xi_barrier) = Self::xi_bounds(&r, v)?;
        let (c, d) = Self::fourier(&r, v)?;
        let real = |vr| r.real(vr);
        Ok(Params {
            adaptation: values.boolean(v.adaptation),
            omega0: r.real(v.omega0)?,
            gamma_omega: r.real(v.gamma_omega)?,
            gamma_rho: r.real(v.gamma_rho)?,
            gamma_xi: r.real(v.gamma_xi)?,
            psi: r.joints(&v.psi, real)?,
            lambda: r.joints(&v.lambda, real)?,
            beta: r.joints(&v.beta, real)?,
            a_rho,
            a_xi,
            tau_dz,
            phi0: r.joints(&v.phi0, real)?,
            dphi: r.joints(&v.dphi, real)?,
            eta: Self::coupling(&r, v)?,
            rho_barrier,
            xi_barrier,
            c,
            d,
            dt,
        })
    }

    /// Checks parameters decoded from an FMU state against the state's own parameter values
    /// (which the layer has checked against their declared ranges): they must be exactly what
    /// [`Params::read`] gives for those values, so every check of `read` (ranges, ordered
    /// barriers, the internal step) holds for them, and a state holding anything else is
    /// refused.
    pub(crate) fn check_against(&self, values: &Values) -> Result<(), String> {
        let read = Params::read(values, variables::vars(), variables::spec())
            .map_err(|e| format!("the CPG state's parameter values: {}", e.message))?;
        if read != *self {
            return Err("the CPG state's parameters are not those its parameter values give".into());
        }
        Ok(())
    }

    /// The amplitude barrier and the nominal amplitudes, which must lie inside it.
    fn rho_bounds(r: &Reader, v: &Vars) -> ModelResult<(Barrier, [f64; NJ])> {
        let (rho_min, rho_th_lo, k_lo) =
            (r.real(v.rho_min)?, r.real(v.rho_th_lo)?, r.real(v.k_rho_lo)?);
        let (rho_th_hi, rho_max, k_hi) =
            (r.real(v.rho_th_hi)?, r.real(v.rho_max)?, r.real(v.k_rho_hi)?);
        if !(rho_min < rho_th_lo && rho_th_lo <= rho_th_hi && rho_th_hi < rho_max) {
            return Err(ModelError::error(format!(
                "parameters must satisfy rho_min < rho_th_lo <= rho_th_hi < rho_max, got \
                 {rho_min} < {rho_th_lo} <= {rho_th_hi} < {rho_max}"
            )));
        }
        let barrier = Barrier::new(rho_min, rho_th_lo, k_lo, rho_th_hi, rho_max, k_hi);
        let a_rho = r.joints(&v.a_rho, |vr| {
            let x = r.real(vr)?;
            if x > rho_min && x < rho_max {
                Ok(x)
            } else {
                Err(ModelError::error(format!(
                    "parameter {} = {x} must lie strictly between rho_min = {rho_min} and rho_max = {rho_max}",
                    r.name(vr)
                )))
            }
        })?;
        Ok((barrier, a_rho))
    }

    /// The nominal offsets and the offset barrier of each joint around its own.
    fn xi_bounds(r: &Reader, v: &Vars) -> ModelResult<([f64; NJ], [Barrier; NJ])> {
        let xi_th = r.real(v.xi_th)?;
        let xi_dev_max = r.real(v.xi_dev_max)?;
        if !(xi_th >= 0.0 && xi_th < xi_dev_max) {
            return Err(ModelError::error(format!(
                "parameters must satisfy 0 <= xi_th < xi_dev_max, got xi_th = {xi_th}, xi_dev_max = {xi_dev_max}"
            )));
        }
        let (k_xi_lo, k_xi_hi) = (r.real(v.k_xi_lo)?, r.real(v.k_xi_hi)?);
        let a_xi = r.joints(&v.a_xi, |vr| r.real(vr))?;
        let xi_barrier = a_xi.map(|a| {
            Barrier::new(a - xi_dev_max, a - xi_th, k_xi_lo, a + xi_th, a + xi_dev_max, k_xi_hi)
        });
        Ok((a_xi, xi_barrier))
    }

    /// The phase coupling gains eta_jk (zero where the table has none).
    fn coupling(r: &Reader, v: &Vars) -> ModelResult<[[f64; NJ]; NJ]> {
        let mut eta = [[0.0; NJ]; NJ];
        for (j, row) in v.eta.iter().enumerate() {
            for (k, vr) in row.iter().enumerate() {
                if let Some(vr) = vr {
                    eta[j][k] = r.real(*vr)?;
                }
            }
        }
        Ok(eta)
    }

    /// The Fourier coefficients c_jl, d_jl of eq. 9.
    fn fourier(r: &Reader, v: &Vars) -> ModelResult<(Coefficients, Coefficients)> {
        let mut c = [[0.0; S]; NJ];
        let mut d = [[0.0; S]; NJ];
        for j in 0..NJ {
            for l in 0..S {
                c[j][l] = r.real(v.c[j][l])?;
                d[j][l] = r.real(v.d[j][l])?;
            }
        }
        Ok((c, d))
    }
}

/// One Fourier coefficient per joint and harmonic.
type Coefficients = [[f64; S]; NJ];

/// Reads parameters by value reference; errors name the variable.
struct Reader<'a> {
    values: &'a Values,
    spec: &'a ModelSpec,
}

impl Reader<'_> {
    fn name(&self, vr: u32) -> &str {
        &self.spec.variables[vr as usize].name
    }
    fn real(&self, vr: u32) -> ModelResult<f64> {
        let x = self.values.real(vr);
        if x.is_finite() {
            Ok(x)
        } else {
            Err(ModelError::error(format!("parameter {} = {x} is not finite", self.name(vr))))
        }
    }
    /// One value per joint, each read by `f`.
    fn joints(
        &self,
        vrs: &[u32; NJ],
        f: impl Fn(u32) -> ModelResult<f64>,
    ) -> ModelResult<[f64; NJ]> {
        let mut out = [0.0; NJ];
        for (o, vr) in out.iter_mut().zip(vrs) {
            *o = f(*vr)?;
        }
        Ok(out)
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
pub(crate) fn law(g: f64, target: f64, x: f64, xd: f64) -> f64 {
    g * (0.25 * g * (target - x) - xd)
}
