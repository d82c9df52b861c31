"""Assembles the paper's scenarios into target/ssp/ with `cosim-master pack`.

Couplings of the passive human to the exoskeleton, all with the exo in position mode tracking
the CPG, the CPG fed by the exo's kinematics and the human's interaction torque:

- paper_gait.ssp — the paper's torque exchange: the human's inverse-dynamics torque tau_int is
  held over each communication step and applied (negated) to the exoskeleton.
- paper_gait_added_mass.ssp — the same, plus the human's joint-space mass matrix handed to the
  exoskeleton at every communication point, which then takes the inertial part of tau_int over
  the step with its own acceleration (an interface-Jacobian coupling).
- paper_gait_rigid.ssp — the human segments' mass properties attached rigidly to the exoskeleton
  links at initialization (calculatedParameter -> parameter); tau_int is reported by the human
  FMU and fed to the CPG but not applied again. This is the monolithic reference.
"""
import pathlib
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parents[1]
JOINTS = ["r_hip", "r_knee", "r_ankle", "l_hip", "l_knee", "l_ankle"]
LINKS = ["thigh_r", "shank_r", "foot_r", "thigh_l", "shank_l", "foot_l"]
LEGS = [JOINTS[:3], JOINTS[3:]]


def base_connections():
    c = []
    for j in JOINTS:
        c += [f"exo.q_{j}=human.q_{j}", f"exo.qd_{j}=human.qd_{j}", f"exo.qdd_{j}=human.qdd_{j}",
              f"exo.q_{j}=cpg.q_{j}", f"exo.qd_{j}=cpg.qd_{j}",
              f"human.tau_int_{j}=cpg.tau_int_{j}",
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


def rigid_attachment():
    c = []
    for link in LINKS:
        for what in ["mass", "com_x", "com_y", "inertia"]:
            c.append(f"human.seg_{what}_{link}=exo.add_{what}_{link}")
    return c


COMMON_PARAMS = ["exo.control_mode=1", "cpg.adaptation=true"]


def scenario_params():
    """The paper set-up's parameter choices, one `component.variable=value` a line, with `#`
    comments saying why (scripts/paper_params.txt)."""
    path = ROOT / "scripts" / "paper_params.txt"
    lines = [ln.split("#", 1)[0].strip() for ln in path.read_text().splitlines()]
    return [ln for ln in lines if ln]

SCENARIOS = {
    "paper_gait": (base_connections() + torque_feedback(), []),
    "paper_gait_added_mass": (base_connections() + torque_feedback() + mass_matrix(),
                              ["human.mass_matrix_outputs=true"]),
    "paper_gait_rigid": (base_connections() + rigid_attachment(), []),
}


def main():
    master = ROOT / "target" / "release" / "cosim-master"
    fmu = ROOT / "target" / "fmu"
    out = ROOT / "target" / "ssp"
    out.mkdir(parents=True, exist_ok=True)
    for name, (connections, params) in SCENARIOS.items():
        cmd = [str(master), "pack", str(out / f"{name}.ssp"), "--name", name,
               "--component", f"exo={fmu / 'exo.fmu'}",
               "--component", f"human={fmu / 'human.fmu'}",
               "--component", f"cpg={fmu / 'cpg.fmu'}",
               "--start-time", "0", "--stop-time", "20", "--step", "0.1"]
        for c in connections:
            cmd += ["--connect", c]
        for p in COMMON_PARAMS + scenario_params() + params:
            cmd += ["--param", p]
        subprocess.run(cmd, check=True)
        print(f"packed target/ssp/{name}.ssp")
    return 0


if __name__ == "__main__":
    sys.exit(main())
