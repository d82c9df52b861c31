//! The adaptive CPG (paper eqs. 4-9) as a state vector integrated by classic RK4 at a fixed
//! internal step inside `do_step`, inputs held over the communication step.

use fmi2_export::{Env, InternalStep, Log, Model, ModelError, ModelResult, ModelSpec, Values};
use serde::{Deserialize, Serialize};

use crate::barrier::{Barrier, Mapped};
use crate::rk4::Stepper;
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

type X = [f64; NX];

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
    fn check_against(&self, values: &Values) -> Result<(), String> {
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

/// The CPG model: parameters (fixed after initialization) and the integrator state.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Cpg {
    pub params: Option<Params>,
    /// The state vector (length NX); a Vec because serde has no impls for arrays this long.
    pub x: Vec<f64>,
}

/// Critically damped second-order law: x'' = g ((g/4)(target - x) - x').
pub(crate) fn law(g: f64, target: f64, x: f64, xd: f64) -> f64 {
    g * (0.25 * g * (target - x) - xd)
}

impl Cpg {
    fn params(&self) -> ModelResult<&Params> {
        self.params.as_ref().ok_or_else(|| ModelError::error("the CPG is not initialized"))
    }

    /// Phase rates phi_j' = omega + sum_k eta_jk sin(phi_j - phi_k - dphi_jk).
    pub(crate) fn phase_rates(p: &Params, x: &X, omega: f64) -> [f64; NJ] {
        let mut r = [omega; NJ];
        for (j, rj) in r.iter_mut().enumerate() {
            for k in 0..NJ {
                let eta = p.eta[j][k];
                if eta != 0.0 {
                    let arg = x[ix(j, PHI)] - x[ix(k, PHI)] - (p.dphi[j] - p.dphi[k]);
                    *rj += eta * arg.sin();
                }
            }
        }
        r
    }

    /// Phase accelerations phi_j'' = omega' + sum_k eta_jk cos(.) (phi_j' - phi_k').
    fn phase_accels(p: &Params, x: &X, omega_d: f64, rates: &[f64; NJ]) -> [f64; NJ] {
        let mut a = [omega_d; NJ];
        for (j, aj) in a.iter_mut().enumerate() {
            for k in 0..NJ {
                let eta = p.eta[j][k];
                if eta != 0.0 {
                    let arg = x[ix(j, PHI)] - x[ix(k, PHI)] - (p.dphi[j] - p.dphi[k]);
                    *aj += eta * arg.cos() * (rates[j] - rates[k]);
                }
            }
        }
        a
    }

    fn state(&self) -> ModelResult<X> {
        <X>::try_from(self.x.as_slice()).map_err(|_| {
            ModelError::error(format!("CPG state has {} entries, expected {NX}", self.x.len()))
        })
    }

    /// The reference of every joint, the shared frequency and the phases, from the state.
    pub fn reference(p: &Params, x: &X) -> ([JointRef; NJ], f64, [f64; NJ]) {
        // q_ref'' needs phi'' and so omega' (a state), not omega''.
        let (omega, omega_d) = if p.adaptation { (x[OM], x[OMD]) } else { (p.omega0, 0.0) };
        let rates = Self::phase_rates(p, x, omega);
        let accels = Self::phase_accels(p, x, omega_d, &rates);
        let mut out = [JointRef { q: 0.0, qd: 0.0, qdd: 0.0, rho: 0.0, xi: 0.0 }; NJ];
        let mut phis = [0.0; NJ];
        for j in 0..NJ {
            let (r, xi) = if p.adaptation {
                let zr = x[ix(j, ZR)];
                let zrd = x[ix(j, ZRD)];
                let zrdd = law(p.gamma_rho, p.a_rho[j] + p.lambda[j] * x[ix(j, EE)], zr, zrd);
                let zx = x[ix(j, ZX)];
                let zxd = x[ix(j, ZXD)];
                let zxdd = law(p.gamma_xi, p.a_xi[j] + p.beta[j] * x[ix(j, TT)], zx, zxd);
                (p.rho_barrier.from_z(zr, zrd, zrdd), p.xi_barrier[j].from_z(zx, zxd, zxdd))
            } else {
                (
                    Mapped { x: p.a_rho[j], xd: 0.0, xdd: 0.0 },
                    Mapped { x: p.a_xi[j], xd: 0.0, xdd: 0.0 },
                )
            };
            let phi = x[ix(j, PHI)];
            phis[j] = phi;
            // F, F', F'' of the Fourier sum at phi.
            let (mut f, mut f1, mut f2) = (0.0, 0.0, 0.0);
            for l in 0..S {
                let lf = (l + 1) as f64;
                let (sn, cs) = (lf * phi).sin_cos();
                let (c, d) = (p.c[j][l], p.d[j][l]);
                f += c * cs + d * sn;
                f1 += lf * (d * cs - c * sn);
                f2 -= lf * lf * (c * cs + d * sn);
            }
            let pd = rates[j];
            let pdd = accels[j];
            out[j] = JointRef {
                q: xi.x + r.x * f,
                qd: xi.xd + r.xd * f + r.x * f1 * pd,
                qdd: xi.xdd + r.xdd * f + 2.0 * r.xd * f1 * pd + r.x * (f2 * pd * pd + f1 * pdd),
                rho: r.x,
                xi: xi.x,
            };
        }
        (out, omega, phis)
    }

    fn write_outputs(&self, values: &mut Values) -> ModelResult {
        let p = self.params()?;
        let x = self.state()?;
        Self::write(p, &x, values);
        Ok(())
    }

    /// The state at the start: nominal frequency, amplitude and offset, at rest, initial phases.
    fn initial_state(p: &Params) -> X {
        let mut x = [0.0; NX];
        x[OM] = p.omega0;
        for j in 0..NJ {
            x[ix(j, PHI)] = p.phi0[j];
            x[ix(j, ZR)] = p.rho_barrier.to_z(p.a_rho[j]);
            x[ix(j, ZX)] = p.xi_barrier[j].to_z(p.a_xi[j]);
        }
        x
    }

    fn write(p: &Params, x: &X, values: &mut Values) {
        let v = variables::vars();
        let (refs, omega, phis) = Self::reference(p, x);
        values.set_real(v.omega, omega);
        for j in 0..NJ {
            values.set_real(v.q_ref[j], refs[j].q);
            values.set_real(v.qd_ref[j], refs[j].qd);
            values.set_real(v.qdd_ref[j], refs[j].qdd);
            values.set_real(v.phi[j], phis[j]);
            values.set_real(v.rho[j], refs[j].rho);
            values.set_real(v.xi[j], refs[j].xi);
            values.set_real(v.e[j], x[ix(j, EE)]);
            values.set_real(v.t[j], x[ix(j, TT)]);
        }
    }
}

impl Model for Cpg {
    fn spec() -> &'static ModelSpec {
        variables::spec()
    }

    fn new(_env: &Env) -> ModelResult<Self> {
        Ok(Cpg { params: None, x: vec![0.0; NX] })
    }

    fn initialize(&mut self, values: &mut Values, _env: &Env, _log: &mut dyn Log) -> ModelResult {
        let p = Params::read(values, variables::vars(), variables::spec())?;
        self.x = Self::initial_state(&p).to_vec();
        self.params = Some(p);
        self.write_outputs(values)
    }

    /// No output depends directly on an input. Before initialization is complete, a read in
    /// Initialization Mode gets the initial outputs for the parameters set so far (invalid
    /// parameters are reported by fmi2ExitInitializationMode, not here).
    fn evaluate(&mut self, values: &mut Values, _log: &mut dyn Log) -> ModelResult {
        if self.params.is_none() {
            if let Ok(p) = Params::read(values, variables::vars(), variables::spec()) {
                Self::write(&p, &Self::initial_state(&p), values);
            }
        }
        Ok(())
    }

    /// A state from the importer: a finite state vector of the right length and, once
    /// initialized, the parameters its parameter values give.
    fn check_state(&self, values: &Values) -> Result<(), String> {
        if self.x.len() != NX {
            return Err(format!("the CPG state has {} entries, expected {NX}", self.x.len()));
        }
        if let Some(i) = self.x.iter().position(|x| !x.is_finite()) {
            return Err(format!("entry {i} of the CPG state is {}", self.x[i]));
        }
        match &self.params {
            Some(p) => p.check_against(values),
            None => Ok(()),
        }
    }

    fn do_step(&mut self, values: &mut Values, t: f64, h: f64, _log: &mut dyn Log) -> ModelResult {
        let v = variables::vars();
        let p = self.params()?;
        let mut held = Held { qd: [0.0; NJ], tau_h: [0.0; NJ] };
        for j in 0..NJ {
            held.qd[j] = values.real(v.qd[j]);
            held.tau_h[j] = dead_zone(-values.real(v.tau_int[j]), p.tau_dz[j]);
        }
        DT_INTERNAL.check_steps(p.dt, h)?;
        let (n, rest) = InternalStep::split_whole(h, p.dt);
        let mut stepper = Stepper::new(p, &held, &self.state()?);
        for _ in 0..n {
            stepper.step(p.dt);
        }
        if rest > 0.0 {
            stepper.step(rest);
        }
        let x = stepper.state();
        let mut bad: Vec<String> = Vec::new();
        for (i, xi) in x.iter().enumerate() {
            if !xi.is_finite() {
                let name = match i {
                    OM | OMD => "omega".to_string(),
                    _ => {
                        let q = ["phi", "rho", "rho", "xi", "xi", "E", "T"][(i - 2) % 7];
                        format!("{q}_{}", variables::JOINTS[(i - 2) / 7])
                    }
                };
                if !bad.contains(&name) {
                    bad.push(name);
                }
            }
        }
        if !bad.is_empty() {
            let what = bad.join(", ");
            // The state is left as it was at t, so the instance stays consistent.
            return Err(ModelError::error(format!(
                "the CPG state ({what}) would not be finite at t = {}: the inputs qd/tau_int \
                 held from t = {t} are too large",
                t + h
            )));
        }
        Self::write(p, &x, values);
        self.x = x.to_vec();
        Ok(())
    }
}
