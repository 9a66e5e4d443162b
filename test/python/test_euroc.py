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
    figures = json.loads((out / "evaluation.json").read_text())["outside_blackout"]
    counters = out / "e_counters.csv"
    if counters.exists():  # filters write their counters (the smoother does not)
        names, values = counters.read_text().split()
        figures["counters"] = dict(zip(names.split(","), map(int, values.split(","))))
    return figures


@pytest.fixture(scope="module")
def euroc_ekf(mocomp_bin, euroc, tmp_path_factory):
    """The tight EKF's errors on the converted session (shared by the tests below)."""
    session, _ = euroc
    return estimate_and_evaluate(mocomp_bin, session, tmp_path_factory.mktemp("ekf"), ["estimate"])


def test_euroc_end_to_end(mocomp_bin, shared_dir, euroc, euroc_ekf, tmp_path):
    session, converted = euroc
    assert converted.returncode == 0, converted.stderr
    # The Vicon origin stands still in the ground truth's IMU frame to 1.9 mm RMS at 0.1925 s.
    assert "Vicon time offset 0.192" in converted.stdout
    check = shared_dir / "tools" / "check_contracts.py"
    assert run(["python3", check, "session", session]).returncode == 0
    tight = euroc_ekf
    ots = estimate_and_evaluate(mocomp_bin, session, tmp_path, ["estimate", "--mode", "ots-only"])
    # Measured 2.1 mm / 0.34 deg RMS, max 9.3 mm, against EuRoC's own batch ground truth; the
    # Vicon alone, held between its 100 Hz poses, 6.1 mm / 0.50 deg. With the Vicon stamps 10 ms
    # off (the alignment before) the EKF had 8.4 mm and restarted twice.
    assert tight["rms_mm"] < 3.0 and tight["max_mm"] < 14.0
    assert tight["rms_mm"] < 0.5 * ots["rms_mm"] and tight["rms_deg"] < ots["rms_deg"]
    assert tight["counters"]["reacquisitions"] == 0, tight["counters"]


def test_euroc_smoother_follows_and_beats_the_ekf(mocomp_bin, euroc, euroc_ekf, tmp_path):
    session, converted = euroc
    assert converted.returncode == 0, converted.stderr
    ekf = euroc_ekf
    smoothed = estimate_and_evaluate(mocomp_bin, session, tmp_path, ["smooth", "--batch"])
    # Measured: smoother 1.8 mm / 0.27 deg, EKF 2.1 mm / 0.34 deg against EuRoC's ground truth
    # (itself a batch estimate of the same data). The smoother, which also sees the future
    # measurements, must follow the whole 117 s and beat the EKF in both.
    assert smoothed["rms_mm"] < 3.0 and smoothed["max_mm"] < 14.0
    assert smoothed["rms_mm"] < ekf["rms_mm"] and smoothed["rms_deg"] < ekf["rms_deg"]
