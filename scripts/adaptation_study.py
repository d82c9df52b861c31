#!/usr/bin/env python3
"""The adapting person (issue 23) in active_cadence: runs of 120 s, each case once with the
fixed internal model (human.adaptation_person = false) and once with the adapting person
(true). The person intends the device's gait (human.intent_omega = the CPG's Omega0) and their
undelayed impedance acts inside the exoskeleton's step, as in the benchmark's scenarios
(bench/standard.toml). Per stride of the person's own right-leg phase (human.intent_phase_r):
the effort, RMS over the stride of the norm of tau_cns over the six joints,
sqrt(mean_t sum_j tau_cns_j^2), and the gait error, sqrt(mean_t sum_j (q_j - intent_q_j)^2).

Cases: the fixed-trajectory device (the CPG with its adaptation off), the benchmark's
transparent device throughout (kp = kd = 0, gravity compensation on), the fixed-trajectory
device removed (made transparent, `at=` of exo_cosim.Session.run) at half time: the
after-effect (Emken et al. 2007), and the benchmark's assist-as-needed controller (the
CPG with its adaptation off streaming the path to the exoskeleton's tunnel mode, with the
parameters of the `assist_as_needed` controller of bench/standard.toml).

Writes to --out (default out/adaptation/): slacking.png, after_effect.png,
adaptation_strides.csv, after_effect_strides.csv, adaptation_person.json and
adaptation_person.md (the section scripts/paper.py --studies puts into out/paper/summary.md).
Runs in this process through exo_cosim (study.run; scripts/build first).

Usage: .venv/bin/python scripts/adaptation_study.py [--stop-time 120] [--out out/adaptation]
       [--param human.adaptation_rate=9 ...]
"""
import argparse
import json
import math
import pathlib
import sys
import tomllib

import numpy as np

import after_effect
import study
from study import ROOT

SSP = study.SSP / "active_cadence.ssp"
#: (name, title, when the device becomes transparent: None never, "start" or "half",
#: the controller: "cpg" the scenario's CPG with its adaptation off, "aan" assist-as-needed).
CASES = [("guided", "fixed-trajectory device", None, "cpg"),
         ("transparent", "transparent device throughout", "start", "cpg"),
         ("removed", "fixed trajectory, made transparent at half time", "half", "cpg"),
         ("assist_as_needed", "assist-as-needed (benchmark's)", None, "aan")]
MODELS = (("fixed", False), ("adapting", True))


def nominal_omega():
    """The CPG's frequency with its adaptation off (its Omega0 as the scenario sets it)."""
    r = study.run(SSP, params={"cpg.adaptation": False}, stop=0.1, record=["cpg.omega"])
    return float(r.expect_ok("active_cadence, 0.1 s")["cpg.omega"][0])


def assist_as_needed_params():
    """The `assist_as_needed` controller's parameters in bench/standard.toml, as a dict."""
    suite = tomllib.loads((ROOT / "bench" / "standard.toml").read_text())
    (aan,) = [c for c in suite["controller"] if c["name"] == "assist_as_needed"]
    out = {}
    for assignment in aan["params"]:
        name, value = assignment.split("=", 1)
        out[name] = {"true": True, "false": False}.get(value, None)
        if out[name] is None:
            out[name] = int(value) if name.endswith("control_mode") else float(value)
    return out


def run_case(case, stop, extra, omega):
    """{fixed, adapting: per-stride rows (after_effect.strides)} of one case."""
    _, _, when, controller = case
    # The muscle layer shares tau_cns among Rajagopal's muscles (muscles = 1, output only: the
    # motion is the same bit for bit) for the per-stride Σa².
    base = {"human.intent_omega": omega, "human.muscles": 1, **after_effect.person_impedance()}
    if controller == "cpg":
        base["cpg.adaptation"] = False
    else:
        base.update(assist_as_needed_params())
    at = None if when is None else [(0.0 if when == "start" else stop / 2, after_effect.REMOVED)]
    out = {}
    for model, adapt in MODELS:
        r = study.run(SSP, stop=stop, record=after_effect.RECORD, at=at,
                      params={**base, "human.adaptation_person": adapt, **extra})
        out[model] = after_effect.strides(r.expect_ok(f"{case[0]}, {model}"))
    return out


def summarize(rows):
    """The numbers a case is reported by: effort first and last, gait error over the last
    five strides, per model."""
    s = {}
    for model, rs in rows.items():
        e, a2 = [r["effort_Nm"] for r in rs], [r["sum_a2"] for r in rs]
        s[model] = {"strides": len(rs), "effort_first_Nm": e[0], "effort_last_Nm": e[-1],
                    "sum_a2_first": a2[0], "sum_a2_last": a2[-1],
                    "effort_last5_Nm": float(np.mean(e[-5:])),
                    "error_last5_rad": float(np.mean([r["error_rad"] for r in rs[-5:]])),
                    "effort_falls_every_stride": all(b < a for a, b in zip(e, e[1:]))}
    s["adapting_last5_over_fixed_last5"] = (s["adapting"]["effort_last5_Nm"]
                                            / s["fixed"]["effort_last5_Nm"])
    return s


def figure(path, results, extra):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    keys = ("effort_Nm", "error_rad", "sum_a2")
    fig, axes = plt.subplots(len(keys), len(CASES), figsize=(3.6 * len(CASES), 8.4), sharex=True)
    for col, (name, title, _, _) in enumerate(CASES):
        for model, style in (("fixed", "o-"), ("adapting", "s-")):
            rs = results[name][model]
            label = "fixed internal model" if model == "fixed" else "adapting person"
            for row, key in enumerate(keys):
                axes[row, col].plot([r["t0"] for r in rs], [r[key] for r in rs], style, ms=3,
                                    label=label)
        axes[0, col].set_title(title, fontsize=9)
        axes[-1, col].set_xlabel("start of the stride (s)")
        for ax in axes[:, col]:
            ax.set_ylim(bottom=0)
    axes[0, 0].set_ylabel("RMS |tau_cns| per stride (N.m)")
    axes[1, 0].set_ylabel("RMS |q - intent_q| per stride (rad)")
    axes[2, 0].set_ylabel("mean sum a^2 per stride (muscle layer)")
    axes[0, 0].legend(fontsize=8)
    given = ", ".join(f"{k}={v:.4g}" for k, v in extra.items())
    fig.suptitle("the adapting person in active_cadence" + (f", {given}" if given else ""),
                 fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def section(summary, results, stop, after):
    """The markdown section with the measured numbers."""
    lines = ["## The adapting person (issue 23)", "",
             f"`scripts/adaptation_study.py`: active_cadence, {stop:g} s, the person intends "
             "the device's gait, their undelayed impedance inside the exoskeleton's step; "
             "effort = RMS over a stride of |tau_cns| (six joints), gait error = RMS over a "
             "stride of |q − intent_q|, per stride of the person's own right-leg phase; "
             "`slacking.png`.", "",
             "| case | strides | fixed model, first → last (N·m) | adapting, first → last (N·m) "
             "| adapting / fixed, last 5 strides | gait error, last 5 strides, fixed / adapting "
             "(rad) | Σa², fixed first → last / adapting first → last |",
             "| --- | --- | --- | --- | --- | --- | --- |"]
    for name, title, _, _ in CASES:
        s = summary[name]
        f, a = s["fixed"], s["adapting"]
        lines.append(f"| {title} | {a['strides']} | {f['effort_first_Nm']:.2f} → "
                     f"{f['effort_last_Nm']:.2f} | {a['effort_first_Nm']:.2f} → "
                     f"{a['effort_last_Nm']:.2f} | {s['adapting_last5_over_fixed_last5']:.2f} "
                     f"| {f['error_last5_rad']:.3f} / {a['error_last5_rad']:.3f} "
                     f"| {f['sum_a2_first']:.4f} → {f['sum_a2_last']:.4f} / "
                     f"{a['sum_a2_first']:.4f} → {a['sum_a2_last']:.4f} |")
    m = ", ".join(f"{r['effort_Nm']:.2f}" for r in results["guided"]["adapting"])
    lines += ["", f"Adapting person, fixed-trajectory device, per stride (N·m): {m}.", "",
              *after_effect.section(after), "",
              "Σa²: the stride's time mean of the muscle layer's sum of squared activations "
              "(human.muscles = 1: tau_cns shared among Rajagopal's muscles by static "
              "optimization; the layer only reads the motion, which stays the same)."]
    return "\n".join(lines) + "\n"


def write_strides(path, results):
    with open(path, "w") as f:
        f.write("case,model,stride,t0_s,effort_Nm,error_rad,sum_a2\n")
        for name, _, _, _ in CASES:
            for model, _ in MODELS:
                for r in results[name][model]:
                    f.write(f"{name},{model},{r['stride']},{r['t0']:.6g},{r['effort_Nm']:.6g},"
                            f"{r['error_rad']:.6g},{r['sum_a2']:.6g}\n")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--stop-time", type=float, default=120.0)
    ap.add_argument("--out", type=pathlib.Path, default=ROOT / "out" / "adaptation")
    ap.add_argument("--param", action="append", default=[], help="component.variable=value")
    a = ap.parse_args(argv)
    if not SSP.exists():
        raise SystemExit(f"{SSP} does not exist: run scripts/build first")
    extra = {k: float(v) for k, v in (p.split("=", 1) for p in a.param)}
    a.out.mkdir(parents=True, exist_ok=True)
    omega = nominal_omega()
    results = {c[0]: run_case(c, a.stop_time, extra, omega) for c in CASES}
    summary = {n: summarize(results[n]) for n in results}
    removed = after_effect.runs(results)
    after = after_effect.summarize(removed, a.stop_time / 2)
    write_strides(a.out / "adaptation_strides.csv", results)
    after_effect.write_strides(a.out / "after_effect_strides.csv", removed)
    doc = {"stop_time_s": a.stop_time, "params": extra, "intent_omega_matched": omega, **summary,
           "after_effect": after}
    (a.out / "adaptation_person.json").write_text(json.dumps(doc, indent=2) + "\n")
    figure(a.out / "slacking.png", results, extra)
    after_effect.figure(a.out / "after_effect.png", removed, a.stop_time / 2)
    text = section(summary, results, a.stop_time, after)
    (a.out / "adaptation_person.md").write_text(text)
    print(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
