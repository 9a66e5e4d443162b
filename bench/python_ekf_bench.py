"""The EKF over a whole session from Python against the `mocomp estimate` command (issue 7: at
most 1.2 times the CLI). All read the same session folder, run the tightly coupled EKF and
write the trajectory (TUM) and the states (CSV). Two Python scripts: the command's work
(`io.ReplayTrackingToFiles`, the estimate written while the filter runs) and one that also gets
every output as numpy arrays (`core.ReplayTracking`, then `io.WriteEstimate`). Median of 5 runs
each.

    PYTHONPATH=python .venv/bin/python bench/python_ekf_bench.py [--duration 600] [--build build]
"""
import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time

from mocomp import core, io, sim


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--duration", type=float, default=600.0, help="seconds of simulated session")
    p.add_argument("--build", default="build")
    p.add_argument("--runs", type=int, default=5)
    a = p.parse_args()
    cli = os.path.join(a.build, "tools", "mocomp")
    work = tempfile.mkdtemp(prefix="mocomp_pybench_")
    session_dir = os.path.join(work, "session")
    sc = sim.TrackingScenario()
    sc.duration_s = a.duration
    io.WriteSession(session_dir, sim.SimulateTrackingSession(sc))

    def run_cli():
        subprocess.run([cli, "estimate", "--session", session_dir, "--out", os.path.join(work, "cli.tum")],
                       check=True, capture_output=True)

    def run_python_streamed():
        session = io.ReadSession(session_dir, False)
        io.ReplayTrackingToFiles(session, "tight", os.path.join(work, "py.tum"),
                                 os.path.join(work, "py.csv"))

    def run_python_arrays():
        session = io.ReadSession(session_dir, False)
        est = core.ReplayTracking(session, "tight")
        poses, t = est.W_T_O, est.t_s  # the arrays a script works with
        io.WriteEstimate(os.path.join(work, "py.tum"), os.path.join(work, "py.csv"), est)

    def median_time(f):
        times = []
        for _ in range(a.runs):
            t0 = time.perf_counter()
            f()
            times.append(time.perf_counter() - t0)
        return statistics.median(times)

    t_cli = median_time(run_cli)
    t_streamed = median_time(run_python_streamed)
    t_arrays = median_time(run_python_arrays)
    print(f"{a.duration:.0f} s session: mocomp estimate {t_cli:.3f} s; Python, the same work "
          f"{t_streamed:.3f} s (ratio {t_streamed / t_cli:.2f}, target <= 1.2); Python with every "
          f"output as arrays {t_arrays:.3f} s (ratio {t_arrays / t_cli:.2f})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
