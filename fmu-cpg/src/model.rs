//! The adaptive CPG (paper eqs. 4-9) as a state vector integrated by classic RK4 at a fixed
//! internal step inside `do_step`, inputs held over the communication step.

use fmi2_export::{Env, InternalStep, Log, Model, ModelError, ModelResult, ModelSpec, Values, Vr};
use serde::{Deserialize, Serialize};

use crate::barrier::Mapped;
use crate::rk4::Stepper;
use crate::variables::{self, Inputs, Outputs, NJ, S};

pub use crate::params::*;

/// The CPG model: parameters (fixed after initialization) and the integrator state.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Cpg {
    pub params: Option<Params>,
    /// The state vector (length NX); a Vec because serde has no impls for arrays this long.
    pub x: Vec<f64>,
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
                let eta = p.coupling[j][k];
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
                let eta = p.coupling[j][k];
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
        let phis: [f64; NJ] = std::array::from_fn(|j| x[ix(j, PHI)]);
        let trig = harmonics(&phis);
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
            // F, F', F'' of the Fourier sum at phi.
            let (mut f, mut f1, mut f2) = (0.0, 0.0, 0.0);
            for l in 0..S {
                let lf = (l + 1) as f64;
                let (sn, cs) = trig[j][l];
                let (c, d) = (p.fourier[j].c[l], p.fourier[j].d[l]);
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
        let (refs, omega, phi) = Self::reference(p, x);
        let outputs = Outputs {
            q_ref: refs.map(|r| r.q),
            qd_ref: refs.map(|r| r.qd),
            qdd_ref: refs.map(|r| r.qdd),
            omega,
            phi,
            rho: refs.map(|r| r.rho),
            xi: refs.map(|r| r.xi),
            e: std::array::from_fn(|j| x[ix(j, EE)]),
            t: std::array::from_fn(|j| x[ix(j, TT)]),
        };
        outputs.write(values, &variables::vars().outputs);
    }

    /// The output that shows state entry `i` (for messages).
    fn state_output(i: usize) -> Vr {
        let o = &variables::vars().outputs;
        if i < 2 {
            return o.omega;
        }
        let j = (i - 2) / 7;
        [o.phi[j], o.rho[j], o.rho[j], o.xi[j], o.xi[j], o.e[j], o.t[j]][(i - 2) % 7]
    }
}

/// sin and cos of l phi_j, l = 1 ..= S, for every joint; joints whose phases are equal bit for
/// bit (without phase coupling, the three joints of a leg) share one evaluation.
fn harmonics(phis: &[f64; NJ]) -> [[(f64, f64); S]; NJ] {
    let mut out = [[(0.0, 0.0); S]; NJ];
    for j in 0..NJ {
        match (0..j).find(|&k| phis[k].to_bits() == phis[j].to_bits()) {
            Some(k) => out[j] = out[k],
            None => {
                for (l, v) in out[j].iter_mut().enumerate() {
                    *v = (((l + 1) as f64) * phis[j]).sin_cos();
                }
            }
        }
    }
    out
}

impl Model for Cpg {
    fn spec() -> &'static ModelSpec {
        variables::spec()
    }

    fn new(_env: &Env) -> ModelResult<Self> {
        Ok(Cpg { params: None, x: vec![0.0; NX] })
    }

    fn initialize(&mut self, values: &mut Values, _env: &Env, _log: &mut dyn Log) -> ModelResult {
        let p = Params::read(values, &variables::vars().params, variables::spec())?;
        self.x = Self::initial_state(&p).to_vec();
        self.params = Some(p);
        self.write_outputs(values)
    }

    /// No output depends directly on an input. Before initialization is complete, a read in
    /// Initialization Mode gets the initial outputs for the parameters set so far (invalid
    /// parameters are reported by fmi2ExitInitializationMode, not here).
    fn evaluate(&mut self, values: &mut Values, _log: &mut dyn Log) -> ModelResult {
        if self.params.is_none() {
            if let Ok(p) = Params::read(values, &variables::vars().params, variables::spec()) {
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
        let p = self.params()?;
        let u = Inputs::read(values, &variables::vars().inputs);
        let held = Held {
            qd: u.qd,
            tau_h: std::array::from_fn(|j| dead_zone(-u.tau_int[j], p.tau_dz[j])),
        };
        DT_INTERNAL.check_steps(p.dt_internal, h)?;
        let (n, rest) = InternalStep::split_whole(h, p.dt_internal);
        let mut stepper = Stepper::new(p, &held, &self.state()?);
        stepper.run(n, p.dt_internal, rest);
        let x = stepper.state();
        let mut bad: Vec<&str> = Vec::new();
        for (i, xi) in x.iter().enumerate() {
            if !xi.is_finite() {
                let name =
                    variables::spec().variables[Self::state_output(i) as usize].name.as_str();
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
