"""fmu-human's forward dynamics (dynamics = 1) against OpenSim 4.6's own.

For Rajagopal2016 and gait2392 and random states (q, q', tau) of the six mapped coordinates,
OpenSim computes the accelerations with Model.realizeAcceleration on the same model: every
force removed, a CoordinateActuator on each mapped coordinate carrying the torque (override
actuation), every other coordinate locked at its default value (the pelvis held), coupled
coordinates (Rajagopal's patella) following their independent coordinate through their
enforced CoordinateCouplerConstraint. The FMU, through FMPy, reads the same state from its
inputs q, qd at initialization and the torques from tau_ext; its qdd_h output must agree with
OpenSim's accelerations within 1e-8 rad/s².
"""
import numpy as np
import opensim
import pytest

from test_human import (COORDS, JOINTS, MODELS, OpenSimID, enforced_couplers,
                        open_in_initialization)

TOL = 1e-8  # rad/s²
STATES = 12


class OpenSimFD(OpenSimID):
    """The model with a CoordinateActuator per mapped coordinate and the others locked."""

    def __init__(self, path):
        model = opensim.Model(str(path))
        model.updForceSet().clearAndDestroy()
        self.actuators = {}
        for name in COORDS:
            act = opensim.CoordinateActuator(name)
            act.setName(f"fd_{name}")
            act.setOptimalForce(1.0)
            model.addForce(act)
            self.actuators[name] = act
        state = model.initSystem()
        self.model, self.state = model, state
        cs = model.getCoordinateSet()
        self.coord = {cs.get(i).getName(): cs.get(i) for i in range(cs.getSize())}
        self.couplers = enforced_couplers(model)
        dependents = {dep for dep, _, _, _ in self.couplers}
        self.locked = [n for n in self.coord if n not in COORDS and n not in dependents]
        for name in self.locked:
            c = self.coord[name]
            c.setValue(state, c.getDefaultValue(), False)
            c.setSpeedValue(state, 0.0)
            c.setLocked(state, True)
        for act in self.actuators.values():
            act.overrideActuation(state, True)

    def accelerations(self, q, qd, tau, signs):
        """The six mapped coordinates' accelerations in the joints' convention."""
        s = self.state
        values = {}
        for j, name in enumerate(COORDS):
            values[name] = (signs[j] * q[j], signs[j] * qd[j])
            self.actuators[name].setOverrideActuation(s, signs[j] * tau[j])
        for dep, ind, fn, scale in self.couplers:
            x, xd = values[ind]
            if ind in COORDS:
                values[dep] = (scale * self._f(fn, x, 0), scale * self._f(fn, x, 1) * xd)
        for name, (x, xd) in values.items():
            self.coord[name].setValue(s, x, False)
            self.coord[name].setSpeedValue(s, xd)
        self.model.realizeAcceleration(s)
        return np.array([signs[j] * self.coord[n].getAccelerationValue(s)
                         for j, n in enumerate(COORDS)])


class ForwardFmu:
    """The human FMU with dynamics = 1, held in initialization mode: each read of qdd_h is the
    forward dynamics at the inputs q, qd (the initial state) and tau_ext."""

    def __init__(self, model_file, signs):
        self.fmu, self.vr = open_in_initialization(model_file, signs)
        self.fmu.setInteger([self.vr["dynamics"]], [1])

    def accelerations(self, q, qd, tau):
        names = [f"{p}_{j}" for p in ("q", "qd", "tau_ext") for j in JOINTS]
        self.fmu.setReal([self.vr[n] for n in names],
                         [float(x) for x in np.concatenate([q, qd, tau])])
        return np.array(self.fmu.getReal([self.vr[f"qdd_h_{j}"] for j in JOINTS]))

    def close(self):
        self.fmu.exitInitializationMode()
        self.fmu.terminate()
        self.fmu.freeInstance()


def random_states(seed):
    rng = np.random.default_rng(seed)
    for _ in range(STATES):
        q = np.array([rng.uniform(lo, hi) for lo, hi in
                      [(-0.4, 1.2), (0.0, 1.6), (-0.4, 0.4)] * 2])
        qd = rng.uniform(-4.0, 4.0, 6)
        tau = rng.uniform(-30.0, 30.0, 6)
        yield q, qd, tau


@pytest.mark.parametrize("name", ["Rajagopal2016", "gait2392"])
def test_forward_dynamics_matches_opensim(name):
    osim_file, model_file, _, signs = MODELS[name]
    ref = OpenSimFD(osim_file)
    fmu = ForwardFmu(model_file, signs)
    worst = np.zeros(6)
    largest = 0.0
    try:
        for q, qd, tau in random_states(13):
            want = ref.accelerations(q, qd, tau, signs)
            got = fmu.accelerations(q, qd, tau)
            worst = np.maximum(worst, np.abs(got - want))
            largest = max(largest, float(np.max(np.abs(want))))
    finally:
        fmu.close()
    print(f"{name}: {STATES} states, accelerations up to {largest:.0f} rad/s², "
          "max |qdd_fmu - qdd_opensim| per joint (rad/s²): "
          + " ".join(f"{j}={e:.1e}" for j, e in zip(JOINTS, worst)))
    assert largest > 10.0  # the states load every joint: not a trivially zero comparison
    assert np.all(worst <= TOL), dict(zip(JOINTS, worst))
