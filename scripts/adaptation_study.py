#!/usr/bin/env python3
"""The adapting person (issue 23) in active_cadence: 120 s with the CPG's own adaptation off
(the fixed-trajectory position controller), the person's error-effort adaptation
(human.adaptation_person) on and off. Per stride of the person's own right-leg phase
(human.intent_phase_r), the person's effort: RMS over the stride of the norm of tau_cns over the
six joints, sqrt(mean_t sum_j tau_cns_j^2). Writes out/adaptation/: slacking.png, strides.csv and
adaptation.json. Runs in this process through exo_cosim (scripts/build first).

Usage: .venv/bin/python scripts/adaptation_study.py [--stop-time 120] [--out out/adaptation]
       [--param human.adaptation_rate=5 ...]
"""
import argparse
import json
import math
import pathlib

import numpy as np

import exo_cosim

from study import JOINTS, ROOT, SSP as SSP_DIR

SSP = SSP_DIR / "active_cadence.ssp"
RECORD = ["human.tau_cns_*", "human.intent_phase_r"]


def run(session, stop, adapting, extra):
    params = {"cpg.adaptation": False, "human.adaptation_person": adapting, **extra}
    return session.run(params, stop_time=stop, record=RECORD)


def per_stride(df):
    """[(stride index, RMS effort in N.m)] over the complete strides of the right leg's own
    phase (the first, partial one and the last, unfinished one left out)."""
    stride = np.floor(df["human.intent_phase_r"].to_numpy() / (2.0 * math.pi)).astype(int)
    tau = np.stack([df[f"human.tau_cns_{j}"].to_numpy() for j in JOINTS])
    sq = (tau ** 2).sum(axis=0)
    out = []
    for k in range(stride.min() + 1, stride.max()):
        m = stride == k
        out.append((int(k), float(np.sqrt(sq[m].mean()))))
    return out


def figure(path, fixed, adapting, extra):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6.5, 3.6))
    ax.plot([k for k, _ in fixed], [e for _, e in fixed], "o-", label="fixed internal model")
    ax.plot([k for k, _ in adapting], [e for _, e in adapting], "s-",
            label="adapting person (error-effort rule)")
    ax.set_xlabel("stride of the person's own phase")
    ax.set_ylabel("RMS |tau_cns| per stride (N.m)")
    given = ", ".join(f"{k}={v:.4g}" for k, v in extra.items())
    ax.set_title("active_cadence, fixed CPG" + (f", {given}" if given else ""), fontsize=9)
    ax.set_ylim(bottom=0)
    ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=120)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--stop-time", type=float, default=120.0)
    ap.add_argument("--out", type=pathlib.Path, default=ROOT / "out" / "adaptation")
    ap.add_argument("--param", action="append", default=[], help="component.variable=value")
    a = ap.parse_args()
    if not SSP.exists():
        raise SystemExit(f"{SSP} does not exist: run scripts/build first")
    extra = {}
    for p in a.param:
        k, v = p.split("=", 1)
        extra[k] = float(v)
    a.out.mkdir(parents=True, exist_ok=True)
    session = exo_cosim.Session(SSP)
    fixed = per_stride(run(session, a.stop_time, False, extra))
    adapting = per_stride(run(session, a.stop_time, True, extra))
    with open(a.out / "strides.csv", "w") as f:
        f.write("stride,effort_fixed_Nm,effort_adapting_Nm\n")
        a0, a1 = dict(fixed), dict(adapting)
        for k in sorted(set(a0) | set(a1)):
            cells = [f"{d[k]:.6g}" if k in d else "" for d in (a0, a1)]
            f.write(f"{k},{cells[0]},{cells[1]}\n")
    summary = {
        "stop_time_s": a.stop_time, "params": extra, "strides_fixed": len(fixed), "strides_adapting": len(adapting),
        "fixed_first_Nm": fixed[0][1], "fixed_last_Nm": fixed[-1][1],
        "adapting_first_Nm": adapting[0][1], "adapting_last_Nm": adapting[-1][1],
        "adapting_last_over_first": adapting[-1][1] / adapting[0][1],
        "adapting_falls_every_stride": all(b[1] < a_[1] for a_, b in zip(adapting, adapting[1:])),
    }
    (a.out / "adaptation.json").write_text(json.dumps(summary, indent=2) + "\n")
    figure(a.out / "slacking.png", fixed, adapting, extra)
    print(json.dumps(summary, indent=2))


if __name__ == "__main__":
    main()
