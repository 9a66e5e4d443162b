"""The EKF on real data: EuRoC V2_03 (shared/data/real), converted, estimated, evaluated."""
import json

import pytest

from conftest import run


def test_euroc_end_to_end(mocomp_bin, shared_dir, tmp_path):
    euroc = shared_dir / "data" / "real" / "euroc_v2_03_difficult"
    if not euroc.is_dir():
        pytest.skip(f"{euroc} not found: the EuRoC run is not done")
    session = tmp_path / "session"
    r = run([mocomp_bin, "convert", "euroc", "--in", euroc, "--out", session])
    assert r.returncode == 0, r.stderr
    assert "Vicon time offset 0.18" in r.stdout
    check = shared_dir / "tools" / "check_contracts.py"
    assert run(["python3", check, "session", session]).returncode == 0
    assert run([mocomp_bin, "estimate", "--session", session, "--out", tmp_path / "t.tum"]).returncode == 0
    assert run([mocomp_bin, "estimate", "--session", session, "--out", tmp_path / "o.tum",
                "--mode", "ots-only"]).returncode == 0
    for name in ("t", "o"):
        r = run([mocomp_bin, "evaluate", "--session", session, "--estimate", tmp_path / f"{name}.tum",
                 "--out", tmp_path / name, "--no-plots"])
        assert r.returncode == 0, r.stderr
    tight = json.loads((tmp_path / "t" / "evaluation.json").read_text())["outside_blackout"]
    ots = json.loads((tmp_path / "o" / "evaluation.json").read_text())["outside_blackout"]
    # Measured 8.4 mm / 0.51 deg RMS (the Vicon alone: 4.3 mm / 0.69 deg) against EuRoC's own
    # batch ground truth: the filter stays on the trajectory for the whole 117 s.
    assert tight["rms_mm"] < 12.0 and tight["max_mm"] < 40.0
    assert tight["rms_deg"] < ots["rms_deg"]


def test_euroc_smoother_and_cross_check(mocomp_bin, shared_dir, tmp_path):
    euroc = shared_dir / "data" / "real" / "euroc_v2_03_difficult"
    if not euroc.is_dir():
        pytest.skip(f"{euroc} not found: the EuRoC smoother run is not done")
    session = tmp_path / "session"
    assert run([mocomp_bin, "convert", "euroc", "--in", euroc, "--out", session]).returncode == 0
    for name in ("t", "s"):
        cmd = ["smooth", "--batch"] if name == "s" else ["estimate"]
        r = run([mocomp_bin, *cmd, "--session", session, "--out", tmp_path / f"{name}.tum"])
        assert r.returncode == 0, r.stderr
        r = run([mocomp_bin, "evaluate", "--session", session, "--estimate", tmp_path / f"{name}.tum",
                 "--out", tmp_path / name, "--no-plots"])
        assert r.returncode == 0, r.stderr
    ekf = json.loads((tmp_path / "t" / "evaluation.json").read_text())["outside_blackout"]
    smoothed = json.loads((tmp_path / "s" / "evaluation.json").read_text())["outside_blackout"]
    # Measured: smoother 8.2 mm / 0.39 deg, EKF 8.4 mm / 0.51 deg against EuRoC's ground truth
    # (itself a batch estimate of the same data, with the Vicon 4.3 mm away). The smoother must
    # follow the whole 117 s and be better in orientation.
    assert smoothed["rms_mm"] < 12.0 and smoothed["max_mm"] < 40.0
    assert smoothed["rms_deg"] < ekf["rms_deg"]
