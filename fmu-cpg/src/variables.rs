//! The variable table of the CPG FMU: the single hand-written description of its interface.
//! Value references, modelDescription.xml and the documentation page all derive from it.

use fmi2_export::{InternalStep, ModelInfo, ModelSpec, SpecBuilder, Value, Vr};

use crate::fourier;

/// Bounds of the internal RK4 step: at most a million steps (about a second of work) per
/// doStep, so 1 ms covers communication steps up to 1000 s and 1 µs up to 1 s.
pub const DT_INTERNAL: InternalStep =
    InternalStep { parameter: "dt_internal", min: 1e-6, max: 1.0, max_per_do_step: 1_000_000 };

pub use exo_conventions::JOINTS;

/// Default sensitivity of omega to each joint's interaction energy (eq. 6), rad/(s.J). The leg's
/// passive energy exchange sums to about zero over a stride, so omega has little to follow;
/// Sharifi et al.'s transcribed 0.141 drives omega to about 7 rad/s with a passive human.
pub const PSI: f64 = 0.0005;
/// Default sensitivity of rho to the interaction energy (eq. 7) for hip, knee, ankle, 1/J. The
/// knees keep the transcribed 0.056; at the hips the passive hip-to-knee energy flow drives rho
/// past its barrier threshold within 6 s at 0.056, so 0.005 there.
pub const LAMBDA: [f64; 3] = [0.005, 0.056, 0.056];
/// Default sensitivity of xi to the interaction torque (eq. 8) for hip, knee, ankle,
/// rad/(N.m.s): 0.022 1/s divided by the passive leg's gravitational stiffness at the mean
/// posture (hip 46, knee 10.6, ankle 0.47 N.m/rad), a loop time constant of about 45 s.
/// The transcribed beta = 2 makes xi bang between its barriers within every stride.
pub const BETA: [f64; 3] = [0.0005, 0.002, 0.047];
/// Number of joints.
pub const NJ: usize = 6;
/// Number of harmonics S of eq. 9.
pub const S: usize = fourier::HARMONICS;

/// Nominal stride frequency of the paper: 0.2 Hz.
pub const OMEGA0_DEFAULT: f64 = 2.0 * std::f64::consts::PI * 0.2;
/// Default dead-zone threshold of the interaction torque (N·m). Ten times the Exo-H3's torque
/// resolution (0.1 N·m) and about a tenth of the RMS interaction torque of the paper's Table I.
pub const TAU_DZ_DEFAULT: f64 = 1.0;

fn deg(x: f64) -> f64 {
    x.to_radians()
}

/// Default initial phase of joint `j`: phi = 0 is the joint's own leg's heel strike; the right
/// leg starts at right heel strike (the first sample of Winter's cycle) and the left leg half a
/// stride behind, which is where Winter's left leg is at right heel strike.
pub fn phi0_default(j: usize) -> f64 {
    if j < 3 {
        0.0
    } else {
        std::f64::consts::PI
    }
}

/// Value references of every variable, grouped for the model.
#[derive(Debug)]
pub struct Vars {
    pub q: [Vr; NJ],
    pub qd: [Vr; NJ],
    pub tau_int: [Vr; NJ],

    pub q_ref: [Vr; NJ],
    pub qd_ref: [Vr; NJ],
    pub qdd_ref: [Vr; NJ],
    pub omega: Vr,
    pub phi: [Vr; NJ],
    pub rho: [Vr; NJ],
    pub xi: [Vr; NJ],
    pub e: [Vr; NJ],
    pub t: [Vr; NJ],

    pub adaptation: Vr,
    pub omega0: Vr,
    pub gamma_omega: Vr,
    pub gamma_rho: Vr,
    pub gamma_xi: Vr,
    pub psi: [Vr; NJ],
    pub lambda: [Vr; NJ],
    pub beta: [Vr; NJ],
    pub a_rho: [Vr; NJ],
    pub a_xi: [Vr; NJ],
    pub tau_dz: [Vr; NJ],
    pub phi0: [Vr; NJ],
    pub dphi: [Vr; NJ],
    /// eta[j][k], j != k; the diagonal is `None`.
    pub eta: [[Option<Vr>; NJ]; NJ],
    pub rho_th_hi: Vr,
    pub rho_max: Vr,
    pub k_rho_hi: Vr,
    pub rho_th_lo: Vr,
    pub rho_min: Vr,
    pub k_rho_lo: Vr,
    pub xi_th: Vr,
    pub xi_dev_max: Vr,
    pub k_xi_hi: Vr,
    pub k_xi_lo: Vr,
    pub c: [[Vr; S]; NJ],
    pub d: [[Vr; S]; NJ],
    pub dt_internal: Vr,
}

/// The documentation paragraphs (ModelInfo.documentation → documentation/index.html).
pub fn documentation() -> Vec<String> {
    [doc_interaction().as_slice(), &doc_adaptation(), &doc_reference(), &doc_integration()]
        .concat()
        .iter()
        .map(|s| s.to_string())
        .collect()
}

/// The CPG and its interface, and the interaction metrics E and T (eqs. 4, 5).
fn doc_interaction() -> [&'static str; 2] {
    [
        "The adaptive Central Pattern Generator (CPG) of the exo-cosim platform: the high-level gait \
           controller of the paper (section II-C, eqs. 4-9), after Sharifi et al. (IEEE RA-L 2021). It \
           generates a joint reference q_ref for the six sagittal joints r_hip r_knee r_ankle l_hip \
           l_knee l_ankle (rad; hip and knee flexion and ankle dorsiflexion positive), with its exact \
           first and second time derivatives qd_ref and qdd_ref for velocity and acceleration \
           feed-forward, and adapts frequency, amplitude and offset to the interaction torque.",
        "Interaction metrics (eqs. 4, 5). The input tau_int_<j> is the torque the exoskeleton applies \
           to the human (for a passive human: the human's inverse-dynamics torque). The CPG works with \
           the human's torque on the exoskeleton, tau_h = -tau_int (Sharifi's tau_HRI), through a \
           continuous dead zone dz(tau) = sign(tau) max(|tau| - tau_dz_<j>, 0): E_<j> = integral of \
           dz(tau_h) qd_<j> dt (J; positive when the human pushes along the motion) and T_<j> = integral \
           of dz(tau_h) dt (N.m.s; positive when the human pushes towards flexion). Torques inside the \
           dead zone leave E and T unchanged; outside it, the threshold is subtracted, so E and T are \
           continuous in tau. The input q_<j> is part of the interface (the exoskeleton's measured \
           angle) but does not enter eqs. 4-9.",
    ]
}

/// The adaptation laws (eqs. 6-8) and the barriers that bound rho and xi.
fn doc_adaptation() -> [&'static str; 2] {
    [
        "Adaptation laws (eqs. 6-8). Each is the critically damped second-order law \
           x'' = gamma ((gamma/4)(target - x) - x'), a double pole at -gamma/2 (no overshoot; 95 % of a \
           step in 4.74/(gamma/2) = 0.43 s at gamma = 22): omega with target Omega0 + sum_k psi_k E_k (one \
           frequency shared by all joints, not bounded, as in the paper); rho_j with target \
           A_rho_j + lambda_j E_j; xi_j with target A_xi_j + beta_j T_j. Sign convention, checked by \
           effect in the tests: with positive sensitivities the gait yields to the human. A sustained \
           tau_int > 0 (the exoskeleton pushing the human towards flexion, i.e. the human resisting \
           flexion) lowers xi; a human pushing towards flexion (tau_int < 0) raises it, so the reference \
           moves to where the human is and |tau_int| falls. Positive human power (pushing along the \
           motion) raises omega and rho. Against a human that holds a posture through an interaction \
           stiffness K, the offset loop s (s + gamma/2)^2 + (gamma/2)^2 beta K is stable only for \
           beta K < gamma_xi (K < 11 N.m/rad with the defaults); stiffer coupling makes xi oscillate \
           within its barriers. The phases follow phi_j' = omega + sum_k eta_j_k sin(phi_j - phi_k - dphi_jk) \
           with dphi_jk = dphi_j - dphi_k (desired phase offsets, default 0 for the right joints and pi \
           for the left ones); eta_j_k < 0 pulls the phase differences to dphi_jk (with eta > 0 that \
           equilibrium is unstable), the default eta = 0 leaves the phases uncoupled.",
        "Barriers. B_rho and B_xi are logarithmic barriers. The paper's eqs. 7 and 8 print them outside \
           the bracket; exo-cosim adds them to the target. For the upper side with threshold x_th, bound \
           x_max, gain k, w = x_max - x_th and s = (x - x_th)/w: B(x) = 0 for x <= x_th and \
           B(x) = k (ln((x_max - x)/w) + s + s^2/2) for x_th < x < x_max. That is the log barrier \
           k ln((x_max - x)/w) plus the two Taylor terms that make it twice continuously differentiable \
           at the threshold, so qd_ref and qdd_ref stay continuous; it tends to -infinity at the bound. \
           The lower side mirrors it. A log barrier in the target of a second-order law does not by \
           itself keep the state inside: its potential is finite at the bound, so enough forcing or \
           speed carries the state across, and a fixed-step integrator can step across anyway. exo-cosim \
           therefore realises the law in the barrier coordinate z = x - B(x): \
           z'' = gamma ((gamma/4)(target - z) - z'). z is x itself between the thresholds, and x -> z is \
           a strictly increasing map of (x_min, x_max) onto all reals. The model integrates z (a linear, \
           stable law, not stiff) and outputs x as the inverse map of z, with x' and x'' from the chain \
           rule. Hence x stays strictly inside (x_min, x_max) for every finite forcing and every step \
           size, by construction: the bound cannot be crossed, and in floating point x is clamped at \
           least one ulp inside. Steady states are those of the target form, x = target + B(x); between \
           the thresholds the law is exactly the paper's. Defaults: rho thresholds 0.9 / 1.1, bounds \
           0.8 / 1.2, gains 1.6 (the upper side from a third-party transcription of Sharifi's code, \
           unverified; the lower side mirrors it, because rho <= 0 would invert the gait); xi thresholds \
           A_xi_j -/+ 5 deg, bounds A_xi_j -/+ 8 deg, gains 5 rad.",
    ]
}

/// The reference (eq. 9) with its default coefficients, and the adaptation defaults.
fn doc_reference() -> [&'static str; 2] {
    [
        "Reference (eq. 9): q_ref_j = xi_j + rho_j sum_{l=1..6} (c_j_l cos(l phi_j) + d_j_l sin(l phi_j)). \
           qd_ref and qdd_ref are its analytic time derivatives including the rho', xi' (states of the \
           second-order laws), rho'', xi'', phi' and phi'' (from omega' and the coupling) terms. The \
           default coefficients are a 6-harmonic least-squares fit (scripts/fit_fourier.py) of D. A. \
           Winter's normal-cadence angles (one stride from right heel strike, 2 % steps), fitted on the 50 \
           periodic samples 0..98 %: RMS error 0.07 deg hip, 0.22 deg knee, 0.33 deg ankle (0.07, 0.25, \
           0.36 deg including the 100 % sample, where the recorded stride does not close exactly). \
           phi = 2 pi times the fraction of the stride since the leg's own heel strike, so Winter's percentage \
           p maps to phi = 2 pi p/100; the left leg uses the right \
           leg's coefficients half a period apart. Default initial phases: right joints 0 (the run starts \
           at right heel strike), left joints pi. A_xi_j defaults to the cycle mean of the data and \
           A_rho_j to 1 (the coefficients carry the amplitude).",
        "Parameter adaptation = false holds omega = Omega0, rho = A_rho, xi = A_xi (the paper's run \
           before adaptive feedback is enabled); the phases still advance and E, T still integrate and \
           are output. Defaults: Omega0 = 2 pi 0.2 rad/s (the paper); gamma_omega = gamma_rho = gamma_xi = \
           22 1/s; adaptation gains sized to the interaction torque of a passive human leg: psi = \
           0.0005 rad/(s.J) at every joint, lambda = 0.005 (hips), 0.056 (knees, ankles) 1/J, beta = \
           0.0005 (hips), 0.002 (knees), 0.047 (ankles) rad/(N.m.s). Sharifi et al.'s gains as a \
           third party transcribed them (unverified) are psi = 0.141, lambda = 0.056, beta = 2: a \
           user can set them, but with a passive human they run away (omega to about 7 rad/s, xi \
           between its barriers within every stride), because the laws integrate the leg's \
           gravitational moment, which oscillates at the stride (fmu-cpg/README.md); dead-zone thresholds 1 N.m (exo-cosim's choice: ten times the \
           Exo-H3's 0.1 N.m torque resolution).",
    ]
}

/// The internal Runge-Kutta steps and how a communication step is split.
fn doc_integration() -> [&'static str; 1] {
    [
        "Integration: the state (omega, omega', and per joint phi, the barrier coordinates of rho and \
           xi and their rates, E, T) is advanced by classic 4th-order Runge-Kutta with the fixed internal \
           step dt_internal (default 1 ms), inputs held over the communication step. A communication \
           step h is split into round(h/dt_internal) full steps when h is a multiple of dt_internal to \
           within 1e-9 dt_internal, otherwise into floor(h/dt_internal) full steps and one shorter final \
           step. So every communication grid that is a multiple of dt_internal (one step of 0.1 s or a \
           hundred of 1 ms) takes the same internal steps and gives bit-identical results with equal \
           inputs. dt_internal lies in 1 us ..= 1 s, and a doStep that would need more than a million \
           internal steps is refused with fmi2Error before any work. Outputs have no direct feedthrough: \
           they are functions of the state.",
    ]
}

fn info() -> ModelInfo {
    ModelInfo {
        model_name: "cpg".to_string(),
        model_identifier: "cpg".to_string(),
        description: "Adaptive central pattern generator: gait reference with exact derivatives, \
                      adapting frequency, amplitude and offset to the interaction torque"
            .to_string(),
        author: "exo-cosim".to_string(),
        version: env!("CARGO_PKG_VERSION").to_string(),
        needs_resources: false,
        default_start: 0.0,
        default_stop: 20.0,
        default_step: 0.1,
        documentation: documentation(),
    }
}

/// One variable per joint: `f(builder, joint index, joint name)`, in the order of [`JOINTS`].
fn each(b: &mut SpecBuilder, mut f: impl FnMut(&mut SpecBuilder, usize, &str) -> Vr) -> [Vr; NJ] {
    let mut out = [0; NJ];
    for (j, name) in JOINTS.iter().enumerate() {
        out[j] = f(b, j, name);
    }
    out
}

/// The inputs: measured angle, velocity and interaction torque per joint.
struct Inputs {
    q: [Vr; NJ],
    qd: [Vr; NJ],
    tau_int: [Vr; NJ],
}

fn inputs(b: &mut SpecBuilder) -> Inputs {
    let r = Value::Real;
    let q = each(b, |b, _, j| {
        b.input(
            &format!("q_{j}"),
            r(0.0),
            &format!("Measured joint angle at {j} (not used by eqs. 4-9)"),
        )
        .unit("rad")
        .vr()
    });
    let qd = each(b, |b, _, j| {
        b.input(&format!("qd_{j}"), r(0.0), &format!("Measured joint velocity at {j}, in eq. 4"))
            .unit("rad/s")
            .vr()
    });
    let tau_int = each(b, |b, _, j| {
        b.input(
            &format!("tau_int_{j}"),
            r(0.0),
            &format!("Interaction torque the exoskeleton applies to the human at {j}"),
        )
        .unit("N.m")
        .vr()
    });
    Inputs { q, qd, tau_int }
}

/// The reference outputs of eq. 9 and their exact derivatives.
struct References {
    q_ref: [Vr; NJ],
    qd_ref: [Vr; NJ],
    qdd_ref: [Vr; NJ],
}

fn references(b: &mut SpecBuilder) -> References {
    let r = Value::Real;
    let q_ref = each(b, |b, _, j| {
        b.output(&format!("q_ref_{j}"), r(0.0), &format!("Reference joint angle at {j} (eq. 9)"))
            .unit("rad")
            .vr()
    });
    let qd_ref = each(b, |b, _, j| {
        b.output(&format!("qd_ref_{j}"), r(0.0), &format!("Exact time derivative of q_ref_{j}"))
            .unit("rad/s")
            .vr()
    });
    let qdd_ref = each(b, |b, _, j| {
        b.output(
            &format!("qdd_ref_{j}"),
            r(0.0),
            &format!("Exact second time derivative of q_ref_{j}"),
        )
        .unit("rad/s2")
        .vr()
    });
    References { q_ref, qd_ref, qdd_ref }
}

/// The state outputs: frequency, phases, amplitude and offset scales.
struct States {
    omega: Vr,
    phi: [Vr; NJ],
    rho: [Vr; NJ],
    xi: [Vr; NJ],
}

fn states(b: &mut SpecBuilder) -> States {
    let r = Value::Real;
    let omega = b
        .output("omega", r(OMEGA0_DEFAULT), "Shared locomotion frequency (eq. 6)")
        .unit("rad/s")
        .vr();
    let phi = each(b, |b, _, j| {
        b.output(&format!("phi_{j}"), r(0.0), &format!("Phase of {j}, unwrapped; 0 at heel strike"))
            .unit("rad")
            .vr()
    });
    let rho = each(b, |b, _, j| {
        b.output(&format!("rho_{j}"), r(1.0), &format!("Amplitude scale of {j} (eq. 7)"))
            .unit("1")
            .vr()
    });
    let xi = each(b, |b, _, j| {
        b.output(
            &format!("xi_{j}"),
            r(0.0),
            &format!("Offset (equilibrium position) of {j} (eq. 8)"),
        )
        .unit("rad")
        .vr()
    });
    States { omega, phi, rho, xi }
}

/// The interaction metrics of eqs. 4 and 5, as outputs: (E, T).
fn metrics(b: &mut SpecBuilder) -> ([Vr; NJ], [Vr; NJ]) {
    let r = Value::Real;
    let e = each(b, |b, _, j| {
        b.output(
            &format!("E_{j}"),
            r(0.0),
            &format!(
                "Interaction energy at {j} (eq. 4): work of the dead-zoned human torque -tau_int"
            ),
        )
        .unit("J")
        .vr()
    });
    let t = each(b, |b, _, j| {
        b.output(
            &format!("T_{j}"),
            r(0.0),
            &format!("Time integral of the dead-zoned human torque -tau_int at {j} (eq. 5)"),
        )
        .unit("N.m.s")
        .vr()
    });
    (e, t)
}

/// The adaptation switch, nominal frequency and convergence gains of eqs. 6-8.
struct Gains {
    adaptation: Vr,
    omega0: Vr,
    gamma_omega: Vr,
    gamma_rho: Vr,
    gamma_xi: Vr,
}

fn gains(b: &mut SpecBuilder) -> Gains {
    let r = Value::Real;
    let adaptation = b
        .parameter(
            "adaptation",
            Value::Boolean(true),
            "true: eqs. 4-8 adapt omega, rho, xi; false: they are held at Omega0, A_rho, A_xi",
        )
        .vr();
    let omega0 = b
        .parameter("Omega0", r(OMEGA0_DEFAULT), "Nominal locomotion frequency (0.2 Hz stride)")
        .unit("rad/s")
        .vr();
    let gamma_omega = b
        .parameter(
            "gamma_omega",
            r(22.0),
            "Convergence gain of the frequency law (double pole at -gamma/2)",
        )
        .unit("1/s")
        .min(POSITIVE_GAIN)
        .vr();
    let gamma_rho = b
        .parameter("gamma_rho", r(22.0), "Convergence gain of the amplitude laws")
        .unit("1/s")
        .min(POSITIVE_GAIN)
        .vr();
    let gamma_xi = b
        .parameter("gamma_xi", r(22.0), "Convergence gain of the offset laws")
        .unit("1/s")
        .min(POSITIVE_GAIN)
        .vr();
    Gains { adaptation, omega0, gamma_omega, gamma_rho, gamma_xi }
}

/// The sensitivities of frequency, amplitude and offset to E and T (eqs. 6-8).
struct Sensitivities {
    psi: [Vr; NJ],
    lambda: [Vr; NJ],
    beta: [Vr; NJ],
}

fn sensitivities(b: &mut SpecBuilder) -> Sensitivities {
    let r = Value::Real;
    let psi = each(b, |b, _, j| {
        b.parameter(&format!("psi_{j}"), r(PSI), &format!("Sensitivity of omega to E_{j} (eq. 6)"))
            .unit("rad/(s.J)")
            .vr()
    });
    let lambda = each(b, |b, k, j| {
        b.parameter(
            &format!("lambda_{j}"),
            r(LAMBDA[k % 3]),
            &format!("Sensitivity of rho_{j} to E_{j} (eq. 7)"),
        )
        .unit("1/J")
        .vr()
    });
    let beta = each(b, |b, k, j| {
        b.parameter(
            &format!("beta_{j}"),
            r(BETA[k % 3]),
            &format!("Sensitivity of xi_{j} to T_{j} (eq. 8)"),
        )
        .unit("rad/(N.m.s)")
        .vr()
    });
    Sensitivities { psi, lambda, beta }
}

/// The nominal amplitude and offset of each joint and its dead-zone threshold.
struct Nominal {
    a_rho: [Vr; NJ],
    a_xi: [Vr; NJ],
    tau_dz: [Vr; NJ],
}

fn nominal(b: &mut SpecBuilder) -> Nominal {
    let r = Value::Real;
    let a_rho = each(b, |b, _, j| {
        b.parameter(&format!("A_rho_{j}"), r(1.0), &format!("Nominal amplitude scale of {j}"))
            .unit("1")
            .vr()
    });
    let a_xi = each(b, |b, k, j| {
        b.parameter(
            &format!("A_xi_{j}"),
            r(fourier::XI0[k % 3]),
            &format!("Nominal offset of {j} (default: cycle mean of Winter's data)"),
        )
        .unit("rad")
        .vr()
    });
    let tau_dz = each(b, |b, _, j| {
        b.parameter(
            &format!("tau_dz_{j}"),
            r(TAU_DZ_DEFAULT),
            &format!("Dead-zone threshold of the interaction torque at {j}"),
        )
        .unit("N.m")
        .min(0.0)
        .vr()
    });
    Nominal { a_rho, a_xi, tau_dz }
}

/// The phases: initial phases, desired phase offsets and couplings eta[j][k] (j != k).
struct Phases {
    phi0: [Vr; NJ],
    dphi: [Vr; NJ],
    eta: [[Option<Vr>; NJ]; NJ],
}

/// The bound on the phase parameters. Large phases lose precision: at 1e17 rad one step of a
/// double (16 rad) exceeds the phase advanced in an internal step and the oscillator stalls;
/// at 1e4 rad that step is 2e-12 rad.
const PHASE_BOUND: f64 = 1e4;

/// The smallest gain of a convergence law or barrier: the laws divide by none of them, but a
/// zero gain stops the law it scales.
const POSITIVE_GAIN: f64 = 1e-9;

fn phases(b: &mut SpecBuilder) -> Phases {
    let r = Value::Real;
    let phi0 = each(b, |b, k, j| {
        b.parameter(
            &format!("phi0_{j}"),
            r(phi0_default(k)),
            &format!("Initial phase of {j} (0 = heel strike of its leg)"),
        )
        .unit("rad")
        .range(-PHASE_BOUND, PHASE_BOUND)
        .vr()
    });
    let dphi = each(b, |b, k, j| {
        b.parameter(
            &format!("dphi_{j}"),
            r(phi0_default(k)),
            &format!("Desired phase of {j} relative to the others: dphi_jk = dphi_j - dphi_k in the coupling"),
        )
        .unit("rad")
        .range(-PHASE_BOUND, PHASE_BOUND)
        .vr()
    });
    Phases { phi0, dphi, eta: couplings(b) }
}

fn couplings(b: &mut SpecBuilder) -> [[Option<Vr>; NJ]; NJ] {
    let mut eta = [[None; NJ]; NJ];
    for (jj, jn) in JOINTS.iter().enumerate() {
        for (kk, kn) in JOINTS.iter().enumerate() {
            if jj != kk {
                eta[jj][kk] = Some(
                    b.parameter(
                        &format!("eta_{jn}_{kn}"),
                        Value::Real(0.0),
                        &format!(
                            "Phase coupling of {jn} to {kn}: phi_{jn}' += eta sin(phi_{jn} - phi_{kn} - (dphi_{jn} - dphi_{kn})); negative attracts"
                        ),
                    )
                    .unit("rad/s")
                    .vr(),
                );
            }
        }
    }
    eta
}

/// The thresholds, bounds and gains of the rho barriers.
struct RhoBarriers {
    rho_th_hi: Vr,
    rho_max: Vr,
    k_rho_hi: Vr,
    rho_th_lo: Vr,
    rho_min: Vr,
    k_rho_lo: Vr,
}

fn rho_barriers(b: &mut SpecBuilder) -> RhoBarriers {
    let r = Value::Real;
    let rho_th_hi = b
        .parameter("rho_th_hi", r(1.1), "Amplitude above which the upper rho barrier acts")
        .unit("1")
        .vr();
    let rho_max =
        b.parameter("rho_max", r(1.2), "Upper bound of rho, never reached").unit("1").vr();
    let k_rho_hi = b
        .parameter("k_rho_hi", r(1.6), "Gain of the upper rho barrier")
        .unit("1")
        .min(POSITIVE_GAIN)
        .vr();
    let rho_th_lo = b
        .parameter("rho_th_lo", r(0.9), "Amplitude below which the lower rho barrier acts")
        .unit("1")
        .vr();
    let rho_min =
        b.parameter("rho_min", r(0.8), "Lower bound of rho, never reached").unit("1").vr();
    let k_rho_lo = b
        .parameter("k_rho_lo", r(1.6), "Gain of the lower rho barrier")
        .unit("1")
        .min(POSITIVE_GAIN)
        .vr();
    RhoBarriers { rho_th_hi, rho_max, k_rho_hi, rho_th_lo, rho_min, k_rho_lo }
}

/// The threshold, bound and gains of the xi barriers.
struct XiBarriers {
    xi_th: Vr,
    xi_dev_max: Vr,
    k_xi_hi: Vr,
    k_xi_lo: Vr,
}

fn xi_barriers(b: &mut SpecBuilder) -> XiBarriers {
    let r = Value::Real;
    let xi_th = b
        .parameter(
            "xi_th",
            r(deg(5.0)),
            "Deviation of xi from A_xi beyond which the xi barriers act",
        )
        .unit("rad")
        .min(0.0)
        .vr();
    let xi_dev_max = b
        .parameter(
            "xi_dev_max",
            r(deg(8.0)),
            "Bound on the deviation of xi from A_xi, never reached",
        )
        .unit("rad")
        .min(1e-6)
        .vr();
    let k_xi_hi = b
        .parameter("k_xi_hi", r(5.0), "Gain of the upper xi barrier")
        .unit("rad")
        .min(POSITIVE_GAIN)
        .vr();
    let k_xi_lo = b
        .parameter("k_xi_lo", r(5.0), "Gain of the lower xi barrier")
        .unit("rad")
        .min(POSITIVE_GAIN)
        .vr();
    XiBarriers { xi_th, xi_dev_max, k_xi_hi, k_xi_lo }
}

/// The Fourier coefficients of eq. 9: (c, d), per joint all cosines then all sines.
fn fourier_coefficients(b: &mut SpecBuilder) -> ([[Vr; S]; NJ], [[Vr; S]; NJ]) {
    let r = Value::Real;
    let mut c = [[0; S]; NJ];
    let mut d = [[0; S]; NJ];
    for (jj, jn) in JOINTS.iter().enumerate() {
        for l in 0..S {
            c[jj][l] = b
                .parameter(
                    &format!("c_{jn}_{}", l + 1),
                    r(fourier::C[jj % 3][l]),
                    &format!("Fourier cosine coefficient of harmonic {} at {jn} (eq. 9)", l + 1),
                )
                .unit("rad")
                .vr();
        }
        for l in 0..S {
            d[jj][l] = b
                .parameter(
                    &format!("d_{jn}_{}", l + 1),
                    r(fourier::D[jj % 3][l]),
                    &format!("Fourier sine coefficient of harmonic {} at {jn} (eq. 9)", l + 1),
                )
                .unit("rad")
                .vr();
        }
    }
    (c, d)
}

/// The whole table, its parts added in the order that fixes the value references.
fn build() -> (ModelSpec, Vars) {
    let mut b = SpecBuilder::new(info());
    let Inputs { q, qd, tau_int } = inputs(&mut b);
    let References { q_ref, qd_ref, qdd_ref } = references(&mut b);
    let States { omega, phi, rho, xi } = states(&mut b);
    let (e, t) = metrics(&mut b);
    let Gains { adaptation, omega0, gamma_omega, gamma_rho, gamma_xi } = gains(&mut b);
    let Sensitivities { psi, lambda, beta } = sensitivities(&mut b);
    let Nominal { a_rho, a_xi, tau_dz } = nominal(&mut b);
    let Phases { phi0, dphi, eta } = phases(&mut b);
    let RhoBarriers { rho_th_hi, rho_max, k_rho_hi, rho_th_lo, rho_min, k_rho_lo } =
        rho_barriers(&mut b);
    let XiBarriers { xi_th, xi_dev_max, k_xi_hi, k_xi_lo } = xi_barriers(&mut b);
    let (c, d) = fourier_coefficients(&mut b);
    let dt_internal = b
        .parameter("dt_internal", Value::Real(1e-3), "Fixed internal RK4 step")
        .unit("s")
        .range(DT_INTERNAL.min, DT_INTERNAL.max)
        .vr();
    #[rustfmt::skip]
    let vars = Vars {
        q, qd, tau_int, q_ref, qd_ref, qdd_ref, omega, phi, rho, xi, e, t,
        adaptation, omega0, gamma_omega, gamma_rho, gamma_xi, psi, lambda, beta,
        a_rho, a_xi, tau_dz, phi0, dphi, eta,
        rho_th_hi, rho_max, k_rho_hi, rho_th_lo, rho_min, k_rho_lo,
        xi_th, xi_dev_max, k_xi_hi, k_xi_lo, c, d, dt_internal,
    };
    (b.build(), vars)
}

static SPEC: fmi2_export::Lazy<(ModelSpec, Vars)> = fmi2_export::Lazy::new(build);

/// The CPG's variable table.
pub fn spec() -> &'static ModelSpec {
    &SPEC.get().0
}

/// The CPG's value references.
pub fn vars() -> &'static Vars {
    &SPEC.get().1
}
