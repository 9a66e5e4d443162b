"""End-to-end: simulate a tracking session, estimate it from the folder, evaluate it."""
import json

import pytest
import yaml

from conftest import run


@pytest.fixture(scope="module")
def tracking_run(mocomp_bin, tmp_path_factory):
    out = tmp_path_factory.mktemp("tracking")
    r = run([mocomp_bin, "simulate", "--experiment", "tracking", "--seed", "2", "--out", out])
    assert r.returncode == 0, r.stderr
    return out, r.stdout


def convert_diodem(mocomp_bin, shared_dir, segment, out):
    """Converts segment K of DIODEM trial 1 into the session folder out (skips, and says so,
    without the shared recordings)."""
    d = shared_dir / "data" / "real" / "diodem_ring"
    if not d.is_dir():
        pytest.skip(f"{d} not found: the DIODEM recording is not run")
    r = run([mocomp_bin, "convert", "diodem", "--omc", d / "trial1_omc.csv", "--imu",
             d / "trial1_imu_rigid.csv", "--segment", str(segment), "--out", out])
    assert r.returncode == 0, r.stderr
    return r


def copy_session(src, dst, rows=lambda name, fields: fields, config=None):
    """Copies the session folder src to dst, each CSV row through rows(file name, fields) (None:
    left out), with config (a dict) as config.yaml when given."""
    dst.mkdir()
    (dst / "config.yaml").write_text(
        yaml.safe_dump(config) if config is not None else (src / "config.yaml").read_text())
    for name in ("imu.csv", "ots.csv"):
        lines = (src / name).read_text().splitlines()
        kept = [rows(name, line.split(",")) for line in lines[1:]]
        (dst / name).write_text("\n".join([lines[0]] + [",".join(f) for f in kept if f]) + "\n")


def test_experiment_prints_the_three_estimators(tracking_run):
    out, stdout = tracking_run
    for mode in ("tight", "loose", "ots-only"):
        assert f"\n{mode} " in stdout
    s = json.loads((out / "summary.json").read_text())
    # The tightly coupled filter beats both baselines, and has no lag.
    for other in ("loose", "ots-only"):
        assert s["tight"]["rms_mm"] < s[other]["rms_mm"]
        assert s["tight"]["one_two_max_mm"] < s[other]["one_two_max_mm"]
    assert abs(s["tight"]["lag_ms"]) <= 2
    assert s["tight"]["nees_in_bounds"] >= 0.9 and s["tight"]["nis_in_bounds"] >= 0.9
    assert (out / "tracking.png").stat().st_size > 0


def test_session_and_trajectories_meet_the_contracts(tracking_run, shared_dir):
    out, _ = tracking_run
    check = shared_dir / "tools" / "check_contracts.py"
    assert run(["python3", check, "session", out / "session"]).returncode == 0
    for mode in ("tight", "loose", "ots-only"):
        c = run(["python3", check, "tum", out / f"estimate_{mode}.tum"])
        assert c.returncode == 0, c.stdout


def test_estimate_then_evaluate_from_the_folder(tracking_run, mocomp_bin, tmp_path):
    out, _ = tracking_run
    tum = tmp_path / "est" / "tight.tum"
    r = run([mocomp_bin, "estimate", "--session", out / "session", "--out", tum])
    assert r.returncode == 0, r.stderr
    assert "gated as outliers" in r.stdout
    for name in ("tight.csv", "tight_nis.csv", "tight_counters.csv"):
        assert (tmp_path / "est" / name).stat().st_size > 0
    r = run([mocomp_bin, "evaluate", "--session", out / "session", "--estimate", tum])
    assert r.returncode == 0, r.stderr
    e = json.loads((tmp_path / "est" / "evaluation.json").read_text())
    assert (tmp_path / "est" / "evaluation.png").stat().st_size > 0  # the error over time
    assert (tmp_path / "est" / "evaluation_series.csv").stat().st_size > 0
    s = json.loads((out / "summary.json").read_text())
    # The files carry the same estimate as the in-memory run (to the printed precision).
    assert e["outside_blackout"]["rms_mm"] == pytest.approx(s["tight"]["rms_mm"], rel=0.01)


def test_better_sensors_are_simulated_modelled_and_stated(tracking_run, mocomp_bin, tmp_path):
    out, _ = tracking_run
    better = tmp_path / "better"
    r = run([mocomp_bin, "simulate", "--experiment", "tracking", "--seed", "2", "--no-plots",
             "--accel-noise-density", "0.002", "--ots-latency", "0.01", "--out", better])
    assert r.returncode == 0, r.stderr
    assert "accelerometer 0.204 mg/sqrt(Hz)" in r.stdout and "10 ms late" in r.stdout
    s = json.loads((better / "summary.json").read_text())
    assert s["sensors"]["accel_noise_density"] == 0.002 and s["sensors"]["ots_latency_s"] == 0.01
    config = yaml.safe_load((better / "session" / "config.yaml").read_text())
    assert config["ots"]["latency_s"] == 0.01
    assert config["imu"]["accel_noise_density"] == 0.002
    # A shorter prediction through a ten times quieter accelerometer: less than half the error
    # of the default sensors (seed 2: 0.306 -> 0.115 mm), still without lag.
    default = json.loads((out / "summary.json").read_text())
    assert s["tight"]["rms_mm"] < 0.5 * default["tight"]["rms_mm"]
    assert abs(s["tight"]["lag_ms"]) <= 2


def test_bad_session_names_the_file_and_line(mocomp_bin, tracking_run, tmp_path):
    out, _ = tracking_run
    bad = tmp_path / "bad"
    bad.mkdir()
    for name in ("config.yaml", "ots.csv"):
        (bad / name).write_text((out / "session" / name).read_text())
    (bad / "imu.csv").write_text("t_ns,wx,wy,wz,ax,ay,az\n100,0,0,0,0,0\n")
    r = run([mocomp_bin, "estimate", "--session", bad, "--out", tmp_path / "x.tum"])
    assert r.returncode == 2
    assert f"{bad}/imu.csv:2: 7 columns expected, 6 found" in r.stderr


def test_smooth_then_cross_check_from_the_folder(tracking_run, mocomp_bin, tmp_path, shared_dir):
    out, _ = tracking_run
    session = out / "session"
    tum = tmp_path / "smooth" / "batch.tum"
    r = run([mocomp_bin, "smooth", "--session", session, "--out", tum, "--batch"])
    assert r.returncode == 0, r.stderr
    assert "marginalised" in r.stdout
    check = shared_dir / "tools" / "check_contracts.py"
    assert run(["python3", check, "tum", tum]).returncode == 0
    r = run([mocomp_bin, "evaluate", "--session", session, "--estimate", tum])
    assert r.returncode == 0, r.stderr
    smoothed = json.loads((tmp_path / "smooth" / "evaluation.json").read_text())
    s = json.loads((out / "summary.json").read_text())
    # The batch smoother (seed 2) against the EKF: measured 0.09 mm against 0.37 mm RMS.
    assert smoothed["outside_blackout"]["rms_mm"] < 0.12
    assert smoothed["outside_blackout"]["rms_mm"] < 0.5 * s["tight"]["rms_mm"]

    # The cross-check stays quiet on the session's own settings, and flags an EKF run with the
    # gyro noise ten times too small.
    r = run([mocomp_bin, "evaluate", "--session", session, "--cross-check", "--out", tmp_path / "ok"])
    assert r.returncode == 0, r.stderr
    ok = json.loads((tmp_path / "ok" / "evaluation.json").read_text())["cross_check"]
    assert not ok["flagged"], ok["message"]
    config = (session / "config.yaml").read_text()
    assert "gyro_noise_density: 0.00087" in config
    wrong = tmp_path / "wrong.yaml"
    wrong.write_text(config.replace("gyro_noise_density: 0.00087", "gyro_noise_density: 0.000087"))
    r = run([mocomp_bin, "evaluate", "--session", session, "--cross-check", "--ekf-config", wrong,
             "--out", tmp_path / "bad"])
    assert r.returncode == 0, r.stderr
    assert "DISAGREES" in r.stdout
    assert json.loads((tmp_path / "bad" / "evaluation.json").read_text())["cross_check"]["flagged"]


def test_smooth_rejects_window_and_batch_together(tracking_run, mocomp_bin, tmp_path):
    out, _ = tracking_run
    r = run([mocomp_bin, "smooth", "--session", out / "session", "--out", tmp_path / "x.tum",
             "--batch", "--window", "1"])
    assert r.returncode != 0
    assert "excludes" in r.stderr


def test_diodem_convert_calibrate_estimate_and_score_without_truth(mocomp_bin, shared_dir, tmp_path):
    raw, cal = tmp_path / "raw", tmp_path / "calibrated"
    r = convert_diodem(mocomp_bin, shared_dir, 1, raw)
    assert "filled by the tracker (left out) 880" in r.stdout
    # The covariance's sigmas (--bootstrap 0): the bootstrap is tested on the simulator.
    r = run([mocomp_bin, "calibrate", "--target-session", raw, "--unknown-geometry", "--out",
             tmp_path / "target.yaml", "--write-session", cal, "--bootstrap", "0"])
    assert r.returncode == 0, r.stderr
    t = yaml.safe_load((tmp_path / "target.yaml").read_text())
    # Measured: the markers lag the IMU by 16.1 ms; the IMU sits 12 cm from marker 1; the
    # markers fit to 0.27 mm, the OMC's noise.
    assert 0.005 < t["latency_s"] < 0.030 and t["sigma_latency_ms"] < 1.0
    assert t["marker_rms_mm"] < 0.4
    assert max(t["sigma_O_T_U"]["translation_mm"]) < 1.0
    scores = {}
    for mode in ("tight", "ots-only"):
        r = run([mocomp_bin, "evaluate", "--session", cal, "--hidden-markers", "--mode", mode,
                 "--out", tmp_path / mode])
        assert r.returncode == 0, r.stderr
        scores[mode] = json.loads((tmp_path / mode / "evaluation.json").read_text())["hidden_markers"]
    # Measured 0.66 mm (hidden markers) and 0.57 mm (dropped frames) against 29 and 23 mm.
    assert scores["tight"]["hidden_rms_mm"] < 1.0 and scores["tight"]["dropped_rms_mm"] < 1.0
    assert scores["tight"]["hidden_rms_mm"] < 0.1 * scores["ots-only"]["hidden_rms_mm"]
    # On this real, fast human motion the jerk as a state with a loose snap prior beats the
    # paper's model too (measured 0.55 against 0.66 mm on the hidden markers).
    config = yaml.safe_load((cal / "config.yaml").read_text())
    config["filter"].update(acceleration_model="jerk-state", snap_density=1000)
    (cal / "config.yaml").write_text(yaml.safe_dump(config))
    r = run([mocomp_bin, "evaluate", "--session", cal, "--hidden-markers", "--out",
             tmp_path / "jerk-state"])
    assert r.returncode == 0, r.stderr
    jerk = json.loads((tmp_path / "jerk-state" / "evaluation.json").read_text())["hidden_markers"]
    assert jerk["hidden_rms_mm"] < 0.9 * scores["tight"]["hidden_rms_mm"], (jerk, scores["tight"])
    assert jerk["dropped_rms_mm"] < scores["tight"]["dropped_rms_mm"]


def test_the_process_noise_matched_to_the_nis_is_an_option_that_keeps_the_tuned_figure(
        mocomp_bin, tmp_path):
    """--process-noise-time-constant is recorded in the summary; on the simulated session, whose
    prior is tuned, it stays within 3 % of the fixed densities (measured 0.2852 against
    0.2852 mm on seed 1) and consistent."""
    rms = {}
    for tau in ("0", "0.05"):
        out = tmp_path / tau
        r = run([mocomp_bin, "simulate", "--experiment", "tracking", "--seed", "1", "--no-plots",
                 "--process-noise-time-constant", tau, "--out", out])
        assert r.returncode == 0, r.stderr
        s = json.loads((out / "summary.json").read_text())
        assert s["filter"].get("process_noise_time_constant_s", 0.0) == float(tau)
        assert s["tight"]["nees_in_bounds"] >= 0.9
        rms[tau] = s["tight"]["rms_mm"]
    assert rms["0.05"] < 1.03 * rms["0"], rms


def test_a_tracker_clock_ahead_of_the_imu_is_estimated_and_evaluated(mocomp_bin, tmp_path):
    """A negative latency (the OTS stamps its frames before they are taken, on the IMU's clock)
    is a valid setup: simulated, estimated, smoothed and evaluated, without lag."""
    out = tmp_path / "ahead"
    r = run([mocomp_bin, "simulate", "--experiment", "tracking", "--seed", "2", "--no-plots",
             "--ots-latency", "-0.012", "--out", out])
    assert r.returncode == 0, r.stderr
    s = json.loads((out / "summary.json").read_text())
    assert s["sensors"]["ots_latency_s"] == -0.012
    assert abs(s["tight"]["lag_ms"]) <= 2 and s["tight"]["nees_in_bounds"] >= 0.9
    assert s["tight"]["rms_mm"] < s["ots-only"]["rms_mm"]
    config = yaml.safe_load((out / "session" / "config.yaml").read_text())
    assert config["ots"]["latency_s"] == -0.012
    tum = tmp_path / "est.tum"
    for cmd in (["estimate", "--session", out / "session", "--out", tum],
                ["evaluate", "--session", out / "session", "--estimate", tum, "--no-plots"],
                ["smooth", "--session", out / "session", "--out", tmp_path / "sm.tum", "--window", "1"]):
        r = run([mocomp_bin, *cmd])
        assert r.returncode == 0, (cmd, r.stderr)
    e = json.loads((tmp_path / "evaluation.json").read_text())
    # The file round trip (ns stamps, 10 digits) flips a few gating decisions: 0.2-1 % of the
    # RMS, for either sign of the latency (measured on seed 2 at +-12 ms).
    assert e["outside_blackout"]["rms_mm"] == pytest.approx(s["tight"]["rms_mm"], rel=0.03)


def test_a_negative_latency_is_refused_where_the_observer_needs_one(mocomp_bin, tmp_path):
    r = run([mocomp_bin, "simulate", "--ots-latency", "-0.01", "--out", tmp_path])
    assert r.returncode == 2 and "for --experiment tracking" in r.stderr


@pytest.mark.parametrize("option,seconds", [("--blackout", "0.2"), ("--single-marker", "2")])
def test_occlusion_test_of_a_recording_without_truth(tracking_run, mocomp_bin, tmp_path, option, seconds):
    """What a user runs on a real recording: every marker (or all but one) hidden in windows,
    scored on the markers the filter was not given, against holding the last pose."""
    out, _ = tracking_run
    r = run([mocomp_bin, "evaluate", "--session", out / "session", "--hidden-markers", option, seconds,
             "--out", tmp_path, "--no-plots"])
    assert r.returncode == 0, r.stderr
    assert "occlusion test" in r.stdout
    o = json.loads((tmp_path / "evaluation.json").read_text())["occlusion_test"]
    # A window starting at every second from 2 s on (one replay per phase of the 5 s period);
    # those in the session's own blackout have no marker to hide and are not listed.
    assert o["window_s"] == float(seconds) and len(o["windows"]) >= 20
    starts = [w["start_s"] for w in o["windows"]]
    assert len(set(starts)) == len(starts) and starts == sorted(starts)
    assert all(abs(t - round(t)) < 1e-9 for t in starts)
    # Bridging on the IMU beats holding the last pose by far, in every window.
    assert o["rms_mm"] < 0.3 * o["hold_rms_mm"]
    for w in o["windows"]:
        assert w["n"] > 0 and w["rms_mm"] < w["hold_rms_mm"]


def test_blackout_and_single_marker_are_not_given_together(tracking_run, mocomp_bin, tmp_path):
    out, _ = tracking_run
    r = run([mocomp_bin, "evaluate", "--session", out / "session", "--hidden-markers", "--blackout", "0.2",
             "--single-marker", "1", "--out", tmp_path])
    assert r.returncode == 2 and "excludes" in r.stderr


def test_a_diodem_excerpt_shifted_ahead_of_the_imu_calibrates_to_a_negative_latency(
        mocomp_bin, shared_dir, tmp_path):
    """The tracker's stamps of DIODEM segment 1 moved 40 ms earlier: its clock is then ahead of
    the IMU's. The calibration finds the latency with its sign (16 ms - 40 ms), writes a session
    that every command runs, and the filter scores as on the original."""
    raw, ahead = tmp_path / "raw", tmp_path / "ahead"
    convert_diodem(mocomp_bin, shared_dir, 1, raw)
    copy_session(raw, ahead, lambda name, f: [str(int(f[0]) - 40_000_000)] + f[1:]
                 if name == "ots.csv" else f)
    scores = {}
    for name, session in (("original", raw), ("ahead", ahead)):
        cal = tmp_path / f"cal_{name}"
        r = run([mocomp_bin, "calibrate", "--target-session", session, "--unknown-geometry",
                 "--out", tmp_path / f"{name}.yaml", "--write-session", cal, "--bootstrap", "0"])
        assert r.returncode == 0, r.stderr
        scores[name] = yaml.safe_load((tmp_path / f"{name}.yaml").read_text())
        r = run([mocomp_bin, "evaluate", "--session", cal, "--hidden-markers", "--out", cal,
                 "--no-plots"])
        assert r.returncode == 0, r.stderr
        scores[name]["hidden"] = json.loads((cal / "evaluation.json").read_text())["hidden_markers"]
        assert run([mocomp_bin, "estimate", "--session", cal, "--out", cal / "e.tum"]).returncode == 0
    lat = {k: 1e3 * v["latency_s"] for k, v in scores.items()}
    assert lat["ahead"] < 0
    assert lat["ahead"] == pytest.approx(lat["original"] - 40.0, abs=0.5)
    assert scores["ahead"]["hidden"]["hidden_rms_mm"] == pytest.approx(
        scores["original"]["hidden"]["hidden_rms_mm"], rel=0.15)


def test_a_diodem_impact_between_imu_samples_is_tracked_through(mocomp_bin, shared_dir, tmp_path):
    """DIODEM segment 5's first 10 s: at 5.1 s an impact between two 40 Hz IMU samples leaves the
    state millimetres off with a covariance of tenths of one, then the tracker leaves a 0.4 s
    gap. Gating the frames that would correct it lost the estimate (a restart, markers 290 mm
    off); inflating the covariance fuses them."""
    raw, excerpt = tmp_path / "raw", tmp_path / "excerpt"
    convert_diodem(mocomp_bin, shared_dir, 5, raw)
    copy_session(raw, excerpt, lambda name, f: f if int(f[0]) < 10_000_000_000 else None)
    cal = tmp_path / "cal"
    r = run([mocomp_bin, "calibrate", "--target-session", excerpt, "--unknown-geometry",
             "--out", tmp_path / "cal.yaml", "--write-session", cal, "--bootstrap", "0"])
    assert r.returncode == 0, r.stderr
    scores = {}
    for name, inflation in (("inflated", None), ("gated", 1)):
        session = tmp_path / name
        config = yaml.safe_load((cal / "config.yaml").read_text())
        if inflation is not None:
            config["filter"]["max_covariance_inflation"] = inflation
        copy_session(cal, session, config=config)
        r = run([mocomp_bin, "estimate", "--session", session, "--out", session / "e.tum"])
        assert r.returncode == 0, r.stderr
        counters = dict(zip(*[line.split(",") for line in
                              (session / "e_counters.csv").read_text().splitlines()]))
        r = run([mocomp_bin, "evaluate", "--session", session, "--hidden-markers", "--out", session,
                 "--no-plots"])
        assert r.returncode == 0, r.stderr
        scores[name] = json.loads((session / "evaluation.json").read_text())["hidden_markers"]
        scores[name].update({k: float(v) for k, v in counters.items()})
    assert scores["gated"]["reacquisitions"] >= 1 and scores["gated"]["hidden_max_mm"] > 100
    assert scores["inflated"]["reacquisitions"] == 0 and scores["inflated"]["frames_inflated"] >= 1
    assert scores["inflated"]["markers_gated"] == 0
    # Measured 4.7 mm RMS (27 mm at the first frame after the 0.4 s gap) against 68 mm.
    assert scores["inflated"]["hidden_rms_mm"] < 0.2 * scores["gated"]["hidden_rms_mm"]
    assert scores["inflated"]["dropped_rms_mm"] < 1.0


def test_python_scores_equal_evaluation_json_key_for_key(tracking_run, mocomp_bin, tmp_path):
    """The dicts of core.ScoreByHiddenMarkers / ScoreByOcclusionWindows and evaluation.json come
    from one description of each score: the same keys, units and figures."""
    from mocomp import core, io

    out, _ = tracking_run
    r = run([mocomp_bin, "evaluate", "--session", out / "session", "--hidden-markers",
             "--blackout", "0.2", "--out", tmp_path, "--no-plots"])
    assert r.returncode == 0, r.stderr
    j = json.loads((tmp_path / "evaluation.json").read_text())
    session = io.ReadSession(str(out / "session"))
    hidden = core.ScoreByHiddenMarkers(session)
    occlusion = core.ScoreByOcclusionWindows(session, kind="blackout", window_s=0.2)
    assert set(hidden) == set(j["hidden_markers"]) - {"mode"}
    assert set(occlusion) == set(j["occlusion_test"]) - {"kind", "window_s", "period_s"}
    assert set(occlusion["windows"][0]) == set(j["occlusion_test"]["windows"][0])
    for key, value in hidden.items():
        expected = j["hidden_markers"][key]  # NaN would be null in JSON
        assert (value != value) if expected is None else value == pytest.approx(expected, rel=1e-9)
    assert occlusion["rms_mm"] == pytest.approx(j["occlusion_test"]["rms_mm"], rel=1e-9)
    assert len(occlusion["windows"]) == len(j["occlusion_test"]["windows"])
    with pytest.raises(ValueError, match="blackout or single-marker"):
        core.ScoreByOcclusionWindows(session, kind="dark")


def test_target_calibration_sigmas_come_from_a_bootstrap_by_default(tracking_run, mocomp_bin,
                                                                   tmp_path):
    """The first 3 s of the simulated session: `calibrate --target-session` reports the
    bootstrap's sigmas with the covariance's beside them; --bootstrap 0 the covariance's."""
    out, _ = tracking_run
    excerpt = tmp_path / "excerpt"
    copy_session(out / "session", excerpt, lambda name, f: f if int(f[0]) < 3_000_000_000 else None)
    results = {}
    for n in ("2", "0"):
        r = run([mocomp_bin, "calibrate", "--target-session", excerpt, "--no-latency",
                 "--bootstrap", n, "--out", tmp_path / f"b{n}.yaml"])
        assert r.returncode == 0, r.stderr
        results[n] = yaml.safe_load((tmp_path / f"b{n}.yaml").read_text())
    assert "sigmas from the bootstrap (2 replicates)" in run(
        [mocomp_bin, "calibrate", "--target-session", excerpt, "--no-latency", "--bootstrap", "2",
         "--out", tmp_path / "again.yaml"]).stdout
    b, c = results["2"], results["0"]
    assert b["sigma_method"] == "bootstrap" and b["bootstrap_replicates"] == 2
    assert c["sigma_method"] == "covariance" and c["bootstrap_replicates"] == 0
    assert b["covariance_sigma_O_T_U"] == c["sigma_O_T_U"]
    assert b["sigma_O_T_U"] != c["sigma_O_T_U"]
    for bad, message in ((["--bootstrap", "1"], "0 or 2 or more replicates"),
                         (["--bootstrap", "-3"], "--bootstrap")):
        r = run([mocomp_bin, "calibrate", "--target-session", excerpt, "--out",
                 tmp_path / "x.yaml"] + bad)
        assert r.returncode != 0 and message in r.stderr, r.stderr
    r = run([mocomp_bin, "calibrate", "--session", excerpt, "--bootstrap", "5", "--out",
             tmp_path / "x.yaml"])
    assert r.returncode != 0 and "--bootstrap needs --time-offset or --target-session" in r.stderr
