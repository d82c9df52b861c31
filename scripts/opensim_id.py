"""OpenSim 4.6's inverse dynamics on the shipped models and motions, and fmu-human driven
through FMPy on the same frames: the oracle of tests/python/test_human.py and the peers of
scripts/bench_human.py (one copy, shared by both).

For each model (Rajagopal2016, gait2392, gait10dof18musc, and the FMU's own built-in .osim), a
walking trajectory is taken from the model's .mot file (the six sagittal joint angles; q' and q''
by finite differences, computed once and fed to both). OpenSim runs inverse dynamics with every
force removed, every other coordinate at its default value with zero speed and acceleration, and
coupled coordinates (Rajagopal's patella) following their independent coordinate.
"""
import numpy as np
import opensim
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

from study import DATA, FMU, JOINTS, ROOT

OSIM = DATA / "osim"
COORDS = ["hip_flexion_r", "knee_angle_r", "ankle_angle_r",
          "hip_flexion_l", "knee_angle_l", "ankle_angle_l"]
BUILTIN = ROOT / "fmu-human" / "resources" / "builtin_75kg_175cm.osim"
KNEE_NEGATIVE = [1, -1, 1, 1, -1, 1]  # gait2392-style models count knee flexion negative

# name: (.osim for OpenSim, model_file parameter for the FMU, .mot, signs)
MODELS = {
    "Rajagopal2016": (OSIM / "Rajagopal2016.osim", str(OSIM / "Rajagopal2016.osim"),
                      OSIM / "subject01_walk1_ik_for_rajagopal.mot", [1] * 6),
    "gait2392": (OSIM / "gait2392_thelen2003muscle.osim",
                 str(OSIM / "gait2392_thelen2003muscle.osim"),
                 OSIM / "subject01_walk1_ik.mot", KNEE_NEGATIVE),
    "gait10dof18musc": (OSIM / "gait10dof18musc.osim", str(OSIM / "gait10dof18musc.osim"),
                        OSIM / "subject01_walk_IK_gait10dof.mot", KNEE_NEGATIVE),
    # The shipped file, found by the FMU through a path relative to its resources folder...
    "builtin_file": (BUILTIN, "builtin_75kg_175cm.osim",
                     OSIM / "subject01_walk1_ik_for_rajagopal.mot", [1] * 6),
    # ...and the model the FMU builds itself from body_mass and body_height (empty model_file).
    "builtin": (BUILTIN, "", OSIM / "subject01_walk1_ik_for_rajagopal.mot", [1] * 6),
}
TOL = 1e-6  # N·m
STRIDE = 4  # every 4th frame of the .mot (37 to 52 frames per model)


def read_mot(path):
    lines = path.read_text().splitlines()
    end = next(i for i, l in enumerate(lines) if l.strip().lower() == "endheader")
    in_degrees = any(l.strip().lower() == "indegrees=yes" for l in lines[:end])
    header = lines[end + 1].split()
    data = np.array([[float(x) for x in l.split()] for l in lines[end + 2:] if l.strip()])
    return header, data, in_degrees


def trajectory(mot, signs):
    """Frames of (q, q', q'') in the FMU's joint convention, shape (n, 3, 6)."""
    header, data, in_degrees = read_mot(mot)
    t = data[:, 0]
    q = np.column_stack([data[:, header.index(c)] for c in COORDS])
    if in_degrees:
        q = np.deg2rad(q)
    q = q * np.array(signs, dtype=float)
    qd = np.gradient(q, t, axis=0)
    qdd = np.gradient(qd, t, axis=0)
    frames = np.stack([q, qd, qdd], axis=1)
    return frames[2:-2:STRIDE]


def enforced_couplers(model):
    """The model's enforced CoordinateCouplerConstraints, each with one independent
    coordinate: (dependent, independent, function, scale factor)."""
    couplers = []
    cons = model.getConstraintSet()
    for i in range(cons.getSize()):
        cc = opensim.CoordinateCouplerConstraint.safeDownCast(cons.get(i))
        if cc is None or not cc.get_isEnforced():
            continue
        names = cc.getIndependentCoordinateNames()
        assert names.getSize() == 1
        scale = opensim.PropertyHelper.getValueDouble(cc.getPropertyByName("scale_factor"))
        couplers.append((cc.getDependentCoordinateName(), names.get(0), cc.getFunction(), scale))
    return couplers


class OpenSimID:
    """InverseDynamicsSolver on a model with every force removed; coordinates by name."""

    def __init__(self, path):
        model = opensim.Model(str(path))
        model.updForceSet().clearAndDestroy()
        self.state = model.initSystem()
        self.model = model
        self.solver = opensim.InverseDynamicsSolver(model)
        cs = model.getCoordinateSet()
        self.coord = {cs.get(i).getName(): cs.get(i) for i in range(cs.getSize())}
        self.nu = self.state.getNU()
        # State and udot are in multibody-tree order: find each coordinate's slot by setting
        # one speed at a time.
        self.u_index = {}
        for name, c in self.coord.items():
            for other in self.coord.values():
                other.setSpeedValue(self.state, 0.0)
            c.setSpeedValue(self.state, 1.0)
            u = self.state.getU()
            hits = [i for i in range(self.nu) if u.get(i) == 1.0]
            assert len(hits) == 1, name
            self.u_index[name] = hits[0]
        for c in self.coord.values():
            c.setSpeedValue(self.state, 0.0)
        self.couplers = enforced_couplers(model)

    @staticmethod
    def _f(fn, x, order):
        arg = opensim.Vector(1, x)
        if order == 0:
            return fn.calcValue(arg)
        d = opensim.StdVectorInt()
        for _ in range(order):
            d.push_back(0)
        return fn.calcDerivative(d, arg)

    def joint_torques(self, kin, signs):
        """The FMU's expected tau_int for one frame kin = (q, q', q'') in joint convention."""
        s = self.state
        udot = opensim.Vector(self.nu, 0.0)
        values = {}
        for j, name in enumerate(COORDS):
            values[name] = [signs[j] * kin[0][j], signs[j] * kin[1][j], signs[j] * kin[2][j]]
        slopes = {}
        for dep, ind, fn, scale in self.couplers:
            x, xd, xdd = values[ind]
            f0, f1, f2 = (scale * self._f(fn, x, k) for k in range(3))
            values[dep] = [f0, f1 * xd, f2 * xd * xd + f1 * xdd]
            slopes.setdefault(ind, []).append((dep, f1))
        for name, (q, u, a) in values.items():
            self.coord[name].setValue(s, q, False)
            self.coord[name].setSpeedValue(s, u)
            udot.set(self.u_index[name], a)
        self.model.realizeVelocity(s)
        tau = self.solver.solve(s, udot)
        out = []
        for j, name in enumerate(COORDS):
            total = tau.get(self.u_index[name])
            for dep, f1 in slopes.get(name, []):
                total += tau.get(self.u_index[dep]) * f1  # virtual work of the coupled coordinate
            out.append(signs[j] * total)
        return np.array(out)


def open_in_initialization(model_file, signs):
    """The human FMU through FMPy, in initialization mode with the model and signs set;
    returns the FMU2Slave and the value references by name."""
    path = FMU / "human.fmu"
    if not path.exists():
        raise FileNotFoundError(f"{path} does not exist: run scripts/build first")
    md = read_model_description(str(path))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=extract(str(path)),
                    modelIdentifier=md.coSimulation.modelIdentifier, instanceName="human")
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.setString([vr["model_file"]], [model_file])
    fmu.setInteger([vr[f"sign_{j}"] for j in JOINTS], [int(x) for x in signs])
    return fmu, vr


class HumanFmu:
    """fmu-human through FMPy's FMI 2.0 Co-Simulation interface."""

    def __init__(self, model_file, signs, mass_matrix=False):
        self.fmu, self.vr = open_in_initialization(model_file, signs)
        self.fmu.setBoolean([self.vr["mass_matrix_outputs"]], [mass_matrix])
        self.fmu.exitInitializationMode()
        self.inputs = [self.vr[f"{p}_{j}"] for p in ("q", "qd", "qdd") for j in JOINTS]
        self.outputs = [self.vr[f"tau_int_{j}"] for j in JOINTS]
        self.t = 0.0

    def joint_torques(self, kin, h=0.01):
        self.fmu.setReal(self.inputs, [float(x) for x in np.ravel(kin)])
        tau = np.array(self.fmu.getReal(self.outputs))
        self.fmu.doStep(self.t, h)
        self.t += h
        # After the step the outputs still belong to the held inputs.
        assert np.array_equal(np.array(self.fmu.getReal(self.outputs)), tau)
        return tau

    def mass_matrix(self, q):
        """The M_<j>_<k> outputs at q as a symmetric 6x6 (cross-leg entries 0)."""
        self.fmu.setReal(self.inputs[:6], [float(x) for x in q])
        m = np.zeros((6, 6))
        for a in range(6):
            for c in range(a, 6):
                if (a < 3) == (c < 3):
                    m[a, c] = m[c, a] = self.fmu.getReal([self.vr[f"M_{JOINTS[a]}_{JOINTS[c]}"]])[0]
        return m

    def close(self):
        self.fmu.terminate()
        self.fmu.freeInstance()
