"""The active-human experiment: the scenarios target/ssp/active_*.ssp and hemiparetic.ssp, each
with adaptation off and on, and the authority sweep in active_cadence. Writes into out/paper/:
CSVs, active_intention.png, active_hemiparetic.png, active_authority.png, and active_human.md
(the section scripts/paper.py includes in summary.md), plus active_metrics.json.

The functions are also used by tests/python/test_active_human.py, which asserts the results
the section reports.
"""
import argparse
import json
import math
import pathlib
import sys

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import paper  # noqa: E402
import scenarios  # noqa: E402

from study import JOINTS, ROOT  # noqa: E402
ACTIVE = ["active_cadence", "active_amplitude", "active_offset"]
SCENARIOS = ACTIVE + ["hemiparetic"]
# Interaction torques are compared after the first seconds, in which the exoskeleton settles
# from rest and the person's phase meets the device's.
T0 = 5.0
RECORD = ["exo.q_*", "human.tau_int_*", "human.tau_cns_*", "human.intent_*", "cpg.omega",
          "cpg.rho_*", "cpg.xi_*", "cpg.q_ref_*"]
# The transcribed defaults of the CPG's sensitivities (fmu-cpg), the "paper's default" of the
# authority sweep, and the sweep's scale factors (ψ, λ, β multiplied together).
PAPER_GAINS = {"psi": 0.141, "lambda": 0.056, "beta": 2.0}
SWEEP_SCALES = [float(x) for x in np.logspace(-2, 1, 13)]


def intention(name):
    """The person's intention in a scenario: own frequency, amplitude and offset per joint."""
    params = dict(p.split("=", 1) for p in scenarios.ACTIVE_SCENARIOS[name])
    omega = float(params.get("human.intent_omega", scenarios.NOMINAL_OMEGA))
    amp = {j: float(params.get(f"human.intent_amplitude_{j}", 1.0)) for j in JOINTS}
    off = {j: float(params.get(f"human.intent_offset_{j}", 0.0)) for j in JOINTS}
    return {"omega": omega, "amplitude": amp, "offset": off}


def run_case(out, name, adaptation, params=None, tag=None):
    """One run of a scenario; returns the loaded results or None if the run failed."""
    ssp = paper.SSP / f"{name}.ssp"
    if not ssp.exists():
        raise SystemExit(f"{ssp} does not exist: run scripts/build first")
    p = {"cpg.adaptation": "true" if adaptation else "false", **(params or {})}
    csv = out / f"{tag or name + ('_on' if adaptation else '_off')}.csv"
    r = paper.run(ssp, csv, p, record=RECORD)
    return r.data if r.ok and paper.all_finite(r.data) else None


def run_all(out):
    """{scenario: {"off": results, "on": results}}; a failed run is an error."""
    res = {}
    for name in SCENARIOS:
        res[name] = {}
        for case, on in [("off", False), ("on", True)]:
            d = run_case(out, name, on)
            if d is None:
                raise SystemExit(f"{name} adaptation {case}: the run failed or is not finite")
            res[name][case] = d
    return res


def rms(d, what, t0=T0):
    m = d["time"] >= t0 - 1e-9
    return {j: float(np.sqrt(np.mean(d[f"human.{what}_{j}"][m] ** 2))) for j in JOINTS}


def table(d):
    """RMS tau_int and tau_cns per joint (after T0) and their totals."""
    ti, tc = rms(d, "tau_int"), rms(d, "tau_cns")
    return {"tau_int": ti, "tau_cns": tc, "total_int": sum(ti.values()),
            "total_cns": sum(tc.values())}


def end_state(d):
    """ω and the hip and knee ρ, ξ at the end of the run."""
    s = {"omega": float(d["cpg.omega"][-1])}
    for j in JOINTS:
        s[f"rho_{j}"] = float(d[f"cpg.rho_{j}"][-1])
        s[f"xi_{j}"] = float(d[f"cpg.xi_{j}"][-1])
    return s


def sweep(out):
    """Total RMS tau_int in active_cadence against the sensitivities scaled together from the
    paper's defaults; None where a run failed."""
    rows = []
    for s in SWEEP_SCALES:
        params = {}
        for j in JOINTS:
            for g, v in PAPER_GAINS.items():
                params[f"cpg.{g}_{j}"] = repr(v * s)
        d = run_case(out, "active_cadence", True, params, tag=f"active_cadence_sweep_{s:.4g}")
        rows.append({"scale": s, "total_int": None if d is None else table(d)["total_int"],
                     "omega_end": None if d is None else float(d["cpg.omega"][-1])})
    return rows


def _plot_param(ax, res, key, label, target):
    for case, style in [("off", "b--"), ("on", "r-")]:
        d = res[case]
        ax.plot(d["time"], d[key], style, lw=1.1, label=f"CPG, adaptation {case}")
    ax.axhline(target, color="k", ls=":", lw=1.2, label="the person's intention")
    ax.set_ylabel(label)
    ax.grid(alpha=0.3)


def figure_intention(out, res):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(3, 2, figsize=(11, 8), sharex=True)
    cad, amp, off = (intention(n) for n in ACTIVE)
    _plot_param(axes[0][0], res["active_cadence"], "cpg.omega", "ω (rad/s)", cad["omega"])
    axes[0][0].set_title("active_cadence: frequency")
    axes[0][1].plot(res["active_cadence"]["on"]["time"],
                    res["active_cadence"]["on"]["human.intent_rate_r"], "g-", lw=0.8)
    axes[0][1].axhline(cad["omega"], color="k", ls=":")
    axes[0][1].set_title("active_cadence: the person's phase rate, right leg, on")
    axes[0][1].set_ylabel("rad/s")
    for col, j in enumerate(["r_hip", "r_knee"]):
        _plot_param(axes[1][col], res["active_amplitude"], f"cpg.rho_{j}", f"ρ {j}",
                    amp["amplitude"][j])
        axes[1][col].set_title(f"active_amplitude: amplitude, {j}")
    for col, j in enumerate(["r_hip", "l_hip"]):
        # A_xi: the offset the CPG holds with adaptation off.
        target = float(res["active_offset"]["off"][f"cpg.xi_{j}"][0]) + off["offset"][j]
        _plot_param(axes[2][col], res["active_offset"], f"cpg.xi_{j}", f"ξ {j} (rad)", target)
        axes[2][col].set_title(f"active_offset: offset, {j}")
        axes[2][col].set_xlabel("time (s)")
    axes[0][0].legend(fontsize=7)
    fig.suptitle("The CPG's ω, ρ, ξ against the person's intention")
    fig.tight_layout()
    fig.savefig(out / "active_intention.png", dpi=110)
    plt.close(fig)


def figure_hemiparetic(out, res):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    h = res["hemiparetic"]
    fig, axes = plt.subplots(3, 2, figsize=(11, 8), sharex=True)
    for col, side in enumerate(["r", "l"]):
        for row, joint in enumerate(["hip", "knee"]):
            j = f"{side}_{joint}"
            ax = axes[row][col]
            for case, style in [("off", "b--"), ("on", "r-")]:
                ax.plot(h[case]["time"], h[case][f"human.tau_int_{j}"], style, lw=1,
                        label=f"τ_int, adaptation {case}")
            ax.plot(h["on"]["time"], h["on"][f"human.tau_cns_{j}"], "g-", lw=0.8,
                    label="τ_CNS (the person), on")
            ax.set_title(f"{j} ({'weak, spastic knee' if side == 'r' else 'unaffected'})")
            ax.set_ylabel("N·m")
            ax.grid(alpha=0.3)
        ax = axes[2][col]
        for joint, style in [("hip", "-"), ("knee", "--")]:
            ax.plot(h["on"]["time"], h["on"][f"cpg.rho_{side}_{joint}"], style, lw=1.1,
                    label=f"ρ {side}_{joint}")
        ax.set_ylabel("ρ (adaptation on)")
        ax.set_xlabel("time (s)")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    axes[0][0].legend(fontsize=7)
    fig.suptitle("hemiparetic: right leg at 30 % strength, spastic right knee")
    fig.tight_layout()
    fig.savefig(out / "active_hemiparetic.png", dpi=110)
    plt.close(fig)


def figure_authority(out, rows, scenario_total, off_total):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(8, 4.5))
    ok = [r for r in rows if r["total_int"] is not None]
    bad = [r for r in rows if r["total_int"] is None]
    ax.semilogx([r["scale"] for r in ok], [r["total_int"] for r in ok], "ko-", lw=1.2,
                label="ψ, λ, β = scale × the transcribed defaults")
    if bad:
        top = max(r["total_int"] for r in ok) if ok else 1.0
        ax.semilogx([r["scale"] for r in bad], [top] * len(bad), "rx", ms=9,
                    label="run failed (not finite)")
    ax.axvline(1.0, color="r", ls=":", label="the paper's default (ψ 0.141, λ 0.056, β 2)")
    ax.axhline(scenario_total, color="g", ls="--",
               label=f"active_cadence's own gains ({scenario_total:.1f} N·m)")
    ax.axhline(off_total, color="b", ls="-.", label=f"adaptation off ({off_total:.1f} N·m)")
    ax.set_yscale("log")
    ax.set_xlabel("scale of the adaptation gains")
    ax.set_ylabel(f"total RMS τ_int after {T0:g} s (N·m)")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=7)
    ax.set_title("Authority sweep, active_cadence")
    fig.tight_layout()
    fig.savefig(out / "active_authority.png", dpi=110)
    plt.close(fig)


def change(on, off):
    return 100.0 * (on - off) / off


def table_lines(name, tabs):
    lines = [f"| joint | τ_int off | τ_int on | change | τ_CNS off | τ_CNS on |",
             "|---|---|---|---|---|---|"]
    off, on = tabs["off"], tabs["on"]
    for j in JOINTS:
        lines.append(f"| {paper.LABELS[j]} | {off['tau_int'][j]:.2f} | {on['tau_int'][j]:.2f} | "
                     f"{change(on['tau_int'][j], off['tau_int'][j]):+.1f} % | "
                     f"{off['tau_cns'][j]:.2f} | {on['tau_cns'][j]:.2f} |")
    lines.append(f"| **total** | {off['total_int']:.2f} | {on['total_int']:.2f} | "
                 f"**{change(on['total_int'], off['total_int']):+.1f} %** | "
                 f"{off['total_cns']:.2f} | {on['total_cns']:.2f} |")
    return lines


def section(metrics, rows):
    """The summary section, as Markdown lines."""
    lines = ["## An active human: does adaptation follow the person?", "",
             "Generated by `scripts/active_human.py` (run by `scripts/studies`). The human FMU "
             "with `active=true` (fmu-human/README.md, \"The active human\"), rigidly attached "
             "(paper_gait), feet off the floor; scenario gains and their reasons in "
             "`scripts/scenarios.py` and `docs/active_human.md`. RMS over "
             f"{T0:g}–20 s, N·m; τ_CNS is the person's own torque (effort).", ""]
    for name in SCENARIOS:
        m = metrics[name]
        lines += [f"### {name}", ""] + table_lines(name, m["table"]) + [""]
        lines += [end_lines(name, m), ""]
    lines += ["Figures: `active_intention.png` (ω, ρ, ξ against the intention), "
              "`active_hemiparetic.png`, `active_authority.png`.", "",
              "### Authority sweep (active_cadence)", "",
              "| scale | ψ | λ | β | total RMS τ_int (N·m) | ω at 20 s (rad/s) |",
              "|---|---|---|---|---|---|"]
    for r in rows:
        g = {k: v * r["scale"] for k, v in PAPER_GAINS.items()}
        tot = "failed" if r["total_int"] is None else f"{r['total_int']:.2f}"
        om = "—" if r["omega_end"] is None else f"{r['omega_end']:.3f}"
        lines.append(f"| {r['scale']:.3g} | {g['psi']:.4g} | {g['lambda']:.4g} | "
                     f"{g['beta']:.4g} | {tot} | {om} |")
    return lines


def end_lines(name, m):
    i, on, off = m["intention"], m["end"]["on"], m["end"]["off"]
    if name == "active_cadence":
        return (f"ω at 20 s: off {off['omega']:.3f}, on {on['omega']:.3f} rad/s; the person's "
                f"cadence {i['omega']:.3f} rad/s ({change(on['omega'], i['omega']):+.1f} %).")
    if name == "active_amplitude":
        return ("ρ at 20 s with adaptation on (intention 1.2): " + ", ".join(
            f"{j} {on['rho_' + j]:.3f}" for j in scenarios.HIP_KNEE) + ".")
    if name == "active_offset":
        return ("ξ_hip at 20 s, change from A_ξ with adaptation on (intention +5.0°): " +
                ", ".join(f"{j} {math.degrees(on['xi_' + j] - off['xi_' + j]):+.2f}°"
                          for j in ["r_hip", "l_hip"]) + ".")
    return ("What the controller does for the weak side (adaptation on, at 20 s): " + ", ".join(
        f"ρ_{j} {on['rho_' + j]:.3f}, ξ_{j} change {math.degrees(on['xi_' + j] - off['xi_' + j]):+.2f}°"
        for j in ["r_hip", "r_knee", "l_hip", "l_knee"]) + ".")


def metrics_of(res):
    return {name: {"intention": intention(name),
                   "table": {c: table(res[name][c]) for c in ("off", "on")},
                   "end": {c: end_state(res[name][c]) for c in ("off", "on")}}
            for name in SCENARIOS}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--out", default=str(ROOT / "out" / "paper"))
    args = ap.parse_args(argv)
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    res = run_all(out)
    metrics = metrics_of(res)
    rows = sweep(out)
    figure_intention(out, res)
    figure_hemiparetic(out, res)
    cad = metrics["active_cadence"]["table"]
    figure_authority(out, rows, cad["on"]["total_int"], cad["off"]["total_int"])
    text = "\n".join(section(metrics, rows))
    doc = ROOT / "docs" / "active_human.md"
    if doc.exists():
        text += "\n\n" + doc.read_text().rstrip()
    (out / "active_human.md").write_text(text + "\n")
    (out / "active_metrics.json").write_text(json.dumps({"scenarios": metrics, "sweep": rows},
                                                        indent=2))
    print(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
