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


def test_calibrate_from_the_folder_with_holdout(mocomp_bin, tmp_path):
    assert run([mocomp_bin, "simulate", "--experiment", "calibration", "--out", tmp_path]).returncode == 0
    out = tmp_path / "again.yaml"
    r = run([mocomp_bin, "calibrate", "--session", tmp_path / "session", "--out", out,
             "--holdout", "0.25", "--compare-opencv"])
    assert r.returncode == 0, r.stderr
    assert "opencv shah" in r.stdout and "held-out samples" in r.stdout
    res = yaml.safe_load(out.read_text())
    assert res["converged"] is True
    assert res["residual_rms_mm"] < 0.5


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
    assert res["residual_rms_mm"] < 4.0


def test_tabb_pose_pairs_from_the_command(mocomp_bin, shared_dir, tmp_path):
    tabb = shared_dir / "data" / "real" / "rwhe_tabb_opencv"
    if not tabb.is_dir():
        pytest.skip(f"{tabb} not found: the Tabb run is not done")
    r = run([mocomp_bin, "calibrate", "--tabb", tabb, "--out", tmp_path / "t.yaml"])
    assert r.returncode == 0, r.stderr
    res = yaml.safe_load((tmp_path / "t.yaml").read_text())
    assert 76 in res["outlier_pairs"]  # the pose its authors call a genuine outlier
    assert res["residual_rms_mm"] < 18.5  # the authors' reference solution fits to 18.5 mm


def test_calibrate_needs_one_input(mocomp_bin, tmp_path):
    r = run([mocomp_bin, "calibrate", "--out", tmp_path / "x.yaml"])
    assert r.returncode == 2 and "--session DIR, --tabb DIR, --target-session DIR, or --a-poses" in r.stderr
