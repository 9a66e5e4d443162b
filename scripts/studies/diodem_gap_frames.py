"""DIODEM: how well can the frames that end the tracker's own gaps be predicted?

Issue 24's hidden-marker RMS on segments 4 and 5 is mostly one sample each, the first frame
after a 0.4 s gap in the recording. This study asks whether that is the filter's fault or the
sensors'. For every segment of trial 1 it converts and calibrates the recording as a user would
(`mocomp convert diodem`, `mocomp calibrate --target-session RAW --unknown-geometry
--write-session CAL --bootstrap 0`), then replays the calibrated session twice with the default
filter, each time leaving some frames out and predicting their markers from the estimate at
their capture time (the causal, latency-compensated output; the frame's receive time minus the
calibrated latency):

- gap ends: every frame that ends a gap of more than 0.1 s (after the 2 s start-up), so each is
  predicted by the IMU alone across the gap;
- ordinary: the same number of other frames, chosen with a fixed seed among those whose
  predecessor came 1/30 s before (a 1/30 s prediction, as the evaluation's dropped frames).

For each group it prints the markers' RMS and max error, the RMS of the filter's own 1-sigma
for a marker (per axis, from the pose covariance through the marker's lever arm), the mean NEES
of the marker errors (3 per marker if the covariance is right) and, for the gap ends, what the
accelerometer's noise density q alone allows over a gap of T seconds (dead reckoning of white
noise on the acceleration: q T^1.5 / sqrt(3) per axis). Last, the occlusion tests with all
markers hidden for 0.2 s and all but one for 2 s (`mocomp evaluate --hidden-markers --blackout
0.2`, `--single-marker 2`, default filter): the RMS, the four worst windows with the longest gap
the recording itself has around each, and the RMS of the other windows.

Run: .venv/bin/python scripts/studies/diodem_gap_frames.py [--segments 1 2 3 4 5]
(about a minute a segment; needs build/tools/mocomp and ../shared/data/real/diodem_ring);
--motion-bank imu-input acceleration-state:30 replays with that bank of priors instead, --set
imu.accel_noise_density=0.015 with that setting (both without the occlusion tests).
"""

import argparse
import copy
import json
import math
import pathlib
import subprocess
import sys
import tempfile

import numpy as np

here = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(here / "python"))
from mocomp import core, io  # noqa: E402
from mocomp.eval import nees_consistency  # noqa: E402

STARTUP_S = 2.0
MIN_GAP_S = 0.1


def run(args):
    r = subprocess.run([str(a) for a in args], capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"{' '.join(map(str, args))} failed:\n{r.stderr}")


def calibrated_session(mocomp, data, segment, work):
    raw, cal = work / f"raw{segment}", work / f"cal{segment}"
    run([mocomp, "convert", "diodem", "--omc", data / "trial1_omc.csv", "--imu",
         data / "trial1_imu_rigid.csv", "--segment", segment, "--out", raw])
    run([mocomp, "calibrate", "--target-session", raw, "--unknown-geometry", "--write-session",
         cal, "--bootstrap", "0", "--out", work / f"cal{segment}.yaml"])
    return io.ReadSession(str(cal), read_truth=False)


def occlusion_windows(mocomp, cal, out, option, seconds, frame_t_rx):
    """`mocomp evaluate --hidden-markers OPTION SECONDS` on cal: the RMS over all windows, the
    four worst windows (start s, RMS mm, the longest gap of the recording itself from 1 s
    before the window to its end, s) and the RMS of the other windows (mm)."""
    run([mocomp, "evaluate", "--session", cal, "--hidden-markers", option, seconds, "--out", out,
         "--no-plots"])
    test = json.loads((out / "evaluation.json").read_text())["occlusion_test"]
    w = sorted(test["windows"], key=lambda x: -x["rms_mm"])
    rest = w[4:]
    rest_rms = math.sqrt(sum(x["rms_mm"]**2 * x["n"] for x in rest) / sum(x["n"] for x in rest))

    def own_gap(x):
        t = frame_t_rx[(frame_t_rx >= x["start_s"] - 1.0) & (frame_t_rx <= x["end_s"] + 0.5)]
        return np.diff(t).max() if len(t) > 1 else float("nan")
    return test["rms_mm"], [(x["start_s"], x["rms_mm"], own_gap(x)) for x in w[:4]], rest_rms


def predict_left_out(session, left_out_t_rx):
    """Replays session without the frames received at left_out_t_rx; for each of them the marker
    errors (m, K x 3), their covariances from the estimate (K x 3 x 3) and the capture time."""
    rows = np.array(session.ots)
    t_rx = rows[:, 0]
    out = rows[np.isin(t_rx, left_out_t_rx)]
    kept = copy.copy(session)
    kept.ots = rows[~np.isin(t_rx, left_out_t_rx)]
    est = core.ReplayTracking(kept, "tight")
    o = session.filter
    O_T_U, O_m = np.array(o.O_T_U), np.array(o.target_markers)
    latency = o.ots.latency_s
    results = []
    for t in left_out_t_rx:
        t_cap = t - latency
        i = np.searchsorted(est.t_s, t_cap)
        if i == 0 or i >= len(est.t_s):
            continue
        # The pose interpolated on SE(3) between the two outputs around t_cap; the nearer one's
        # covariance.
        w = (t_cap - est.t_s[i - 1]) / (est.t_s[i] - est.t_s[i - 1])
        k = i if w > 0.5 else i - 1
        W_T_O = core.Interpolate(est.W_T_O[i - 1], est.W_T_O[i], w)
        W_R_O, W_p_O = W_T_O[:3, :3], W_T_O[:3, 3]
        W_R_U = W_R_O @ O_T_U[:3, :3]
        P = est.P_pose[k]
        errs, covs = [], []
        for r in out[out[:, 0] == t]:
            O_p = O_m[int(r[1])]
            e = W_R_O @ O_p + W_p_O - r[2:5]
            # The marker in U; the attitude error is a right perturbation of W_R_U.
            U_p = O_T_U[:3, :3].T @ (O_p - O_T_U[:3, 3])
            J = np.hstack([np.eye(3), -W_R_U @ core.Hat(U_p)])
            errs.append(e)
            covs.append(J @ P @ J.T)
        results.append((t_cap, np.array(errs), np.array(covs)))
    return results


def summarise(results):
    e = np.concatenate([r[1] for r in results])
    c = np.concatenate([r[2] for r in results])
    norms = np.linalg.norm(e, axis=1) * 1e3
    sigma = np.sqrt(np.mean(np.trace(c, axis1=1, axis2=2) / 3)) * 1e3
    return np.sqrt(np.mean(norms**2)), norms.max(), sigma, nees_consistency(e, c)["mean"]


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--segments", type=int, nargs="+", default=[1, 2, 3, 4, 5])
    p.add_argument("--mocomp", default=here / "build" / "tools" / "mocomp")
    p.add_argument("--data", default=here.parent / "shared" / "data" / "real" / "diodem_ring")
    p.add_argument("--motion-bank", nargs="+", default=[],
                   help="replay with this bank of priors instead of the calibrated session's "
                        "filter (e.g. imu-input acceleration-state:30)")
    p.add_argument("--set", nargs="+", default=[], metavar="KEY=VALUE",
                   help="replay with a filter setting changed, e.g. imu.accel_noise_density=0.015 "
                        "or process_noise_time_constant_s=0 (OtsImuEkfOptions' names)")
    a = p.parse_args()
    data = pathlib.Path(a.data)
    if not data.is_dir():
        sys.exit(f"{data} not found: this study needs the DIODEM recording")
    print("| segment | gap ends | gap s (median) | gap ends RMS (max) mm | filter's sigma mm | "
          "NEES (3) | accelerometer alone mm | ordinary RMS (max) mm | filter's sigma mm | "
          "NEES (3) |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    occlusion = {"--blackout 0.2": [], "--single-marker 2": []}
    with tempfile.TemporaryDirectory() as tmp:
        for segment in a.segments:
            s = calibrated_session(a.mocomp, data, segment, pathlib.Path(tmp))
            t = np.unique(np.array(s.ots)[:, 0])
            if not (a.motion_bank or a.set):
                for test, rows in occlusion.items():
                    option, seconds = test.split()
                    rows.append((segment, occlusion_windows(
                        a.mocomp, pathlib.Path(tmp) / f"cal{segment}",
                        pathlib.Path(tmp) / f"occlusion{segment}", option, seconds, t)))
            o = s.filter
            if a.motion_bank:
                o.motion_bank = a.motion_bank
            for setting in a.set:
                key, value = setting.split("=")
                if key.startswith("imu."):
                    imu = o.imu
                    setattr(imu, key[4:], float(value))
                    o.imu = imu
                else:
                    setattr(o, key, float(value))
            s.filter = o
            gap = np.diff(t)
            ends = np.where((gap > MIN_GAP_S) & (t[1:] > STARTUP_S))[0] + 1
            ordinary = np.where((np.abs(gap - 1 / 30) < 1e-3) & (t[1:] > STARTUP_S))[0] + 1
            ordinary = np.setdiff1d(ordinary, ends)
            ordinary = np.random.default_rng(1).choice(ordinary, len(ends), replace=False)
            g = summarise(predict_left_out(s, t[ends]))
            n = summarise(predict_left_out(s, t[ordinary]))
            q = s.filter.imu.accel_noise_density
            T = np.median(gap[ends - 1])
            alone = q * T**1.5 / math.sqrt(3) * 1e3
            print(f"| {segment} | {len(ends)} | {T:.3f} | {g[0]:.2f} ({g[1]:.1f}) | {g[2]:.2f} | "
                  f"{g[3]:.1f} | {alone:.1f} per axis | {n[0]:.2f} ({n[1]:.1f}) | {n[2]:.2f} | "
                  f"{n[3]:.1f} |", flush=True)
    for test, rows in occlusion.items():
        if not rows:
            continue
        print(f"\n| segment | {test}: RMS mm | worst four windows: start, RMS mm (the "
              "recording's own longest gap around it) | the other windows, RMS mm |")
        print("|---|---|---|---|")
        for segment, (rms, worst, rest) in rows:
            w = ", ".join(f"{t:.0f} s: {r:.1f} (gap {g:.2f} s)" for t, r, g in worst)
            print(f"| {segment} | {rms:.2f} | {w} | {rest:.2f} |")

if __name__ == "__main__":
    main()
