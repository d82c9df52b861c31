//! The classic RK4 step of the CPG's state equation, laid out for speed.
//!
//! The model keeps its state joint by joint ([`crate::params::NX`] entries: omega, omega', then
//! per joint phi, z_rho, z_rho', z_xi, z_xi', E, T). Here the state is kind by kind (every
//! phi, then every z_rho, ...), so that each stage is a handful of loops over six contiguous
//! joints which the compiler vectorizes, with no copy of the whole state per stage and the
//! phase coupling visited only where a gain is non-zero. Every entry goes through exactly the
//! floating-point operations of the textbook form (`y = x + a k`, `x += h/6 (k1 + 2 k2 + 2 k3
//! + k4)`, the same sums in the same order), so the results are bit for bit those of
//! [`reference`], which the tests keep as the specification.

use crate::params::{law, Held, Params, NX};
use crate::variables::NJ;

// Offsets of the kinds in the kind-major layout.
const OM: usize = 0;
const OMD: usize = 1;
const PHI: usize = 2;
const ZR: usize = PHI + NJ;
const ZRD: usize = ZR + NJ;
const ZX: usize = ZRD + NJ;
const ZXD: usize = ZX + NJ;
const EE: usize = ZXD + NJ;
const TT: usize = EE + NJ;

type X = [f64; NX];

/// Where kind `k` (0 phi ... 6 T) of joint `j` lives in the model's joint-major layout.
fn joint_major(j: usize, k: usize) -> usize {
    2 + 7 * j + k
}

/// The integrator for one communication step: the parameters, the held inputs and the
/// non-zero phase couplings, with the state in the kind-major layout.
pub struct Stepper<'a> {
    p: &'a Params,
    /// (j, k, eta_jk, dphi_j - dphi_k) for every eta_jk != 0, j then k ascending.
    pairs: Vec<(usize, usize, f64, f64)>,
    x: X,
    /// The four stage derivatives. E' and T' do not depend on the state: they are written
    /// once, here, and [`deriv`] writes the other entries.
    k: [X; 4],
    /// The stage state.
    y: X,
    /// The step length of `inc` and, for it, the RK4 increment of E and T (constant rates).
    inc_h: f64,
    inc: [f64; 2 * NJ],
    /// When adapting without phase coupling (the default): omega and the barrier
    /// coordinates as lanes, which hold them instead of `x` ([`Stepper::step_laws`]).
    lanes: Option<Lanes3>,
}

impl<'a> Stepper<'a> {
    /// Starts from the model's state `x` (joint-major layout).
    pub fn new(p: &'a Params, u: &Held, x: &X) -> Stepper<'a> {
        let mut pairs = Vec::new();
        for j in 0..NJ {
            for k in 0..NJ {
                if p.coupling[j][k] != 0.0 {
                    pairs.push((j, k, p.coupling[j][k], p.dphi[j] - p.dphi[k]));
                }
            }
        }
        let mut fixed = [0.0; NX];
        for j in 0..NJ {
            fixed[EE + j] = u.tau_h[j] * u.qd[j];
            fixed[TT + j] = u.tau_h[j];
        }
        let (k, y, inc) = ([fixed; 4], [0.0; NX], [0.0; 2 * NJ]);
        let laws = p.adaptation && pairs.is_empty();
        let mut s = Stepper { p, pairs, x: [0.0; NX], k, y, inc_h: f64::NAN, inc, lanes: None };
        s.x[OM] = x[0];
        s.x[OMD] = x[1];
        for j in 0..NJ {
            for k in 0..7 {
                s.x[PHI + k * NJ + j] = x[joint_major(j, k)];
            }
        }
        s.lanes = laws.then(|| Lanes3::new(p, &s.x));
        s
    }

    /// The state in the model's joint-major layout.
    pub fn state(&self) -> X {
        let mut kinds = self.x;
        if let Some(l) = &self.lanes {
            l.store(&mut kinds);
        }
        let mut x = [0.0; NX];
        x[0] = kinds[OM];
        x[1] = kinds[OMD];
        for j in 0..NJ {
            for k in 0..7 {
                x[joint_major(j, k)] = kinds[PHI + k * NJ + j];
            }
        }
        x
    }

    /// `y = x + a k[s]` for the entries the right-hand side reads: omega, the barrier
    /// coordinates, E and T when adapting, the phases when a coupling reads them.
    fn stage(&mut self, a: f64, s: usize) {
        let (x, k, y) = (&self.x, &self.k[s], &mut self.y);
        if self.p.adaptation {
            y[OM] = x[OM] + a * k[OM];
            y[OMD] = x[OMD] + a * k[OMD];
            for i in ZR..NX {
                y[i] = x[i] + a * k[i];
            }
        }
        if !self.pairs.is_empty() {
            for i in PHI..ZR {
                y[i] = x[i] + a * k[i];
            }
        }
    }

    /// `n` RK4 steps of length `h`, then one of length `rest` if it is positive.
    pub fn run(&mut self, n: u64, h: f64, rest: f64) {
        if self.lanes.is_some() {
            return fmi2_export::simd::with_avx(RunLaws { s: self, n, h, rest });
        }
        for _ in 0..n {
            self.step(h);
        }
        if rest > 0.0 {
            self.step(rest);
        }
    }

    /// [`Stepper::run`] when adapting without phase coupling (`lanes` is set), inlined into
    /// each build of [`RunLaws`].
    #[inline(always)]
    pub(crate) fn run_laws(&mut self, n: u64, h: f64, rest: f64) {
        for _ in 0..n {
            self.step_laws(h);
        }
        if rest > 0.0 {
            self.step_laws(rest);
        }
    }

    /// One RK4 step of length `h`.
    pub fn step(&mut self, h: f64) {
        if self.lanes.is_some() {
            return self.step_laws(h);
        }
        let (p, pairs) = (self.p, &self.pairs);
        deriv(p, pairs, &self.x, &mut self.k[0]);
        self.stage(0.5 * h, 0);
        deriv(p, &self.pairs, &self.y, &mut self.k[1]);
        self.stage(0.5 * h, 1);
        deriv(p, &self.pairs, &self.y, &mut self.k[2]);
        self.stage(h, 2);
        deriv(p, &self.pairs, &self.y, &mut self.k[3]);
        let [k1, k2, k3, k4] = &self.k;
        let x = &mut self.x;
        let rk = |i: usize| h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        x[OM] += rk(OM);
        x[OMD] += rk(OMD);
        for i in ZR..EE {
            x[i] += rk(i);
        }
        if self.pairs.is_empty() {
            // Every phase has the rate omega at every stage, so the same increment.
            let d = rk(PHI);
            x[PHI..ZR].iter_mut().for_each(|v| *v += d);
        } else {
            for i in PHI..ZR {
                x[i] += rk(i);
            }
        }
        self.step_e_t(h);
    }

    /// E and T: their rates are the same at every stage, so their increment depends on h alone.
    #[inline(always)]
    fn step_e_t(&mut self, h: f64) {
        if self.inc_h.to_bits() != h.to_bits() {
            self.inc_h = h;
            let [k1, k2, k3, k4] = &self.k;
            for i in 0..2 * NJ {
                let e = EE + i;
                self.inc[i] = h / 6.0 * (k1[e] + 2.0 * k2[e] + 2.0 * k3[e] + k4[e]);
            }
        }
        for i in 0..2 * NJ {
            self.x[EE + i] += self.inc[i];
        }
    }
}

/// [`Stepper::run_laws`] as a kernel: in an AVX build when the processor has AVX, bit for bit
/// the SSE2 build.
pub(crate) struct RunLaws<'s, 'p> {
    pub(crate) s: &'s mut Stepper<'p>,
    pub(crate) n: u64,
    pub(crate) h: f64,
    pub(crate) rest: f64,
}

impl fmi2_export::simd::Kernel for RunLaws<'_, '_> {
    type Output = ();
    #[inline(always)]
    fn run(self) {
        self.s.run_laws(self.n, self.h, self.rest)
    }
}

/// Lanes of the barrier coordinates' laws stepped side by side: the six z_rho, then the six
/// z_xi (omega's law is stepped beside them, on its own).
const L: usize = 2 * NJ;
type Lanes = [f64; L];

/// The targets of the laws at one stage state: omega's and the barrier coordinates'.
#[derive(Clone, Copy)]
struct Targets {
    om: f64,
    z: Lanes,
}

impl Stepper<'_> {
    /// Each law's target at E, T of a stage state (`e` holds E then T).
    #[inline(always)]
    fn targets(&self, e: &[f64]) -> Targets {
        let p = self.p;
        let om = p.omega0 + (0..NJ).map(|k| p.psi[k] * e[k]).sum::<f64>();
        let mut z = [0.0; L];
        for j in 0..NJ {
            z[j] = p.a_rho[j] + p.lambda[j] * e[j];
            z[NJ + j] = p.a_xi[j] + p.beta[j] * e[NJ + j];
        }
        Targets { om, z }
    }

    /// The RK4 step when adapting without phase coupling. Then E' and T' are constant, so the
    /// stage states of E and T are x, x + h/2 k, x + h/2 k (the same: k2 = k1) and x + h k,
    /// known before the step; the targets of the laws follow from them, every law (omega,
    /// z_rho, z_xi) is an independent two-state RK4 of `law`, and every phase has the rate
    /// omega of the stage state. The operations on every entry are those of [`reference`].
    #[inline(always)]
    fn step_laws(&mut self, h: f64) {
        let a = 0.5 * h;
        let c = &self.k[0][EE..NX];
        let (mut e2, mut e4) = ([0.0; 2 * NJ], [0.0; 2 * NJ]);
        for i in 0..2 * NJ {
            e2[i] = self.x[EE + i] + a * c[i];
            e4[i] = self.x[EE + i] + h * c[i];
        }
        let t = [self.targets(&self.x[EE..NX]), self.targets(&e2), self.targets(&e4)];
        let Some(l) = self.lanes.as_mut() else { return };
        let om = rk4_law(l.og, [t[0].om, t[1].om, t[2].om], &mut l.oq, &mut l.oqd, h);
        // Each lane's whole step in registers, lane after lane (the lanes of a vector at once).
        for i in 0..L {
            let ti = [t[0].z[i], t[1].z[i], t[2].z[i]];
            rk4_law(l.g[i], ti, &mut l.q[i], &mut l.qd[i], h);
        }
        let d = h / 6.0 * (om[0] + 2.0 * om[1] + 2.0 * om[2] + om[3]);
        self.x[PHI..ZR].iter_mut().for_each(|v| *v += d);
        self.step_e_t(h);
    }
}

/// The laws: omega's gain, value and rate, and the barrier coordinates' as lanes.
#[derive(Clone, Copy)]
struct Lanes3 {
    og: f64,
    oq: f64,
    oqd: f64,
    g: Lanes,
    q: Lanes,
    qd: Lanes,
}

impl Lanes3 {
    /// The omega and barrier-coordinate entries of the kind-major state `x` as lanes.
    fn new(p: &Params, x: &X) -> Lanes3 {
        let (og, oq, oqd) = (p.gamma_omega, x[OM], x[OMD]);
        let mut l = Lanes3 { og, oq, oqd, g: [0.0; L], q: [0.0; L], qd: [0.0; L] };
        for j in 0..NJ {
            (l.g[j], l.q[j], l.qd[j]) = (p.gamma_rho, x[ZR + j], x[ZRD + j]);
            let i = NJ + j;
            (l.g[i], l.q[i], l.qd[i]) = (p.gamma_xi, x[ZX + j], x[ZXD + j]);
        }
        l
    }

    /// Writes the lanes back into the kind-major state `x`.
    fn store(&self, x: &mut X) {
        (x[OM], x[OMD]) = (self.oq, self.oqd);
        for j in 0..NJ {
            (x[ZR + j], x[ZRD + j]) = (self.q[j], self.qd[j]);
            (x[ZX + j], x[ZXD + j]) = (self.q[NJ + j], self.qd[NJ + j]);
        }
    }
}

/// One RK4 step of the law `q'' = law(g, target, q, q')`, the targets at the stage states
/// given (`t[0]` first, `t[1]` second and third, `t[2]` fourth); returns q at the four stage
/// states. The stage rates are summed as they come, `((k1 + 2 k2) + 2 k3) + k4`, the order of
/// the textbook sum.
#[inline(always)]
fn rk4_law(g: f64, t: [f64; 3], q: &mut f64, qd: &mut f64, h: f64) -> [f64; 4] {
    let a = 0.5 * h;
    let (q0, qd0) = (*q, *qd);
    let (k1, kd1) = (qd0, law(g, t[0], q0, qd0));
    let (y2, yd2) = (q0 + a * k1, qd0 + a * kd1);
    let (k2, kd2) = (yd2, law(g, t[1], y2, yd2));
    let (y3, yd3) = (q0 + a * k2, qd0 + a * kd2);
    let (k3, kd3) = (yd3, law(g, t[1], y3, yd3));
    let (y4, yd4) = (q0 + h * k3, qd0 + h * kd3);
    let (k4, kd4) = (yd4, law(g, t[2], y4, yd4));
    *q = q0 + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    *qd = qd0 + h / 6.0 * (kd1 + 2.0 * kd2 + 2.0 * kd3 + kd4);
    [q0, y2, y3, y4]
}

/// The right-hand side at `x` into `dx` (kind-major), but E' and T', which `dx` holds.
fn deriv(p: &Params, pairs: &[(usize, usize, f64, f64)], x: &X, dx: &mut X) {
    let omega = if p.adaptation {
        let target = p.omega0 + (0..NJ).map(|k| p.psi[k] * x[EE + k]).sum::<f64>();
        dx[OM] = x[OMD];
        dx[OMD] = law(p.gamma_omega, target, x[OM], x[OMD]);
        x[OM]
    } else {
        p.omega0
    };
    dx[PHI..ZR].fill(omega);
    for &(j, k, eta, dphi) in pairs {
        dx[PHI + j] += eta * (x[PHI + j] - x[PHI + k] - dphi).sin();
    }
    if p.adaptation {
        for j in 0..NJ {
            dx[ZR + j] = x[ZRD + j];
            let target = p.a_rho[j] + p.lambda[j] * x[EE + j];
            dx[ZRD + j] = law(p.gamma_rho, target, x[ZR + j], x[ZRD + j]);
            dx[ZX + j] = x[ZXD + j];
            let target = p.a_xi[j] + p.beta[j] * x[TT + j];
            dx[ZXD + j] = law(p.gamma_xi, target, x[ZX + j], x[ZXD + j]);
        }
    }
}

/// The state equation and RK4 step as first written (joint-major, one whole-state copy per
/// stage): the specification [`Stepper`] must reproduce bit for bit.
#[cfg(test)]
pub mod reference {
    use super::{law, Held, Params, NJ, NX, X};
    use crate::model::Cpg;
    use crate::params::{ix, EE, PHI, TT, ZR, ZRD, ZX, ZXD};

    fn deriv(p: &Params, x: &X, u: &Held) -> X {
        let mut dx = [0.0; NX];
        let omega = if p.adaptation {
            let target = p.omega0 + (0..NJ).map(|k| p.psi[k] * x[ix(k, EE)]).sum::<f64>();
            dx[0] = x[1];
            dx[1] = law(p.gamma_omega, target, x[0], x[1]);
            x[0]
        } else {
            p.omega0
        };
        let rates = Cpg::phase_rates(p, x, omega);
        for j in 0..NJ {
            dx[ix(j, PHI)] = rates[j];
            if p.adaptation {
                let (e, t) = (x[ix(j, EE)], x[ix(j, TT)]);
                dx[ix(j, ZR)] = x[ix(j, ZRD)];
                dx[ix(j, ZRD)] =
                    law(p.gamma_rho, p.a_rho[j] + p.lambda[j] * e, x[ix(j, ZR)], x[ix(j, ZRD)]);
                dx[ix(j, ZX)] = x[ix(j, ZXD)];
                dx[ix(j, ZXD)] =
                    law(p.gamma_xi, p.a_xi[j] + p.beta[j] * t, x[ix(j, ZX)], x[ix(j, ZXD)]);
            }
            dx[ix(j, EE)] = u.tau_h[j] * u.qd[j];
            dx[ix(j, TT)] = u.tau_h[j];
        }
        dx
    }

    pub fn rk4(p: &Params, x: &mut X, u: &Held, h: f64) {
        let axpy = |x: &X, a: f64, k: &X| {
            let mut y = *x;
            for i in 0..NX {
                y[i] += a * k[i];
            }
            y
        };
        let k1 = deriv(p, x, u);
        let k2 = deriv(p, &axpy(x, 0.5 * h, &k1), u);
        let k3 = deriv(p, &axpy(x, 0.5 * h, &k2), u);
        let k4 = deriv(p, &axpy(x, h, &k3), u);
        for i in 0..NX {
            x[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::variables;
    use fmi2_export::Values;

    /// A small deterministic generator (no dependency) for states, inputs and gains.
    struct Lcg(u64);
    impl Lcg {
        fn next(&mut self) -> f64 {
            self.0 = self.0.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (self.0 >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
        }
    }

    fn params(adaptation: bool, coupled: bool, rng: &mut Lcg) -> Params {
        let spec = variables::spec();
        let values = Values::from_spec(spec);
        let mut p = Params::read(&values, &variables::vars().params, spec).unwrap();
        p.adaptation = adaptation;
        for j in 0..NJ {
            p.psi[j] = 0.2 * rng.next();
            for k in 0..NJ {
                p.coupling[j][k] = if coupled && (j + k) % 3 == 0 { rng.next() } else { 0.0 };
            }
        }
        p
    }

    /// A random state and held inputs.
    fn start(rng: &mut Lcg) -> (X, Held) {
        let mut x = [0.0; NX];
        x.iter_mut().for_each(|v| *v = 3.0 * rng.next());
        let u = Held {
            qd: [0.0; NJ].map(|_| 2.0 * rng.next()),
            tau_h: [0.0; NJ].map(|_| 20.0 * rng.next()),
        };
        (x, u)
    }

    /// `run` (on this processor the AVX build when it has AVX) against the SSE2 build (the
    /// build for every x86-64), with a short last step, adapting without coupling; the
    /// reference test covers the step itself.
    #[test]
    fn the_avx_build_is_the_sse2_build_bit_for_bit() {
        let mut rng = Lcg(11);
        let p = params(true, false, &mut rng);
        for case in 0..20 {
            let (x, u) = start(&mut rng);
            let (n, h, rest) = (37 + case, 1e-3 * (1.0 + rng.next().abs()), 2.3e-4);
            let (mut run, mut steps) = (Stepper::new(&p, &u, &x), Stepper::new(&p, &u, &x));
            run.run(n, h, rest);
            let s = &mut steps;
            fmi2_export::simd::without_avx(RunLaws { s, n, h, rest });
            let (a, b) = (run.state(), steps.state());
            for i in 0..NX {
                assert_eq!(a[i].to_bits(), b[i].to_bits(), "case {case} entry {i}");
            }
        }
    }

    #[test]
    fn the_fast_step_is_the_reference_step_bit_for_bit() {
        let mut rng = Lcg(7);
        for case in 0..4 {
            let p = params(case & 1 == 0, case & 2 == 0, &mut rng);
            for _ in 0..50 {
                let (mut x, u) = start(&mut rng);
                let mut fast = Stepper::new(&p, &u, &x);
                for h in [1e-3, 1e-3, 3.7e-4, 0.02] {
                    reference::rk4(&p, &mut x, &u, h);
                    fast.step(h);
                    let got = fast.state();
                    for i in 0..NX {
                        assert_eq!(got[i].to_bits(), x[i].to_bits(), "case {case} entry {i}");
                    }
                }
            }
        }
    }
}
