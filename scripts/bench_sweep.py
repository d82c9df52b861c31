#!/usr/bin/env python3
"""Benchmark of exo_cosim.sweep, all in one run of this script on the same machine:

- bare: the runs one after the other in this process with one exo_cosim.Session
  (`Session.run_raw`: FMU instances reset between runs, in-memory results, built-in metrics),
  the same with `Session(reuse=False)` (fresh instances every run), and the runs split
  between 2 plain processes started together (the machine's own scaling, the peer of the
  2-worker sweep);
- `cosim-master sweep --jobs 1` and `--jobs 2` (threads) over the same table;
- sweep on the LocalCluster `exo_cosim.sweep` starts by default (`exo_cosim._sweep.
  local_cluster`: one thread a worker, no worker profiler), of 1 worker process, then of 2,
  each hosted by a process of its own (its scheduler and nannies there, as in a user's
  sweep) and kept for every round, as a client kept for many sweeps; each cluster is started
  and given two warm-up runs per worker (each loads the scenario once) before the rounds
  (that start is timed and reported apart: a sweep without a client pays it once), and the
  timing covers the whole `exo_cosim.sweep` call (table check, task submission, runs,
  metrics, gathering).

The configurations run in rounds, each round every configuration once, in an order that
rotates from round to round (other work on a shared machine then hits all of them alike).
Reports medians over the rounds of the throughput of 2 workers over 1 (target ≥ 1.8×) and of
the per-run overhead of the 1-worker sweep over a bare run (target ≤ 5 %), each ratio taken
within a round; wall and CPU time (the process hosting the LocalCluster's scheduler and nannies, the
worker processes, the cosim-master child); how many rounds met each target; and
the load average (the machine is shared). The sweep results are checked to be identical to the bare runs' in every round.

Usage: .venv/bin/python scripts/bench_sweep.py [--runs 12] [--rounds 7] [--stop-time 20]
       [--out out/sweep]
"""
import argparse
import contextlib
import json
import math
import os
import pathlib
import resource
import statistics
import subprocess
import sys
import tempfile
import time


ROOT = pathlib.Path(__file__).resolve().parents[1]
SSP = ROOT / "target" / "ssp" / "paper_gait.ssp"
MASTER = ROOT / "target" / "release" / "cosim-master"


def bench_table(n):
    """n runs: adaptation gain and perturbation size varied (the paper scenario otherwise)."""
    return [{"cpg.lambda_r_hip": 0.005 * (1 + i % 4), "exo.disturbance_joint": 1,
             "exo.disturbance_torque": -10.0 - 5.0 * (i // 4)} for i in range(n)]


def cpu_of(pids):
    """User + system CPU seconds of processes (from /proc)."""
    tick = os.sysconf("SC_CLK_TCK")
    total = 0.0
    for pid in pids:
        try:
            f = open(f"/proc/{pid}/stat").read().rsplit(")", 1)[1].split()
            total += (int(f[11]) + int(f[12])) / tick
        except OSError:
            pass
    return total


def bare(session, rows, stop):
    c0, w0 = time.process_time(), time.perf_counter()
    metrics = [session.run_raw(r, stop_time=stop).metrics for r in rows]
    return time.perf_counter() - w0, time.process_time() - c0, metrics


def peer(conn, ssp, row, stop):
    """One of the plain processes of the "bare, 2 processes" configuration: a Session loaded
    and warmed up once, then the runs it is sent, started at the time it is sent."""
    import exo_cosim
    session = exo_cosim.Session(ssp)
    for _ in range(2):
        session.run_raw(row, stop_time=stop)
    conn.send(os.getpid())
    while (msg := conn.recv()) is not None:
        rows, start = msg
        while time.time() < start:
            time.sleep(0.0005)
        conn.send(bare(session, rows, stop))


class Peers:
    """Plain processes, one per core, for the machine's own scaling: the runs split between
    them in table order, no dask, the peer the sweep on as many workers is measured against.
    They wait idle (blocked on their pipe) while the other configurations run."""

    def __init__(self, ssp, n, row, stop):
        import multiprocessing
        ctx = multiprocessing.get_context("spawn")
        self.ends, self.procs = [], []
        for _ in range(n):
            conn, child = ctx.Pipe()
            proc = ctx.Process(target=peer, args=(child, str(ssp), row, stop))
            proc.start()
            self.ends.append(conn)
            self.procs.append(proc)
        for conn in self.ends:
            conn.recv()

    def run(self, rows):
        """(wall from the common start to the last peer's end, CPU of all, metrics)."""
        n = len(self.ends)
        parts = [rows[len(rows) * i // n:len(rows) * (i + 1) // n] for i in range(n)]
        start = time.time() + 0.05
        for conn, part in zip(self.ends, parts):
            conn.send((part, start))
        got = [conn.recv() for conn in self.ends]
        return (max(w for w, _, _ in got), sum(c for _, c, _ in got),
                [m for _, _, ms in got for m in ms])

    def close(self):
        for conn in self.ends:
            conn.send(None)
        for proc in self.procs:
            proc.join(60)


def timed_sweep(ssp, rows, stop, client):
    """(wall, CPU of this process, result frame, seconds the workers spent computing tasks)
    of one sweep; the caller adds the workers' CPU time."""
    import exo_cosim
    from distributed import get_task_stream
    with get_task_stream(client=client) as stream:
        p0, w0 = time.process_time(), time.perf_counter()
        df = exo_cosim.sweep(ssp, rows, client=client, stop_time=stop, progress=False)
        wall, cpu = time.perf_counter() - w0, time.process_time() - p0
    compute = sum(x["stop"] - x["start"] for d in stream.data for x in d["startstops"]
                  if x["action"] == "compute")
    return wall, cpu, df, compute


#: Seconds a started cluster is left idle after its warm-up (the workers' start-up work ends).
SETTLE_S = 1.0


def host(conn, ssp, workers, row, stop):
    """A process of its own for one cluster, as a user's sweep has: it starts the LocalCluster
    `exo_cosim.sweep` starts by default (its scheduler and nannies in this process), warms it
    up with two runs per worker (each loads the scenario once), reports how long that took,
    then runs the sweeps it is sent and returns their timings."""
    import exo_cosim
    from distributed import Client
    from exo_cosim._sweep import local_cluster
    t0 = time.perf_counter()
    with local_cluster(workers) as cluster, Client(cluster) as client:
        client.wait_for_workers(workers)
        exo_cosim.sweep(ssp, [row] * (2 * workers), client=client, stop_time=stop,
                        progress=False)
        start = time.perf_counter() - t0
        time.sleep(SETTLE_S)
        conn.send((list(client.run(os.getpid).values()), start))
        while (rows := conn.recv()) is not None:
            conn.send(timed_sweep(ssp, rows, stop, client))


class Host:
    """A `host` process with a warmed-up cluster of `workers`, kept for every round (as a
    client kept for many sweeps); between its sweeps it idles, its event loops taking about
    1 % of a core (the idle figure in the report). `sweep` returns what `timed_sweep` does,
    the CPU time of the workers added to the host's; `start` is the seconds from starting the
    cluster to its end of warm-up (what a sweep without a client pays once)."""

    def __init__(self, ssp, workers, row, stop):
        import multiprocessing
        ctx = multiprocessing.get_context("spawn")
        self.conn, child = ctx.Pipe()
        self.proc = ctx.Process(target=host, args=(child, str(ssp), workers, row, stop))
        self.proc.start()
        self.pids, self.start = self.conn.recv()

    def sweep(self, rows):
        c0 = cpu_of(self.pids)
        self.conn.send(rows)
        wall, cpu, df, compute = self.conn.recv()
        return wall, cpu + cpu_of(self.pids) - c0, df, compute

    def close(self):
        self.conn.send(None)
        self.proc.join(60)


def cli_sweep(ssp, rows, stop, jobs, tmp):
    """(wall, CPU of the child, results) of `cosim-master sweep --jobs N` over the same runs."""
    import pandas as pd
    table, out = tmp / "runs.csv", tmp / f"out{jobs}.csv"
    pd.DataFrame(rows).to_csv(table, index=False)
    r0, w0 = resource.getrusage(resource.RUSAGE_CHILDREN), time.perf_counter()
    subprocess.run([str(MASTER), "sweep", str(ssp), "--table", str(table), "--jobs", str(jobs),
                    "-o", str(out), "--stop-time", repr(stop), "--quiet"], check=True)
    wall, r1 = time.perf_counter() - w0, resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (r1.ru_utime - r0.ru_utime) + (r1.ru_stime - r0.ru_stime)
    return wall, cpu, pd.read_csv(out)


def identical(df, metrics):
    for i, m in enumerate(metrics):
        for k, v in m.items():
            got = df.loc[i, k]
            if not (got == v or (math.isnan(got) and math.isnan(v))):
                return False
    return True


def idle_cpu(tuned, seconds=3.0):
    """Cores an idle 1-worker LocalCluster takes (this process, which holds its scheduler and
    nanny, plus the worker), with exo_cosim's settings (`tuned`) or dask's defaults but for the
    profiler."""
    import dask
    from distributed import Client, LocalCluster
    from exo_cosim._sweep import local_cluster
    with contextlib.ExitStack() as stack:
        if tuned:
            cluster = stack.enter_context(local_cluster(1))
        else:
            with dask.config.set({"distributed.worker.profile.enabled": False}):
                cluster = stack.enter_context(LocalCluster(
                    n_workers=1, threads_per_worker=1, processes=True, dashboard_address=None))
        client = stack.enter_context(Client(cluster))
        pids = list(client.run(os.getpid).values())
        time.sleep(1.0)
        c0, p0, w0 = cpu_of(pids), time.process_time(), time.perf_counter()
        time.sleep(seconds)
        cpu = cpu_of(pids) - c0 + time.process_time() - p0
        return cpu / (time.perf_counter() - w0)


CONFIGS = ("bare", "bare_fresh", "bare_2", "sweep_1", "sweep_2", "cli_1", "cli_2")


def machine_busy():
    """CPU seconds the whole machine has been busy (every process, from /proc/stat)."""
    with open("/proc/stat") as f:
        ticks = [int(x) for x in f.readline().split()[1:]]
    idle = ticks[3] + ticks[4]  # idle, iowait
    return (sum(ticks[:8]) - idle) / os.sysconf("SC_CLK_TCK")


def one_round(order, ssp, rows, stop, runners, tmp):
    """Every configuration once, in `order`, each on its runner (`runners`: a Session, the
    plain-process Peers or a cluster Host by configuration; the CLI runs start a process):
    {config: (wall, CPU, frame or metrics)}, the CPU
    seconds other processes used meanwhile {config: seconds}, and the 1-worker sweep's time
    outside its tasks."""
    got, other, outside = {}, {}, None
    for key in order:
        if key.startswith("sweep_"):
            busy0 = machine_busy()
            w, c, df, compute = runners[key].sweep(rows)
            busy = machine_busy() - busy0
            got[key] = (w, c, df)
            if key == "sweep_1":
                outside = w - compute
        else:
            busy0 = machine_busy()
            if key == "bare_2":
                got[key] = runners[key].run(rows)
            elif key.startswith("bare"):
                got[key] = bare(runners[key], rows, stop)
            else:
                got[key] = cli_sweep(ssp, rows, stop, int(key[-1]), tmp)
            busy = machine_busy() - busy0
        other[key] = max(busy - got[key][1], 0.0)
    return got, other, outside


def paired(rounds_, f):
    """f(round) for every round, with their median, smallest and largest."""
    v = [f(r) for r in rounds_]
    return dict(median=statistics.median(v), min=min(v), max=max(v), all=v)


def measure(ssp, runs, stop, rounds):
    """Rounds of every configuration over the same runs. The order of the configurations
    rotates from round to round, so that no configuration always gets the same slot while
    other processes load the machine; figures are medians over the rounds, and the ratios
    are taken within each round (paired) before the median."""
    import exo_cosim
    import pandas as pd
    rows = bench_table(runs)
    load0 = os.getloadavg()
    runners = {"bare": exo_cosim.Session(ssp), "bare_fresh": exo_cosim.Session(ssp, reuse=False)}
    for session in runners.values():
        session.run_raw(rows[0], stop_time=stop)  # warm-up, as the workers get
    per_round, outside, loads, same = [], [], [], True
    with contextlib.ExitStack() as stack:
        tmp = pathlib.Path(stack.enter_context(tempfile.TemporaryDirectory()))
        runners["bare_2"] = stack.enter_context(contextlib.closing(Peers(ssp, 2, rows[0], stop)))
        for n in (1, 2):
            runners[f"sweep_{n}"] = stack.enter_context(
                contextlib.closing(Host(ssp, n, rows[0], stop)))
        starts = {n: runners[f"sweep_{n}"].start for n in (1, 2)}
        for k in range(rounds):
            order = CONFIGS[k % len(CONFIGS):] + CONFIGS[:k % len(CONFIGS)]
            got, other, out1 = one_round(order, ssp, rows, stop, runners, tmp)
            metrics = got["bare"][2]
            same = same and identical(pd.DataFrame(got["bare_fresh"][2]), metrics)
            same = same and identical(pd.DataFrame(got["bare_2"][2]), metrics)
            for key in CONFIGS[3:]:
                df = got[key][2]
                same = same and identical(df, metrics) and set(df["status"]) == {"ok"}
            per_round.append({key: (w, c, other[key] / w) for key, (w, c, _) in got.items()})
            outside.append(out1)
            loads.append(os.getloadavg()[0])
    out = {}
    for key in CONFIGS:
        walls, cpus = [r[key][0] for r in per_round], [r[key][1] for r in per_round]
        others = [r[key][2] for r in per_round]
        wall, cpu = statistics.median(walls), statistics.median(cpus)
        out[key] = dict(wall=wall, cpu=cpu, wall_min=min(walls), wall_max=max(walls),
                        wall_all=walls, cpu_all=cpus, other_cores_all=others,
                        per_run=wall / runs,
                        cpu_per_run=cpu / runs, runs_per_s=runs / wall)
    wall = lambda key: lambda r: r[key][0]  # noqa: E731
    cpu = lambda key: lambda r: r[key][1]  # noqa: E731
    return dict(
        runs=runs, rounds=rounds, stop_time=stop, cores=os.cpu_count(),
        load_average_start=load0, load_average_rounds=loads, **out,
        speedup_2_over_1=paired(per_round, lambda r: wall("sweep_1")(r) / wall("sweep_2")(r)),
        bare_speedup_2_over_1=paired(per_round, lambda r: wall("bare")(r) / wall("bare_2")(r)),
        sweep_2_over_bare_2=paired(per_round, lambda r: wall("sweep_2")(r) / wall("bare_2")(r) - 1),
        cli_speedup_2_over_1=paired(per_round, lambda r: wall("cli_1")(r) / wall("cli_2")(r)),
        overhead_1_over_bare=paired(per_round, lambda r: wall("sweep_1")(r) / wall("bare")(r) - 1),
        cpu_overhead_1_over_bare=paired(per_round,
                                        lambda r: cpu("sweep_1")(r) / cpu("bare")(r) - 1),
        cpu_2_over_1=paired(per_round, lambda r: cpu("sweep_2")(r) / cpu("sweep_1")(r)),
        cores_2=paired(per_round, lambda r: cpu("sweep_2")(r) / wall("sweep_2")(r)),
        others_2=paired(per_round, lambda r: r["sweep_2"][2]),
        quiet=quiet_rounds(per_round),
        fresh_over_reuse=paired(per_round, lambda r: wall("bare_fresh")(r) / wall("bare")(r) - 1),
        outside_runs_per_run=statistics.median(outside) / runs,
        idle_cores=dict(tuned=idle_cpu(True), defaults=idle_cpu(False)),
        cluster_start_s=starts,
        identical=same)


#: Other processes' CPU, in cores, below which a round counts as quiet for the scaling.
QUIET_CORES = 0.2


def quiet_rounds(per_round):
    """The 2-over-1 throughput of the rounds in which other processes used less than
    QUIET_CORES during both sweeps."""
    q = [r["sweep_1"][0] / r["sweep_2"][0] for r in per_round
         if max(r["sweep_1"][2], r["sweep_2"][2]) < QUIET_CORES]
    return dict(rounds=len(q), all=q, median=statistics.median(q) if q else None)


def spread(p, fmt):
    return f"{fmt(p['median'])} (rounds: {fmt(p['min'])} … {fmt(p['max'])})"


def markdown(r):
    sp, ov = r["speedup_2_over_1"], r["overhead_1_over_bare"]
    ok2, ok5 = sp["median"] >= 1.8, ov["median"] <= 0.05
    n2 = sum(x >= 1.8 for x in sp["all"])
    n5 = sum(x <= 0.05 for x in ov["all"])
    la = r["load_average_start"][0]
    lr = r["load_average_rounds"]
    pct = lambda x: f"{100 * x:+.1f} %"  # noqa: E731
    times = lambda x: f"{x:.2f}×"  # noqa: E731
    row = lambda name, k: (  # noqa: E731
        f"| {name} | {r[k]['wall']:.2f} ({r[k]['wall_min']:.2f} … {r[k]['wall_max']:.2f}) | "
        f"{r[k]['cpu']:.2f} | {r[k]['per_run']:.3f} | {r[k]['cpu_per_run']:.3f} | "
        f"{r[k]['runs_per_s']:.2f} |")
    return "\n".join([
        "## Sweep benchmark", "",
        f"`.venv/bin/python scripts/bench_sweep.py --runs {r['runs']} --rounds {r['rounds']} "
        f"--stop-time {r['stop_time']:g}`: {r['rounds']} rounds of {r['runs']} runs of "
        f"`paper_gait.ssp` ({r['stop_time']:g} s simulated each), in one run of the script. "
        "Each round runs every configuration once, in an order that rotates from round to "
        "round: bare in-process runs with one `exo_cosim.Session` (also with `reuse=False`: "
        "fresh FMU instances every run), `exo_cosim.sweep` on a "
        "LocalCluster of 1 and of 2 worker processes (each hosted by a process of its own, as "
        "a user's sweep is; started and warmed up by two runs per worker before the rounds and "
        "kept for all of them, as a client kept for many sweeps), the runs split between 2 "
        "plain processes (no dask: the machine's own scaling), and `cosim-master sweep "
        "--jobs 1` and `--jobs 2`. All but the `reuse=False` "
        "one reuse their FMU instances (fmi2Reset between runs). Times are medians over the rounds "
        "(smallest … largest in brackets); ratios are taken within each round, then the "
        "median. CPU time is user + system of every process involved (the bare runs' process; "
        "the process hosting a LocalCluster's scheduler and nannies, and its workers; the "
        "`cosim-master` child). "
        f"Machine: {r['cores']} cores, shared "
        f"with other work: load average {la:.1f} at the start, "
        f"{min(lr):.1f} … {max(lr):.1f} after the rounds.", "",
        "| | wall (s) | CPU (s) | wall per run (s) | CPU per run (s) | runs/s |",
        "|---|---|---|---|---|---|",
        row("bare runs, one Session", "bare"),
        row("bare runs, one Session, fresh instances every run", "bare_fresh"),
        row("bare runs, 2 plain processes (half the runs each, no dask)", "bare_2"),
        row("sweep, 1 worker", "sweep_1"),
        row("sweep, 2 workers", "sweep_2"),
        row("`cosim-master sweep --jobs 1` (process start, unpacking, CSV included)", "cli_1"),
        row("`cosim-master sweep --jobs 2` (threads)", "cli_2"), "",
        f"- throughput, 2 workers over 1: **{spread(sp, times)}**; target ≥ 1.8×: "
        f"{'met' if ok2 else 'NOT met'} by the median, in {n2} of {r['rounds']} rounds",
        f"- CPU per run, 2 workers over 1: {spread(r['cpu_2_over_1'], times)} (1.00× is "
        "perfect scaling); cores the 2-worker sweep obtained (its CPU time over its wall "
        f"time): {spread(r['cores_2'], lambda x: f'{x:.2f}')} of {r['cores']}, while other "
        f"processes on the machine used {spread(r['others_2'], lambda x: f'{x:.2f}')} cores "
        "(from /proc/stat)",
        f"- rounds in which other processes used under {QUIET_CORES:g} core during both "
        f"sweeps: {r['quiet']['rounds']} of {r['rounds']}"
        + (f"; their 2-over-1 throughput: median {r['quiet']['median']:.2f}× ("
           + ", ".join(f"{x:.2f}×" for x in r['quiet']['all']) + ")"
           if r['quiet']['rounds'] else ""),
        f"- the machine's own scaling, 2 plain processes over 1: "
        f"{spread(r['bare_speedup_2_over_1'], times)}; the 2-worker sweep's wall time over "
        f"theirs: {spread(r['sweep_2_over_bare_2'], pct)}",
        f"- `cosim-master sweep`, 2 threads over 1: {spread(r['cli_speedup_2_over_1'], times)}",
        f"- per-run overhead of the 1-worker sweep over a bare run: **{spread(ov, pct)}** by "
        f"wall time; target ≤ 5 %: {'met' if ok5 else 'NOT met'} by the median, in {n5} of "
        f"{r['rounds']} rounds; by CPU time {spread(r['cpu_overhead_1_over_bare'], pct)} "
        "(worker and caller against the caller alone)",
        f"- bare runs re-instantiating the FMUs every run over bare runs on reset instances: "
        f"{spread(r['fresh_over_reuse'], pct)} by wall time",
        f"- time of the 1-worker sweep outside the runs themselves (its wall time minus the "
        "worker's task compute time: checking the table, shipping the SSP, scheduling, "
        f"gathering): {1e3 * r['outside_runs_per_run']:.1f} ms per run, "
        f"{100 * r['outside_runs_per_run'] / r['bare']['per_run']:.1f} % of a bare run "
        "(median of the rounds)",
        f"- an idle 1-worker LocalCluster (caller and worker) takes "
        f"{100 * r['idle_cores']['tuned']:.1f} % of a core with the settings "
        "`exo_cosim.sweep` starts it with (`exo_cosim._sweep.LOCAL_CLUSTER_CONFIG`), "
        f"{100 * r['idle_cores']['defaults']:.1f} % with dask's defaults (profiler off in both)",
        f"- starting a LocalCluster and loading the scenario on its workers (what "
        "`exo_cosim.sweep` without a client pays once per call, before its first run): "
        f"{r['cluster_start_s'][1]:.1f} s for 1 worker, {r['cluster_start_s'][2]:.1f} s for 2",
        f"- results: {'identical to the bare runs' if r['identical'] else 'DIFFER from the bare runs'}"
        " (every built-in metric of every run in every round, bit for bit, also "
        "`cosim-master sweep`'s)", ""])


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--runs", type=int, default=12, help="runs per round")
    ap.add_argument("--rounds", type=int, default=7)
    ap.add_argument("--stop-time", type=float, default=20.0)
    ap.add_argument("--out", default=str(ROOT / "out" / "sweep"))
    a = ap.parse_args(argv)
    if not SSP.exists():
        sys.exit(f"bench_sweep: {SSP} missing: run scripts/build")
    out = pathlib.Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    r = measure(SSP, a.runs, a.stop_time, a.rounds)
    (out / "benchmark.json").write_text(json.dumps(r, indent=2) + "\n")
    (out / "benchmark.md").write_text(markdown(r))
    print(markdown(r))
    return 0 if r["identical"] else 1


if __name__ == "__main__":
    sys.exit(main())
