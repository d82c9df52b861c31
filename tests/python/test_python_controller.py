"""The worked example examples/python-controller: a gait controller written in Python and
exported with pythonfmu replaces cpg.fmu in the paper's loop, built, packed and run with the
commands of its README.

cosim-master must load the pythonfmu binary unchanged (it expects its host to provide
libpython), the exoskeleton must track the controller's references, and an independent FMPy
master (tests/python/test_master.py's reference) must give the same values.
"""
import csv
import json
import os
import pathlib
import subprocess
import sys

import numpy as np
import pytest

from conftest import ROOT, fmu_path
from test_master import master_binary

EXAMPLE = ROOT / "examples" / "python-controller"
GAIT = ROOT / "tests" / "data" / "gait" / "winter_normal_angles.csv"
JOINTS = ["r_hip", "r_knee", "r_ankle", "l_hip", "l_knee", "l_ankle"]
STOP = 8.0


def venv_env():
    """The environment `. .venv/bin/activate` gives (the README's set-up)."""
    env = dict(os.environ)
    prefix = pathlib.Path(sys.prefix)
    env["VIRTUAL_ENV"] = str(prefix)
    env["PATH"] = f"{prefix / 'bin'}{os.pathsep}{env.get('PATH', '')}"
    for k in ("PYTHONPATH", "PYTHONHOME", "EXO_COSIM_LIBPYTHON", "EXO_COSIM_PYTHON"):
        env.pop(k, None)
    return env


def scenario_params():
    """The paper scenario's exoskeleton and human parameters (scripts/paper_params.txt; the
    cpg.* lines belong to the controller this example replaces)."""
    lines = [ln.split("#", 1)[0].strip() for ln in
             (ROOT / "scripts" / "paper_params.txt").read_text().splitlines()]
    return ["exo.control_mode=1"] + [ln for ln in lines if ln.startswith(("exo.", "human."))]


def connections():
    out = []
    for j in JOINTS:
        out += [f"exo.{k}_{j}=human.{k}_{j}" for k in ("q", "qd", "qdd")]
        out += [f"human.tau_int_{j}=exo.tau_int_{j}",
                f"ctl.q_ref_{j}=exo.q_ref_{j}", f"ctl.qd_ref_{j}=exo.qd_ref_{j}"]
    return out


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    work = tmp_path_factory.mktemp("python_controller")
    p = subprocess.run([sys.executable, "-m", "pythonfmu", "build", "-f",
                        str(EXAMPLE / "controller.py"), str(GAIT), "-d", str(work)],
                       capture_output=True, text=True, env=venv_env())
    assert p.returncode == 0, p.stdout + p.stderr
    fmu = work / "Controller.fmu"
    assert fmu.is_file()
    ssp = work / "python_controller.ssp"
    args = [str(master_binary()), "pack", str(ssp), "--stop-time", str(STOP), "--step", "0.1",
            "--component", f"exo={fmu_path('exo')}", "--component", f"human={fmu_path('human')}",
            "--component", f"ctl={fmu}"]
    for c in connections():
        args += ["--connect", c]
    for prm in scenario_params():
        args += ["--param", prm]
    p = subprocess.run(args, capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    return work, ssp


@pytest.fixture(scope="module")
def run(built):
    """cosim-master's run of the example, in the environment the README sets up."""
    work, ssp = built
    out = work / "run.csv"
    p = subprocess.run([str(master_binary()), "run", str(ssp), "-o", str(out)],
                       capture_output=True, text=True, env=venv_env())
    assert p.returncode == 0, p.stderr
    with open(out, newline="") as f:
        rows = list(csv.reader(f))
    return p.stderr, rows[0], np.array([[float(x) for x in r] for r in rows[1:]])


def test_cosim_master_runs_the_pythonfmu_controller_and_the_exo_tracks_it(run):
    stderr, header, data = run
    assert "libpython" in stderr and "with global symbols" in stderr, stderr
    col = {name: data[:, i] for i, name in enumerate(header)}
    assert col["time"][-1] == pytest.approx(STOP)
    after = col["time"] >= 2.0
    for j in JOINTS:
        ref, q = col[f"ctl.q_ref_{j}"], col[f"exo.q_{j}"]
        # The controller's output is the gait, not a constant: the hip swings ~0.5 rad.
        assert np.ptp(ref[after]) > (0.3 if j.endswith("hip") else 0.1), j
        rmse = float(np.sqrt(np.mean((q[after] - ref[after]) ** 2)))
        assert rmse < 0.1, f"{j}: tracking RMSE {rmse:.3f} rad after 2 s"
        assert np.all(np.isfinite(col[f"human.tau_int_{j}"]))


# The FMPy master of test_master.py, run in a child process. pythonfmu 0.7's library
# destructor (finalizePythonInterpreter) reads memory its own static destructors already freed
# at process exit (valgrind shows it in cosim-master too); in a Python host this sometimes
# corrupts the heap at exit (2 crashes in 5 runs with faulthandler on). The child therefore
# leaves with os._exit once its results are written: the results are unaffected, the exit is.
REFERENCE = """
import json, os, pathlib, sys
sys.path[:0] = [sys.argv[1], sys.argv[2]]
from test_master import Reference
from ssp_model import Scenario
work = pathlib.Path(sys.argv[4])
ref = Reference(Scenario(sys.argv[3], work / "unpacked"), work)
recorded = []
for col in json.loads(sys.argv[5]):
    comp = max((n for n in ref.names if col.startswith(n + ".")), key=len)
    c = ref.names.index(comp)
    recorded.append((c, ref.models[c].index[col[len(comp) + 1:]]))
rows = ref.run(recorded, "jacobi")
(work / "reference.json").write_text(json.dumps(rows))
sys.stdout.flush()
os._exit(0)
"""


def test_fmpy_gives_the_same_values(built, run, tmp_path):
    _, ssp = built
    _, header, data = run
    p = subprocess.run([sys.executable, "-c", REFERENCE, str(ROOT / "tests" / "python"),
                        str(ROOT / "scripts"), str(ssp), str(tmp_path), json.dumps(header[1:])],
                       capture_output=True, text=True, env=venv_env())
    assert p.returncode == 0, p.stdout + p.stderr
    expected = np.array(json.loads((tmp_path / "reference.json").read_text()), dtype=float)
    # 81 points × (time + 36 connected outputs), every one within 1e-12.
    assert expected.shape == data.shape == (int(STOP / 0.1) + 1, 37)
    diff = np.abs(expected - data)
    worst = np.unravel_index(int(np.argmax(diff)), diff.shape)
    assert diff.max() <= 1e-12, f"{header[worst[1]]} at t = {data[worst[0], 0]}: {diff.max()}"


def test_a_sweep_resets_the_pythonfmu_controller_between_runs(built, tmp_path):
    """cosim-master sweep reuses the instances (fmi2Reset between runs) of an FMU exported by
    another tool too: the table equals the one from fresh instances for every run, and the
    third run, a repeat of the first, equals it."""
    _, ssp = built
    table = tmp_path / "runs.csv"
    table.write_text("exo.kp_r_hip,exo.disturbance_torque\n400,-20\n250,-35\n400,-20\n")
    outs = {}
    for mode in ("reuse", "fresh"):
        outs[mode] = tmp_path / f"{mode}.csv"
        args = [str(master_binary()), "sweep", str(ssp), "--table", str(table), "--jobs", "1",
                "-o", str(outs[mode]), "--stop-time", "3"]
        p = subprocess.run(args + (["--fresh-instances"] if mode == "fresh" else []),
                           capture_output=True, text=True, env=venv_env())
        assert p.returncode == 0, p.stderr
        assert "note:" not in p.stderr, p.stderr  # no fmi2Reset failed
    reuse, fresh = outs["reuse"].read_text(), outs["fresh"].read_text()
    assert reuse == fresh
    rows = [r.split(",", 1)[1] for r in reuse.splitlines()[1:]]
    assert len(rows) == 3 and rows[0] == rows[2] != rows[1]
    assert ",ok," in rows[0]
