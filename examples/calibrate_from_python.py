"""Robot-world/hand-eye calibration from Python: simulate a calibration session of the arm
(markers seen by the OTS, two samples with a bumped marker), solve it with Ceres, compare with
the truth and with OpenCV's closed forms, and score every method on held-out samples.

    PYTHONPATH=python .venv/bin/python examples/calibrate_from_python.py [--samples 40] [--seed 1]
"""
import argparse

import numpy as np

from mocomp import calib, core, sim


def pose_error(A, B):
    """Translation (mm) and rotation (deg) between two 4x4 poses."""
    d = core.Inverse(A) @ B
    return 1e3 * np.linalg.norm(d[:3, 3]), np.degrees(np.linalg.norm(core.LogSo3(d[:3, :3])))


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--samples", type=int, default=40)
    p.add_argument("--seed", type=int, default=1)
    a = p.parse_args()

    data = sim.SimulateCalibration(num_samples=a.samples + 10, seed=a.seed)
    everything = data["session"]
    # The first `samples` samples calibrate, the last 10 are held out.
    fit, held_out = calib.CalibrationSession(), calib.CalibrationSession()
    for s, rows in ((fit, slice(0, a.samples)), (held_out, slice(a.samples, None))):
        s.chain, s.robot_markers = everything.chain, everything.robot_markers
        s.ots = everything.ots
        s.q = everything.q[rows]
        m = everything.markers
        first = 0 if rows.start == 0 else a.samples
        keep = (m[:, 0] >= first) & (m[:, 0] < first + len(s.q))
        m = m[keep].copy()
        m[:, 0] -= first
        s.markers = m

    result = calib.SolveRobotWorldHandEye(fit)
    print(f"Ceres on {fit.num_samples} samples: converged {result['converged']} "
          f"(start {result['start']}), residual RMS {result['residual_rms_mm']:.3f} mm")
    print(f"  flagged samples {result['outlier_samples']} (bumped: {[b for b in data['bumped'] if b < a.samples]})")
    for w in result["warnings"]:
        print(f"  warning: {w}")
    print(f"{'method':<14}{'W_T_B mm':>10}{'deg':>8}{'H_T_M mm':>10}{'deg':>8}{'held-out mm':>13}")
    methods = [("ceres", (result["W_T_B"], result["H_T_M"]))]
    for name in ("shah", "li"):
        closed = calib.ClosedFormRobotWorldHandEye(fit, name)
        if closed is not None:
            methods.append((f"opencv {name}", closed))
    for name, (W_T_B, H_T_M) in methods:
        eb, rb = pose_error(W_T_B, data["W_T_B"])
        eh, rh = pose_error(H_T_M, data["H_T_M"])
        held = 1e3 * calib.MarkerPredictionRms(held_out, W_T_B, H_T_M)
        print(f"{name:<14}{eb:>10.3f}{rb:>8.3f}{eh:>10.3f}{rh:>8.3f}{held:>13.3f}")
    sigma = result["sigma_W_T_B"]
    print(f"reported 1-sigma of W_T_B: {sigma['translation_mm']} mm, {sigma['rotation_deg']} deg")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
