#!/usr/bin/env python3
"""Coupling study: the paper's scenario at communication steps from 0.1 s down to 1 ms, for the
paper's torque exchange and for the two stable couplings, compared with a monolithic reference.

Couplings (the SSPs assembled by scripts/scenarios.py in target/ssp/):
- torque      paper_gait_torque.ssp      the paper's scheme: the human's inverse-dynamics torque
                                         tau_int held over each step and applied to the exo;
- added_mass  paper_gait_added_mass.ssp  the same plus the human's joint-space mass matrix
                                         handed to the exo every step (interface Jacobian);
- rigid       paper_gait.ssp             the human segments' mass properties attached rigidly to
                                         the exo links (exo coupling 2, one physics world).

Reference: paper_gait.ssp at a 1 ms communication step (= the exo's 1 ms physics and
controller step), same variant (parameters). At that step nothing is exchanged slower than the
physics runs: the rigid system at 1 ms is the monolithic human + exoskeleton + CPG system.

Variants (parameter overrides on top of the SSPs' own bindings):
- on            as packed (adaptation on, foot contact on): the paper's set-up;
- off           --param cpg.adaptation=false (the CPG is then an open-loop reference);
- off_noground  adaptation off and --param exo.ground_enabled=false (no foot contact).

Every run is compared with the reference of its variant at the 0.1 s points 0, 0.1, ..., stop
(present in every run), over the six joints: max and RMS of |q - q_ref| (rad) and of
|tau_int - tau_int_ref| (N·m). A run is *diverged* when cosim-master exits non-zero (it stops at
the first non-finite value or FMU error, with the results so far in its CSV), when a value is
not finite, or when the RMS of tau_int over the six joints and any 1 s window exceeds
DIVERGED_RMS N·m (stable runs stay below 150 N·m, unstable ones exceed 10^4 N·m); the time is
the end of the first such window, or where the master stopped.

Writes to --out (default out/paper): coupling.csv, coupling.md, coupling_error.png.
Usage: .venv/bin/python scripts/coupling_study.py [--out out/paper] [--stop-time S]
       [--steps 0.1,0.05,...] [--couplings torque,added_mass,rigid] [--variants on,off,...]
"""
import argparse
import csv
import math
import pathlib
import sys
import time

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import study as lib  # noqa: E402  (coupling_study has a function named study)
from study import JOINTS, MASTER, ROOT  # noqa: E402,F401
from study import SSP as SSP_DIR  # noqa: E402
STEPS = [0.1, 0.05, 0.02, 0.01, 0.005, 0.001]
COUPLINGS = {  # name -> (ssp, label)
    "torque": ("paper_gait_torque", "torque exchange (paper)"),
    "added_mass": ("paper_gait_added_mass", "added mass (M_h each step)"),
    "rigid": ("paper_gait", "rigid attachment"),
}
VARIANTS = {  # name -> (label, parameter overrides)
    "on": ("adaptation on (as packed)", []),
    "off": ("adaptation off", ["cpg.adaptation=false"]),
    "off_noground": ("adaptation off, no foot contact",
                     ["cpg.adaptation=false", "exo.ground_enabled=false"]),
}
REF_COUPLING, REF_STEP = "rigid", 0.001
GRID = 0.1
DIVERGED_RMS = 1000.0  # N·m, RMS of tau_int over 1 s and the six joints
WINDOW = 1.0


def require_inputs(couplings):
    missing = [p for p in [MASTER] + [SSP_DIR / f"{COUPLINGS[c][0]}.ssp" for c in couplings]
               if not p.exists()]
    if missing:
        sys.exit("coupling_study: missing " + ", ".join(str(m) for m in missing)
                 + "\n  build them with scripts/build and python3 scripts/scenarios.py")


def first_unbounded(t, tau):
    """End time of the first 1 s window whose RMS of tau_int exceeds DIVERGED_RMS (non-finite
    values count as unbounded), or None."""
    with np.errstate(over="ignore", invalid="ignore"):
        sq = np.where(np.isfinite(tau), tau, np.inf) ** 2
        sq = np.minimum(sq, 1e300).sum(axis=1)
    c = np.concatenate([[0.0], np.cumsum(sq)])
    start = np.searchsorted(t, t - WINDOW + 1e-12)
    n = (np.arange(len(t)) - start + 1) * tau.shape[1]
    with np.errstate(over="ignore", invalid="ignore"):
        rms = np.sqrt((c[1:] - c[start]) / n)
    bad = ~(rms <= DIVERGED_RMS)
    return float(t[np.argmax(bad)]) if bad.any() else None


def run(coupling, step, stop_time, variant):
    """One run in process (lib.run, scripts/study.py); returns a dict with status, stop time
    and the grid values. A run that fails keeps its results up to the failure."""
    ssp = SSP_DIR / f"{COUPLINGS[coupling][0]}.ssp"
    params = dict(p.split("=", 1) for p in VARIANTS[variant][1])
    record = [f"exo.q_{j}" for j in JOINTS] + [f"human.tau_int_{j}" for j in JOINTS] + \
        ["cpg.omega"] + [f"cpg.E_{j}" for j in JOINTS]
    r = lib.run(ssp, params=params, step=step, stop=stop_time, record=record)
    wall, msg = r.wall, "" if r.ok else r.error.strip().splitlines()[0]
    d = r.data
    t = d["time"]
    q, tau, energy = (np.stack([d[f"{c}_{j}"] for j in JOINTS], axis=1)
                      for c in ("exo.q", "human.tau_int", "cpg.E"))
    omega = d["cpg.omega"]
    t_end = float(t[-1]) if len(t) else 0.0
    t_bad = first_unbounded(t, tau) if len(t) else None
    res = dict(coupling=coupling, step=step, variant=variant, rc=0 if r.ok else 1, wall=wall)
    if not r.ok:
        res.update(diverged=True, t_end=t_end if t_bad is None else min(t_end, t_bad),
                   reason="cosim-master stopped: " + msg)
    elif t_bad is not None:
        res.update(diverged=True, t_end=t_bad,
                   reason=f"tau_int RMS over 1 s above {DIVERGED_RMS:g} N·m "
                          f"(max |tau_int| {np.nanmax(np.abs(tau)):.3g} N·m)")
    else:
        res.update(diverged=False, t_end=t_end, reason="")
    res["omega_end"] = float(omega[-1]) if len(t) else math.nan
    # Interaction energy the CPG has integrated (eq. 4), summed over the joints, at the end.
    res["E_end"] = float(energy[-1].sum()) if len(t) else math.nan
    k = np.rint(t / GRID)
    on_grid = np.abs(t - k * GRID) < 1e-9 * max(1.0, t_end)
    res["grid_t"], res["q"], res["tau"] = t[on_grid], q[on_grid], tau[on_grid]
    return res


def compare(res, ref):
    """Max and RMS over the grid times and joints of |q - q_ref| and |tau - tau_ref|."""
    if res["diverged"]:
        return dict(max_dq=math.nan, rms_dq=math.nan, max_dtau=math.nan, rms_dtau=math.nan)
    if len(res["grid_t"]) != len(ref["grid_t"]) or \
            not np.allclose(res["grid_t"], ref["grid_t"], atol=1e-9):
        raise RuntimeError(f"{res['coupling']} at H = {res['step']}: its 0.1 s points differ "
                           "from the reference's")
    dq = np.abs(res["q"] - ref["q"])
    dt = np.abs(res["tau"] - ref["tau"])
    return dict(max_dq=float(dq.max()), rms_dq=float(np.sqrt(np.mean(dq ** 2))),
                max_dtau=float(dt.max()), rms_dtau=float(np.sqrt(np.mean(dt ** 2))))


def order_of(rows, key, min_points=2):
    """Least-squares slope of log(error) against log(H) over the finite, non-zero errors of one
    coupling, and the local orders between neighbouring steps."""
    pts = sorted(((r["step"], r[key]) for r in rows
                  if not r["diverged"] and math.isfinite(r[key]) and r[key] > 0), reverse=True)
    if len(pts) < min_points:
        return math.nan, []
    x, y = np.log([p[0] for p in pts]), np.log([p[1] for p in pts])
    slope = float(np.polyfit(x, y, 1)[0])
    local = [(pts[i][0], pts[i + 1][0], float((y[i] - y[i + 1]) / (x[i] - x[i + 1])))
             for i in range(len(pts) - 1)]
    return slope, local


def study(steps, couplings, stop_time, variant, log=print):
    """All runs of one variant; returns the rows (dicts), reference included."""
    ref = run(REF_COUPLING, REF_STEP, stop_time, variant)
    if ref["diverged"]:
        raise RuntimeError(f"the reference run diverged ({variant}): {ref['reason']}")
    rows = []
    for c in couplings:
        for h in steps:
            r = ref if (c, h) == (REF_COUPLING, REF_STEP) else \
                run(c, h, stop_time, variant)
            r = dict(r, **compare(r, ref))
            rows.append(r)
            log(f"  {variant:12s} {c:10s} H = {h:<6g} "
                + (f"DIVERGED at t = {r['t_end']:.3f} s ({r['reason'][:100]})" if r["diverged"]
                   else f"max|dq| {r['max_dq']:.3e} rad  rms {r['rms_dq']:.3e}  "
                        f"max|dtau| {r['max_dtau']:.3e} N·m  rms {r['rms_dtau']:.3e}")
                + f"  omega(end) {r['omega_end']:.3g}  [{r['wall']:.2f} s]")
    return rows


FIELDS = ["variant", "coupling", "ssp", "step_s", "status", "t_end_s", "max_dq_rad",
          "rms_dq_rad", "max_dtau_Nm", "rms_dtau_Nm", "omega_end_rad_s", "E_sum_end_J", "wall_s",
          "reason"]


def write_csv(path, rows):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(FIELDS)
        for r in rows:
            w.writerow([r["variant"], r["coupling"], COUPLINGS[r["coupling"]][0] + ".ssp",
                        f"{r['step']:g}", "diverged" if r["diverged"] else "ok",
                        f"{r['t_end']:.6g}"]
                       + ["" if math.isnan(r[k]) else f"{r[k]:.6e}"
                          for k in ("max_dq", "rms_dq", "max_dtau", "rms_dtau")]
                       + [f"{r['omega_end']:.6g}", f"{r['E_end']:.6g}", f"{r['wall']:.3f}",
                          r["reason"]])


def read_csv(path):
    """The rows of a coupling.csv written before, as study() returns them (without grid data)."""
    results = {}
    with open(path, newline="") as f:
        for d in csv.DictReader(f):
            num = lambda k: float(d[k]) if d[k] else math.nan  # noqa: E731
            results.setdefault(d["variant"], []).append(dict(
                variant=d["variant"], coupling=d["coupling"], step=float(d["step_s"]),
                diverged=d["status"] == "diverged", t_end=num("t_end_s"),
                max_dq=num("max_dq_rad"), rms_dq=num("rms_dq_rad"),
                max_dtau=num("max_dtau_Nm"), rms_dtau=num("rms_dtau_Nm"),
                omega_end=num("omega_end_rad_s"), E_end=num("E_sum_end_J"), wall=num("wall_s"),
                reason=d["reason"]))
    return results


COLORS = {"torque": "tab:red", "added_mass": "tab:blue", "rigid": "tab:green"}


def plot(path, results, steps, couplings):
    """One column per variant; top row joint-angle error, bottom row interaction-torque error;
    diverged runs as crosses above the line at the top of each panel."""
    import warnings

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    # matplotlib's log-axis tick labels go through pyparsing's deprecated API.
    warnings.filterwarnings("ignore", category=DeprecationWarning, module="matplotlib")
    warnings.filterwarnings("ignore", message=".*deprecated.*", module="pyparsing")
    variants = list(results)
    fig, axes = plt.subplots(2, len(variants), figsize=(4.6 * len(variants) + 0.6, 7.6),
                             squeeze=False, sharex=True)
    keys = (("max_dq", "q", "rad"), ("max_dtau", "τ_int", "N·m"))
    for row, (key, what, unit) in enumerate(keys):
        finite = [r[key] for rows in results.values() for r in rows
                  if not r["diverged"] and r[key] > 0]
        lo, hi = (min(finite), max(finite)) if finite else (1e-3, 1.0)
        top = hi * 4
        for col, v in enumerate(variants):
            ax = axes[row][col]
            rows = results[v]
            for ci, c in enumerate(couplings):
                rs = sorted((r for r in rows if r["coupling"] == c), key=lambda r: r["step"])
                ok = [r for r in rs if not r["diverged"] and r[key] > 0]
                ax.loglog([r["step"] for r in ok], [r[key] for r in ok], "-o", ms=4,
                          color=COLORS[c], label=COUPLINGS[c][1])
                dv = [r for r in rs if r["diverged"]]
                ax.loglog([r["step"] for r in dv], [top * 1.5 ** (ci + 1)] * len(dv), "x",
                          color=COLORS[c], ms=8, mew=2,
                          label=f"{COUPLINGS[c][1]}: diverged" if dv else None)
            ax.axhline(top, color="grey", lw=0.6)
            h = np.array([min(steps), max(steps)])
            base = [r[key] for r in rows if r["coupling"] == "rigid"
                    and r["step"] == max(steps) and not r["diverged"]]
            if base:
                ax.loglog(h, base[0] * h / max(steps) / 2, color="k", lw=0.7, ls="--",
                          label="slope 1 (first order)")
            ax.set_ylim(lo / 3, top * 1.5 ** (len(couplings) + 1.5))
            ax.grid(True, which="both", lw=0.3)
            if row == 0:
                ax.set_title(VARIANTS[v][0], fontsize=10)
            else:
                ax.set_xlabel("communication step H (s)")
            if col == 0:
                ax.set_ylabel(f"max |{what} − reference| ({unit})")
    handles, labels = [], []
    for ax in axes.flat:
        for hd, lb in zip(*ax.get_legend_handles_labels()):
            if lb not in labels:
                handles.append(hd)
                labels.append(lb)
    fig.legend(handles, labels, loc="lower center", ncol=4, fontsize=8, frameon=False)
    fig.suptitle("Coupling error vs communication step (max over the 0.1 s points and six "
                 "joints); reference: rigid attachment at H = 1 ms = physics step; "
                 "× above the grey line: diverged", fontsize=9)
    fig.tight_layout(rect=(0, 0.07, 1, 0.97))
    fig.savefig(path, dpi=110)
    plt.close(fig)


def fmt(x, digits=2):
    return "—" if x is None or (isinstance(x, float) and math.isnan(x)) else f"{x:.{digits}e}"


def stability_text(rows, c):
    ok = sorted((r["step"] for r in rows if r["coupling"] == c and not r["diverged"]),
                reverse=True)
    bad = sorted((r for r in rows if r["coupling"] == c and r["diverged"]),
                 key=lambda r: -r["step"])
    s = ("stable at H = " + ", ".join(f"{h:g}" for h in ok) + " s") if ok else \
        "diverged at every step"
    if bad:
        s += ("; " if ok else ": ") + ("diverged at " if ok else "") + ", ".join(
            f"H = {r['step']:g} s (t = {r['t_end']:.3g} s)" for r in bad)
    return s


def table(rows, couplings, steps):
    head = "| H (s) | " + " | ".join(f"{COUPLINGS[c][1]}" for c in couplings) + " |"
    lines = [head, "|---|" + "---|" * len(couplings)]
    for h in steps:
        cells = []
        for c in couplings:
            r = next((r for r in rows if r["coupling"] == c and r["step"] == h), None)
            if r is None:
                cells.append("")
            elif r["diverged"]:
                cells.append(f"**diverged** at t = {r['t_end']:.3g} s")
            elif (c, h) == (REF_COUPLING, REF_STEP):
                cells.append("reference")
            else:
                cells.append(f"{fmt(r['max_dq'])} / {fmt(r['max_dtau'])}")
        lines.append(f"| {h:g} | " + " | ".join(cells) + " |")
    return lines


def orders(rows, couplings):
    lines = []
    for c in couplings:
        rs = [r for r in rows if r["coupling"] == c]
        parts = []
        for key, what in (("max_dq", "max|Δq|"), ("max_dtau", "max|Δτ|")):
            p, local = order_of(rs, key, min_points=3)
            if not math.isnan(p):
                parts.append(f"{what} {p:.2f} (" + ", ".join(
                    f"{a:g}→{b:g}: {o:.1f}" for a, b, o in local) + ")")
        if parts:
            lines.append(f"  - {COUPLINGS[c][1]}: " + "; ".join(parts))
    return lines


def get(results, variant, coupling, step):
    return next((r for r in results.get(variant, []) if r["coupling"] == coupling
                 and r["step"] == step), None)


def markdown(results, couplings, stop, steps):
    L = ["## Coupling study", ""]
    L.append(
        f"The paper's scenario ({stop:g} s, exo in position mode tracking the CPG, 1 ms physics "
        f"and controller steps) run by cosim-master at H = {', '.join(f'{h:g}' for h in steps)} s "
        "for three couplings of the passive human to the exoskeleton: the paper's torque "
        "exchange (`paper_gait_torque.ssp`, which keeps the exo's rapier engine: "
        "fmu-exo/README.md), the same plus the human's joint-space mass matrix handed "
        "to the exo every step (`paper_gait_added_mass.ssp`), and the human segments' mass "
        "properties attached rigidly to the exo links (`paper_gait.ssp`). "
        "**Reference**: `paper_gait.ssp` at H = 1 ms, the physics step, with the same "
        "parameters — one exo physics (the default native engine) carrying exo and human, "
        "nothing exchanged slower than "
        "the physics. **Metric**: at the 0.1 s points, over the six joints, max |q − q_ref| (rad) "
        "/ max |τ_int − τ_int,ref| (N·m); RMS values and ω at the end are in `coupling.csv`. "
        "**Diverged**: cosim-master stopped (non-zero exit: a non-finite value or an FMU error) "
        f"or the RMS of τ_int over any 1 s exceeded {DIVERGED_RMS:g} N·m (stable runs stay below "
        "150 N·m, unstable ones pass 10⁴ N·m); the time given is where that happened. "
        "Produced by `.venv/bin/python scripts/coupling_study.py`.")
    L.append("")
    L.append("Cells: max |Δq| (rad) / max |Δτ_int| (N·m) against the reference.")
    L.append("")
    for v, rows in results.items():
        L.append(f"**{VARIANTS[v][0]}**" + (f" (`--param {' --param '.join(VARIANTS[v][1])}`)"
                                            if VARIANTS[v][1] else "") + ":")
        L.append("")
        L += table(rows, couplings, steps)
        L.append("")
        L.append("- Stability: " + "; ".join(f"{COUPLINGS[c][1]} {stability_text(rows, c)}"
                                             for c in couplings) + ".")
        o = orders(rows, couplings)
        if o:
            L.append("- Observed order (least-squares slope of log error vs log H over the stable "
                     "runs, where there are three or more; local orders between neighbouring "
                     "steps in brackets):")
            L += o
        if v == "on":
            L.append("- ω at the end (rad/s, Ω0 = 1.26): " + "; ".join(
                f"{COUPLINGS[c][1]} " + ", ".join(
                    f"{r['step']:g} s: {r['omega_end']:.3g}" for r in rows
                    if r["coupling"] == c and not r["diverged"])
                for c in couplings if any(r["coupling"] == c and not r["diverged"]
                                          for r in rows)) + ".")
        L.append("")
    L.append("![coupling error vs step](coupling_error.png)")
    L.append("")
    L += findings(results, couplings, steps)
    return "\n".join(L) + "\n"


def findings(results, couplings, steps):
    """The explanation, with the numbers of this run filled in."""
    L = []
    for s in (torque_findings(results, steps), stable_findings(results, steps),
              adaptation_findings(results, couplings)):
        if s is not None:
            L += [s, ""]
    return L


def torque_findings(results, steps):
    """The paper's torque exchange: where it is stable, and why it diverges."""
    tq_off = [r for r in results.get("off", []) if r["coupling"] == "torque"]
    if tq_off:
        ok = [r["step"] for r in tq_off if not r["diverged"]]
        bad = [r["step"] for r in tq_off if r["diverged"]]
        s = "**The paper's torque exchange.** "
        s += (f"With the CPG as an open-loop reference it is stable at H ≥ {min(ok):g} s"
              if ok else "With the CPG as an open-loop reference it diverges at every step")
        if bad:
            s += f" and diverges at H ≤ {max(bad):g} s, within "
            s += f"{max(r['t_end'] for r in tq_off if r['diverged']):.2g} s"
        s += (". This is the added-mass instability of partitioned co-simulation: the human's "
              "inverse-dynamics torque τ_int = M_h q̈ + C_h q̇ + G_h is computed from the exo's "
              "state at the communication point and held over the next step, so its inertial "
              "part M_h q̈ acts one step late. The human leg outweighs the exo leg (Rajagopal's "
              "thigh, shank and foot 9.39, 3.71 and 1.57 kg against the exo's 1.715, 1.647 and "
              "0.909 kg: add_mass_* and mass_* in fmu-exo/VARIABLES.md), and a delayed inertia "
              "larger than "
              "the body it acts on feeds the acceleration back with a gain above one unless the "
              "exo's own damping removes enough energy within the step — which it does at long "
              "steps (Kd·H large) and not at short ones. Refining the step therefore makes it "
              "worse, which rules the paper's scheme out for the high-frequency reflex studies "
              "its authors mention. With the exo's damping Kd = 40 N·m·s/rad (kd_* in "
              "fmu-exo/VARIABLES.md) the limit lies between the steps run, ")
        if ok and bad:
            s += f"{max(bad):g} s < H* < {min(ok):g} s, H*·Kd between {40 * max(bad):.2g} and {40 * min(ok):.2g}. "
        else:
            s += "outside the steps run. "
        r1 = get(results, "off", "torque", max(steps))
        if r1 is not None and not r1["diverged"]:
            s += (f"Where it is stable it is also the least accurate: max |Δq| {fmt(r1['max_dq'])} "
                  f"rad at {max(steps):g} s against the rigid coupling's "
                  f"{fmt(get(results, 'off', 'rigid', max(steps))['max_dq'])} rad. ")
        tq_on = [r for r in results.get("on", []) if r["coupling"] == "torque"]
        if tq_on:
            ok_on = [r["step"] for r in tq_on if not r["diverged"]]
            r = get(results, "on", "torque", max(steps))
            if r is not None and r["diverged"]:
                s += (f"With adaptation on it also diverges at {max(steps):g} s, after "
                      f"t = {r['t_end']:.2g} s. ")
            elif ok_on:
                s += ("With adaptation on it is stable at H = "
                      + ", ".join(f"{h:g}" for h in sorted(ok_on, reverse=True)) + " s only. ")
            else:
                s += "With adaptation on it diverges at every step. "
        return s
    return None


def stable_findings(results, steps):
    """The added-mass and rigid couplings: stability and convergence."""
    off = {r["step"]: r for r in results.get("off", []) if r["coupling"] == "added_mass"}
    nog = {r["step"]: r for r in results.get("off_noground", []) if r["coupling"] == "added_mass"}
    rig = {r["step"]: r for r in results.get("off", []) if r["coupling"] == "rigid"}
    if off or nog:
        s = ("**The stable couplings.** Handing M_h(q_k) to the exo with τ_int lets the exo take "
             "the inertial part with its own acceleration inside each physics step, so only the "
             "slowly varying M_h, C_h q̇ and G_h are held; it stays stable at every step. The "
             "rigid attachment is its limit and is stable by construction. ")
        if rig:
            p, _ = order_of(list(rig.values()), "max_dq")
            s += (f"With the CPG as an open-loop reference, the rigid coupling converges to the "
                  f"reference with observed order {p:.2f} (max |Δq| {fmt(rig[max(steps)]['max_dq'])} "
                  f"rad at {max(steps):g} s); its remaining error is what any coupling inherits "
                  "from the co-simulation itself: the CPG's q_ref, qd_ref held over H (a staircase "
                  "the exo's PD tracks) and the CPG fed τ_int sampled every H. ")
        if nog:
            p, _ = order_of(list(nog.values()), "max_dq")
            small = min(steps)
            s += (f"Without foot contact the added-mass coupling converges to the rigid "
                  f"reference too (order {p:.2f}; max |Δq| {fmt(nog[small]['max_dq'])} rad at "
                  f"H = {small:g} s; the exo FMU's own test of it against a monolithic model, "
                  "coupling::added_mass_coupling_converges_to_the_monolithic_reference in "
                  "fmu-exo/README.md: 4.7e-3, 8.9e-4 and 2.1e-4 rad at 0.1, 0.02 and 0.005 s). ")
        if off and min(steps) in off and not off[min(steps)]["diverged"]:
            s += (f"With foot contact it comes within max |Δq| "
                  f"{fmt(off[min(steps)]['max_dq'])} rad of the rigid reference at H = "
                  f"{min(steps):g} s: the exo's native engine solves contacts, friction and "
                  "limits with the exoskeleton's and the human's inertia together. With the "
                  "rapier engine (`--param exo.engine=1`), which solves contact and stick/slip "
                  "with the exoskeleton's inertia alone, it levels off near 2.5e-2 rad even at "
                  "1 ms.")
        return s
    return None


def adaptation_findings(results, couplings):
    """What adaptation changes in the picture, with the sampled interaction energy."""
    on = results.get("on", [])
    if on:
        s = "**Adaptation on** (the paper's set-up, with the scenario's adaptation gains). "
        if "off" in results:
            same = all(stability_text(on, c) == stability_text(results["off"], c)
                       for c in couplings)
            s += ("The stability picture is the same as with the CPG open-loop. " if same else
                  "The stability picture differs from the open-loop CPG's (tables). ")
        ron = sorted((r for r in on if r["coupling"] == "rigid" and not r["diverged"]
                      and r["step"] != REF_STEP), key=lambda r: -r["step"])
        if len(ron) >= 2:
            p_on, _ = order_of(ron, "max_dq")
            s += (f"The rigid coupling's error goes from {fmt(ron[0]['max_dq'])} rad at "
                  f"H = {ron[0]['step']:g} s to {fmt(ron[-1]['max_dq'])} rad at "
                  f"H = {ron[-1]['step']:g} s, observed order {p_on:.2f}")
            roff = [r for r in results.get("off", []) if r["coupling"] == "rigid"]
            if roff:
                s += f" (open-loop CPG: {order_of(roff, 'max_dq')[0]:.2f})"
            s += ("; the adaptation integrates the sampled exchange, so the reference "
                  "trajectory itself moves with H and convergence is slower and less regular. ")
        om = [r["omega_end"] for r in on if not r["diverged"]]
        if om:
            s += (f"ω(20 s) lies between {min(om):.3g} and {max(om):.3g} rad/s over the stable "
                  "runs (Ω0 = 1.26). ")
        ro = sorted((r for r in results.get("off", []) if r["coupling"] == "rigid"
                     and not r["diverged"] and math.isfinite(r.get("E_end", math.nan))),
                    key=lambda r: -r["step"])
        if ro:
            s += ("The adaptation laws read the interaction energy E_k = ∫dz(−τ_int,k) q̇_k "
                  "(eq. 4), which the CPG integrates from τ_int and q̇ sampled at the "
                  "communication points and held, while the exo tracks its references as a "
                  "staircase; the sampling alone shifts that energy: with the CPG open-loop "
                  "(the same reference at every step) the summed energy at the end, "
                  "ΣE_k(20 s), is " + ", ".join(f"{r['E_end']:+.1f}" for r in ro)
                  + " J at H = " + ", ".join(f"{r['step']:g}" for r in ro) + " s — energy the "
                  "frequency and amplitude laws take for human effort. With the transcribed "
                  "gains (ψ = 0.141, λ = 0.056, β = 2, Sharifi et al.'s) this made ω run to "
                  "7.2 rad/s at H = 0.1 s and 0.95 rad/s at 1 ms for the rigid coupling, and "
                  "every coupling stayed ~1 rad from the reference at every step (measured "
                  "before the CPG's default gains were sized to the passive leg, "
                  "fmu-cpg/src/variables.rs). For the adaptation's results to be independent of "
                  "H, the CPG would need the interaction work integrated at the physics rate "
                  "(e.g. an exo or human FMU output of ∫τ_int q̇ dt over each step) rather than "
                  "products of held samples.")
        return s
    return None


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", default=str(ROOT / "out" / "paper"))
    ap.add_argument("--stop-time", type=float, default=None,
                    help="stop time in s (default: the scenario's, 20 s)")
    ap.add_argument("--steps", default=",".join(f"{h:g}" for h in STEPS),
                    help="communication steps in s, comma separated, each dividing 0.1 s")
    ap.add_argument("--couplings", default=",".join(COUPLINGS))
    ap.add_argument("--variants", default=",".join(VARIANTS),
                    help=f"comma separated, of {', '.join(VARIANTS)}")
    ap.add_argument("--no-plot", action="store_true")
    ap.add_argument("--from-csv", action="store_true",
                    help="no runs: rewrite coupling.md and the figure from OUT/coupling.csv")
    a = ap.parse_args(argv)
    steps = sorted({float(s) for s in a.steps.split(",")}, reverse=True)
    couplings = [c for c in a.couplings.split(",") if c]
    variants = [v for v in a.variants.split(",") if v]
    for c in couplings:
        if c not in COUPLINGS:
            ap.error(f"unknown coupling {c}; known: {', '.join(COUPLINGS)}")
    for v in variants:
        if v not in VARIANTS:
            ap.error(f"unknown variant {v}; known: {', '.join(VARIANTS)}")
    for h in steps:
        if abs(GRID / h - round(GRID / h)) > 1e-9:
            ap.error(f"step {h} does not divide the {GRID} s comparison grid")
    out = pathlib.Path(a.out)
    stop = a.stop_time if a.stop_time is not None else 20.0
    if a.from_csv:
        results = read_csv(out / "coupling.csv")
        steps = sorted({r["step"] for rows in results.values() for r in rows}, reverse=True)
        couplings = [c for c in COUPLINGS if any(r["coupling"] == c for rows in
                                                 results.values() for r in rows)]
        (out / "coupling.md").write_text(markdown(results, couplings, stop, steps))
        if not a.no_plot:
            plot(out / "coupling_error.png", results, steps, couplings)
        print(f"rewrote {out / 'coupling.md'} from {out / 'coupling.csv'}")
        return 0
    require_inputs(set(couplings) | {REF_COUPLING})
    out.mkdir(parents=True, exist_ok=True)
    t0 = time.perf_counter()
    results = {}
    for v in variants:
        print(f"coupling study: {VARIANTS[v][0]}, stop time {stop:g} s", flush=True)
        results[v] = study(steps, couplings, a.stop_time, v)
    write_csv(out / "coupling.csv", [r for v in variants for r in results[v]])
    (out / "coupling.md").write_text(markdown(results, couplings, stop, steps))
    if not a.no_plot:
        plot(out / "coupling_error.png", results, steps, couplings)
    print(f"wrote {out / 'coupling.csv'}, {out / 'coupling.md'}"
          + ("" if a.no_plot else f", {out / 'coupling_error.png'}")
          + f" in {time.perf_counter() - t0:.1f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
