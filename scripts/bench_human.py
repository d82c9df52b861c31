#!/usr/bin/env python3
"""Time per inverse-dynamics call: fmu-human's engine against OpenSim 4.6's InverseDynamicsSolver,
on the same model and the same walking frames, measured in the same run.

    .venv/bin/python scripts/bench_human.py [--min-ratio 50]

For each model the frames of scripts/opensim_id.py (those of tests/python/test_human.py) are used (q, q', q'' from the .mot file).
OpenSim: per frame, state.setQ, state.setU (prepared vectors) and InverseDynamicsSolver.solve —
the work of one ID call, realization included. fmu-human: the `bench_id` example (release build),
which runs the code behind tau_int on the same frames (and the same through the FMU's in-process
fmi2_export::Instance: set 18 inputs, get 6 outputs). For reference, the FMU through FMPy
(fmi2SetReal of 18 inputs + fmi2GetReal of 6 outputs, Python/ctypes overhead included) is timed
too. The torques of both are compared, so both did the same work. Timings are medians of 5 repeats.
"""
import argparse
import pathlib
import subprocess
import sys
import tempfile
import time

import numpy as np
import opensim

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "scripts"))
import opensim_id as th  # noqa: E402  (frames, OpenSim harness, FMPy driver)

BENCH = ROOT / "target" / "release" / "examples" / "bench_id"
CASES = ["Rajagopal2016", "gait2392", "gait10dof18musc", "builtin"]


def opensim_time(ref, frames, signs):
    """Median µs per (setQ, setU, solve) and the torques in joint convention."""
    s = ref.state
    prepared, want = [], []
    for kin in frames:
        want.append(ref.joint_torques(kin, signs))  # sets q, u for this frame
        udot = opensim.Vector(ref.nu, 0.0)
        for j, c in enumerate(th.COORDS):
            udot.set(ref.u_index[c], signs[j] * kin[2][j])
        for dep, ind, fn, scale in ref.couplers:
            x, xd = s.getQ().get(ref.u_index[ind]), s.getU().get(ref.u_index[ind])
            xdd = udot.get(ref.u_index[ind])
            f1, f2 = scale * ref._f(fn, x, 1), scale * ref._f(fn, x, 2)
            udot.set(ref.u_index[dep], f2 * xd * xd + f1 * xdd)
        prepared.append((opensim.Vector(s.getQ()), opensim.Vector(s.getU()), udot))
    runs = []
    passes = 1
    while True:  # about 0.3 s per repeat
        t0 = time.perf_counter()
        for _ in range(passes):
            for q, u, udot in prepared:
                s.setQ(q)
                s.setU(u)
                ref.solver.solve(s, udot)
        dt = time.perf_counter() - t0
        if dt > 0.3 or passes > 1000:
            break
        passes *= 2
    runs.append(dt / (passes * len(prepared)))
    for _ in range(4):
        t0 = time.perf_counter()
        for _ in range(passes):
            for q, u, udot in prepared:
                s.setQ(q)
                s.setU(u)
                ref.solver.solve(s, udot)
        runs.append((time.perf_counter() - t0) / (passes * len(prepared)))
    return 1e6 * float(np.median(runs)), np.array(want)


def native_time(model_arg, frames, signs):
    with tempfile.TemporaryDirectory() as d:
        fin, fout = pathlib.Path(d, "frames.csv"), pathlib.Path(d, "tau.csv")
        np.savetxt(fin, frames.reshape(len(frames), 18), delimiter=",", fmt="%.17g")
        out = subprocess.run([str(BENCH), model_arg, str(fin), str(fout), ",".join(str(float(x)) for x in signs)],
                             check=True, capture_output=True, text=True).stdout
        fields = dict(kv.split("=") for kv in out.split())
        tau = np.loadtxt(fout, delimiter=",", ndmin=2)
    return float(fields["ns_per_call"]) / 1000.0, float(fields["instance_ns_per_call"]) / 1000.0, tau


def fmpy_time(model_file, frames, signs):
    fmu = th.HumanFmu(model_file, signs)
    try:
        t0 = time.perf_counter()
        for _ in range(5):
            for kin in frames:
                fmu.fmu.setReal(fmu.inputs, [float(x) for x in np.ravel(kin)])
                fmu.fmu.getReal(fmu.outputs)
        return 1e6 * (time.perf_counter() - t0) / (5 * len(frames))
    finally:
        fmu.close()


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--min-ratio", type=float, default=0.0,
                    help="exit 1 when the Rajagopal speed ratio is below this")
    args = ap.parse_args()
    subprocess.run(["cargo", "build", "-q", "--release", "-p", "fmu-human", "--example", "bench_id"],
                   cwd=ROOT, check=True)
    have_fmu = (ROOT / "target" / "fmu" / "human.fmu").exists()
    print(f"{'model':18} {'frames':>6} {'OpenSim us':>11} {'fmu-human us':>13} {'ratio':>7} "
          f"{'max |dtau| N.m':>15} {'FMU in-proc us':>15} {'via FMPy us':>12}")
    ratios = {}
    for name in CASES:
        osim_file, model_file, mot, signs = th.MODELS[name]
        frames = th.trajectory(mot, signs)
        ref = th.OpenSimID(osim_file)
        t_os, want = opensim_time(ref, frames, signs)
        t_rs, t_inst, got = native_time("builtin" if name == "builtin" else str(osim_file), frames, signs)
        err = float(np.max(np.abs(got - want)))
        t_fmpy = fmpy_time(model_file, frames, signs) if have_fmu else float("nan")
        ratios[name] = t_os / t_rs
        print(f"{name:18} {len(frames):6d} {t_os:11.2f} {t_rs:13.3f} {t_os / t_rs:7.1f} {err:15.2e} "
              f"{t_inst:15.3f} {t_fmpy:12.2f}")
        if err > 1e-6:
            print(f"  torques differ by {err} N.m: not the same computation", file=sys.stderr)
            return 1
    if ratios["Rajagopal2016"] < args.min_ratio:
        print(f"Rajagopal speed ratio {ratios['Rajagopal2016']:.1f} < {args.min_ratio}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
