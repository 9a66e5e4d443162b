"""End-to-end: simulate a calibration session, calibrate it from the folder."""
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
