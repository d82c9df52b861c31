"""exo-muscles against live OpenSim 4.6: every curve of every muscle of Rajagopal2016,
gait10dof18musc (Millard2012EquilibriumMuscle) and gait2392 (Thelen2003Muscle) on a grid, and
the force per unit activation StaticOptimization uses (calcInextensibleTendonActiveFiberForce)
at random poses and speeds."""
import numpy as np
import opensim
import pytest

from conftest import DATA
from exo_cosim.muscles import Muscles

OSIM = DATA / "osim"
MILLARD_MODELS = ["Rajagopal2016.osim", "gait10dof18musc.osim"]
REL = 1e-9

GRIDS = {
    "active_force_length": np.linspace(0.0, 2.2, 221),
    "force_velocity": np.linspace(-1.2, 1.2, 241),
    "fiber_force_length": np.linspace(0.8, 2.0, 121),
    "tendon_force_length": np.linspace(0.95, 1.12, 171),
}


def close(ours, ref, what):
    ours, ref = np.asarray(ours), np.asarray(ref)
    err = np.abs(ours - ref) / np.maximum(np.abs(ref), 1e-3)
    k = int(np.argmax(err))
    assert err[k] <= REL, f"{what}: {ours[k]!r} vs OpenSim {ref[k]!r} (relative {err[k]:.2e}) at index {k}"


def load(name):
    model = opensim.Model(str(OSIM / name))
    state = model.initSystem()
    return model, state


def millard_curves(m):
    mm = opensim.Millard2012EquilibriumMuscle.safeDownCast(m)
    return {
        "active_force_length": mm.getActiveForceLengthCurve(),
        "force_velocity": mm.getForceVelocityCurve(),
        "fiber_force_length": mm.getFiberForceLengthCurve(),
        "tendon_force_length": mm.getTendonForceLengthCurve(),
    }


@pytest.mark.parametrize("model_file", MILLARD_MODELS)
def test_millard_curves_match_opensim(model_file):
    model, _ = load(model_file)
    ours = Muscles(OSIM / model_file)
    muscles = model.getMuscles()
    assert sorted(ours.names) == sorted(muscles.get(i).getName() for i in range(muscles.getSize()))
    for i in range(muscles.getSize()):
        m = muscles.get(i)
        for curve, ref in millard_curves(m).items():
            x = GRIDS[curve]
            close(ours.curve(m.getName(), curve, x.tolist()), [ref.calcValue(v) for v in x], f"{m.getName()} {curve}")


@pytest.mark.parametrize("model_file", MILLARD_MODELS)
def test_millard_force_velocity_inverse_matches_opensim(model_file):
    """Millard2012 builds its inverse force-velocity curve with end slopes half the near-vmax ones."""
    model, _ = load(model_file)
    ours = Muscles(OSIM / model_file)
    x = np.linspace(-0.1, 1.5, 161)
    for i in range(model.getMuscles().getSize()):
        m = model.getMuscles().get(i)
        fv = opensim.Millard2012EquilibriumMuscle.safeDownCast(m).getForceVelocityCurve()
        c, e = fv.getConcentricSlopeNearVmax(), fv.getEccentricSlopeNearVmax()
        inv = opensim.ForceVelocityInverseCurve(
            0.5 * c, c, fv.getIsometricSlope(), 0.5 * e, e, fv.getMaxEccentricVelocityForceMultiplier(),
            fv.getConcentricCurviness(), fv.getEccentricCurviness())
        close(ours.curve(m.getName(), "force_velocity_inverse", x.tolist()), [inv.calcValue(v) for v in x],
              f"{m.getName()} force_velocity_inverse")


def random_states(model, state, count, seed):
    """Random poses within each free coordinate's range and random speeds (±2 rad/s)."""
    rng = np.random.default_rng(seed)
    coords = model.getCoordinateSet()
    for _ in range(count):
        for j in range(coords.getSize()):
            c = coords.get(j)
            if c.getLocked(state) or c.isConstrained(state):
                continue
            lo, hi = c.getRangeMin(), c.getRangeMax()
            c.setValue(state, rng.uniform(lo, hi), False)
            c.setSpeedValue(state, rng.uniform(-2.0, 2.0))
        model.assemble(state)
        model.realizeVelocity(state)
        yield state


@pytest.mark.parametrize("model_file", MILLARD_MODELS)
def test_so_force_per_activation_matches_opensim(model_file):
    """The force StaticOptimization buys with one unit of activation, at random states."""
    model, state = load(model_file)
    ours = Muscles(OSIM / model_file)
    muscles = model.getMuscles()
    for s in random_states(model, state, 6, seed=7):
        for i in range(muscles.getSize()):
            m = muscles.get(i)
            length, speed = m.getLength(s), m.getLengtheningSpeed(s)
            ref = m.calcInextensibleTendonActiveFiberForce(s, 1.0)
            got = ours.so_force(m.getName(), length, speed)
            assert abs(got - ref) <= REL * max(abs(ref), 1.0), \
                f"{m.getName()} at l={length}, v={speed}: {got!r} vs OpenSim {ref!r}"


def test_thelen_curves_match_opensim():
    """gait2392's Thelen2003Muscle curves through OpenSim's own muscle state: fibre length set,
    the multipliers and the tendon force read back."""
    model, state = load("gait2392_thelen2003muscle.osim")
    ours = Muscles(OSIM / "gait2392_thelen2003muscle.osim")
    muscles = model.getMuscles()
    model.realizePosition(state)
    for i in range(muscles.getSize()):
        m = opensim.Thelen2003Muscle.safeDownCast(muscles.get(i))
        name, lopt = m.getName(), m.getOptimalFiberLength()
        fal, fpe, fse, fal_ref, fpe_ref, fse_ref = [], [], [], [], [], []
        for lce_n in np.linspace(0.5, 1.6, 12):
            m.setActivation(state, 0.5)
            m.setFiberLength(state, lce_n * lopt)
            model.realizeDynamics(state)
            n = m.getNormalizedFiberLength(state)
            fal.append(ours.curve(name, "active_force_length", [n])[0])
            fal_ref.append(m.getActiveForceLengthMultiplier(state))
            fpe.append(ours.curve(name, "fiber_force_length", [n])[0])
            fpe_ref.append(m.getPassiveForceMultiplier(state))
            fse.append(ours.curve(name, "tendon_force_length", [m.getTendonLength(state) / m.getTendonSlackLength()])[0])
            fse_ref.append(m.getTendonForce(state) / m.getMaxIsometricForce())
        close(fal, fal_ref, f"{name} active_force_length")
        close(fpe, fpe_ref, f"{name} fiber_force_length")
        close(fse, fse_ref, f"{name} tendon_force_length")


def test_reader_refuses_other_muscle_classes(tmp_path):
    text = (OSIM / "gait10dof18musc.osim").read_text()
    first = text.index("<Millard2012EquilibriumMuscle name=\"hamstrings_r\"")
    end = text.index("</Millard2012EquilibriumMuscle>", first) + len("</Millard2012EquilibriumMuscle>")
    block = text[first:end].replace("Millard2012EquilibriumMuscle", "RigidTendonMuscle")
    bad = tmp_path / "bad.osim"
    bad.write_text(text[:first] + block + text[end:])
    with pytest.raises(ValueError, match=r"bad.osim:\d+: muscle hamstrings_r: muscle class RigidTendonMuscle"):
        Muscles(bad)
    skipped = Muscles(bad, skip_unsupported=True)
    assert skipped.skipped == [("hamstrings_r", "RigidTendonMuscle")]
    assert "hamstrings_r" not in skipped.names and len(skipped.names) == 17
