"""The EKF on real data: EuRoC V2_03 (shared/data/real), converted, estimated, evaluated."""
import json

import pytest

from conftest import run


@pytest.fixture(scope="module")
def euroc(mocomp_bin, shared_dir, tmp_path_factory):
    """The EuRoC folder converted once into a session, and the converter's output."""
    folder = shared_dir / "data" / "real" / "euroc_v2_03_difficult"
    if not folder.is_dir():
        pytest.skip(f"{folder} not found: the EuRoC runs are not done")
    session = tmp_path_factory.mktemp("euroc") / "session"
    return session, run([mocomp_bin, "convert", "euroc", "--in", folder, "--out", session])


def estimate_and_evaluate(mocomp_bin, session, out, command):
    """Runs `mocomp COMMAND` on the session, evaluates it; returns the figures outside blackouts."""
    r = run([mocomp_bin, *command, "--session", session, "--out", out / "e.tum"])
    assert r.returncode == 0, r.stderr
    r = run([mocomp_bin, "evaluate", "--session", session, "--estimate", out / "e.tum",
             "--out", out, "--no-plots"])
    assert r.returncode == 0, r.stderr
    return json.loads((out / "evaluation.json").read_text())["outside_blackout"]


@pytest.fixture(scope="module")
def euroc_ekf(mocomp_bin, euroc, tmp_path_factory):
    """The tight EKF's errors on the converted session (shared by the tests below)."""
    session, _ = euroc
    return estimate_and_evaluate(mocomp_bin, session, tmp_path_factory.mktemp("ekf"), ["estimate"])


def test_euroc_end_to_end(mocomp_bin, shared_dir, euroc, euroc_ekf, tmp_path):
    session, converted = euroc
    assert converted.returncode == 0, converted.stderr
    assert "Vicon time offset 0.18" in converted.stdout
    check = shared_dir / "tools" / "check_contracts.py"
    assert run(["python3", check, "session", session]).returncode == 0
    tight = euroc_ekf
    ots = estimate_and_evaluate(mocomp_bin, session, tmp_path, ["estimate", "--mode", "ots-only"])
    # Measured 8.4 mm / 0.51 deg RMS (the Vicon alone: 4.3 mm / 0.69 deg) against EuRoC's own
    # batch ground truth: the filter stays on the trajectory for the whole 117 s.
    assert tight["rms_mm"] < 12.0 and tight["max_mm"] < 40.0
    assert tight["rms_deg"] < ots["rms_deg"]


def test_euroc_smoother_follows_and_beats_the_ekf_in_orientation(mocomp_bin, euroc, euroc_ekf, tmp_path):
    session, converted = euroc
    assert converted.returncode == 0, converted.stderr
    ekf = euroc_ekf
    smoothed = estimate_and_evaluate(mocomp_bin, session, tmp_path, ["smooth", "--batch"])
    # Measured: smoother 8.2 mm / 0.39 deg, EKF 8.4 mm / 0.51 deg against EuRoC's ground truth
    # (itself a batch estimate of the same data, with the Vicon 4.3 mm away). The smoother must
    # follow the whole 117 s and be better in orientation.
    assert smoothed["rms_mm"] < 12.0 and smoothed["max_mm"] < 40.0
    assert smoothed["rms_deg"] < ekf["rms_deg"]
