"""The transparent device (exoskeleton torque-free: zero PD gains, its own links' gravity
compensated) with the hemiparetic person in compliant straps (hemiparetic_compliant.ssp, human
dynamics = 2) at the 0.1 s exchange. The human FMU hands the straps' torque to the
exoskeleton, which holds it over the step: a feedback loop on the 5000 N/m straps sampled far
below their rate, which diverges within a second. With the straps' joint-space stiffness and
damping applied inside the exoskeleton's step (exo.strap_*, fmu-exo README; the values
bench/standard.toml gives the torque-mode baselines) the run lasts its 20 s with a bounded
interaction torque; with the parameters at 0 it is the held exchange, bit for bit."""
import tomllib

import numpy as np
import pytest

import exo_cosim
from conftest import ROOT

SSP = ROOT / "target" / "ssp" / "hemiparetic_compliant.ssp"
JOINTS = ["r_hip", "r_knee", "r_ankle", "l_hip", "l_knee", "l_ankle"]
STRAPS = ["thigh_r", "shank_r", "foot_r", "thigh_l", "shank_l", "foot_l"]


def baseline(name):
    """A controller of bench/standard.toml as {component.variable: value}."""
    suite = tomllib.loads((ROOT / "bench" / "standard.toml").read_text())
    c = next(c for c in suite["controller"] if c["name"] == name)
    return {k: float(v) if v not in ("true", "false") else v == "true"
            for k, v in (p.split("=", 1) for p in c["params"])}


def without_straps(params):
    return {k: v for k, v in params.items() if not k.startswith("exo.strap_")}


@pytest.fixture(scope="module")
def session():
    return exo_cosim.Session(SSP)


def tau_int(r):
    return np.array([r[f"human.tau_int_{j}"] for j in JOINTS])


def test_the_transparent_device_runs_the_straps_with_their_stiffness_inside_the_step(session):
    params = baseline("transparent")
    assert params["exo.strap_stiffness_r_hip"] > 0.0
    r = session.run(params, step=0.1, record=["human.tau_int_*", "human.cuff_f*"])
    t, tau = np.asarray(r["time"]), tau_int(r)
    assert t[-1] == pytest.approx(20.0) and np.isfinite(tau).all()
    # Measured: peak |tau_int| 31.4 N.m, strap forces below 90 N (the benchmark's bound: 300).
    assert np.abs(tau).max() < 60.0, np.abs(tau).max()
    fx = np.array([r[f"human.cuff_fx_{s}"] for s in STRAPS])
    fy = np.array([r[f"human.cuff_fy_{s}"] for s in STRAPS])
    assert np.hypot(fx, fy).max() < 200.0


def test_held_over_the_step_the_straps_diverge(session):
    with pytest.raises(exo_cosim.CosimError) as e:
        session.run(without_straps(baseline("transparent")), step=0.1)
    # Measured: the human's inputs are NaN at 0.7 s.
    assert e.value.results["time"].iloc[-1] < 2.0


def test_the_straps_parameters_at_zero_are_the_held_exchange_bit_for_bit(session):
    # The scenario as packed: the device's PD tracking the CPG.
    plain = session.run(stop_time=3.0, record=["human.tau_int_*", "exo.q_*"])
    zero = {f"exo.strap_{k}_{j}": 0.0 for k in ("stiffness", "damping") for j in JOINTS}
    again = session.run(zero, stop_time=3.0, record=["human.tau_int_*", "exo.q_*"])
    assert plain.equals(again)
