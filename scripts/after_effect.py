"""The after-effect of the adapting person (issue 23; Emken, Benitez, Sideris, Bobrow and
Reinkensmeyer, J Neurophysiol 2007): the fixed-trajectory device guides the person along their
own intention for the first half of the run, then is switched to the benchmark's transparent
device (kp = kd = 0, gravity compensation on) in the middle of the run (exo_cosim's `at=`, the
master's --at). Per stride of the person's own right-leg phase: the effort (RMS |tau_cns|) and
the gait error against the intention (sqrt(mean_t sum_j (q_j - intent_q_j)^2)).

Four runs of adaptation_study.py's cases: the adapting person with the switch, the fixed
internal model with the same switch (which cannot show an after-effect: its feed-forward never
changed), and both in the transparent device from the start (the level each settles to
unassisted). The person's undelayed impedance acts inside the exoskeleton's step, as in the
benchmark's scenarios (bench/standard.toml), without which the transparent device is unstable
with an active person (docs/benchmark.md)."""
import math

import numpy as np

import study
from study import JOINTS

RECORD = ["human.tau_cns_*", "human.intent_phase_r", "human.intent_q_*", "exo.q_*", "human.effort"]
#: The benchmark's transparent controller (bench/standard.toml), as a change in the run.
REMOVED = {"exo.kp_*": 0.0, "exo.kd_*": 0.0, "exo.gravity_compensation": True}
#: fmu-human's default joint impedance (hip, knee, ankle) and the share that acts undelayed.
STIFFNESS, DAMPING, INTRINSIC = (50.0, 2.0, 85.0), (3.0, 0.1, 1.2), 0.7
#: (name, legend, adaptation_study's case and model).
RUNS = [("adapting", "adapting person, device removed", "removed", "adapting"),
        ("fixed", "fixed internal model, device removed", "removed", "fixed"),
        ("transparent", "adapting person, transparent throughout", "transparent", "adapting"),
        ("fixed_transparent", "fixed internal model, transparent throughout", "transparent",
         "fixed")]


def person_impedance():
    """The person's undelayed impedance inside the exoskeleton's step, as the benchmark sets
    it: impedance_intrinsic_fraction times fmu-human's defaults."""
    p = {"human.impedance_intrinsic_fraction": INTRINSIC}
    for j in JOINTS:
        k = ("hip", "knee", "ankle").index(j.split("_")[1])
        p[f"exo.person_stiffness_{j}"] = INTRINSIC * STIFFNESS[k]
        p[f"exo.person_damping_{j}"] = INTRINSIC * DAMPING[k]
    return p


def strides(d):
    """[{stride, t0, effort_Nm, error_rad, sum_a2}] over the complete strides of the right leg's
    own phase (the first, partial stride and the last, unfinished one left out); sum_a2 is the
    stride's time mean of the muscle layer's Σa² (human.effort), None if not recorded."""
    phase, t = np.asarray(d["human.intent_phase_r"]), np.asarray(d["time"])
    k = np.floor(phase / (2.0 * math.pi)).astype(int)
    tau = (np.stack([d[f"human.tau_cns_{j}"] for j in JOINTS]) ** 2).sum(axis=0)
    err = (np.stack([d[f"exo.q_{j}"] - d[f"human.intent_q_{j}"] for j in JOINTS]) ** 2).sum(axis=0)
    a2 = d.get("human.effort")
    rows = []
    for s in range(k.min() + 1, k.max()):
        w = k == s
        if w.any():
            rows.append({"stride": int(s), "t0": float(t[w][0]),
                         "effort_Nm": float(np.sqrt(tau[w].mean())),
                         "error_rad": float(np.sqrt(err[w].mean())),
                         "sum_a2": None if a2 is None else float(np.asarray(a2)[w].mean())})
    return rows


def runs(results):
    """{run name: strides} of the four runs, from adaptation_study's {case: {model: strides}}."""
    return {name: results[case][model] for name, _, case, model in RUNS}


def decay_strides(gap):
    """Strides after the first one until the gap has fallen below 1/e of its first value
    (None if it never does within the run)."""
    for i, g in enumerate(gap):
        if abs(g) < abs(gap[0]) / math.e:
            return i
    return None


def summarize(runs, switch):
    """The after-effect's size and decay, from the strides that begin after the switch: the
    adapting person against the adapting person in the transparent device throughout (the
    level they settle to unassisted), stride by stride."""
    after = {n: [r for r in rs if r["t0"] >= switch] for n, rs in runs.items()}
    before = {n: [r for r in rs if r["t0"] + 1e-9 < switch] for n, rs in runs.items()}
    by_stride = {r["stride"]: r for r in runs["transparent"]}
    a = [r for r in after["adapting"] if r["stride"] in by_stride]
    err_gap = [r["error_rad"] - by_stride[r["stride"]]["error_rad"] for r in a]
    eff_gap = [r["effort_Nm"] - by_stride[r["stride"]]["effort_Nm"] for r in a]
    return {"switch_s": switch, "strides_after": len(a),
            "before_last": {n: rs[-1] for n, rs in before.items()},
            "first_after": {n: rs[0] for n, rs in after.items()},
            "last": {n: rs[-1] for n, rs in runs.items()},
            "error_gap_rad": err_gap, "effort_gap_Nm": eff_gap,
            "error_gap_decay_strides": decay_strides(err_gap),
            "effort_gap_decay_strides": decay_strides(eff_gap)}


def figure(path, runs, switch):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 2, figsize=(10, 3.6))
    for name, legend, _, _ in RUNS:
        t = [r["t0"] for r in runs[name]]
        for ax, key in zip(axes, ("effort_Nm", "error_rad")):
            ax.plot(t, [r[key] for r in runs[name]], "o-", ms=3, label=legend)
    for ax, label in zip(axes, ("RMS |tau_cns| per stride (N.m)",
                                "RMS |q - intent_q| per stride (rad)")):
        ax.axvline(switch, color="k", lw=0.8, ls="--")
        ax.set_xlabel("start of the stride (s)")
        ax.set_ylabel(label)
        ax.set_ylim(bottom=0)
    axes[0].legend(fontsize=8)
    fig.suptitle(f"after-effect: fixed-trajectory device removed (transparent) at {switch:g} s",
                 fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def write_strides(path, runs):
    with open(path, "w") as f:
        f.write("run,stride,t0_s,effort_Nm,error_rad\n")
        for name, rs in runs.items():
            for r in rs:
                f.write(f"{name},{r['stride']},{r['t0']:.6g},{r['effort_Nm']:.6g},"
                        f"{r['error_rad']:.6g}\n")


def strides_text(gap, unit):
    return ", ".join(f"{g:+.3f}" for g in gap[:12]) + f" {unit}"


def section(s):
    """The markdown lines of the after-effect, from the measurement."""
    at = f"{s['switch_s']:g} s"
    rows = [(f"effort, last stride before {at} (N·m)", "before_last", "effort_Nm", ".2f"),
            (f"effort, first stride after {at} (N·m)", "first_after", "effort_Nm", ".2f"),
            ("effort, last stride (N·m)", "last", "effort_Nm", ".2f"),
            (f"gait error, last stride before {at} (rad)", "before_last", "error_rad", ".3f"),
            (f"gait error, first stride after {at} (rad)", "first_after", "error_rad", ".3f"),
            ("gait error, last stride (rad)", "last", "error_rad", ".3f")]
    lines = [
        f"**After-effect** (`after_effect.png`, `after_effect_strides.csv`): the device guides "
        f"the person along their intention for {s['switch_s']:g} s, then is the benchmark's "
        "transparent device (kp = kd = 0, gravity compensation on, set in the run with `at=`); "
        "the person's undelayed impedance acts inside the exoskeleton's step in all four runs.",
        "", "| per stride | " + " | ".join(legend for _, legend, _, _ in RUNS) + " |",
        "| --- |" + " --- |" * len(RUNS)]
    for title, when, key, fmt in rows:
        cells = []
        for name, _, _, _ in RUNS:
            r = s[when].get(name)
            cells.append("–" if r is None else format(r[key], fmt))
        lines.append(f"| {title} | " + " | ".join(cells) + " |")
    decay = {k: ("not within the run" if s[k] is None else f"{s[k]} strides later")
             for k in ("error_gap_decay_strides", "effort_gap_decay_strides")}
    lines += ["", "Adapting person with the device removed minus the adapting person in the "
              "transparent device throughout, per stride after the removal: gait error "
              f"{strides_text(s['error_gap_rad'], 'rad')} (below 1/e of the first value "
              f"{decay['error_gap_decay_strides']}); effort "
              f"{strides_text(s['effort_gap_Nm'], 'N·m')} (below 1/e of the first value "
              f"{decay['effort_gap_decay_strides']})."]
    return lines
