#!/usr/bin/env python3
"""A parameter study of the paper scenario with exo_cosim.sweep, written to out/sweep/:

1,024 runs of `paper_gait.ssp` (20 s each): the CPG's adaptation gains (every psi, lambda and
beta the scenario runs with, scaled by 0, 0.5, 1, 2) against the right-hip perturbation's
size (−10 … −40 N·m for 0.5 s) and onset (5, 8, 11, 14 s), and the built-in human model's
height (1.6 … 1.9 m) and mass (55 … 100 kg) — fmu-human's body_height and body_mass, with
model_file empty (the built-in model instead of the default .osim).

Writes results.parquet and results.csv (parameters, status, built-in and study metrics, one row a
run), heatmap.png, and summary.md (the tables, wall time, runs per second, and the scaling from
1 worker to all cores measured by scripts/bench_sweep.py in the same run).

Usage: .venv/bin/python scripts/sweep_study.py [--out out/sweep] [--bench-runs 96]
       [--bench-rounds 7]
"""
import argparse
import itertools
import json
import os
import pathlib
import sys
import time

import numpy as np
import pandas as pd

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "scripts"))
import bench_sweep  # noqa: E402
from study import JOINTS  # noqa: E402

SSP = ROOT / "target" / "ssp" / "paper_gait.ssp"
GAIN_SCALE = [0.0, 0.5, 1.0, 2.0]
TORQUE = [-10.0, -20.0, -30.0, -40.0]
ONSET = [5.0, 8.0, 11.0, 14.0]
HEIGHT = [1.6, 1.7, 1.8, 1.9]
MASS = [55.0, 70.0, 85.0, 100.0]
DURATION = 0.5
# A passive leg's interaction torque stays below ~50 N·m (out/paper/summary.md); far beyond
# that the coupling is diverging (the added-mass effect of a held-torque exchange, README).
DIVERGED_NM = 200.0


def paper_gains():
    """The adaptation gains (psi, lambda, beta) the scenario runs with, name → value: the
    scenario's bindings over the CPG's defaults."""
    import exo_cosim
    info = exo_cosim.inspect(SSP)
    v = info["variables"]
    names = v["name"][v["name"].str.match(r"cpg\.(psi|lambda|beta)_")]
    start = dict(zip(v["name"], v["start"]))
    return {n: float(info["parameters"].get(n, start[n])) for n in names}


def table():
    gains = paper_gains()
    rows = []
    for g, tau, onset, h, m in itertools.product(GAIN_SCALE, TORQUE, ONSET, HEIGHT, MASS):
        row = {"gain_scale": g}
        row.update({k: v * g for k, v in gains.items()})
        row.update({"exo.disturbance_torque": tau, "exo.disturbance_start": onset,
                    "exo.disturbance_stop": onset + DURATION, "human.body_height": h,
                    "human.body_mass": m})
        rows.append(row)
    return rows


def max_hip_deviation(d):
    """Largest right-hip tracking error after the 2 s settling (rad): the perturbation's
    peak effect on the motion."""
    m = d["time"] >= 2.0 - 1e-9
    return float(np.max(np.abs(d["exo.q_r_hip"][m] - d["cpg.q_ref_r_hip"][m])))


def run_study(out, subset=None):
    import exo_cosim
    rows = table()
    if subset:
        rows = rows[::max(1, len(rows) // subset)][:subset]
    scale = [r.pop("gain_scale") for r in rows]
    t0 = time.perf_counter()
    df = exo_cosim.sweep(SSP, rows, metrics=[max_hip_deviation],
                         params={"exo.disturbance_joint": 1, "human.model_file": ""},
                         record=["exo.q_*", "cpg.q_ref_*", "human.tau_int_*", "exo.tau_motor_*"])
    wall = time.perf_counter() - t0
    df.insert(1, "gain_scale", scale)
    df["total_rms_tau_int"] = sum(df[f"rms_tau_int_{j}"] for j in JOINTS)
    df.to_parquet(out / "results.parquet")
    df.to_csv(out / "results.csv", index=False)
    (out / "study.json").write_text(json.dumps({"runs": len(df), "wall_s": wall}) + "\n")
    return df, wall


def heatmap(df, out):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    panels = [("gain_scale", "human.body_mass", "total_rms_tau_int",
               "total RMS τ_int (N·m), mean over the rest"),
              ("exo.disturbance_start", "exo.disturbance_torque", "max_hip_deviation",
               "max right-hip tracking error (rad), mean over the rest")]
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.5))
    pivots = []
    for ax, (row, col, value, title) in zip(axes, panels):
        p = df[df["status"] == "ok"].pivot_table(index=row, columns=col, values=value,
                                                 aggfunc="mean")
        pivots.append((row, col, value, p))
        im = ax.imshow(p.to_numpy(), origin="lower", aspect="auto", cmap="viridis")
        ax.set_xticks(range(len(p.columns)), [f"{c:g}" for c in p.columns])
        ax.set_yticks(range(len(p.index)), [f"{i:g}" for i in p.index])
        ax.set_xlabel(col)
        ax.set_ylabel(row)
        ax.set_title(title, fontsize=9)
        for (i, j), v in np.ndenumerate(p.to_numpy()):
            ax.text(j, i, f"{v:.3g}", ha="center", va="center", color="w", fontsize=8)
        fig.colorbar(im, ax=ax)
    fig.suptitle(f"paper_gait.ssp: {len(df)} runs (exo_cosim.sweep)")
    fig.tight_layout()
    fig.savefig(out / "heatmap.png", dpi=110)
    plt.close(fig)
    return pivots


def md_pivot(row, col, value, p):
    lines = [f"{value}: rows {row}, columns {col} (mean over the other parameters)", "",
             f"| {row} \\ {col} | " + " | ".join(f"{c:g}" for c in p.columns) + " |",
             "|---|" + "---|" * len(p.columns)]
    for i, r in p.iterrows():
        lines.append(f"| {i:g} | " + " | ".join(f"{v:.4g}" for v in r) + " |")
    return lines + [""]


def summary(df, wall, pivots, bench, out):
    ok = df["status"] == "ok"
    n = len(df)
    cores = os.cpu_count()
    best = df[ok].nsmallest(1, "total_rms_tau_int").iloc[0]
    diverged = df["max_abs_tau_int"] > DIVERGED_NM
    L = ["# exo-cosim: a parameter study of the paper scenario", "",
         "Generated by `scripts/studies` (`scripts/sweep_study.py`) with `exo_cosim.sweep` on a "
         f"LocalCluster of {cores} worker processes (one per core). {n} runs of "
         "`paper_gait.ssp`, 20 s each: the CPG's adaptation gains (every psi, lambda and beta "
         "the scenario runs with, scaled by `gain_scale`; 0 = no adaptation) × the "
         f"right-hip perturbation's size ({', '.join(f'{t:g}' for t in TORQUE)} N·m for "
         f"{DURATION:g} s) × its onset ({', '.join(f'{t:g}' for t in ONSET)} s) × the "
         "built-in human model's (`human.model_file` empty) height "
         f"({', '.join(f'{h:g}' for h in HEIGHT)} m) × mass "
         f"({', '.join(f'{m:g}' for m in MASS)} kg).", "",
         f"- wall time {wall:.1f} s for {n} runs: **{n / wall:.2f} runs per second** on "
         f"{cores} cores (load average {os.getloadavg()[0]:.1f} at the end; the machine is "
         "shared)",
         f"- runs that failed: {int((~ok).sum())}; runs with non-finite values: "
         f"{int((df['nonfinite'] > 0).sum())}; runs whose interaction torque exceeded "
         f"{DIVERGED_NM:g} N·m (a diverging coupling): {int(diverged.sum())} — by "
         "body mass " + ", ".join(f"{m:g} kg: {int(diverged[df['human.body_mass'] == m].sum())}"
                                  for m in MASS),
         f"- lowest total RMS interaction torque: {best['total_rms_tau_int']:.2f} N·m at "
         f"gain_scale {best['gain_scale']:g}, height {best['human.body_height']:g} m, mass "
         f"{best['human.body_mass']:g} kg", "",
         "Every row: `results.parquet` / `results.csv` (parameters, status, the built-in "
         "metrics and `max_hip_deviation`). Figure: `heatmap.png`.", ""]
    L += ["## Tables", ""]
    for p in pivots:
        L += md_pivot(*p)
    L += ["## Scaling from 1 worker to all cores", ""]
    L += [bench.rstrip(), ""]
    (out / "summary.md").write_text("\n".join(L))


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", default=str(ROOT / "out" / "sweep"))
    ap.add_argument("--bench-runs", type=int, default=96)
    ap.add_argument("--bench-rounds", type=int, default=7)
    ap.add_argument("--bench-stop-time", type=float, default=20.0)
    ap.add_argument("--bench-only", action="store_true",
                    help="keep the study's results in OUT (results.parquet, study.json), rerun "
                         "only the benchmark and rewrite the figure and summary.md")
    ap.add_argument("--subset", type=int, default=None,
                    help="run only this many rows of the table, evenly spread (a quick check)")
    a = ap.parse_args(argv)
    if not SSP.exists():
        sys.exit(f"sweep_study: {SSP} missing: run scripts/build")
    out = pathlib.Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    if a.bench_only:
        df = pd.read_parquet(out / "results.parquet")
        wall = json.loads((out / "study.json").read_text())["wall_s"]
    else:
        df, wall = run_study(out, a.subset)
    pivots = heatmap(df, out)
    bench_sweep.main(["--runs", str(a.bench_runs), "--rounds", str(a.bench_rounds),
                      "--stop-time", str(a.bench_stop_time),
                      "--out", str(out)])
    summary(df, wall, pivots, (out / "benchmark.md").read_text(), out)
    print((out / "summary.md").read_text())
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
