"""BROAD trials (Laidig, Caruso, Cereatti, Seel, Data 6(7), 2021) as tracking sessions.

A BROAD trial is one HDF5 file: an IMU (`imu_acc` m/s^2, `imu_gyr` rad/s) and an OptiTrack
rigid-body pose (`opt_pos` m, `opt_quat` w-first, orientation aligned to the IMU, ENU world, NaN
rows where the body was not seen) on one time base at `sampling_rate` (285.7 Hz), and the
`movement` flag of the samples to score. There are no marker positions and no tracker latency,
so the session is what an optical tracker with a latency would have delivered:

- the OptiTrack pose every 1/ots_rate_hz s (the sample nearest to that time) becomes three
  virtual markers ``virtual_marker_offset_m`` along the axes of its body frame O, received
  ``latency_s`` after it was taken;
- the IMU is U, with O_T_U = identity and gravity -9.81 m/s^2 along z as BROAD states them
  (calibrate them: ``mocomp calibrate --target-session``; on trial 15 U is 1 deg and 1 cm off O
  and the two clocks 3.6 ms apart);
- the truth is the OptiTrack pose at every sample of the movement phase, not delayed.

So the filter sees 60 Hz poses 30 ms late and is scored against the pose at the IMU rate: the
test of its latency compensation on real, fast motion. BROAD does not give the IMU's noise; the
defaults (0.01 rad/s/sqrt(Hz), 0.1 m/s^2/sqrt(Hz)) are wide, for motion of up to 5.5 g and
7.6 rad/s.

    python -m mocomp.broad --in TRIAL.hdf5 --out SESSION [--ots-rate 60] [--latency 0.03]

writes a session folder for ``mocomp estimate``, ``mocomp calibrate --target-session`` and
``mocomp evaluate``. Reading needs h5py (``pip install h5py``).
"""
import argparse
import copy
import sys

import numpy as np

from mocomp import calib, core, io


def _rotation_matrices(q_wxyz):
    w, x, y, z = np.asarray(q_wxyz).T
    return np.stack([
        np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)], -1),
        np.stack([2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)], -1),
        np.stack([2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)], -1)], 1)


def read_broad(path, ots_rate_hz=60.0, latency_s=0.03, marker_noise_m=5e-4,
               virtual_marker_offset_m=0.1, gyro_noise_density=0.01, accel_noise_density=0.1):
    """The trial at ``path`` as a core.TrackingSession (see the module's docstring).

    Raises ValueError naming the file when it is not a BROAD trial or h5py is missing."""
    try:
        import h5py
    except ImportError as e:
        raise ValueError(f"{path}: reading BROAD's HDF5 files needs h5py (pip install h5py)") from e
    if not (ots_rate_hz > 0 and latency_s >= 0 and marker_noise_m > 0):
        raise ValueError("read_broad: ots_rate_hz > 0, latency_s >= 0, marker_noise_m > 0")
    try:
        with h5py.File(path, "r") as f:
            fs = float(f.attrs["sampling_rate"])
            acc, gyr = f["imu_acc"][:], f["imu_gyr"][:]
            pos, quat, moving = f["opt_pos"][:], f["opt_quat"][:], f["movement"][:].astype(bool)
    except (OSError, KeyError) as e:
        raise ValueError(f"{path}: not a BROAD trial ({e})") from e
    n = len(acc)
    if not (len(gyr) == len(pos) == len(quat) == len(moving) == n and n > 1):
        raise ValueError(f"{path}: the datasets have different lengths")
    t = np.arange(n) / fs
    seen = np.isfinite(pos).all(1) & np.isfinite(quat).all(1)
    imu_ok = np.isfinite(acc).all(1) & np.isfinite(gyr).all(1)
    W_T_O = np.tile(np.eye(4), (n, 1, 1))
    q = quat[seen] / np.linalg.norm(quat[seen], axis=1)[:, None]
    W_T_O[seen, :3, :3] = _rotation_matrices(q)
    W_T_O[seen, :3, 3] = pos[seen]

    s = core.TrackingSession()
    s.filter = io.RecordingFilterOptions()
    s.imu = np.column_stack([t, gyr, acc])[imu_ok]
    markers = virtual_marker_offset_m * np.eye(3)
    frames = np.unique(np.round(np.arange(0.0, t[-1] * ots_rate_hz) * fs / ots_rate_hz).astype(int))
    frames = frames[(frames < n)]
    frames = frames[seen[frames]]  # a frame without the body has no markers
    rows = [[t[i] + latency_s, j, *(W_T_O[i, :3, :3] @ markers[j] + W_T_O[i, :3, 3]), 1.0]
            for i in frames for j in range(3)]
    if not rows:
        raise ValueError(f"{path}: the OptiTrack never saw the body")
    s.ots = np.array(rows)
    s.filter.ots.rate_hz = ots_rate_hz
    truth = seen & moving
    s.truth_t_s = t[truth]
    s.truth_W_T_O = W_T_O[truth]

    o = s.filter
    o.target_markers = markers
    o.O_T_U = np.eye(4)
    o.W_g = np.array([0.0, 0.0, -9.81])
    o.ots.latency_s = latency_s
    o.ots.noise_lateral_m = o.ots.noise_along_m = marker_noise_m
    o.imu.rate_hz = fs
    o.imu.gyro_noise_density = gyro_noise_density
    o.imu.accel_noise_density = accel_noise_density
    o.imu.gyro_bias_walk = 1e-4
    o.imu.accel_bias_walk = 1e-3
    s.filter = o
    return s


def excerpt(session, t0_s, t1_s):
    """A copy of the session with its IMU samples and frames within [t0_s, t1_s)."""
    e = copy.copy(session)
    e.imu = session.imu[(session.imu[:, 0] >= t0_s) & (session.imu[:, 0] < t1_s)]
    e.ots = session.ots[(session.ots[:, 0] >= t0_s) & (session.ots[:, 0] < t1_s)]
    return e


def calibrate(session, duration_s=30.0, bootstrap=0):
    """Calibrates the setup (calib.CalibrateTarget: O_T_U, gravity, latency) on the first
    duration_s of the movement phase and returns (the session with it, the calibration, the
    offset of the tracker's clock behind the IMU's in s). The latency takes up that offset, so
    the truth, the tracker's own pose, is moved onto the IMU's clock by it. The calibration's
    sigmas are the covariance's unless bootstrap=N replicates are asked for (minutes on 30 s)."""
    if len(session.truth_t_s) == 0:
        raise ValueError("broad.calibrate: the session has no movement phase (no truth)")
    start = float(session.truth_t_s[0])
    result = calib.CalibrateTarget(excerpt(session, start, start + duration_s),
                                   bootstrap=bootstrap)
    c = copy.copy(session)
    o = copy.copy(session.filter)
    clock_offset_s = o.ots.latency_s - result["latency_s"]
    o.O_T_U, o.W_g, o.ots.latency_s = result["O_T_U"], result["W_g"], result["latency_s"]
    c.filter = o
    c.truth_t_s = np.asarray(session.truth_t_s) + clock_offset_s
    return c, result, clock_offset_s


def main(argv=None):
    p = argparse.ArgumentParser(prog="python -m mocomp.broad", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--in", dest="path", required=True, help="a BROAD trial (.hdf5)")
    p.add_argument("--out", required=True, help="session folder to write")
    p.add_argument("--ots-rate", type=float, default=60.0, help="tracker rate (Hz)")
    p.add_argument("--latency", type=float, default=0.03, help="tracker latency (s)")
    p.add_argument("--marker-noise", type=float, default=5e-4, help="virtual marker noise (m)")
    a = p.parse_args(argv)
    try:
        s = read_broad(a.path, a.ots_rate, a.latency, a.marker_noise)
        io.WriteSession(a.out, s)
    except ValueError as e:
        print(f"mocomp.broad: {e}", file=sys.stderr)
        return 2
    print(f"mocomp.broad: {len(s.imu)} IMU samples, {s.num_frames} tracker frames at "
          f"{a.ots_rate:g} Hz, {a.latency * 1e3:g} ms late, {len(s.truth_t_s)} truth poses "
          f"(the movement phase); wrote {a.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
