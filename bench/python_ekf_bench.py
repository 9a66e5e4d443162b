"""The EKF over a whole session from Python against the `mocomp estimate` command (issue 7: at
most 1.2 times the CLI). Both read the same session folder, run the tightly coupled EKF and
write the trajectory (TUM) and the states (CSV); Python also gets every output as numpy arrays.
Median of 5 runs each.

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

    def run_python():
        session = io.ReadSession(session_dir, False)
        est = core.ReplayTracking(session, "tight")
        poses, t = est.W_T_O, est.t_s  # the arrays a script works with
        io.WriteTum(os.path.join(work, "py.tum"), t.tolist(), poses)
        io.WriteEstimateCsv(os.path.join(work, "py.csv"), est)

    def median_time(f):
        times = []
        for _ in range(a.runs):
            t0 = time.perf_counter()
            f()
            times.append(time.perf_counter() - t0)
        return statistics.median(times)

    t_cli = median_time(run_cli)
    t_py = median_time(run_python)
    print(f"{a.duration:.0f} s session: mocomp estimate {t_cli:.3f} s, Python {t_py:.3f} s, "
          f"ratio {t_py / t_cli:.2f} (target <= 1.2)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
