"""The exoskeleton FMU (target/fmu/exo.fmu) through FMPy against the in-process Rust run of the
same model (fmu-exo/examples/exo_run.rs): the same inputs must give bit-identical outputs.
And `fmpy validate` is clean, and the packaged documentation explains the model."""
import csv
import subprocess
import sys
import zipfile

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu

from conftest import ROOT, fmu_path, bit_mismatches, read_columns

STEP = 0.01
STOP = 2.0
JOINTS = ["r_hip", "r_knee", "r_ankle", "l_hip", "l_knee", "l_ankle"]
# Slider pelvis on a moving belt with contact, gravity compensation, a rate limit and the
# disturbance window inside the run, so every part of the model is exercised.
PARAMS = {
    "pelvis_mode": 1,
    "bws_fraction": 0.4,
    "pelvis_clearance": -0.02,
    "belt_speed": 0.3,
    "gravity_compensation": True,
    "tau_rate_max": 2000.0,
    "disturbance_joint": 1,
    "disturbance_start": 0.5,
    "disturbance_stop": 0.8,
}


def input_steps():
    """Inputs held over each communication step k: a stepping-like reference on both legs,
    its velocity, and a seeded random interaction torque."""
    n = int(round(STOP / STEP))
    t = np.arange(n) * STEP
    w = 2.0 * np.pi * 1.2
    names, cols = [], []
    for side, phase in ((0, 0.0), (1, np.pi)):
        s = np.sin(w * t + phase)
        c = np.cos(w * t + phase)
        ref = [0.3 * s, 0.45 - 0.4 * c, 0.12 * s]
        dref = [0.3 * w * c, 0.4 * w * s, 0.12 * w * c]
        for j in range(3):
            names.append(f"q_ref_{JOINTS[3 * side + j]}")
            cols.append(ref[j])
        for j in range(3):
            names.append(f"qd_ref_{JOINTS[3 * side + j]}")
            cols.append(dref[j])
    for j in JOINTS:
        names.append(f"tau_cmd_{j}")
        cols.append(np.zeros(n))
    rng = np.random.default_rng(5)
    for j in JOINTS:
        names.append(f"tau_int_{j}")
        cols.append(rng.uniform(-3.0, 3.0, size=n))
    return names, np.column_stack(cols)


def fmpy_signals(names, values):
    """Piecewise-constant FMPy input table: a time event (two rows at the same time) at every
    communication point, so `Input.apply(t, after_event=True)` returns exactly the value of
    the step that starts at t."""
    n = values.shape[0]
    rows = [(0.0, *values[0])]
    for k in range(1, n):
        t = k * STEP  # the same float FMPy computes as start_time + n_steps * output_interval
        rows.append((t, *values[k - 1]))
        rows.append((t, *values[k]))
    rows.append((n * STEP, *values[n - 1]))
    dtype = [("time", np.float64)] + [(name, np.float64) for name in names]
    return np.array(rows, dtype=dtype)


def param_text(v):
    if isinstance(v, bool):
        return "true" if v else "false"
    return repr(v)


def run_rust(tmp_path, names, values):
    inp = tmp_path / "in.csv"
    out = tmp_path / "out.csv"
    n = values.shape[0]
    with open(inp, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["time", *names])
        for k in range(n + 1):
            row = values[min(k, n - 1)]
            w.writerow([repr(k * STEP), *(repr(float(x)) for x in row)])
    cmd = ["cargo", "run", "--release", "-q", "-p", "fmu-exo", "--example", "exo_run", "--",
           str(inp), str(out)] + [f"{k}={param_text(v)}" for k, v in PARAMS.items()]
    proc = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    return read_columns(out)


def test_simulate_fmu_matches_the_in_process_model_bit_for_bit(tmp_path):
    path = fmu_path("exo")
    md = read_model_description(str(path))
    outputs = [v.name for v in md.modelVariables if v.causality == "output"]
    names, values = input_steps()
    result = simulate_fmu(
        str(path),
        start_time=0.0,
        stop_time=STOP,
        output_interval=STEP,
        input=fmpy_signals(names, values),
        start_values=PARAMS,
        output=outputs,
    )
    rust = run_rust(tmp_path, names, values)
    n = int(round(STOP / STEP)) + 1
    assert len(result) == n and len(rust["time"]) == n, (len(result), len(rust["time"]))
    assert np.array_equal(result["time"], rust["time"])
    mismatched = bit_mismatches(result, rust, outputs)
    assert not mismatched, "\n".join(mismatched[:10])
    # The run is not trivial: the feet touch the belt, the switches change, the
    # disturbance shows in the delivered hip torque, and nothing diverged.
    assert result["grf_r"].max() > 50.0 and result["grf_l"].max() > 50.0
    switches = [np.count_nonzero(result[s]) for s in ("heel_r", "toe_r", "heel_l", "toe_l")]
    assert any(0 < c < n for c in switches), switches
    t = result["time"]
    window = (t > 0.5 + 1e-9) & (t <= 0.8 + 1e-9)
    assert np.all(np.abs(result["tau_motor_r_hip"][window]) <= 40.0 + 20.0)
    assert np.all(np.abs(result["tau_motor_r_hip"][~window]) <= 40.0)
    assert all(np.all(np.isfinite(np.asarray(result[name], dtype=float))) for name in outputs)


def test_fmpy_validate_reports_no_problems():
    path = fmu_path("exo")
    proc = subprocess.run([sys.executable, "-m", "fmpy.cli", "validate", str(path)],
                          capture_output=True, text=True)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert "No problems found" in proc.stdout, proc.stdout


def test_interface_names_units_and_descriptions():
    md = read_model_description(str(fmu_path("exo")))
    by_name = {v.name: v for v in md.modelVariables}
    for j in JOINTS:
        for n in ("q_ref", "qd_ref", "tau_cmd", "tau_int"):
            assert by_name[f"{n}_{j}"].causality == "input"
        for n in ("q", "qd", "qdd", "tau_motor"):
            assert by_name[f"{n}_{j}"].causality == "output"
    for n in ("grf_r", "grf_l"):
        assert by_name[n].causality == "output" and by_name[n].unit == "N"
    for n in ("heel_r", "toe_r", "heel_l", "toe_l"):
        assert by_name[n].type == "Boolean" and by_name[n].causality == "output"
    for v in md.modelVariables:
        assert v.description, v.name
    assert by_name["tau_max"].start == "40.0" or float(by_name["tau_max"].start) == 40.0
    assert by_name["q_r_hip"].unit == "rad" and by_name["tau_motor_r_hip"].unit == "N.m"


def test_documentation_explains_the_model():
    with zipfile.ZipFile(fmu_path("exo")) as z:
        html = z.read("documentation/index.html").decode()
    for phrase in ["rapier3d", "unverified", "dorsiflexion", "after saturation", "bit-identically",
                   "bws_fraction", "-tau_int"]:
        assert phrase in html, phrase


@pytest.mark.parametrize("engine", [0, 1])
def test_fmu_state_restore_through_the_c_api_continues_bit_identically(engine):
    """fmi2GetFMUstate / fmi2SetFMUstate and the serialized form, through FMPy's FMU2Slave:
    restoring a state taken in contact and stepping again repeats the outputs bit for bit,
    with either physics engine."""
    from fmpy import extract
    from fmpy.fmi2 import FMU2Slave

    path = fmu_path("exo")
    md = read_model_description(str(path))
    assert md.coSimulation.canGetAndSetFMUstate and md.coSimulation.canSerializeFMUstate
    vr = {v.name: v.valueReference for v in md.modelVariables}
    outputs = [v.valueReference for v in md.modelVariables if v.causality == "output" and v.type == "Real"]
    unzipdir = extract(str(path))
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir,
                    modelIdentifier=md.coSimulation.modelIdentifier, instanceName="exo")
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.setInteger([vr["pelvis_mode"], vr["engine"]], [1, engine])
    fmu.setReal([vr["bws_fraction"], vr["pelvis_clearance"]], [0.3, 0.0])
    fmu.exitInitializationMode()
    refs = [vr[f"q_ref_{j}"] for j in JOINTS]

    def run(t0, n):
        out = []
        for k in range(n):
            t = t0 + k * STEP
            s = np.sin(2 * np.pi * t)
            fmu.setReal(refs, [0.3 * s, 0.4 + 0.3 * s, 0.1 * s, -0.3 * s, 0.4 - 0.3 * s, -0.1 * s])
            fmu.doStep(currentCommunicationPoint=t, communicationStepSize=STEP)
            out.append(fmu.getReal(outputs))
        return np.array(out)

    run(0.0, 50)
    assert fmu.getReal([vr["grf_r"]])[0] > 10.0
    state = fmu.getFMUState()
    blob = fmu.serializeFMUstate(state)
    first = run(0.5, 40)
    fmu.setFMUState(state)
    again = run(0.5, 40)
    fmu.setFMUState(fmu.deSerializeFMUstate(blob))
    third = run(0.5, 40)
    fmu.freeFMUState(state)
    fmu.terminate()
    fmu.freeInstance()
    assert np.array_equal(first.view(np.uint64), again.view(np.uint64))
    assert np.array_equal(first.view(np.uint64), third.view(np.uint64))


def _coupled_run(H, added_mass, T=4.0, f0=0.2):
    """exo + human FMUs exchanging at step H (the paper's torque coupling: exo q, qd, qdd ->
    human inverse dynamics -> tau_int -> exo), exo in position mode on a gait-like reference,
    pelvis fixed, no ground. With added_mass the human's mass matrix goes to the exo's M_h_*
    inputs too. Returns the joint RMSE after 1 s, or None if the run diverged."""
    from fmpy import extract
    from fmpy.fmi1 import FMICallException
    from fmpy.fmi2 import FMU2Slave

    def load(name):
        path = fmu_path(name)
        md = read_model_description(str(path))
        f = FMU2Slave(guid=md.guid, unzipDirectory=extract(str(path)),
                      modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
        f.instantiate()
        f.setupExperiment(startTime=0.0)
        f.enterInitializationMode()
        return f, {v.name: v.valueReference for v in md.modelVariables}

    exo, ev = load("exo")
    hum, hv = load("human")
    exo.setBoolean([ev["ground_enabled"], ev["gravity_compensation"]], [False, True])
    # The torque exchange (coupling 0) or the added-mass coupling (1), not the default rigid one.
    exo.setInteger([ev["coupling"]], [1 if added_mass else 0])
    if added_mass:
        hum.setBoolean([hv["mass_matrix_outputs"]], [True])
    exo.exitInitializationMode()
    hum.exitInitializationMode()
    pairs = [(3 * s + a, 3 * s + b) for s in range(2) for a in range(3) for b in range(a, 3)]
    w = 2 * np.pi * f0
    def ref(t):
        q, qd = [], []
        for ph in (w * t, w * t + np.pi):
            q += [0.3 * np.sin(ph), 0.5 - 0.45 * np.cos(ph), 0.1 * np.sin(ph)]
            qd += [0.3 * w * np.cos(ph), 0.45 * w * np.sin(ph), 0.1 * w * np.cos(ph)]
        return q, qd
    err = []
    try:
        for k in range(int(round(T / H))):
            t = k * H
            kin = exo.getReal([ev[f"{p}_{j}"] for p in ("q", "qd", "qdd") for j in JOINTS])
            hum.setReal([hv[f"{p}_{j}"] for p in ("q", "qd", "qdd") for j in JOINTS], kin)
            tau = hum.getReal([hv[f"tau_int_{j}"] for j in JOINTS])
            if not np.all(np.isfinite(tau)) or np.abs(tau).max() > 1e4:
                return None
            exo.setReal([ev[f"tau_int_{j}"] for j in JOINTS], tau)
            if added_mass:
                names = [f"{JOINTS[a]}_{JOINTS[b]}" for a, b in pairs]
                exo.setReal([ev[f"M_h_{n}"] for n in names], hum.getReal([hv[f"M_{n}"] for n in names]))
            q_ref, qd_ref = ref(t)
            exo.setReal([ev[f"q_ref_{j}"] for j in JOINTS], q_ref)
            exo.setReal([ev[f"qd_ref_{j}"] for j in JOINTS], qd_ref)
            exo.doStep(currentCommunicationPoint=t, communicationStepSize=H)
            hum.doStep(currentCommunicationPoint=t, communicationStepSize=H)
            q = np.array(exo.getReal([ev[f"q_{j}"] for j in JOINTS]))
            if not np.all(np.isfinite(q)) or np.abs(q).max() > 10:
                return None
            if t + H > 1.0:
                err.append(q - np.array(ref(t + H)[0]))
    except FMICallException:  # the exo reports a diverged physics as an FMU error
        return None
    finally:
        for f in (exo, hum):
            f.terminate()
            f.freeInstance()
    return np.sqrt(np.mean(np.array(err) ** 2, axis=0))


def test_added_mass_inputs_keep_the_coupling_with_the_human_fmu_stable_at_small_steps():
    """With the human FMU's tau_int alone, the exchange is stable at the paper's 0.1 s and
    diverges at 0.01 s (the human's inertia arrives one step late); handing the human's mass
    matrix to M_h_* keeps it stable and tracking."""
    plain_coarse = _coupled_run(0.1, False)
    assert plain_coarse is not None and np.all(plain_coarse < 0.1), plain_coarse
    assert _coupled_run(0.01, False) is None
    rmse = _coupled_run(0.01, True)
    assert rmse is not None and np.all(rmse < 0.05), rmse
