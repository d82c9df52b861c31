"""The paper scenario's results in the field's own formats, written into out/paper/ by
scripts/demo:

- opensim/: the OpenSim files of a 20 s run with adaptation on (scripts/opensim_export.py):
  gait.mot, gait_speeds.sto, gait_accelerations.sto, gait_tau_int.sto (and gait_tau_<kind>.sto
  for every other human.tau_<kind>_<j> output), gait_grf.mot with gait_external_loads.xml, and
  the model's .osim;
- gait_cycle_r.png, gait_cycle_l.png: joint angles and interaction torques over the gait cycle,
  mean ± SD over the strides of 60 s runs with adaptation off and on, against Winter's
  normal-cadence angles and the CPG's reference (scripts/gait_cycle.py);
- gait.gif and gait_frame.png: the side-view animation of the 20 s run (scripts/animate.py).

The scenario is paper_gait (the human's segments rigidly attached: stable at every
communication step) at a 10 ms step, so that the motion is sampled finely enough for OpenSim's
own inverse dynamics (see the README); --scenario and --step choose others.
"""
import argparse
import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import animate  # noqa: E402
import gait_cycle  # noqa: E402
import opensim_export as ox  # noqa: E402
import paper  # noqa: E402

RECORD = ox.RECORD + ["exo.q_*", "exo.pelvis_y", "cpg.q_ref_*", "cpg.omega", "cpg.phi_*"] + \
    [f"exo.{p}" for p in animate.GEOMETRY]
GAIT_CYCLE_STOP_S = 60.0
ANIMATION_STOP_S = 20.0
FRAME_TIME_S = 3.0  # right toe on the belt


def simulate(ssp, csv, params, step, stop):
    paper.run(ssp, csv, params, step=step, stop=stop, record=RECORD).expect_ok(ssp.name)
    return ox.Results(csv)


def write_all(out, scenario="paper_gait", step=0.01, show=False):
    ssp = paper.SSP / f"{scenario}.ssp"
    if not ssp.exists():
        raise SystemExit(f"{ssp} does not exist: run scripts/build first")
    runs = out / "formats"
    runs.mkdir(parents=True, exist_ok=True)
    csv = runs / f"{scenario}_20s.csv"
    simulate(ssp, csv, {}, step, ANIMATION_STOP_S)
    files = ox.export(csv, out / "opensim", name="gait")
    cases = {}
    for label, params, colour in (("adaptation off", {"cpg.adaptation": "false"}, "tab:blue"),
                                  ("adaptation on", {}, "tab:red")):
        name = label.replace(" ", "_")
        d = simulate(ssp, runs / f"{scenario}_{name}_60s.csv", params, step, GAIT_CYCLE_STOP_S)
        cases[label] = (d.num, colour)
    for side in "rl":
        files[f"gait_cycle_{side}"] = gait_cycle.figure(
            out / f"gait_cycle_{side}.png", cases, side, paper.SETTLE_S,
            f"{scenario}, {GAIT_CYCLE_STOP_S:g} s runs")
    files["animation"] = animate.animate(csv, out / "gait.gif", out / "gait_frame.png",
                                         FRAME_TIME_S, show=show)
    files["animation_frame"] = out / "gait_frame.png"
    return files


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", default=str(paper.ROOT / "out" / "paper"))
    ap.add_argument("--scenario", default="paper_gait")
    ap.add_argument("--step", type=float, default=0.01)
    ap.add_argument("--show", action="store_true", help="also open the animation in a window")
    args = ap.parse_args(argv)
    return ox.run_cli("paper_formats", lambda: write_all(pathlib.Path(args.out), args.scenario,
                                                         args.step, args.show))


if __name__ == "__main__":
    sys.exit(main())
