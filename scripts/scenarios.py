"""Assembles the paper's scenarios into target/ssp/ with `cosim-master pack`.

Every scenario is the documented wiring (README "How it fits together") with the FMUs'
defaults, which are the paper's working set-up: the exo in position mode tracking the CPG, the
CPG fed by the exo's kinematics and the human's interaction torque. Only output -> input
connections and parameter bindings are written, so any SSP 1.0 tool can load them.

- paper_gait.ssp: the documented wiring. The human's segments ride on the exoskeleton's links
  (exo coupling 2, rigid; exo.add_* bound to the human FMU's seg_* values, read from the human
  FMU at pack time); tau_int goes to the CPG only. Stable at every communication step.
- paper_gait_torque.ssp: the paper's torque exchange (exo coupling 0): the human's
  inverse-dynamics torque is held over each communication step and applied (negated) to the
  exoskeleton. Stable at 0.1 s, divergent below about 0.05 s. It keeps the exo's rapier
  engine (exo.engine=1): with the native engine's stiffer penalty contact a heel strike's
  acceleration spike, held for 0.1 s, makes it diverge at the paper's own step as well
  (fmu-exo/README.md), and the scenario is there to show the paper's scheme at that step.
- paper_gait_added_mass.ssp: the torque exchange plus the human's joint-space mass matrix
  handed to the exoskeleton at every communication point (exo coupling 1).
- paper_gait_compliant.ssp: the human with its own dynamics strapped to the exoskeleton by
  compliant cuffs (human dynamics 2): the human FMU integrates the cuffs against the
  exoskeleton's extrapolated motion and returns their torque averaged over the step, the
  exoskeleton takes it with the human's mass matrix (exo coupling 1), as in
  paper_gait_added_mass (fmu-human/README.md, "Cuffs").
- active_*.ssp, hemiparetic.ssp and their <name>_compliant.ssp counterparts: the active human
  (below); hemiparetic_muscles.ssp: the same hemiparesis at the muscle level (muscles = 1).
"""
import math
import pathlib
import subprocess
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from study import JOINTS, ROOT  # noqa: E402
LINKS = ["thigh_r", "shank_r", "foot_r", "thigh_l", "shank_l", "foot_l"]
LEGS = [JOINTS[:3], JOINTS[3:]]


def base_connections():
    c = []
    for j in JOINTS:
        c += [f"exo.q_{j}=human.q_{j}", f"exo.qd_{j}=human.qd_{j}", f"exo.qdd_{j}=human.qdd_{j}",
              f"exo.q_{j}=cpg.q_{j}", f"exo.qd_{j}=cpg.qd_{j}",
              f"human.tau_int_{j}=cpg.tau_int_{j}", f"human.tau_cns_{j}=exo.tau_cns_{j}",
              f"cpg.q_ref_{j}=exo.q_ref_{j}", f"cpg.qd_ref_{j}=exo.qd_ref_{j}"]
    return c


def torque_feedback():
    return [f"human.tau_int_{j}=exo.tau_int_{j}" for j in JOINTS]


def mass_matrix():
    c = []
    for leg in LEGS:
        for a in range(3):
            for b in range(a, 3):
                c.append(f"human.M_{leg[a]}_{leg[b]}=exo.M_h_{leg[a]}_{leg[b]}")
    return c


def rigid_attachment(human_params=None):
    """exo.add_* bindings: the segments of the human FMU as configured by `human_params`
    (human variable name -> value), read from the FMU itself."""
    sys.path.insert(0, str(ROOT / "scripts"))
    from human_segments import human_segments
    seg = human_segments(ROOT / "target" / "fmu" / "human.fmu", human_params)
    return [f"exo.add_{name[len('seg_'):]}={value!r}" for name, value in seg.items()]


def scenario_params():
    """The paper set-up's parameter choices, one `component.variable=value` a line, with `#`
    comments saying why (scripts/paper_params.txt)."""
    path = ROOT / "scripts" / "paper_params.txt"
    lines = [ln.split("#", 1)[0].strip() for ln in path.read_text().splitlines()]
    return [ln for ln in lines if ln]

SCENARIOS = {
    "paper_gait": (base_connections(), []),
    "paper_gait_torque": (base_connections() + torque_feedback(), ["exo.coupling=0", "exo.engine=1"]),
    "paper_gait_added_mass": (base_connections() + torque_feedback() + mass_matrix(),
                              ["exo.coupling=1", "human.mass_matrix_outputs=true"]),
    "paper_gait_compliant": (base_connections() + torque_feedback() + mass_matrix(),
                             ["exo.coupling=1", "human.mass_matrix_outputs=true",
                              "human.dynamics=2"]),
}


# --- The active human (fmu-human's active=true) -------------------------------------------
# Built on paper_gait (human segments rigidly attached: the coupling the coupling study
# shows stable and convergent at every step): the person's own torque tau_cns acts at the
# joints of the exoskeleton that carries the person's segments (human.tau_cns -> exo.tau_cns,
# part of the documented wiring), and the CPG reads tau_int = ID - tau_cns. Reasons and measured figures:
# docs/active_human.md.
ACTIVE_BASE = "paper_gait"
NOMINAL_OMEGA = 2 * math.pi * 0.2
HIP_KNEE = ["r_hip", "l_hip", "r_knee", "l_knee"]


def per_joint(what, value, joints=JOINTS):
    return [f"{what}_{j}={value}" for j in joints]


# Common to every active scenario. The feet are kept off the floor: fmu-exo's ground does not
# move (belt_speed 0) and the pelvis is held, so a stance foot is held by friction whatever
# cadence the person or the CPG chooses, a contact torque no gait adaptation can remove.
ACTIVE_COMMON = ["human.active=true", "exo.ground_enabled=false"]

ACTIVE_SCENARIOS = {
    # The person wants a stride 20 % faster than Omega0. Frequency law at every joint,
    # psi = 0.006 rad/(s.J) (12x the passive set-up's 0.0005): large enough that omega reaches
    # the person's cadence within the run, small enough that the drift of E (the delayed
    # impedance and the 0.1 s exchange: 32 J in 20 s with the person wanting the nominal gait)
    # keeps omega within 5 %; amplitude law
    # off (lambda = 0): E is shared with eq. 7, which would read the cadence push as a wish
    # for a larger swing.
    "active_cadence": ["human.intent_omega=" + repr(1.2 * NOMINAL_OMEGA)]
                      + per_joint("cpg.psi", 0.006) + per_joint("cpg.lambda", 0.0),
    # The person wants a 20 % larger hip and knee swing. Amplitude law lambda = 0.05 1/J at the
    # hips and knees (10x the passive hip value; the knees keep about the transcribed 0.056).
    "active_amplitude": per_joint("human.intent_amplitude", 1.2, HIP_KNEE)
                        + per_joint("cpg.lambda", 0.05, HIP_KNEE),
    # The person wants 5 deg more hip flexion. Offset law beta = 0.002 rad/(N.m.s) at the hips
    # (4x the passive value): with the person's hip stiffness plus the gravity stiffness
    # (~100 N.m/rad) the offset converges in ~5 s; amplitude law off (lambda = 0): E drifts at
    # the knees and would raise rho_knee, away from what the person wants.
    "active_offset": per_joint("human.intent_offset", repr(math.radians(5.0)), ["r_hip", "l_hip"])
                     + per_joint("cpg.beta", 0.002, ["r_hip", "l_hip"])
                     + per_joint("cpg.lambda", 0.0),
    # A right hemiparesis: the right leg at 30 % strength, a spastic right knee (velocity
    # threshold 0.5 rad/s, 5 N.m.s/rad). The person wants the nominal gait; the CPG keeps the
    # passive set-up's gains (scripts/paper_params.txt).
    "hemiparetic": per_joint("human.strength", 0.3, JOINTS[:3])
                   + ["human.spasticity_gain_r_knee=5", "human.spasticity_threshold_r_knee=0.5"],
}


def rajagopal_muscles():
    """The muscles of the shipped Rajagopal2016.osim (the human FMU's per-muscle variables)."""
    import re
    text = (ROOT / "fmu-human" / "resources" / "Rajagopal2016.osim").read_text()
    names = re.findall(r'<Millard2012EquilibriumMuscle name="([^"]+)"', text)
    return [n for n in names if n != "default"]


# The knee extensors of the right leg: the spastic muscles of the muscle-level hemiparesis.
RIGHT_KNEE_EXTENSORS = ["recfem_r", "vasint_r", "vaslat_r", "vasmed_r"]

# The same right hemiparesis at the muscle level: the person's own torque (the torque-level
# hemiparetic person's) shared among Rajagopal's muscles by static optimization (muscles = 1),
# every right-leg muscle at 30 % of its max isometric force, and a stretch reflex on the right
# knee extensors (gain 2 per max contraction velocity above 0.05 of it: at a knee flexing at
# 5 rad/s the vasti lengthen at about 0.2 of it, a reflex excitation of about 0.3) that keeps
# them active while the knee flexes. The reserves carry what the weak muscles cannot.
ACTIVE_SCENARIOS["hemiparetic_muscles"] = (
    ACTIVE_SCENARIOS["hemiparetic"] + ["human.muscles=1"]
    + [f"human.strength_{m}=0.3" for m in rajagopal_muscles() if m.endswith("_r")]
    + [f"human.spasticity_gain_{m}=2" for m in RIGHT_KNEE_EXTENSORS]
    + [f"human.spasticity_threshold_{m}=0.05" for m in RIGHT_KNEE_EXTENSORS])


# The compliant counterparts <name>_compliant: the same person and gains in the straps of
# paper_gait_compliant (human dynamics 2, exo coupling 1); the person's own torque then acts
# on the human's own joints, and the exoskeleton feels it only through the straps. There 70 %
# of the person's impedance acts without the neural delay (intrinsic muscle stiffness and
# damping; the reflex share of ankle stiffness measured 1-55 %): with all of it 40 ms late the
# light foot in its strap oscillates and diverges within 0.4 s at every step (docs/compliant.md,
# "The active human in the straps").
COMPLIANT_BASE = "paper_gait_compliant"
COMPLIANT_ACTIVE = ["active_cadence", "active_amplitude", "active_offset", "hemiparetic"]
INTRINSIC_FRACTION = 0.7
COMPLIANT_PERSON = [f"human.impedance_intrinsic_fraction={INTRINSIC_FRACTION}"]


def active_scenarios():
    """name -> (connections, parameters) of the active-human scenarios, on ACTIVE_BASE, and
    their compliant counterparts on COMPLIANT_BASE."""
    out = {}
    for suffix, base, names, person in [("", ACTIVE_BASE, ACTIVE_SCENARIOS, []),
                                        ("_compliant", COMPLIANT_BASE, COMPLIANT_ACTIVE,
                                         COMPLIANT_PERSON)]:
        connections, params = SCENARIOS[base]
        for name in names:
            out[name + suffix] = (connections,
                                  params + ACTIVE_COMMON + person + ACTIVE_SCENARIOS[name])
    return out


# --- The benchmark suite's body sizes (bench/standard.toml) -------------------------------
# The built-in anthropometric model (human.model_file empty: de Leva's segments scaled from
# body_mass and body_height) at a small and a large body, on paper_gait (the documented
# wiring); the third size is the shipped Rajagopal subject, the default. The exoskeleton
# carries each body's own segments (exo.add_* read from the human FMU so configured).
BENCH_SIZES = {
    "bench_small": {"model_file": "", "body_mass": 55.0, "body_height": 1.55},
    "bench_large": {"model_file": "", "body_mass": 95.0, "body_height": 1.90},
}


def bench_scenarios():
    """name -> (connections, parameters, human parameters) of the benchmark's body sizes."""
    connections, params = SCENARIOS["paper_gait"]
    out = {}
    for name, human in BENCH_SIZES.items():
        person = [f"human.{k}={v}" for k, v in human.items()]
        out[name] = (connections, params + person, human)
    return out


def build_controllers():
    """The benchmark's baseline controller FMUs, built with pythonfmu into target/fmu/:
    python_example.fmu (examples/python-controller/controller.py, position mode, the gait of
    gait.py), assist_as_needed.fmu (bench/controllers/assist_as_needed.py, the virtual
    tunnel around the same gait as a position-mode reference: an example, no longer the
    benchmark's baseline) and learned_policy.fmu (build_learned_policy)."""
    example = ROOT / "examples" / "python-controller"
    data = [example / "gait.py", ROOT / "tests" / "data" / "gait" / "winter_normal_angles.csv"]
    for script, built, name in [(example / "controller.py", "Controller.fmu", "python_example"),
                                (ROOT / "bench" / "controllers" / "assist_as_needed.py",
                                 "AssistAsNeeded.fmu", "assist_as_needed")]:
        pythonfmu_build([script, *data], built, ROOT / "target" / "fmu" / f"{name}.fmu")
    build_learned_policy()


def build_learned_policy(dest=None):
    """target/fmu/learned_policy.fmu (or `dest`): bench/controllers/learned_policy.py with the
    law (examples/learn-assistance/phase_policy.py) and the learned gains
    (learned_policy.json) in its resources."""
    example = ROOT / "examples" / "learn-assistance"
    files = [ROOT / "bench" / "controllers" / "learned_policy.py", example / "phase_policy.py",
             example / "learned_policy.json"]
    dest = dest or ROOT / "target" / "fmu" / "learned_policy.fmu"
    pythonfmu_build(files, "LearnedPolicy.fmu", dest)


def pythonfmu_build(files, built, dest):
    """pythonfmu build of files[0] with the other files as resources; the FMU (named `built` by
    pythonfmu after the class) copied to `dest`."""
    import shutil
    import tempfile
    with tempfile.TemporaryDirectory() as work:
        # pythonfmu imports the script at build time with its own folder on sys.path, so the
        # modules it imports go beside it.
        src = [shutil.copy(f, work) for f in files]
        subprocess.run([sys.executable, "-m", "pythonfmu", "build", "-f", *src, "-d", work],
                       check=True, capture_output=True)
        shutil.copyfile(pathlib.Path(work) / built, dest)
    print(f"built {dest}")


def pack(name, connections, params, bindings):
    """Packs target/ssp/<name>.ssp: the three FMUs, `connections`, the set-up parameters,
    `bindings` (the rigid attachment) unless `params` choose a coupling, then `params`."""
    fmu = ROOT / "target" / "fmu"
    out = ROOT / "target" / "ssp"
    cmd = [str(ROOT / "target" / "release" / "cosim-master"), "pack", str(out / f"{name}.ssp"),
           "--name", name,
           "--component", f"exo={fmu / 'exo.fmu'}",
           "--component", f"human={fmu / 'human.fmu'}",
           "--component", f"cpg={fmu / 'cpg.fmu'}",
           "--start-time", "0", "--stop-time", "20", "--step", "0.1"]
    for c in connections:
        cmd += ["--connect", c]
    rigid = bindings if "exo.coupling" not in " ".join(params) else []
    for p in scenario_params() + rigid + params:
        cmd += ["--param", p]
    subprocess.run(cmd, check=True)
    print(f"packed target/ssp/{name}.ssp")


def main():
    (ROOT / "target" / "ssp").mkdir(parents=True, exist_ok=True)
    bindings = rigid_attachment()  # the default human's segments, read once
    for name, (connections, params) in {**SCENARIOS, **active_scenarios()}.items():
        pack(name, connections, params, bindings)
    for name, (connections, params, human) in bench_scenarios().items():
        pack(name, connections, params, rigid_attachment(human))
    build_controllers()
    return 0


if __name__ == "__main__":
    sys.exit(main())
