"""How mocomp.sweep scales with its Dask workers (issue 22: 2 workers at least 1.8 times one on
a 2-core machine). The same 24 runs of the main job (30 s of motion, both modes, seeds 1-12) on a
LocalCluster of 1 and of 2 worker processes; the time is from the submission to the last result
(the cluster's start is not counted: a study pays it once).

    PYTHONPATH=python .venv/bin/python bench/sweep_scaling.py [--runs-per-mode 12] [--repeats 3]
"""
import argparse
import concurrent.futures
import multiprocessing
import pathlib
import statistics
import tempfile
import time

from dask.distributed import LocalCluster

from mocomp import sweep


def _dask(runs, n):
    with LocalCluster(n_workers=n, threads_per_worker=1, processes=True,
                      dashboard_address=None) as cluster, tempfile.TemporaryDirectory() as out:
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
    a = p.parse_args()
    runs = [sweep.Run("", (), mode, seed) for mode in ("paper", "predictive")
            for seed in range(1, a.runs_per_mode + 1)]
    times = {k: [] for k in ("dask 1", "dask 2", "plain 1", "plain 2")}
    for r in range(a.repeats):
        for n in (1, 2):
            times[f"dask {n}"].append(_dask(runs, n))
            times[f"plain {n}"].append(_plain(runs, n))
        print(f"round {r + 1}: " + ", ".join(f"{k} {v[-1]:.1f} s" for k, v in times.items()),
              flush=True)
    med = {k: statistics.median(v) for k, v in times.items()}
    print(f"{len(runs)} runs, median of {a.repeats} rounds: Dask 1 worker {med['dask 1']:.1f} s, "
          f"2 workers {med['dask 2']:.1f} s: {med['dask 1'] / med['dask 2']:.2f}x; plain "
          f"processes {med['plain 1']:.1f} s / {med['plain 2']:.1f} s: "
          f"{med['plain 1'] / med['plain 2']:.2f}x (the machine's own)")


if __name__ == "__main__":
    main()
