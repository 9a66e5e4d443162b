"""The tightly coupled EKF, and the smoother that cross-checks it, on the EuRoC V2_03 recording
(../shared/data/real/euroc_v2_03_difficult): the Vicon pose becomes three virtual markers, the
IMU drives the filter, EuRoC's ground truth scores it.

    PYTHONPATH=python .venv/bin/python examples/ekf_on_euroc.py [--euroc DIR] [--no-smoother]
"""
import argparse
import os
import sys

from mocomp import calib, core, io

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DEFAULT = os.path.join(ROOT, "..", "shared", "data", "real", "euroc_v2_03_difficult")


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--euroc", default=os.environ.get("MOCOMP_EUROC_DIR", DEFAULT))
    p.add_argument("--no-smoother", action="store_true")
    a = p.parse_args()
    if not os.path.isdir(a.euroc):
        print(f"ekf_on_euroc: {a.euroc} not found: the EuRoC recording is not there, nothing run",
              file=sys.stderr)
        return 2

    session = io.ReadEuroc(a.euroc)
    print(f"EuRoC: {len(session.imu)} IMU samples, {session.num_frames} Vicon poses, "
          f"{len(session.truth_t_s)} ground-truth poses")
    estimates = {"tight EKF": core.ReplayTracking(session, "tight"),
                 "Vicon alone": core.ReplayTracking(session, "ots-only")}
    smoothed = None
    if not a.no_smoother:
        smoothed = calib.SmoothSession(session)
        estimates["batch smoother"] = smoothed.estimate
    print(f"{'estimator':<16}{'RMS mm':>9}{'max mm':>9}{'RMS deg':>9}{'max deg':>9}")
    for name, est in estimates.items():
        e = core.EvaluateTracking(session, est)["outside_blackout"]
        print(f"{name:<16}{e['rms_mm']:>9.2f}{e['max_mm']:>9.2f}{e['rms_deg']:>9.3f}{e['max_deg']:>9.3f}")
    if smoothed is not None:
        cc = calib.CrossCheckEkf(estimates["tight EKF"], smoothed, session.filter.O_T_U)
        print("cross-check:", cc["message"])
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
