"""End-to-end: simulate a calibration session, calibrate it from the folder."""
import pytest
import yaml

from conftest import run


def test_simulated_calibration_meets_the_contracts(mocomp_bin, shared_dir, tmp_path):
    r = run([mocomp_bin, "simulate", "--experiment", "calibration", "--out", tmp_path])
    assert r.returncode == 0, r.stderr
    check = shared_dir / "tools" / "check_contracts.py"
    assert run(["python3", check, "calib-session", tmp_path / "session"]).returncode == 0
    c = run(["python3", check, "calib-result", tmp_path / "calibration.yaml"])
    assert c.returncode == 0, c.stdout
    result = yaml.safe_load((tmp_path / "calibration.yaml").read_text())
    flagged = [s["sample"] for s in result["samples"] if s["outlier"]]
    assert flagged == [3, 23]  # the two bumped samples, nothing else
    # Python's dict and the file come from one key list (RobotWorldHandEyeSummary::Serialize).
    from mocomp import calib, io
    d = calib.SolveRobotWorldHandEye(io.ReadCalibrationSession(str(tmp_path / "session")))
    assert set(d) - {"chain"} == set(result) - {"held_out"}  # the command adds cross-validation
    # The same session calibrated from its folder (the written session rounds the markers).
    assert run([mocomp_bin, "calibrate", "--session", tmp_path / "session", "--out",
                tmp_path / "again.yaml"]).returncode == 0
    result = yaml.safe_load((tmp_path / "again.yaml").read_text())
    assert d["residual_rms_mm"] == pytest.approx(result["residual_rms_mm"], rel=1e-6)
    assert list(d["sigma_W_T_B"]["translation_mm"]) == pytest.approx(
        result["sigma_W_T_B"]["translation_mm"], rel=1e-6)


def test_calibrate_from_the_folder_with_holdout(mocomp_bin, tmp_path):
    assert run([mocomp_bin, "simulate", "--experiment", "calibration", "--out", tmp_path]).returncode == 0
    out = tmp_path / "again.yaml"
    r = run([mocomp_bin, "calibrate", "--session", tmp_path / "session", "--out", out,
             "--holdout", "0.25", "--compare-opencv"])
    assert r.returncode == 0, r.stderr
    assert "opencv shah" in r.stdout and "held-out samples" in r.stdout
    assert "held out (5 contiguous folds" in r.stdout
    res = yaml.safe_load(out.read_text())
    assert res["converged"] is True
    assert res["residual_rms_mm"] < 0.5
    # Cross-validated on the calibrating samples: above the fit's residual (bumped samples too).
    assert res["held_out"]["folds"] == 5
    assert res["residual_rms_mm"] < res["held_out"]["rms_mm"] < 2 * res["residual_rms_mm"]
    r = run([mocomp_bin, "calibrate", "--session", tmp_path / "session", "--out", out,
             "--learning-curve"])
    assert r.returncode == 0, r.stderr
    assert "15 samples:" in r.stdout and "40 samples:" in r.stdout


def test_suggest_lists_candidates_in_the_order_to_take_them(mocomp_bin, tmp_path):
    assert run([mocomp_bin, "simulate", "--experiment", "calibration", "--out", tmp_path]).returncode == 0
    other = tmp_path / "other"
    assert run([mocomp_bin, "simulate", "--experiment", "calibration", "--seed", "2",
                "--out", other]).returncode == 0
    candidates = other / "session" / "samples.csv"
    out = tmp_path / "next.csv"
    r = run([mocomp_bin, "calibrate", "--session", tmp_path / "session", "--out", tmp_path / "c.yaml",
             "--suggest", "3", "--candidates", candidates, "--suggest-out", out])
    assert r.returncode == 0, r.stderr
    assert "next poses (D-optimal" in r.stdout
    rows = out.read_text().splitlines()
    assert rows[0] == "sample,q1,q2,q3,q4,q5,q6,q7" and len(rows) == 4
    given = {tuple(round(float(v), 9) for v in line.split(",")[1:])
             for line in candidates.read_text().splitlines()[1:]}
    for line in rows[1:]:
        assert tuple(round(float(v), 9) for v in line.split(",")[1:]) in given
    # Sampled candidates, and a malformed candidates file named with its line.
    r = run([mocomp_bin, "calibrate", "--session", tmp_path / "session", "--out", tmp_path / "c.yaml",
             "--suggest", "2", "--sample-candidates", "200"])
    assert r.returncode == 0, r.stderr
    assert "200 sampled in the session's joint range" in r.stdout
    bad = tmp_path / "bad.csv"
    bad.write_text("sample,q1,q2,q3,q4,q5,q6,q7\n0,1,2,3,4,5,6,nan\n")
    r = run([mocomp_bin, "calibrate", "--session", tmp_path / "session", "--out", tmp_path / "c.yaml",
             "--suggest", "2", "--candidates", bad])
    assert r.returncode == 2 and f"{bad}:2:" in r.stderr


def test_malformed_samples_file_names_file_and_line(mocomp_bin, tmp_path):
    assert run([mocomp_bin, "simulate", "--experiment", "calibration", "--out", tmp_path]).returncode == 0
    samples = tmp_path / "session" / "samples.csv"
    lines = samples.read_text().splitlines()
    lines[3] = "2,0.1,0.2"
    samples.write_text("\n".join(lines) + "\n")
    r = run([mocomp_bin, "calibrate", "--session", tmp_path / "session", "--out", tmp_path / "x.yaml"])
    assert r.returncode == 2
    assert f"{samples}:4: 8 columns expected, 3 found" in r.stderr


def test_pose_streams_with_a_time_offset_eth(mocomp_bin, shared_dir, tmp_path):
    eth = shared_dir / "data" / "real" / "handeye_eth_asl" / "robot_arm_w_color_camera_real"
    if not eth.is_dir():
        pytest.skip(f"{eth} not found: the ETH hand-eye run is not done")
    out = tmp_path / "eth.yaml"
    r = run([mocomp_bin, "calibrate", "--a-poses", eth / "robot_arm_complete_bag_color_and_ir_target_ir.csv",
             "--b-poses", eth / "robot_arm_complete_bag_color_and_ir_base_link_sr300_hinge.csv",
             "--invert-a", "--invert-b", "--time-offset", "--compare-opencv", "--out", out])
    assert r.returncode == 0, r.stderr
    assert "opencv shah" in r.stdout
    res = yaml.safe_load(out.read_text())
    # Measured -16.6 +- 0.3 ms; the arm's stream lags the camera's.
    assert -0.025 < res["time_offset_s"] < -0.010
    assert res["sigma_time_offset_s"] < 1e-3
    # Over 10 time windows the offset scatters more than the curvature says (0.71 against
    # 0.34 ms): consecutive pairs of the streams are not independent.
    assert len(res["window_time_offsets_s"]) == 10
    assert res["sigma_time_offset_s"] < res["sigma_time_offset_windows_s"] < 3e-3
    assert "time windows" in r.stdout
    assert res["residual_rms_mm"] < 4.0
    assert res["warnings"] == []  # the arm turned about every axis
    assert res["b_rotations"]["weakest_rms_deg"] > 5.0
    assert 0.0 < max(res["sigma_X"]["translation_mm"]) < 1.0


def test_tabb_pose_pairs_from_the_command(mocomp_bin, shared_dir, tmp_path):
    tabb = shared_dir / "data" / "real" / "rwhe_tabb_opencv"
    if not tabb.is_dir():
        pytest.skip(f"{tabb} not found: the Tabb run is not done")
    r = run([mocomp_bin, "calibrate", "--tabb", tabb, "--out", tmp_path / "t.yaml"])
    assert r.returncode == 0, r.stderr
    res = yaml.safe_load((tmp_path / "t.yaml").read_text())
    assert 76 in res["outlier_pairs"]  # the pose its authors call a genuine outlier
    assert res["residual_rms_mm"] < 18.5  # the authors' reference solution fits to 18.5 mm
    # The camera hardly rolls about its optical axis in this data set: said, with the axis.
    assert any("A poses (--a-poses): hardly any rotation about their own z axis" in w
               for w in res["warnings"]), res["warnings"]
    assert "WARNING: the A poses" in r.stdout
    # Its X to some 10 mm (the reference lies 46 mm away: another error is minimised).
    assert 3.0 < max(res["sigma_X"]["translation_mm"]) < 20.0
    # The least determined direction is at least as uncertain as the worst axis, and printed.
    xt = res["X_translation"]
    assert xt["weakest_sigma_mm"] >= max(res["sigma_X"]["translation_mm"]) - 1e-6
    assert abs(sum(c * c for c in xt["weakest_direction"]) - 1.0) < 1e-6
    assert "X's translation least determined along" in r.stdout and res["condition_number"] > 1.0
    # Held-out pairs (5 contiguous folds) are predicted worse than the fitted ones: 16.4 mm.
    assert res["residual_rms_mm"] < res["held_out"]["rms_mm"] < 25.0


def test_calibrate_needs_one_input(mocomp_bin, tmp_path):
    r = run([mocomp_bin, "calibrate", "--out", tmp_path / "x.yaml"])
    assert r.returncode == 2 and "--session DIR, --tabb DIR, --target-session DIR, or --a-poses" in r.stderr


def test_pose_streams_with_repeated_time_stamps_are_merged_and_counted(mocomp_bin, tmp_path):
    """A pose stream printed at 10 ms resolution (Vicon CSVs) repeats the previous row's time
    stamp now and then; those rows are data: merged into one pose at that stamp, and counted."""
    import numpy as np
    import yaml

    from mocomp import core

    X = core.ExpSe3(np.array([0.05, 0.0, 0.1, 0.1, 0.2, -0.3]))
    Z = core.ExpSe3(np.array([0.3, 0.4, 1.2, 1.0, -0.5, 0.2]))
    t = np.arange(0.0, 20.0, 0.01)
    rows_a, rows_b = [], []
    for k, tk in enumerate(t):
        B = core.ExpSe3(np.array([0.1 * np.sin(0.7 * tk), 0.08 * np.cos(0.5 * tk), 0.05 * np.sin(1.1 * tk),
                                  0.6 * np.sin(0.9 * tk), 0.5 * np.cos(0.6 * tk), 0.4 * np.sin(1.3 * tk)]))
        A = Z @ B @ np.linalg.inv(X)
        for T, rows, stamp in ((A, rows_a, tk), (B, rows_b, tk - 0.01 if k % 17 == 5 else tk)):
            q = core.QuaternionFromRotation(T[:3, :3]) if hasattr(core, "QuaternionFromRotation") else None
            if q is None:  # x, y, z, w from the rotation matrix
                R = T[:3, :3]
                w = np.sqrt(max(1e-12, 1 + R[0, 0] + R[1, 1] + R[2, 2])) / 2
                q = [(R[2, 1] - R[1, 2]) / (4 * w), (R[0, 2] - R[2, 0]) / (4 * w), (R[1, 0] - R[0, 1]) / (4 * w), w]
            rows.append(f"{stamp:.2f}," + ",".join(f"{v:.9f}" for v in (*T[:3, 3], *q)))
    (tmp_path / "a.csv").write_text("t,x,y,z,qx,qy,qz,qw\n" + "\n".join(rows_a) + "\n")
    (tmp_path / "b.csv").write_text("t,x,y,z,qx,qy,qz,qw\n" + "\n".join(rows_b) + "\n")
    r = run([mocomp_bin, "calibrate", "--a-poses", tmp_path / "a.csv", "--b-poses", tmp_path / "b.csv",
             "--out", tmp_path / "r.yaml"])
    assert r.returncode == 0, r.stderr
    repeats = sum(1 for k in range(len(t)) if k % 17 == 5 and k > 0)
    assert f"{repeats} rows with the previous row's time stamp merged" in r.stdout
    result = yaml.safe_load((tmp_path / "r.yaml").read_text())
    assert result["streams"]["b_repeated_stamps_merged"] == repeats
    assert result["streams"]["a_repeated_stamps_merged"] == 0
    # The merged rows are within one resolution step: the fit stays at the millimetre level.
    assert result["residual_rms_mm"] < 5.0
