"""The paper's experiment end to end: runs the scenarios in target/ssp/ with cosim-master and
writes out/paper/: the CSVs, Figs. 3-5 as PNG, and summary.md (tracking RMSE, Table I, the
perturbation's deviation and recovery, wall time and real-time factor).

The functions are also used by tests/python/test_paper.py, which asserts what summary.md
reports.
"""
import argparse
import json
import pathlib
import subprocess
import sys
import time

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[1]
MASTER = ROOT / "target" / "release" / "cosim-master"
SSP = ROOT / "target" / "ssp"
JOINTS = ["r_hip", "r_knee", "r_ankle", "l_hip", "l_knee", "l_ankle"]
LABELS = {"r_hip": "Right Hip", "l_hip": "Left Hip", "r_knee": "Right Knee",
          "l_knee": "Left Knee", "r_ankle": "Right Ankle", "l_ankle": "Left Ankle"}
# Table I of the paper: RMS interaction torque (N·m) before / after enabling adaptation.
PAPER_TABLE_I = {"r_hip": (14.81, 13.84), "l_hip": (13.50, 13.45), "r_knee": (16.49, 16.17),
                 "l_knee": (17.75, 17.33), "r_ankle": (9.73, 9.73), "l_ankle": (10.64, 10.65)}
PAPER_WALL_S = 1407.0

# The tracking error is measured after the exoskeleton has settled under gravity against the
# held pelvis (the paper's "initial spike"); interaction torques over the same window.
SETTLE_S = 2.0
# The paper's perturbation: a step decrease of 20 N·m on the right hip actuator (joint 1).
PERTURBATION = {"exo.disturbance_joint": "1", "exo.disturbance_torque": "-20",
                "exo.disturbance_start": "13.0", "exo.disturbance_stop": "13.5"}
# Recovered: the perturbed right-hip interaction torque stays within this band of the
# unperturbed trace from then on.
RECOVERY_BAND_NM = 0.5

RECORD = ["exo.q_*", "exo.qd_*", "exo.qdd_*", "exo.tau_motor_*", "exo.grf_*",
          "human.tau_int_*", "cpg.q_ref_*", "cpg.qd_ref_*", "cpg.omega", "cpg.rho_*",
          "cpg.xi_*"]


def load_csv(path):
    """A cosim-master results file as {column: array}."""
    with open(path) as f:
        names = f.readline().strip().split(",")
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return {n: data[:, i] for i, n in enumerate(names)}


def run(ssp, out_csv, params=None, step=None, stop=None, record=RECORD):
    """Runs one scenario; returns (exit code, wall seconds, stderr)."""
    cmd = [str(MASTER), "run", str(ssp), "-o", str(out_csv), "--quiet"]
    for k, v in (params or {}).items():
        cmd += ["--param", f"{k}={v}"]
    if step is not None:
        cmd += ["--step", str(step)]
    if stop is not None:
        cmd += ["--stop-time", str(stop)]
    for r in record:
        cmd += ["--record", r]
    t0 = time.perf_counter()
    p = subprocess.run(cmd, capture_output=True, text=True)
    return p.returncode, time.perf_counter() - t0, p.stderr


def window(d, t0=SETTLE_S):
    return d["time"] >= t0 - 1e-9


def tracking_rmse(d, t0=SETTLE_S):
    m = window(d, t0)
    return {j: float(np.sqrt(np.mean((d[f"exo.q_{j}"][m] - d[f"cpg.q_ref_{j}"][m]) ** 2)))
            for j in JOINTS}


def rms_tau(d, t0=SETTLE_S):
    m = window(d, t0)
    return {j: float(np.sqrt(np.mean(d[f"human.tau_int_{j}"][m] ** 2))) for j in JOINTS}


def all_finite(d):
    return all(np.all(np.isfinite(v)) for v in d.values())


def perturbation_response(nominal, perturbed, joint="r_hip"):
    """Peak deviation of the interaction torque caused by the perturbation, and when it
    returned for good to within RECOVERY_BAND_NM of the unperturbed trace."""
    t = nominal["time"]
    dev = perturbed[f"human.tau_int_{joint}"] - nominal[f"human.tau_int_{joint}"]
    start = float(PERTURBATION["exo.disturbance_start"])
    stop = float(PERTURBATION["exo.disturbance_stop"])
    after = t >= start - 1e-9
    peak_i = int(np.argmax(np.where(after, np.abs(dev), -1)))
    outside = np.where(after & (np.abs(dev) > RECOVERY_BAND_NM))[0]
    if len(outside) == 0:
        recovered_at = start
    elif outside[-1] + 1 < len(t):
        recovered_at = float(t[outside[-1] + 1])
    else:
        recovered_at = float("inf")
    nominal_peak = float(np.max(np.abs(nominal[f"human.tau_int_{joint}"])))
    return {"peak_deviation": float(abs(dev[peak_i])), "peak_time": float(t[peak_i]),
            "recovered_at": recovered_at, "recovery_after_stop": recovered_at - stop,
            "max_abs_perturbed": float(np.max(np.abs(perturbed[f"human.tau_int_{joint}"]))),
            "max_abs_nominal": nominal_peak, "band": RECOVERY_BAND_NM}


def run_paper(out, scenario="paper_gait"):
    """Runs adaptation on, off and the perturbation; returns the loaded results and timings."""
    ssp = SSP / f"{scenario}.ssp"
    if not ssp.exists():
        raise SystemExit(f"{ssp} does not exist: run scripts/build first")
    cases = {"adaptation_on": {}, "adaptation_off": {"cpg.adaptation": "false"},
             "perturbation": dict(PERTURBATION)}
    results, walls = {}, {}
    for name, params in cases.items():
        csv = out / f"{name}.csv"
        rc, wall, err = run(ssp, csv, params)
        if rc != 0:
            raise SystemExit(f"cosim-master failed on {name} (exit {rc}):\n{err}")
        results[name] = load_csv(csv)
        walls[name] = wall
    return results, walls


def figures(out, res):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    on, off, pert = res["adaptation_on"], res["adaptation_off"], res["perturbation"]
    fig, axes = plt.subplots(3, 2, figsize=(11, 8), sharex=True)
    for col, side in enumerate(["r", "l"]):
        for row, joint in enumerate(["hip", "knee", "ankle"]):
            j = f"{side}_{joint}"
            ax = axes[row][col]
            ax.plot(on["time"], np.degrees(on[f"cpg.q_ref_{j}"]), "k--", lw=1, label="desired (CPG)")
            ax.plot(on["time"], np.degrees(on[f"exo.q_{j}"]), "r-", lw=1.2, label="actual (exo)")
            ax.set_title(LABELS[j])
            ax.set_ylabel("angle (deg)")
            ax.grid(alpha=0.3)
    axes[2][0].set_xlabel("time (s)")
    axes[2][1].set_xlabel("time (s)")
    axes[0][0].legend(loc="upper right", fontsize=8)
    fig.suptitle("Fig. 3 — joint tracking, adaptation on")
    fig.tight_layout()
    fig.savefig(out / "fig3_tracking.png", dpi=110)
    plt.close(fig)

    fig, axes = plt.subplots(2, 1, figsize=(10, 6), sharex=True)
    for ax, j in zip(axes, ["r_hip", "r_knee"]):
        ax.plot(off["time"], off[f"human.tau_int_{j}"], "b--", lw=1.2, label="adaptation off")
        ax.plot(on["time"], on[f"human.tau_int_{j}"], "r-", lw=1.2, label="adaptation on")
        ax.set_title(f"{LABELS[j]} interaction torque")
        ax.set_ylabel("τ_int (N·m)")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    axes[1].set_xlabel("time (s)")
    fig.suptitle("Fig. 4 — interaction torque before / after enabling adaptation")
    fig.tight_layout()
    fig.savefig(out / "fig4_interaction.png", dpi=110)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(10, 4))
    start = float(PERTURBATION["exo.disturbance_start"])
    stop = float(PERTURBATION["exo.disturbance_stop"])
    ax.axvspan(start, stop, color="0.85", label="perturbation (−20 N·m, right hip)")
    ax.plot(on["time"], on["human.tau_int_r_hip"], "k--", lw=1.2, label="unperturbed")
    ax.plot(pert["time"], pert["human.tau_int_r_hip"], "r-", lw=1.2, label="perturbed")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("τ_int right hip (N·m)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    ax.set_title("Fig. 5 — perturbation response")
    fig.tight_layout()
    fig.savefig(out / "fig5_perturbation.png", dpi=110)
    plt.close(fig)


def summary(out, res, walls, scenario):
    on, off, pert = res["adaptation_on"], res["adaptation_off"], res["perturbation"]
    rmse = tracking_rmse(on)
    rms_on, rms_off = rms_tau(on), rms_tau(off)
    p = perturbation_response(on, pert)
    sim_s = float(on["time"][-1] - on["time"][0])
    lines = [f"# exo-cosim: the paper's experiment ({scenario}.ssp)", ""]
    lines += ["Generated by `scripts/demo` (`scripts/paper.py`); figures in this folder.", ""]
    lines += [f"## Tracking (Fig. 3)", "",
              f"RMSE of the exoskeleton's joint angles against the CPG's references at the "
              f"communication points, adaptation on, excluding the first {SETTLE_S:g} s in which "
              f"the exoskeleton settles under gravity against the held pelvis.", "",
              "| joint | RMSE (rad) | RMSE (deg) |", "|---|---|---|"]
    for j in JOINTS:
        lines.append(f"| {LABELS[j]} | {rmse[j]:.4f} | {np.degrees(rmse[j]):.2f} |")
    worst = max(rmse.values())
    lines += ["", f"Largest: {worst:.4f} rad (paper: < 0.10 rad for all joints).", ""]
    tot_on, tot_off = sum(rms_on.values()), sum(rms_off.values())
    lines += ["## Table I — RMS interaction torque before / after enabling adaptation", "",
              f"RMS of the human FMU's tau_int over {SETTLE_S:g}–{sim_s:g} s.", "",
              "| joint | off (N·m) | on (N·m) | change | paper off | paper on | paper change |",
              "|---|---|---|---|---|---|---|"]
    for j in ["r_hip", "l_hip", "r_knee", "l_knee", "r_ankle", "l_ankle"]:
        po, pn = PAPER_TABLE_I[j]
        lines.append(f"| {LABELS[j]} | {rms_off[j]:.2f} | {rms_on[j]:.2f} | "
                     f"{100 * (rms_on[j] - rms_off[j]) / rms_off[j]:+.2f} % | {po:.2f} | {pn:.2f} | "
                     f"{100 * (pn - po) / po:+.2f} % |")
    p_off = sum(v[0] for v in PAPER_TABLE_I.values())
    p_on = sum(v[1] for v in PAPER_TABLE_I.values())
    lines.append(f"| **total** | {tot_off:.2f} | {tot_on:.2f} | "
                 f"{100 * (tot_on - tot_off) / tot_off:+.2f} % | {p_off:.2f} | {p_on:.2f} | "
                 f"{100 * (p_on - p_off) / p_off:+.2f} % |")
    lines += ["", "## Perturbation (Fig. 5)", "",
              f"−20 N·m on the right hip actuator from {PERTURBATION['exo.disturbance_start']} s "
              f"to {PERTURBATION['exo.disturbance_stop']} s, adaptation on.", "",
              f"- peak deviation of the right-hip interaction torque from the unperturbed run: "
              f"{p['peak_deviation']:.2f} N·m at {p['peak_time']:.2f} s",
              f"- largest |tau_int| at the right hip: {p['max_abs_perturbed']:.2f} N·m perturbed, "
              f"{p['max_abs_nominal']:.2f} N·m unperturbed",
              f"- back within ±{p['band']:g} N·m of the unperturbed trace for good at "
              f"{p['recovered_at']:.2f} s, {p['recovery_after_stop']:.2f} s after the "
              f"perturbation ends", ""]
    lines += ["## Cost", "",
              "| run | wall time (s) | real-time factor |", "|---|---|---|"]
    for name, w in walls.items():
        lines.append(f"| {name} | {w:.3f} | {sim_s / w:.0f}× |")
    lines += ["", f"The paper: {PAPER_WALL_S:g} s wall time for {sim_s:g} s simulated "
              f"(real-time factor ≈ {sim_s / PAPER_WALL_S:.3f}); the adaptation-on run here is "
              f"{PAPER_WALL_S / walls['adaptation_on']:.0f}× faster (different machines; the "
              f"benchmark below compares peers measured in the same run).", ""]
    for extra in ["coupling.md", "benchmark.md", "adaptation.md"]:
        f = out / extra
        if f.exists():
            lines += [f.read_text().rstrip(), ""]
    (out / "summary.md").write_text("\n".join(lines))
    metrics = {"tracking_rmse": rmse, "rms_tau_on": rms_on, "rms_tau_off": rms_off,
               "total_change_percent": 100 * (tot_on - tot_off) / tot_off,
               "perturbation": p, "wall_s": walls, "settle_s": SETTLE_S}
    (out / "metrics.json").write_text(json.dumps(metrics, indent=2))
    return metrics


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--out", default=str(ROOT / "out" / "paper"))
    ap.add_argument("--scenario", default="paper_gait")
    ap.add_argument("--skip-studies", action="store_true",
                    help="do not run the coupling study and the benchmark")
    args = ap.parse_args(argv)
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    py = sys.executable
    if not args.skip_studies:
        for script in ["coupling_study.py", "bench_paper.py"]:
            path = ROOT / "scripts" / script
            if path.exists():
                subprocess.run([py, str(path), "--out", str(out)], check=True)
    res, walls = run_paper(out, args.scenario)
    for name, d in res.items():
        if not all_finite(d):
            raise SystemExit(f"{name}: non-finite values in the results")
    figures(out, res)
    m = summary(out, res, walls, args.scenario)
    print((out / "summary.md").read_text())
    worst = max(m["tracking_rmse"].values())
    print(f"wrote {out}: worst tracking RMSE {worst:.4f} rad, total interaction torque change "
          f"{m['total_change_percent']:+.2f} %")
    return 0


if __name__ == "__main__":
    sys.exit(main())
