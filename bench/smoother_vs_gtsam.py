"""The batch smoother against GTSAM on the same problem (issue 22: at least 1.25 times faster
than GTSAM's Levenberg-Marquardt, with the accuracy it has).

One simulated 30 s tracking session (the default scenario: 500 Hz IMU, 60 Hz OTS, occlusion
phases), and one problem built twice from it:

- the states at the frames' physical times that `mocomp smooth --batch` keeps, started from the
  same initial guess (the tightly coupled EKF's estimate interpolated at those times);
- one marker factor per usable marker, W_p_U + W_R_U U_p = W_z with the marker's covariance
  (lateral / along the line of sight) and a Huber loss at 3 sigma; gtsam.GPSFactorArm is that
  factor (the marker's position in U is its lever arm);
- IMU preintegration between consecutive states from the same samples (interpolated at the ends,
  averaged over each step, as mocomp does), with the session's noise densities, and the biases'
  random walk between states (gtsam.ImuFactor + BetweenFactorConstantBias);
- a prior on the first state with the filter's initial sigmas;
- the same gate: after a solve, markers beyond chi2 16.27 (3 dof) are removed and the problem
  is solved again.

Both are timed from the start of the first solve to the end of the last one (building the
graphs, in C++ and in Python, is not counted); both run single-threaded. Errors are of the
target O against the simulator's truth at the state times, after the first 2 s.

    PYTHONPATH=python .venv/bin/python bench/smoother_vs_gtsam.py [--repeats 3]

gtsam comes from PyPI (`pip install gtsam==4.3.0` in the venv; requirements-bench.txt).
"""
import argparse
import statistics
import sys
import time

import numpy as np

try:
    import gtsam
    from gtsam.symbol_shorthand import B, V, X
except ImportError:  # pragma: no cover
    sys.exit("smoother_vs_gtsam.py needs gtsam: .venv/bin/pip install -r requirements-bench.txt")

from mocomp import calib, core, sim

HUBER_SIGMA = 3.0  # WindowedSmootherOptions::huber_sigma
GATE_CHI2 = 16.27  # WindowedSmootherOptions::gate_chi2
STARTUP_S = 2.0    # EvaluateTracking's default


def marker_covariance(f, W_p):
    """MarkerNoiseModel::Covariance."""
    sl2, sa2 = f.ots.noise_lateral_m ** 2, f.ots.noise_along_m ** 2
    cams = np.asarray(f.ots.W_cameras)
    if cams.size == 0:
        return sa2 * np.eye(3)
    u = W_p - cams.mean(axis=0)
    n = np.linalg.norm(u)
    if n <= 1e-9:
        return sa2 * np.eye(3)
    u /= n
    return sl2 * np.eye(3) + (sa2 - sl2) * np.outer(u, u)


def frames_by_time(session):
    """{t_rx_s: [(marker, W_p, quality)]} from the session's OTS rows."""
    frames = {}
    for t, m, x, y, z, q in session.ots:
        frames.setdefault(t, []).append((int(m), np.array([x, y, z]), q))
    return frames


def imu_steps(imu, t0, t1):
    """The (w, a, dt) steps from t0 to t1: inputs interpolated at both ends, each step's mean
    (PreintegrateBetween)."""
    t = imu[:, 0]
    inside = (t > t0) & (t < t1)
    knots_t = np.concatenate([[t0], t[inside], [t1]])
    knots = np.column_stack([np.interp(knots_t, t, imu[:, c]) for c in range(1, 7)])
    mean = 0.5 * (knots[1:] + knots[:-1])
    return mean[:, :3], mean[:, 3:], np.diff(knots_t)


def gtsam_problem(session, state_t, guesses):
    f = session.filter
    U_T_O = np.linalg.inv(f.O_T_U)
    U_markers = [(U_T_O @ np.append(p, 1.0))[:3] for p in np.asarray(f.target_markers)]
    latency = f.ots.latency_s
    frames = frames_by_time(session)
    frame_at = {round(t_rx - latency, 9): obs for t_rx, obs in frames.items()}

    params = gtsam.PreintegrationParams(np.asarray(f.W_g, dtype=float))
    params.setGyroscopeCovariance(f.imu.gyro_noise_density ** 2 * np.eye(3))
    params.setAccelerometerCovariance(f.imu.accel_noise_density ** 2 * np.eye(3))
    params.setIntegrationCovariance(1e-12 * np.eye(3))
    huber = gtsam.noiseModel.mEstimator.Huber.Create(HUBER_SIGMA)

    graph = gtsam.NonlinearFactorGraph()
    values = gtsam.Values()
    markers = []  # (factor index, state index)
    imu = session.imu
    for k, t in enumerate(state_t):
        T, v, ba, bw = guesses[k]
        values.insert(X(k), gtsam.Pose3(T))
        values.insert(V(k), v)
        values.insert(B(k), gtsam.imuBias.ConstantBias(ba, bw))
        for m, W_p, q in frame_at[round(t, 9)]:
            if not (0 <= m < len(U_markers) and np.all(np.isfinite(W_p)) and q >= f.ots.quality_min):
                continue
            noise = gtsam.noiseModel.Robust.Create(
                huber, gtsam.noiseModel.Gaussian.Covariance(marker_covariance(f, W_p)))
            markers.append((graph.size(), k))
            graph.add(gtsam.GPSFactorArm(X(k), W_p, U_markers[m], noise))
        if k == 0:
            s = np.array([f.init_sigma_theta_rad] * 3 + [f.init_sigma_p_m] * 3)
            graph.add(gtsam.PriorFactorPose3(X(0), gtsam.Pose3(T),
                                             gtsam.noiseModel.Diagonal.Sigmas(s)))
            graph.add(gtsam.PriorFactorVector(V(0), v,
                                              gtsam.noiseModel.Isotropic.Sigma(3, f.init_sigma_v_mps)))
            sb = np.array([f.init_sigma_ba_mps2] * 3 + [f.init_sigma_bw_radps] * 3)
            graph.add(gtsam.PriorFactorConstantBias(B(0), gtsam.imuBias.ConstantBias(ba, bw),
                                                    gtsam.noiseModel.Diagonal.Sigmas(sb)))
            continue
        t0 = state_t[k - 1]
        pim = gtsam.PreintegratedImuMeasurements(params, values.atConstantBias(B(k - 1)))
        for w, a, dt in zip(*imu_steps(imu, t0, t)):
            pim.integrateMeasurement(a, w, dt)
        graph.add(gtsam.ImuFactor(X(k - 1), V(k - 1), X(k), V(k), B(k - 1), pim))
        sw = np.sqrt(max(t - t0, 1e-9))
        sb = np.array([max(f.imu.accel_bias_walk, 1e-9) * sw] * 3 +
                      [max(f.imu.gyro_bias_walk, 1e-9) * sw] * 3)
        graph.add(gtsam.BetweenFactorConstantBias(B(k - 1), B(k), gtsam.imuBias.ConstantBias(),
                                                  gtsam.noiseModel.Diagonal.Sigmas(sb)))
    return graph, values, markers


def gtsam_solve(graph, values, markers, max_iterations=30, tol=1e-6):
    p = gtsam.LevenbergMarquardtParams()
    p.setMaxIterations(max_iterations)
    p.setRelativeErrorTol(tol)
    p.setAbsoluteErrorTol(0.0)
    p.setVerbosityLM("SILENT")
    started = time.perf_counter()
    opt = gtsam.LevenbergMarquardtOptimizer(graph, values, p)
    result = opt.optimize()
    iterations, solves = opt.iterations(), 1
    # The gate: a marker whose whitened squared error (before the robust loss) is beyond chi2.
    gated = []
    for i, _ in markers:
        factor = graph.at(i)
        e = factor.unwhitenedError(result)
        w = factor.noiseModel().noise().whiten(e)  # the Gaussian inside the robust model
        if float(w @ w) > GATE_CHI2:
            gated.append(i)
    if gated:
        for i in gated:
            graph.remove(i)
        opt = gtsam.LevenbergMarquardtOptimizer(graph, result, p)
        result = opt.optimize()
        iterations += opt.iterations()
        solves += 1
    return result, time.perf_counter() - started, solves, iterations, len(gated)


def errors(session, state_t, W_T_O):
    """RMS position (mm) and orientation (deg) error of O after STARTUP_S, at the state times."""
    tt = session.truth_t_s
    truth = session.truth_W_T_O
    dp, dr = [], []
    for t, T in zip(state_t, W_T_O):
        if t < tt[0] + STARTUP_S or t > tt[-1]:
            continue
        k = min(max(int(np.searchsorted(tt, t)), 1), len(tt) - 1)
        s = (t - tt[k - 1]) / (tt[k] - tt[k - 1])
        Tt = core.Interpolate(truth[k - 1], truth[k], s)
        dp.append(np.linalg.norm(T[:3, 3] - Tt[:3, 3]))
        dR = Tt[:3, :3].T @ T[:3, :3]
        dr.append(np.arccos(np.clip(0.5 * (np.trace(dR) - 1.0), -1.0, 1.0)))
    dp, dr = np.array(dp), np.array(dr)
    return 1e3 * np.sqrt(np.mean(dp ** 2)), np.degrees(np.sqrt(np.mean(dr ** 2)))


def ekf_guesses(session, ekf, state_t):
    """EkfGuessAt of windowed_smoother.cc: the EKF's estimate interpolated at each state time."""
    O_T_U = session.filter.O_T_U
    t = ekf.t_s
    W_T_O, W_v_U, U_b_a, U_b_w = ekf.W_T_O, ekf.W_v_U, ekf.U_b_a, ekf.U_b_w
    out = []
    for ts in state_t:
        k = min(max(int(np.searchsorted(t, ts, side="right")), 1), len(t) - 1)
        dt = t[k] - t[k - 1]
        s = np.clip((ts - t[k - 1]) / dt, 0.0, 1.0) if dt > 0 else 1.0
        T = core.Interpolate(W_T_O[k - 1], W_T_O[k], s) @ O_T_U
        out.append((T, W_v_U[k - 1] + s * (W_v_U[k] - W_v_U[k - 1]), U_b_a[k], U_b_w[k]))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--repeats", type=int, default=3, help="timed runs of each (median)")
    args = ap.parse_args()

    session = sim.SimulateTrackingSession(sim.TrackingScenario.Default())
    ekf = core.ReplayTracking(session, "tight")
    mocomp_times, mocomp_run = [], None
    for _ in range(args.repeats):
        mocomp_run = calib.SmoothSession(session, compute_covariance=False)
        mocomp_times.append(mocomp_run.summary["solve_time_s"])
    ms = mocomp_run.summary
    state_t = np.asarray(mocomp_run.estimate.t_s)
    guesses = ekf_guesses(session, ekf, state_t)
    mocomp_err = errors(session, state_t, mocomp_run.estimate.W_T_O)

    gtsam_times = []
    for _ in range(args.repeats):
        graph, values, markers = gtsam_problem(session, state_t, guesses)
        result, dt, g_solves, g_iterations, g_gated = gtsam_solve(graph, values, markers)
        gtsam_times.append(dt)
    U_T_O = np.linalg.inv(session.filter.O_T_U)
    g_W_T_O = [result.atPose3(X(k)).matrix() @ U_T_O for k in range(len(state_t))]
    gtsam_err = errors(session, state_t, g_W_T_O)

    t_m, t_g = statistics.median(mocomp_times), statistics.median(gtsam_times)
    print(f"session: {len(state_t)} states, {ms['markers_used'] + ms['markers_gated']} markers, "
          f"{len(session.imu)} IMU samples; median of {args.repeats} runs each, one thread")
    print(f"{'':8s} {'time (s)':>9s} {'solves':>6s} {'iter.':>6s} {'gated':>6s} "
          f"{'pos. RMS (mm)':>14s} {'rot. RMS (deg)':>15s}")
    print(f"{'mocomp':8s} {t_m:9.3f} {ms['solves']:6d} {ms['iterations']:6d} "
          f"{ms['markers_gated']:6d} {mocomp_err[0]:14.4f} {mocomp_err[1]:15.4f}")
    print(f"{'GTSAM':8s} {t_g:9.3f} {g_solves:6d} {g_iterations:6d} {g_gated:6d} "
          f"{gtsam_err[0]:14.4f} {gtsam_err[1]:15.4f}")
    print(f"GTSAM time / mocomp time: {t_g / t_m:.2f} (goal >= 1.25)")


if __name__ == "__main__":
    main()
