"""The extension's submodules core, calib, sim and io, as a researcher scripts them: numpy in,
numpy out, ValueError with the C++ message on bad input, docstrings and stubs for everything."""
import copy
import json
import os
import pathlib
import subprocess
import sys

import numpy as np
import pytest

from mocomp import _mocomp, calib, core, eval as mceval, io, report, sim

ROOT = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def short_session():
    sc = sim.TrackingScenario()
    sc.duration_s = 6.0
    sc.phases = [(3.0, 4.0, [0, 1])]
    sc.seed = 3
    return sim.SimulateTrackingSession(sc)


def test_session_arrays_have_the_documented_shapes(short_session):
    s = short_session
    assert s.imu.shape[1] == 7 and s.imu.shape[0] > 2900
    assert s.ots.shape[1] == 6 and s.num_frames > 350
    assert s.truth_W_T_O.shape == (len(s.truth_t_s), 4, 4)
    assert s.filter.target_markers.shape == (4, 3)


def feed(ekf, s, until_s=float("inf")):
    """Feeds the session's IMU samples and frames in time order, as ReplayTracking does; returns
    the last output pose."""
    frames = np.split(s.ots, np.nonzero(np.diff(s.ots[:, 0]))[0] + 1)
    j, last = 0, None
    for row in s.imu[s.imu[:, 0] <= until_s]:
        while j < len(frames) and frames[j][0, 0] <= row[0]:
            f = frames[j]
            ekf.AddOtsFrame(f[0, 0], f[:, 2:5], f[:, 1].astype(int).tolist(), f[:, 5].tolist())
            j += 1
        if ekf.AddImu(row[0], row[1:4], row[4:7]) and ekf.initialised:
            last = ekf.W_T_O
    return last


def test_ekf_step_by_step_equals_the_whole_session_call(short_session):
    s = short_session
    whole = core.ReplayTracking(s, "tight")
    ekf = core.OtsImuEkf(s.filter)
    last = feed(ekf, s)
    np.testing.assert_allclose(last, whole.W_T_O[-1], atol=1e-12)
    assert ekf.counters == whole.counters
    assert whole.P_pose.shape == (len(whole), 6, 6)


def test_evaluation_and_smoother_and_cross_check(short_session):
    s = short_session
    ekf = core.ReplayTracking(s, "tight")
    smoothed = calib.SmoothSession(s)
    e_ekf = core.EvaluateTracking(s, ekf)["outside_blackout"]
    e_sm = core.EvaluateTracking(s, smoothed.estimate)["outside_blackout"]
    # As in the C++ tests: the batch is below 0.12 mm and clearly better than the EKF.
    assert e_sm["rms_mm"] < 0.12 and e_sm["rms_mm"] < 0.5 * e_ekf["rms_mm"]
    # The simulated session has camera centres: the error splits along and across the line of
    # sight, and a stereo tracker's depth is its worst axis.
    split = e_ekf["rms_along_mm"] ** 2 + 2 * e_ekf["rms_across_mm"] ** 2
    assert split == pytest.approx(e_ekf["rms_mm"] ** 2, rel=1e-9)
    assert e_ekf["rms_along_mm"] > e_ekf["rms_across_mm"]
    assert smoothed.summary["failed_solves"] == 0
    # A window's step takes one iteration by default (Ceres counts its first evaluation too: 2
    # a step; the final solve and its re-solve after the gate up to 31 each; 2 iterations a step
    # give 935 here, 1 gives 719); an invalid count is a clear error.
    window = calib.SmoothSession(s, window_s=0.5, compute_covariance=False)
    assert window.summary["iterations"] <= 2 * window.summary["solves"] + 2 * 31
    with pytest.raises(ValueError, match="max_iterations_per_step"):
        calib.SmoothSession(s, window_s=0.5, max_iterations_per_step=0)
    cc = mceval.cross_check(s, ekf=ekf)
    assert not cc["flagged"], cc["message"]
    assert cc["nd2"].shape == cc["t_s"].shape
    wrong = copy.copy(s)
    wrong.filter.imu.gyro_noise_density /= 10
    assert s.filter.imu.gyro_noise_density == pytest.approx(10 * wrong.filter.imu.gyro_noise_density)
    assert calib.CrossCheckEkf(core.ReplayTracking(wrong), smoothed, s.filter.O_T_U)["flagged"]


def test_a_scenario_with_a_better_accelerometer_simulates_and_models_it():
    sc = sim.TrackingScenario()
    sc.duration_s, sc.phases, sc.seed = 8.0, [], 3
    assert sc.imu.accel_noise_density == pytest.approx(0.02)  # DESIGN.md section 7
    rms = {}
    for density in (0.02, 0.002):
        sc.imu.accel_noise_density = density
        s = sim.SimulateTrackingSession(sc)
        assert s.filter.imu.accel_noise_density == pytest.approx(density)
        rms[density] = core.EvaluateTracking(s, core.ReplayTracking(s))["outside_blackout"][
            "rms_mm"]
    # The output is a 30-46 ms prediction that integrates the accelerometer's noise: with a ten
    # times better one the error falls by about half (seeds 1-4 of this 8 s session: 0.24-0.27 ->
    # 0.11-0.13 mm; the 30 s session, seeds 1-5: 0.297 -> 0.137 mm).
    assert rms[0.002] < 0.7 * rms[0.02]


def test_hand_held_motion_is_scriptable_and_checked():
    sc = sim.TrackingScenario()
    sc.duration_s, sc.phases = 4.0, []
    sc.hand_held.translation_amplitude_m = [0.01, 0.02, 0.0]
    sc.hand_held.max_frequency_hz = 1.5
    p = sim.SimulateTrackingSession(sc).truth_W_T_O[:, :3, 3]
    # The sum of an axis' sines peaks at its amplitude and starts at W_T_O0: the axis stays
    # within twice the amplitude of the start.
    start = sc.hand_held.W_T_O0[:3, 3]
    assert np.all(np.abs(p - start).max(axis=0) <= [0.02 + 1e-12, 0.04 + 1e-12, 1e-12])
    assert np.ptp(p[:, 1]) > np.ptp(p[:, 0]) > 0.0
    sc.hand_held.sines_per_axis = 0
    with pytest.raises(ValueError, match="hand_held: sines_per_axis must be at least 1"):
        sim.SimulateTrackingSession(sc)


def test_all_acceleration_models_track_the_session(short_session):
    s = short_session
    assert s.filter.acceleration_model == "jerk-state"  # the simulated default
    errors = {}
    for model in ("imu-input", "acceleration-state", "jerk-state"):
        options = copy.copy(s.filter)
        options.acceleration_model = model
        session = copy.copy(s)
        session.filter = options
        est = core.ReplayTracking(session, "tight")
        errors[model] = core.EvaluateTracking(session, est)["outside_blackout"]["rms_mm"]
    # 0.37, 0.32 and 0.30 mm on the 30 s default session (README); a short run is noisier.
    assert errors["jerk-state"] < errors["acceleration-state"] < errors["imu-input"] < 0.6, errors


def test_ekf_covariance_has_the_rows_of_its_model(short_session):
    # [dp, dtheta, dv, db_a, db_w, da, dj]: da and dj are estimated by the chain models only.
    estimated = {"imu-input": 15, "acceleration-state": 18, "jerk-state": 21}
    for model, n in estimated.items():
        options = copy.copy(short_session.filter)
        options.acceleration_model = model
        ekf = core.OtsImuEkf(options)
        feed(ekf, short_session, until_s=1.0)
        P = ekf.covariance
        assert P.shape == (21, 21)
        np.testing.assert_allclose(P, P.T, rtol=0, atol=1e-12 * np.abs(P).max())
        assert np.all(np.linalg.eigvalsh(P[:n, :n]) > 0), model
        assert not P[n:].any() and not P[:, n:].any(), model


def test_a_motion_bank_weighs_its_priors_and_its_covariance_is_the_mixtures(short_session):
    options = copy.copy(short_session.filter)
    options.motion_bank = ["imu-input", "jerk-state:3"]
    assert options.motion_bank == ["imu-input", "jerk-state:3"]
    ekf = core.OtsImuEkf(options)
    feed(ekf, short_session, until_s=1.0)
    w = ekf.bank_weights
    assert len(w) == 2 and abs(sum(w) - 1.0) < 1e-12 and min(w) > 0.0
    P = ekf.covariance
    np.testing.assert_allclose(P, P.T, rtol=0, atol=1e-12 * np.abs(P).max())
    assert np.all(np.linalg.eigvalsh(P) > 0)  # the jerk-state member estimates all 21
    assert core.OtsImuEkf(short_session.filter).bank_weights == []
    with pytest.raises(ValueError, match="not 'jerk-state'"):
        options.motion_bank = ["jerk-state"]


def test_the_process_noise_scale_is_an_option_that_stays_at_one_when_off(short_session):
    options = copy.copy(short_session.filter)
    assert options.process_noise_time_constant_s == 0.0
    ekf = core.OtsImuEkf(options)
    feed(ekf, short_session, until_s=1.0)
    assert ekf.process_noise_scale == 1.0
    # A jerk prior 1000 times too stiff for hand-held motion: its innovations exceed their
    # covariance, so the scale rises above 1 within the second.
    options.acceleration_model = "acceleration-state"
    options.jerk_density = 1e-3
    options.process_noise_time_constant_s = 0.2
    ekf = core.OtsImuEkf(options)
    feed(ekf, short_session, until_s=1.0)
    assert 1.0 < ekf.process_noise_scale <= options.process_noise_max_scale
    # The simulator's markers are as noisy as it says: their factors stay near 1.
    assert 1.0 <= ekf.marker_noise_scale_lateral < 1.5
    assert 1.0 <= ekf.marker_noise_scale_along < 1.5
    # Recordings get it by default.
    assert io.RecordingFilterOptions().process_noise_time_constant_s == 0.05
    options.process_noise_max_scale = 0.5
    with pytest.raises(ValueError, match="max_scale must be >= 1"):
        core.OtsImuEkf(options)


def test_bad_input_raises_value_error_with_the_reason(short_session, tmp_path):
    with pytest.raises(ValueError, match="3 to 16 markers"):
        core.OtsImuEkf(core.OtsImuEkfOptions())
    with pytest.raises(ValueError, match="N x 4 x 4"):
        calib.SolveAxZb(np.zeros((3, 4)), np.zeros((3, 4)))
    with pytest.raises(ValueError, match="poses\\[1\\]"):
        T = np.stack([np.eye(4), np.eye(4) * 2])
        io.WriteTum(str(tmp_path / "x.tum"), [0.0, 1.0], T)
    (tmp_path / "bad.tum").write_text("0 1 2 3\n")
    with pytest.raises(ValueError, match="bad.tum:1"):
        io.ReadTum(str(tmp_path / "bad.tum"))
    with pytest.raises(ValueError, match="a K x 3 array"):
        core.OtsImuEkf(short_session.filter).AddOtsFrame(0.0, np.zeros((2, 2)), [0, 1])
    with pytest.raises(ValueError, match="imu-input, acceleration-state or jerk-state, not 'kalman'"):
        short_session.filter.acceleration_model = "kalman"
    # NaN is not an error inside the filter: it is counted.
    ekf = core.OtsImuEkf(short_session.filter)
    assert not ekf.AddImu(float("nan"), [0, 0, 0], [0, 0, 9.81])
    assert ekf.counters["imu_rejected"] == 1


def test_session_folder_and_tum_round_trip(short_session, tmp_path):
    io.WriteSession(str(tmp_path / "s"), short_session)
    back = io.ReadSession(str(tmp_path / "s"))
    np.testing.assert_allclose(back.imu, short_session.imu, atol=1e-9)
    np.testing.assert_allclose(back.ots[:, 2:5], short_session.ots[:, 2:5], atol=1e-9)
    t, T = io.ReadTum(str(tmp_path / "s" / "truth" / "target.tum"))
    np.testing.assert_allclose(T, short_session.truth_W_T_O, atol=1e-8)
    est = core.ReplayTracking(back)
    io.WriteTum(str(tmp_path / "e.tum"), est.t_s.tolist(), est.W_T_O)
    t2, T2 = io.ReadTum(str(tmp_path / "e.tum"))
    np.testing.assert_allclose(T2, est.W_T_O, atol=1e-8)


def test_one_ots_setup_is_edited_in_place_and_survives_a_session_folder(short_session, tmp_path):
    s = copy.copy(short_session)
    s.filter.ots.latency_s = -0.012  # a tracker whose clock runs ahead
    s.filter.ots.rate_hz = 120.0
    assert s.filter.ots.CaptureTime(1.0) == pytest.approx(1.012, abs=1e-15)
    assert s.filter.ots.W_cameras.shape == (2, 3)  # the simulator's stereo pair
    io.WriteSession(str(tmp_path / "s"), s)
    back = io.ReadSession(str(tmp_path / "s")).filter.ots
    assert (back.latency_s, back.rate_hz) == (-0.012, 120.0)
    np.testing.assert_allclose(back.W_cameras, s.filter.ots.W_cameras, atol=1e-12)
    assert short_session.filter.ots.latency_s == 0.030  # the copy was edited, not the fixture
    bad = core.OtsSetup()
    bad.rate_hz = 0.0
    assert bad.IsValid() == (False, "rate_hz must be positive")
    f = core.OtsImuEkfOptions()
    f.ots = bad
    ok, why = f.IsValid()
    assert not ok and why == "ots: rate_hz must be positive"


def test_the_imu_setup_a_scenario_simulates_is_the_one_its_filter_holds(tmp_path):
    sc = sim.TrackingScenario()
    sc.duration_s = 1.0
    sc.imu.rate_hz, sc.imu.gyro_bias_walk = 400.0, 1e-5  # sim.ImuModelOptions is a core.ImuSetup
    s = sim.SimulateTrackingSession(sc)
    assert (s.filter.imu.rate_hz, s.filter.imu.gyro_bias_walk) == (400.0, 1e-5)
    io.WriteSession(str(tmp_path / "s"), s)
    assert io.ReadSession(str(tmp_path / "s")).filter.imu.gyro_bias_walk == 1e-5
    s.filter.imu.accel_noise_density = -1.0
    ok, why = s.filter.IsValid()
    assert not ok and why == "imu: rate_hz must be positive and the noise values >= 0"


def test_replay_to_files_writes_what_the_whole_estimate_writes(short_session, tmp_path):
    est = core.ReplayTracking(short_session, "tight")
    io.WriteEstimate(str(tmp_path / "whole.tum"), str(tmp_path / "whole.csv"), est)
    s = io.ReplayTrackingToFiles(short_session, "tight", str(tmp_path / "streamed.tum"),
                                 str(tmp_path / "streamed.csv"))
    assert s["rows"] == len(est) and s["t_last_s"] == est.t_s[-1]
    assert s["counters"] == est.counters
    for suffix in (".tum", ".csv", "_nis.csv", "_counters.csv"):
        assert (tmp_path / f"streamed{suffix}").read_bytes() == (tmp_path / f"whole{suffix}").read_bytes()
    with pytest.raises(ValueError, match="unknown tracking mode 'kalman'"):
        io.ReplayTrackingToFiles(short_session, "kalman", str(tmp_path / "x.tum"), str(tmp_path / "x.csv"))


def test_calibration_recovers_the_simulated_registration():
    data = sim.SimulateCalibration(num_samples=30, seed=2)
    r = calib.SolveRobotWorldHandEye(data["session"])
    assert r["converged"]
    assert sorted(r["outlier_samples"]) == sorted(data["bumped"])
    assert [s["sample"] for s in r["samples"] if s["outlier"]] == r["outlier_samples"]
    assert r["correlation"].shape == (12, 12) and np.allclose(np.diag(r["correlation"]), 1.0)
    d = core.Inverse(r["W_T_B"]) @ data["W_T_B"]
    assert np.linalg.norm(d[:3, 3]) < 0.2e-3  # reported sigma is about 0.03 mm
    # Pose pairs from the same truth, noise-free: AX = ZB holds exactly at the solution.
    rng = np.random.default_rng(0)
    X, Z = core.ExpSe3(rng.normal(size=6) * 0.3), core.ExpSe3(rng.normal(size=6) * 0.3)
    B = np.stack([core.ExpSe3(rng.normal(size=6)) for _ in range(10)])
    A = np.stack([Z @ b @ core.Inverse(X) for b in B])
    pp = calib.SolveAxZb(A, B)
    np.testing.assert_allclose(pp["X"], X, atol=1e-6)
    np.testing.assert_allclose(pp["Z"], Z, atol=1e-6)
    # The degeneracy diagnostics come with it: a unit direction, sigmas, a condition number.
    xt = pp["X_translation"]
    assert abs(np.linalg.norm(xt["weakest_direction"]) - 1.0) < 1e-9
    assert xt["weakest_sigma_mm"] >= xt["across_sigma_mm"] >= 0.0
    assert pp["condition_number"] >= 1.0
    assert pp["pairs"] == len(A) and pp["outlier_pairs"] == [] and pp["residual_rms_mm"] < 1e-6
    cv = calib.CrossValidateAxZb(A, B, folds=3)
    assert cv["pairs"] == len(A) and cv["rms_mm"] < 1e-3  # exact pairs



def test_target_calibration_says_where_its_sigmas_come_from():
    sc = sim.TrackingScenario.Default()
    sc.duration_s, sc.phases, sc.seed = 3.0, [], 5
    session = sim.SimulateTrackingSession(sc)
    r = calib.CalibrateTarget(session, estimate_latency=False, bootstrap=2)
    assert r["converged"] and r["sigma_method"] == "bootstrap" and r["bootstrap_replicates"] == 2
    # The covariance's sigmas are kept beside the bootstrap's, in the same units.
    boot, cov = r["sigma_O_T_U"]["translation_mm"], r["covariance_sigma_O_T_U"]["translation_mm"]
    assert np.all(boot > 0) and np.all(cov > 0) and not np.allclose(boot, cov)
    r0 = calib.CalibrateTarget(session, estimate_latency=False, bootstrap=0)
    assert r0["sigma_method"] == "covariance" and r0["bootstrap_replicates"] == 0
    np.testing.assert_array_equal(r0["sigma_O_T_U"]["translation_mm"], cov)
    for bad in (-1, 1):
        with pytest.raises(ValueError, match="bootstrap_replicates 0 or at least 2"):
            calib.CalibrateTarget(session, estimate_latency=False, bootstrap=bad)

def test_suggested_poses_come_from_the_candidates_with_falling_sigmas():
    data = sim.SimulateCalibration(num_samples=6, seed=3, bumped_samples=0)
    r = calib.SolveRobotWorldHandEye(data["session"])
    candidates = sim.SimulateCalibration(num_samples=40, seed=4)["session"].q
    s = calib.SuggestPoses(data["session"], r["W_T_B"], r["H_T_M"], candidates, count=4)
    assert len(set(s["candidate"])) == 4
    np.testing.assert_array_equal(s["q"], candidates[s["candidate"]])
    worst = np.max(s["sigma_H_T_M_after"][:, :3], axis=1)
    assert worst[0] < np.max(s["sigma_H_T_M"][:3]) and np.all(np.diff(worst) <= 1e-12)
    assert np.all(np.diff(s["information_gain_nats"]) <= 1e-9)
    cv = calib.CrossValidateRobotWorldHandEye(sim.SimulateCalibration(num_samples=20, seed=3)["session"])
    assert cv["folds"] == 5 and cv["samples"] == 20 and 0.1 < cv["rms_mm"] < 1.0
    with pytest.raises(ValueError, match="candidate 0 needs"):
        calib.SuggestPoses(data["session"], r["W_T_B"], r["H_T_M"], candidates[:, :3])


def test_motion_compensator_holds_without_target_and_follows_it():
    c = core.MotionCompensator(core.MotionCompensatorOptions())
    W_T_M = np.eye(4)
    c.Reset(W_T_M)
    t = core.TargetEstimate()
    out = c.Step(1 / 3000, t, np.eye(4))
    assert c.holding and c.hold_reason != "none"
    np.testing.assert_allclose(out, W_T_M, atol=1e-12)
    run = sim.RunMotionCompensation(mode="paper", duration_s=2.0)
    assert run["t_s"].shape[0] == run["error_m"].shape[0] > 100
    assert run["tool_error_mm"]["max"] < 5.0  # the paper's order of magnitude


def test_a_motion_bank_of_the_scenarios_own_prior_runs_as_the_scenario():
    # The default scenario's filter is the jerk state with a snap prior of 3; a bank of that one
    # prior is that filter (MotionBank.OfOnePriorIsThatPriorsFilter), so the run is the same.
    a = sim.RunMotionCompensation(mode="predictive", seed=1, duration_s=2.0)
    b = sim.RunMotionCompensation(mode="predictive", seed=1, duration_s=2.0,
                                  motion_bank="jerk-state:3")
    assert abs(a["tool_error_mm"]["rms"] - b["tool_error_mm"]["rms"]) < 1e-6
    c = sim.RunMotionCompensation(mode="predictive", seed=1, duration_s=2.0,
                                  motion_bank="imu-input, acceleration-state:30")
    assert c["tool_error_mm"]["rms"] != a["tool_error_mm"]["rms"]
    with pytest.raises(ValueError, match="unknown motion prior 'snap'"):
        sim.RunMotionCompensation(duration_s=1.0, motion_bank="snap")


def test_adaptive_velocity_filter_prefers_a_slow_observer_on_slow_noisy_motion():
    rng = np.random.default_rng(1)
    f = core.AdaptiveVelocityFilter()
    f.Reset(np.zeros(3), np.zeros(3))
    dt, errs_f, errs_m = 1 / 3000, [], []
    for k in range(3000 * 12):
        t = k * dt
        p = 0.008 * np.sin(2 * np.pi * 0.25 * t) * np.array([1.0, 0.5, 0.0])
        v = 0.008 * 2 * np.pi * 0.25 * np.cos(2 * np.pi * 0.25 * t) * np.array([1.0, 0.5, 0.0])
        v_m = v + rng.normal(0.0, 5e-3, 3)  # white: 9 mm/s RMS in 3-D
        v_f = f.Step(dt, p + rng.normal(0.0, 1e-4, 3), v_m)
        if t > 4:
            errs_f.append(np.linalg.norm(v_f - v))
            errs_m.append(np.linalg.norm(v_m - v))
    assert len(f.weights) == 7 and abs(sum(f.weights) - 1.0) < 1e-9
    assert f.weights[-1] < 0.5  # not the measured velocity
    assert np.sqrt(np.mean(np.square(errs_f))) < 0.5 * np.sqrt(np.mean(np.square(errs_m)))


def test_every_binding_has_a_docstring():
    missing = []
    for name in ("core", "calib", "sim", "io"):
        mod = getattr(_mocomp, name)
        for attr, obj in vars(mod).items():
            if attr.startswith("_"):
                continue
            doc = [line for line in (obj.__doc__ or "").splitlines() if line.strip()]
            # pybind11 puts the signature first: a docstring is what follows it.
            if isinstance(obj, type):
                if not doc or doc[0].startswith(attr + "("):
                    missing.append(f"{name}.{attr}")
                for m, f in vars(obj).items():
                    if callable(f) and not m.startswith("_"):
                        if len([l for l in (f.__doc__ or "").splitlines() if l.strip()]) < 2:
                            missing.append(f"{name}.{attr}.{m}")
            elif callable(obj) and len(doc) < 2:
                missing.append(f"{name}.{attr}")
    assert not missing, missing


def test_committed_stubs_match_the_extension(tmp_path):
    stubgen = pathlib.Path(sys.executable).parent / "pybind11-stubgen"
    if not stubgen.exists():
        pytest.skip("pybind11-stubgen not in this environment (scripts/setup.sh installs it)")
    r = subprocess.run(["bash", str(ROOT / "scripts" / "stubs.sh"), str(tmp_path)],
                       capture_output=True, text=True, env={**os.environ, "PYTHONPATH": str(ROOT / "python")})
    assert r.returncode == 0, r.stderr
    for name in ("__init__", "core", "calib", "sim", "io"):
        new = (tmp_path / "mocomp" / "_mocomp" / f"{name}.pyi").read_text()
        old = (ROOT / "python" / "mocomp" / "_mocomp" / f"{name}.pyi").read_text()
        assert new == old, f"{name}.pyi is out of date: run scripts/stubs.sh"


def test_report_writes_one_page_with_the_table_and_figures(tmp_path):
    (tmp_path / "summary.json").write_text('{"experiment": "tracking", "tight": {"rms_mm": 0.37}}')
    (tmp_path / "tracking.png").write_bytes(b"\x89PNG\r\n")
    page = pathlib.Path(report.write_report(str(tmp_path))).read_text()
    assert "tight.rms_mm" in page and "0.37" in page and "tracking.png" in page
    r = subprocess.run([sys.executable, "-m", "mocomp.report", str(tmp_path / "missing")],
                       capture_output=True, text=True, env={**os.environ, "PYTHONPATH": str(ROOT / "python")})
    assert r.returncode == 2 and "summary.json" in r.stderr


def test_report_compares_the_modes_against_the_goals(tmp_path):
    summary = {"experiment": "motion-comp", "seeds": [1, 2],
               "paper": {"tool_error_mm": {"rms": 1.07, "max": 2.08}},
               "predictive": {"tool_error_mm": {"rms": 0.40, "max": 1.16}},
               "worst": {"paper": {"tool_error_mm": {"rms": 1.49, "max": 2.45}},
                         "predictive": {"tool_error_mm": {"rms": 0.44, "max": 1.6}}}}
    (tmp_path / "summary.json").write_text(json.dumps(summary))
    heading, header, rows, note = report.comparison(summary)
    assert header[:3] == ["run", "tool RMS mm", "tool max mm"]
    assert rows[0][:3] == ["paper", "1.07 (1.49)", "2.08 (2.45)"]  # no goal for the paper mode
    # The goal is judged on the worst seed: RMS met, max (1.6 > 1.5) not.
    assert rows[1][1] == "0.4 (0.44) ✓" and rows[1][2] == "1.16 (1.6) ✗"
    if pathlib.Path(sys.prefix) == ROOT / ".venv":  # the development install of scripts/setup.sh
        env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
        r = subprocess.run([sys.executable, "-m", "mocomp.report", str(tmp_path)], cwd=tmp_path,
                           capture_output=True, text=True, env=env)
        assert r.returncode == 0, r.stderr
        assert "0.4 (0.44) ✓" in (tmp_path / "report.html").read_text()


def test_time_offset_and_kinematics_from_python():
    X, Z = core.ExpSe3(np.array([0.05, 0, 0.1, 0.1, 0.2, -0.3])), core.ExpSe3(np.array([0.3, 0.4, 1.2, 1, -0.5, 0.2]))

    def hand(t):
        return core.ExpSe3(np.array([0.1 * np.sin(0.7 * t), 0.08 * np.cos(0.5 * t), 0.05 * np.sin(1.1 * t),
                                     0.6 * np.sin(0.9 * t) + 0.15 * np.sin(4.1 * t),
                                     0.5 * np.sin(0.4 * t) + 0.1 * np.sin(5.3 * t),
                                     0.7 * np.cos(0.6 * t) + 0.12 * np.cos(3.7 * t)]))
    tB = np.arange(0, 30, 1 / 50)
    tA = np.arange(0.013, 30, 1 / 30)
    B = np.stack([hand(t) for t in tB])
    A = np.stack([Z @ hand(t + 0.021) @ core.Inverse(X) for t in tA])
    r = calib.SolveAxZbWithTimeOffset(tA, A, tB, B)
    assert abs(r["time_offset_s"] - 0.021) < 2e-4
    assert len(r["window_time_offsets_s"]) == 10 and r["sigma_time_offset_windows_s"] > 0.0
    np.testing.assert_allclose(r["X"], X, atol=1e-4)
    data = sim.SimulateCalibration(num_samples=40, seed=1)
    k = calib.SolveRobotWorldHandEye(data["session"], estimate_kinematics=True)
    assert [j["joint"] for j in k["kinematic_corrections"]] == list(range(1, 8))
    assert "joint 7 d" in k["kinematic_held_fixed"]
    assert k["kinematic_corrections"][6]["sigma"]["dd_mm"] == 0.0  # held fixed


def test_the_version_is_cmakes_project_version():
    import re

    import mocomp
    from conftest import ROOT

    cmake = (ROOT / "CMakeLists.txt").read_text()
    assert mocomp.__version__ == re.search(r"project\(mocomp VERSION ([0-9.]+)", cmake).group(1)


def test_the_ots_stream_a_scenario_simulates_is_the_one_its_filter_holds():
    sc = sim.TrackingScenario()
    sc.duration_s, sc.phases = 1.0, []
    assert isinstance(sc.ots, core.OtsStream)  # sim.StereoOtsOptions: the rig and its stream
    sc.ots.rate_hz, sc.ots.latency_s, sc.ots.quality_min = 50.0, 0.02, 0.6
    s = sim.SimulateTrackingSession(sc)
    f = s.filter.ots
    assert (f.rate_hz, f.latency_s, f.quality_min) == (50.0, 0.02, 0.6)
    # Frames come at that rate, each stamped its latency after the capture on the 20 ms grid.
    t_rx = np.unique(s.ots[:, 0])
    np.testing.assert_allclose(np.diff(t_rx), 0.02, atol=1e-9)
    np.testing.assert_allclose(f.CaptureTime(t_rx[0]), 0.0, atol=1e-12)
    assert f.ReceiveTime(f.CaptureTime(0.5)) == pytest.approx(0.5, abs=1e-15)
    sc.ots.rate_hz = 0.0
    with pytest.raises(ValueError, match="ots: rate_hz must be positive"):
        sim.SimulateTrackingSession(sc)


def test_a_derived_setup_copies_and_checks_as_itself():
    sc = sim.TrackingScenario()
    sc.imu.initial_gyro_bias_sigma = -1.0  # the simulator's own field, not the core.ImuSetup's
    assert sc.imu.IsValid() == (False, "the initial bias sigmas must be >= 0")
    imu = copy.copy(sc.imu)
    assert isinstance(imu, sim.ImuModelOptions) and imu.initial_gyro_bias_sigma == -1.0
    rig = copy.deepcopy(sc.ots)
    assert isinstance(rig, sim.StereoOtsOptions) and rig.W_T_C.shape == (2, 4, 4)
