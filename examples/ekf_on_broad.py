"""Latency compensation on real, fast motion: BROAD trial 15 (Laidig et al., Data 2021;
../shared/data/real/broad), an IMU and an OptiTrack pose at 285.7 Hz of a hand-held body moved
at up to 3.8 m/s and 5.5 g. The EKF gets the pose as a 60 Hz tracker 30 ms late would give
it (mocomp.broad) and is scored against the pose at every sample of the movement phase.

The setup is calibrated first on the first 30 s of movement (calib.CalibrateTarget: O_T_U,
gravity and the latency, which also takes up the offset between the IMU's and the OptiTrack's
clocks), then the filter runs on the whole trial.

    PYTHONPATH=python .venv/bin/python examples/ekf_on_broad.py [--trial FILE] [--calibration-s S]
"""
import argparse
import os
import sys

import numpy as np

from mocomp import broad, core

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DEFAULT = os.path.join(ROOT, "..", "shared", "data", "real", "broad",
                       "15_undisturbed_fast_translation_A.hdf5")


def main():
    p = argparse.ArgumentParser(description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--trial", default=os.environ.get("MOCOMP_BROAD_TRIAL", DEFAULT))
    p.add_argument("--calibration-s", type=float, default=30.0,
                   help="length of the calibration excerpt (s)")
    a = p.parse_args()
    if not os.path.isfile(a.trial):
        print(f"ekf_on_broad: {a.trial} not found: the BROAD trial is not there, nothing run",
              file=sys.stderr)
        return 2
    try:
        session = broad.read_broad(a.trial)
    except ValueError as e:
        print(f"ekf_on_broad: {e}", file=sys.stderr)
        return 2
    cal, result, clock_offset_s = broad.calibrate(session, a.calibration_s)
    lever_mm = 1e3 * np.linalg.norm(result["O_T_U"][:3, 3])
    print(f"BROAD: {len(session.imu)} IMU samples, {session.num_frames} frames at 60 Hz, 30 ms "
          f"late; calibrated on {a.calibration_s:g} s: the IMU {lever_mm:.1f} mm from O, latency "
          f"{1e3 * result['latency_s']:.2f} ms (the clocks {1e3 * clock_offset_s:.2f} ms apart)")
    runs = {"tight, BROAD's setup": (session, "tight"),
            "tight, calibrated": (cal, "tight"),
            "tracker as received": (cal, "ots-only")}
    print(f"{'estimator':<22}{'RMS mm':>9}{'max mm':>9}{'RMS deg':>9}{'lag ms':>8}{'restarts':>10}")
    for name, (s, mode) in runs.items():
        est = core.ReplayTracking(s, mode)
        ev = core.EvaluateTracking(s, est, startup_s=0.0)
        e = ev["outside_blackout"]
        print(f"{name:<22}{e['rms_mm']:>9.2f}{e['max_mm']:>9.2f}{e['rms_deg']:>9.3f}"
              f"{ev['lag_ms']:>8.1f}{est.counters['reacquisitions']:>10}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
