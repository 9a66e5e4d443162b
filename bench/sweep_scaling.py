"""How mocomp.sweep scales with its Dask workers (issue 22: 2 workers at least 1.8 times one on
a 2-core machine). The same 24 runs of the main job (30 s of motion, both modes, seeds 1-12) on a
LocalCluster of 1 and of 2 worker processes, and in plain worker processes without Dask (the
machine's own scaling); the time is from the submission to the last result (the start of the
cluster and the loading of the extension in each worker are not counted: a study pays them once).

    PYTHONPATH=python .venv/bin/python bench/sweep_scaling.py [--runs-per-mode 12] [--repeats 3]
"""
import argparse
import concurrent.futures
import multiprocessing
import pathlib
import statistics
import subprocess
import sys
import tempfile
import time

import dask
from dask.distributed import Client, LocalCluster

from mocomp import sweep


def _load_extension():
    import mocomp._mocomp  # noqa: F401  (Bullet, Ceres, OpenCV: about a second per process)

    return True


def _dask(runs, n):
    # The cluster run_sweep makes itself (without the workers' profiler), made here so that its
    # start is not timed.
    with dask.config.set({"distributed.worker.profile.enabled": False}), \
            LocalCluster(n_workers=n, threads_per_worker=1, processes=True,
                         dashboard_address=None) as cluster, Client(cluster) as client, \
            tempfile.TemporaryDirectory() as out:
        client.run(_load_extension)  # as the plain processes below: a study pays it once
        started = time.perf_counter()
        table = sweep.run_sweep(runs, pathlib.Path(out), scheduler=cluster.scheduler_address,
                                progress=False)
        elapsed = time.perf_counter() - started
        assert (table["error"] == "").all(), table["error"]
    return elapsed


def _plain(runs, n):
    """The machine's own ceiling, without Dask: the same runs in plain worker processes."""
    ctx = multiprocessing.get_context("spawn")
    with concurrent.futures.ProcessPoolExecutor(n, mp_context=ctx) as pool:
        list(pool.map(sweep.run_one, runs[:n]))  # the extension loaded in every process
        started = time.perf_counter()
        list(pool.map(sweep.run_one, runs))
        return time.perf_counter() - started


def main():
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--runs-per-mode", type=int, default=12)
    p.add_argument("--repeats", type=int, default=3,
                   help="rounds of every measurement, interleaved; the medians are compared")
    p.add_argument("--single", nargs=2, metavar=("KIND", "N"), help=argparse.SUPPRESS)
    a = p.parse_args()
    runs = [sweep.Run("", (), mode, seed) for mode in ("paper", "predictive")
            for seed in range(1, a.runs_per_mode + 1)]
    if a.single:  # one measurement, in a process of its own
        kind, n = a.single[0], int(a.single[1])
        print((_dask if kind == "dask" else _plain)(runs, n))
        return
    times = {k: [] for k in ("dask 1", "dask 2", "plain 1", "plain 2")}
    for r in range(a.repeats):
        for key in times:
            kind, n = key.split()
            # Each in a fresh process: nothing of the one before (a closed cluster's threads, a
            # pool's processes) runs beside it.
            out = subprocess.run([sys.executable, __file__, "--runs-per-mode", str(a.runs_per_mode),
                                  "--single", kind, n], capture_output=True, text=True, check=True)
            times[key].append(float(out.stdout.split()[-1]))
        print(f"round {r + 1}: " + ", ".join(f"{k} {v[-1]:.1f} s" for k, v in times.items()),
              flush=True)
    med = {k: statistics.median(v) for k, v in times.items()}
    print(f"{len(runs)} runs, median of {a.repeats} rounds: Dask 1 worker {med['dask 1']:.1f} s, "
          f"2 workers {med['dask 2']:.1f} s: {med['dask 1'] / med['dask 2']:.2f}x; plain "
          f"processes {med['plain 1']:.1f} s / {med['plain 2']:.1f} s: "
          f"{med['plain 1'] / med['plain 2']:.2f}x (the machine's own)")


if __name__ == "__main__":
    main()
