"""exo-muscles against live OpenSim 4.6: every curve of every muscle of Rajagopal2016,
gait10dof18musc (Millard2012EquilibriumMuscle) and gait2392 (Thelen2003Muscle) on a grid, and
the force per unit activation StaticOptimization uses (calcInextensibleTendonActiveFiberForce)
at random poses and speeds."""
import pathlib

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
    the multipliers and the tendon force read back; the force-velocity multiplier at the fibre
    velocity OpenSim derives from the equilibrium (Thelen's velocity law, inverted here)."""
    model, state = load("gait2392_thelen2003muscle.osim")
    ours = Muscles(OSIM / "gait2392_thelen2003muscle.osim")
    muscles = model.getMuscles()
    model.realizePosition(state)
    for i in range(muscles.getSize()):
        m = opensim.Thelen2003Muscle.safeDownCast(muscles.get(i))
        name, lopt = m.getName(), m.getOptimalFiberLength()
        fal, fpe, fse, fal_ref, fpe_ref, fse_ref, fv, fv_ref = [], [], [], [], [], [], [], []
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
            v_n = m.getNormalizedFiberVelocity(state)
            if v_n != 0.0:  # 0 where OpenSim clamps the fibre state
                fv.append(ours.curve(name, "force_velocity", [v_n], activation=m.getActivation(state))[0])
                fv_ref.append(m.getForceVelocityMultiplier(state))
        close(fal, fal_ref, f"{name} active_force_length")
        close(fpe, fpe_ref, f"{name} fiber_force_length")
        close(fse, fse_ref, f"{name} tendon_force_length")
        assert len(fv) >= 6
        close(fv, fv_ref, f"{name} force_velocity")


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


def probe_model(model_file):
    """The model with both metabolic probes over every muscle, per-muscle outputs on."""
    model = opensim.Model(str(OSIM / model_file))
    umb = opensim.Umberger2010MuscleMetabolicsProbe(True, True, True, True)
    bha = opensim.Bhargava2004MuscleMetabolicsProbe(True, True, True, True, True)
    for probe in (umb, bha):
        probe.set_report_total_metabolics_only(False)
    muscles = model.getMuscles()
    for i in range(muscles.getSize()):
        umb.addMuscle(muscles.get(i).getName(), 0.5)
        bha.addMuscle(muscles.get(i).getName(), 0.5, 40.0, 133.0, 74.0, 111.0)
    model.addProbe(umb)
    model.addProbe(bha)
    return model, umb, bha


def test_metabolic_rates_match_opensim_probes():
    """Umberger2010 and Bhargava2004 per muscle and in total (with the basal rate) against
    OpenSim's probes on the same muscle states: random poses, speeds, activations, excitations
    and fibre lengths (concentric and eccentric, short and long fibres)."""
    model, umb, bha = probe_model("gait10dof18musc.osim")
    state = model.initSystem()
    ours = Muscles(OSIM / "gait10dof18musc.osim")
    muscles = model.getMuscles()
    rng = np.random.default_rng(3)
    seen = set()
    for s in random_states(model, state, 8, seed=11):
        controls = model.updControls(s)
        for i in range(muscles.getSize()):
            m = opensim.Millard2012EquilibriumMuscle.safeDownCast(muscles.get(i))
            m.setActivation(s, rng.uniform(0.02, 1.0))
            m.setFiberLength(s, rng.uniform(0.6, 1.5) * m.getOptimalFiberLength())
            controls.set(i, rng.uniform(0.0, 1.0))
        model.setControls(s, controls)
        model.realizeDynamics(s)
        ref_u, ref_b = umb.getProbeOutputs(s), bha.getProbeOutputs(s)
        total_u = total_b = ours.basal_rate(model.getTotalMass(s))
        for i in range(muscles.getSize()):
            m = muscles.get(i)
            st = dict(excitation=m.getControl(s), activation=m.getActivation(s),
                      norm_fiber_length=m.getNormalizedFiberLength(s), fiber_velocity=m.getFiberVelocity(s),
                      active_fiber_force=m.getActiveFiberForce(s), passive_fiber_force=m.getPassiveFiberForce(s),
                      active_force_length=m.getActiveForceLengthMultiplier(s))
            seen.add((st["fiber_velocity"] > 0, st["norm_fiber_length"] > 1))
            u, b = ours.metabolic_rates(m.getName(), st)
            assert u == pytest.approx(ref_u.get(i + 2), rel=0.01, abs=1e-9), f"{m.getName()} Umberger"
            assert b == pytest.approx(ref_b.get(i + 2), rel=0.01, abs=1e-9), f"{m.getName()} Bhargava"
            total_u, total_b = total_u + u, total_b + b
        assert total_u == pytest.approx(ref_u.get(0), rel=0.01)
        assert total_b == pytest.approx(ref_b.get(0), rel=0.01)
    assert len(seen) == 4, f"states cover concentric/eccentric x short/long fibres: {seen}"


def test_activation_dynamics_match_opensim():
    """First-order activation dynamics with each muscle's own time constants, against
    OpenSim's MuscleFirstOrderActivationDynamicModel."""
    for model_file in ["gait10dof18musc.osim", "gait2392_thelen2003muscle.osim"]:
        model, _ = load(model_file)
        ours = Muscles(OSIM / model_file)
        for i in range(model.getMuscles().getSize()):
            m = model.getMuscles().get(i)
            p = ours.properties(m.getName())
            ref = opensim.MuscleFirstOrderActivationDynamicModel(
                p["activation_time_constant"], p["deactivation_time_constant"], p["minimum_activation"], "act")
            for a, u in [(0.02, 0.9), (0.5, 0.1), (0.8, 0.8), (0.3, 1.0), (0.0, 0.0)]:
                assert ours.activation_derivative(m.getName(), a, u) == pytest.approx(ref.calcDerivative(a, u), rel=1e-12)


SIX = ["hip_flexion_r", "knee_angle_r", "ankle_angle_r", "hip_flexion_l", "knee_angle_l", "ankle_angle_l"]


def read_sto(path):
    """An OpenSim .sto file as (column names, rows)."""
    lines = pathlib.Path(path).read_text().splitlines()
    k = next(i for i, line in enumerate(lines) if line.strip() == "endheader")
    names = lines[k + 1].split("\t")
    rows = [[float(v) for v in line.split()] for line in lines[k + 2:] if line.strip()]
    return [n.strip() for n in names], np.array(rows)


def run_opensim_static_optimization(model, state, out, t0, t1):
    """OpenSim's StaticOptimization tool (AnalyzeTool) over [t0, t1] of the gait motion, with a
    StatesReporter so that the states it used can be read back."""
    mot = OSIM / "subject01_walk1_ik_for_rajagopal.mot"
    tool = opensim.AnalyzeTool()
    tool.setName("so")
    tool.setModel(model)
    tool.setCoordinatesFileName(str(mot))
    tool.setInitialTime(t0)
    tool.setFinalTime(t1)
    tool.setResultsDir(str(out))
    so = opensim.StaticOptimization()
    so.setStartTime(t0)
    so.setEndTime(t1)
    so.setUseMusclePhysiology(True)
    so.setActivationExponent(2)
    so.setConvergenceCriterion(1e-10)
    so.setMaxIterations(1000)
    tool.getAnalysisSet().cloneAndAppend(so)
    reporter = opensim.StatesReporter()
    reporter.setStartTime(t0)
    reporter.setEndTime(t1)
    tool.getAnalysisSet().cloneAndAppend(reporter)
    tool.setStatesFromMotion(state, opensim.Storage(str(mot)), True)
    tool.addAnalysisSetToModel()
    tool.run()
    return read_sto(out / "so_StaticOptimization_activation.sto"), read_sto(out / "so_StatesReporter_states.sto")


def rajagopal_six_free():
    """Rajagopal2016 with every coordinate but the six sagittal leg joints (and the coupled
    patellae) locked at its default, and a CoordinateActuator reserve of optimal force 1 N·m,
    unbounded, on each of the six."""
    model = opensim.Model(str(OSIM / "Rajagopal2016.osim"))
    coords = model.getCoordinateSet()
    for i in range(coords.getSize()):
        c = coords.get(i)
        if c.getName() not in SIX and not c.getName().endswith("_beta"):
            c.set_locked(True)
    for name in SIX:
        reserve = opensim.CoordinateActuator(name)
        reserve.setName("reserve_" + name)
        reserve.setOptimalForce(1.0)
        reserve.setMinControl(-np.inf)
        reserve.setMaxControl(np.inf)
        model.addForce(reserve)
    model.finalizeConnections()
    return model, model.initSystem()


def test_static_optimization_matches_opensim_tool(tmp_path):
    """Our solver on OpenSim's own lengths, speeds and moment arms (computeMomentArm) at the
    states OpenSim's StaticOptimization used, against the tool's activations and reserves.
    The tool solves acceleration constraints, equivalent (the other coordinates locked) to
    Σ a_i F_i r_ij + e_j = τ_j; τ_j is taken from the tool's own optimum through that equation,
    so the test checks the same problem (forces per activation, bounds, reserves in the cost)
    reaches the same optimum."""
    model, state = rajagopal_six_free()
    (anames, acts), (snames, states) = run_opensim_static_optimization(model, state, tmp_path, 0.6, 0.7)
    ours = Muscles(OSIM / "Rajagopal2016.osim")
    muscles = model.getMuscles()
    names = [muscles.get(i).getName() for i in range(muscles.getSize())]
    coords = [model.getCoordinateSet().get(n) for n in SIX]
    col = {n: k for k, n in enumerate(anames)}
    d_act, d_res = [], []
    for row, srow in zip(acts, states):
        assert abs(row[0] - srow[0]) < 1e-9
        for k, n in enumerate(snames[1:], start=1):
            if n.endswith("/value") or n.endswith("/speed"):
                model.setStateVariableValue(state, n, srow[k])
        model.realizeVelocity(state)
        lengths = [muscles.get(i).getLength(state) for i in range(len(names))]
        speeds = [muscles.get(i).getLengtheningSpeed(state) for i in range(len(names))]
        arms = [[muscles.get(i).computeMomentArm(state, c) for i in range(len(names))] for c in coords]
        force = [ours.so_force(n, lengths[i], speeds[i]) for i, n in enumerate(names)]
        a_ref = np.array([row[col[n]] for n in names])
        e_ref = np.array([row[col["reserve_" + c]] for c in SIX])
        tau = [float(np.dot(a_ref * force, arms[j]) + e_ref[j]) for j in range(6)]
        got = ours.static_optimization(arms, tau, lengths, speeds)
        d_act.append(np.array(got["activations"]) - a_ref)
        d_res.append(np.array(got["reserves"]) - e_ref)
    d_act, d_res = np.array(d_act), np.array(d_res)
    assert len(d_act) >= 5
    assert np.sqrt(np.mean(d_act ** 2)) <= 0.01 and np.max(np.abs(d_act)) <= 0.05, \
        f"activations: RMS {np.sqrt(np.mean(d_act ** 2)):.2e}, max {np.max(np.abs(d_act)):.2e}"
    assert np.max(np.abs(d_res)) <= 0.1, f"reserves differ by up to {np.max(np.abs(d_res)):.3f} N·m"


def test_rigid_tendon_state_and_its_metabolics_match_opensim():
    """Rajagopal2016's rigid-tendon muscles (ignore_tendon_compliance): fibre length, velocity,
    pennation, active and passive fibre force and tendon force from MTU length and speed, and
    both metabolic rates from that state, against OpenSim's muscle and probes at random poses,
    speeds, activations and excitations."""
    model = opensim.Model(str(OSIM / "Rajagopal2016.osim"))
    umb = opensim.Umberger2010MuscleMetabolicsProbe(True, True, True, True)
    bha = opensim.Bhargava2004MuscleMetabolicsProbe(True, True, True, True, True)
    muscles = model.getMuscles()
    rigid = [i for i in range(muscles.getSize()) if muscles.get(i).get_ignore_tendon_compliance()]
    assert len(rigid) == 34
    for probe in (umb, bha):
        probe.set_report_total_metabolics_only(False)
    for i in rigid:
        umb.addMuscle(muscles.get(i).getName(), 0.5)
        bha.addMuscle(muscles.get(i).getName(), 0.5, 40.0, 133.0, 74.0, 111.0)
    model.addProbe(umb)
    model.addProbe(bha)
    state = model.initSystem()
    ours = Muscles(OSIM / "Rajagopal2016.osim")
    rng = np.random.default_rng(5)
    checks = [("fiber_length", "getFiberLength"), ("fiber_velocity", "getFiberVelocity"),
              ("pennation_angle", "getPennationAngle"), ("active_fiber_force", "getActiveFiberForce"),
              ("passive_fiber_force", "getPassiveFiberForce"), ("tendon_force", "getTendonForce")]
    for s in random_states(model, state, 6, seed=13):
        controls = model.updControls(s)
        for i in rigid:
            opensim.Millard2012EquilibriumMuscle.safeDownCast(muscles.get(i)).setActivation(s, rng.uniform(0.0, 1.0))
        for i in range(muscles.getSize()):
            controls.set(i, rng.uniform(0.0, 1.0))
        model.setControls(s, controls)
        model.realizeDynamics(s)
        ref_u, ref_b = umb.getProbeOutputs(s), bha.getProbeOutputs(s)
        for k, i in enumerate(rigid):
            m = muscles.get(i)
            a, u = m.getActivation(s), m.getControl(s)
            st = ours.rigid_tendon(m.getName(), m.getLength(s), m.getLengtheningSpeed(s), a)
            for key, getter in checks:
                ref = getattr(m, getter)(s)
                assert st[key] == pytest.approx(ref, rel=1e-9, abs=1e-9), f"{m.getName()} {key}"
            st.update(excitation=u, activation=a)
            rate_u, rate_b = ours.metabolic_rates(m.getName(), st)
            assert rate_u == pytest.approx(ref_u.get(k + 2), rel=0.01, abs=1e-6), f"{m.getName()} Umberger"
            assert rate_b == pytest.approx(ref_b.get(k + 2), rel=0.01, abs=1e-6), f"{m.getName()} Bhargava"
