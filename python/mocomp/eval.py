"""mocomp.eval: trajectory errors against truth, filter consistency (NEES, NIS) and the
cross-check of the EKF against the smoother, on numpy arrays.

All frames are known in a simulation or a calibrated setup, so errors are taken without any
alignment. Trajectories are N x 8 arrays in TUM order (t, x, y, z, qx, qy, qz, qw).
"""
import math

import numpy as np

from mocomp.plot import read_tum  # noqa: F401  (re-exported: the TUM reader)


def read_euroc_groundtruth(path):
    """EuRoC's state_groundtruth_estimate0/data.csv (w-first quaternions, ns) as a TUM array."""
    rows = np.loadtxt(path, delimiter=",", comments="#", ndmin=2)
    if rows.shape[1] < 8:
        raise ValueError(f"{path}: at least 8 columns expected, {rows.shape[1]} found")
    t = rows[:, 0] * 1e-9
    return np.column_stack([t, rows[:, 1:4], rows[:, 5:8], rows[:, 4]])


def _quat_angle(q1, q2):
    d = np.abs(np.sum(q1 * q2, axis=1) /
               (np.linalg.norm(q1, axis=1) * np.linalg.norm(q2, axis=1))).clip(0.0, 1.0)
    return 2.0 * np.arccos(d)


def errors(estimate, truth, max_gap_s=0.02):
    """Position (m) and orientation (rad) errors of `estimate` against the nearest `truth`
    sample in time (within max_gap_s). Returns (t, e_p, e_r), estimate samples without truth
    near them left out."""
    estimate, truth = np.asarray(estimate, float), np.asarray(truth, float)
    if estimate.ndim != 2 or estimate.shape[1] != 8 or truth.ndim != 2 or truth.shape[1] != 8:
        raise ValueError("trajectories are N x 8 arrays (t, x, y, z, qx, qy, qz, qw)")
    if np.any(np.diff(truth[:, 0]) <= 0):
        raise ValueError("the truth's time stamps must increase")
    idx = np.clip(np.searchsorted(truth[:, 0], estimate[:, 0]), 1, len(truth) - 1)
    left = np.abs(truth[idx - 1, 0] - estimate[:, 0]) < np.abs(truth[idx, 0] - estimate[:, 0])
    idx = idx - left
    keep = np.abs(truth[idx, 0] - estimate[:, 0]) <= max_gap_s
    e, g = estimate[keep], truth[idx[keep]]
    return e[:, 0], np.linalg.norm(e[:, 1:4] - g[:, 1:4], axis=1), _quat_angle(e[:, 4:8], g[:, 4:8])


def summary(estimate, truth, start_s=0.0):
    """RMS and max of the position (mm) and orientation (deg) errors from start_s on."""
    t, ep, er = errors(estimate, truth)
    m = t >= t[0] + start_s if len(t) else t
    ep, er = ep[m], er[m]
    if len(ep) == 0:
        raise ValueError("no estimate sample has truth near it")
    return {"rms_mm": 1e3 * math.sqrt(np.mean(ep ** 2)), "max_mm": 1e3 * float(ep.max()),
            "rms_deg": math.degrees(math.sqrt(np.mean(er ** 2))),
            "max_deg": math.degrees(float(er.max())), "samples": int(len(ep))}


def chi2_quantile(p, dof):
    """The p-quantile of the chi-square distribution (Wilson-Hilferty, as the C++ library)."""
    if not (0.0 < p < 1.0) or dof < 1:
        raise ValueError("0 < p < 1 and dof >= 1 required")
    # Acklam's inverse normal, good to 1e-9.
    a = [-3.969683028665376e+01, 2.209460984245205e+02, -2.759285104469687e+02,
         1.383577518672690e+02, -3.066479806614716e+01, 2.506628277459239e+00]
    b = [-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
         6.680131188771972e+01, -1.328068155288572e+01]
    c = [-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
         -2.549732539343734e+00, 4.374664141464968e+00, 2.938163982698783e+00]
    d = [7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
         3.754408661907416e+00]

    def normal(q):
        if q < 0.02425:
            r = math.sqrt(-2 * math.log(q))
            return (((((c[0] * r + c[1]) * r + c[2]) * r + c[3]) * r + c[4]) * r + c[5]) / \
                ((((d[0] * r + d[1]) * r + d[2]) * r + d[3]) * r + 1)
        if q > 1 - 0.02425:
            return -normal(1 - q)
        r = q - 0.5
        s = r * r
        return (((((a[0] * s + a[1]) * s + a[2]) * s + a[3]) * s + a[4]) * s + a[5]) * r / \
            (((((b[0] * s + b[1]) * s + b[2]) * s + b[3]) * s + b[4]) * s + 1)

    h = 2.0 / (9.0 * dof)
    return dof * max(0.0, 1.0 - h + normal(p) * math.sqrt(h)) ** 3


def nis_consistency(nis_csv):
    """Fraction of the frames of a FILE_nis.csv (t_s, nis, dof) inside their 95 % two-sided
    chi-square bounds, and the mean NIS per degree of freedom (1 for a consistent filter)."""
    rows = np.loadtxt(nis_csv, delimiter=",", skiprows=1, ndmin=2)
    if rows.size == 0:
        raise ValueError(f"{nis_csv}: no NIS rows")
    inside = [chi2_quantile(0.025, int(k)) <= n <= chi2_quantile(0.975, int(k))
              for n, k in rows[:, 1:3]]
    return {"in_bounds": float(np.mean(inside)), "mean_per_dof": float(np.mean(rows[:, 1] / rows[:, 2]))}


def nees_consistency(errors, covariances):
    """The NEES e^T P^-1 e of N errors (N x d, e.g. [dp, dtheta] of U against the truth) with
    their covariances (N x d x d, e.g. a TrackingEstimate's P_pose): the fraction inside the 95 %
    two-sided chi-square bounds (d dof) and the mean (d for a consistent estimator). Rows with a
    non-finite covariance are left out; vectorised over N."""
    e = np.asarray(errors, float)
    P = np.asarray(covariances, float)
    if e.ndim != 2 or P.shape != (e.shape[0], e.shape[1], e.shape[1]):
        raise ValueError("errors are N x d, covariances N x d x d")
    ok = np.all(np.isfinite(P.reshape(len(P), -1)), axis=1) & np.all(np.isfinite(e), axis=1)
    if not np.any(ok):
        raise ValueError("no row with a finite covariance")
    nees = np.einsum("ni,ni->n", e[ok], np.linalg.solve(P[ok], e[ok][..., None])[..., 0])
    d = e.shape[1]
    lo, hi = chi2_quantile(0.025, d), chi2_quantile(0.975, d)
    return {"in_bounds": float(np.mean((nees >= lo) & (nees <= hi))), "mean": float(np.mean(nees)),
            "nees": nees}


def cross_check(session, ekf=None, window_s=0.0):
    """The EKF against the smoother on a session (no truth needed): runs the tightly coupled
    EKF (unless `ekf`, a TrackingEstimate, is given, e.g. one run with other settings) and the
    batch smoother (or the fixed-lag one with window_s > 0), and returns CrossCheckEkf's dict:
    `flagged`, `message`, the difference statistics (mm, deg), the normalised differences per
    state (`t_s`, `nd2`) and the intervals in which they disagree."""
    from mocomp import calib, core  # the extension, only when this is used

    if ekf is None:
        ekf = core.ReplayTracking(session, "tight")
    smoothed = calib.SmoothSession(session, window_s=window_s)
    return calib.CrossCheckEkf(ekf, smoothed, session.filter.O_T_U)
