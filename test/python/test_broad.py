"""Latency compensation on real, fast motion: BROAD trial 15 (shared/data/real/broad)."""
import os
import sys

import numpy as np
import pytest

from conftest import ROOT, run
from mocomp import broad, core

TRIAL = "15_undisturbed_fast_translation_A.hdf5"


@pytest.fixture(scope="module")
def trial(shared_dir):
    path = shared_dir / "data" / "real" / "broad" / TRIAL
    if not path.is_file():
        pytest.skip(f"{path} not found: the BROAD runs are not done")
    pytest.importorskip("h5py", reason="h5py (requirements.txt) is needed to read BROAD")
    return path


def test_a_trial_becomes_a_late_60_hz_tracker_and_an_undelayed_truth(trial, tmp_path):
    s = broad.read_broad(trial)
    # 183.9 s at 285.7 Hz; frames every 1/60 s except where OptiTrack lost the body (86 rows).
    assert len(s.imu) == 52556
    assert 11000 < s.num_frames <= int(183.9 * 60) + 1
    t_rx = s.ots[::3, 0]
    assert np.median(np.diff(t_rx)) == pytest.approx(1 / 60, abs=2e-3)
    # The truth covers the movement phase (40.5-146.3 s) only, at the IMU's rate.
    assert s.truth_t_s[0] == pytest.approx(40.5, abs=0.1)
    assert s.truth_t_s[-1] == pytest.approx(146.3, abs=0.1)
    r = run([sys.executable, "-m", "mocomp.broad", "--in", trial, "--out", tmp_path / "s"],
            env={**os.environ, "PYTHONPATH": str(ROOT / "python")})
    assert r.returncode == 0, r.stderr
    assert (tmp_path / "s" / "truth" / "target.tum").is_file()


def test_calibrated_filter_compensates_the_latency_of_fast_motion(trial):
    s = broad.read_broad(trial)
    cal, result, clock_offset_s = broad.calibrate(s)
    figures = {}
    for name, session, mode in (("broad", s, "tight"), ("tight", cal, "tight"),
                                ("received", cal, "ots-only")):
        est = core.ReplayTracking(session, mode)
        ev = core.EvaluateTracking(session, est, startup_s=0.0)
        figures[name] = {**ev["outside_blackout"], "lag_ms": ev["lag_ms"],
                         "restarts": est.counters["reacquisitions"]}
    tight, received = figures["tight"], figures["received"]
    # Measured 0.48 mm RMS, 2.5 mm max, 0.23 deg, no lag, over 106 s at up to 3.8 m/s; the
    # poses as received 62 mm RMS with their 33 ms lag; with BROAD's own setup (the IMU taken to
    # be at O, the clocks equal) 1.26 mm.
    assert tight["rms_mm"] < 1.0 and tight["max_mm"] < 5.0 and tight["rms_deg"] < 0.5
    assert abs(tight["lag_ms"]) <= 1.0 and tight["restarts"] == 0
    assert tight["rms_mm"] < 0.02 * received["rms_mm"] and received["lag_ms"] > 25.0
    assert tight["rms_mm"] < 0.6 * figures["broad"]["rms_mm"]
    # The calibration finds the IMU about 1 cm from O and the clocks a few ms apart.
    assert 1e3 * np.linalg.norm(result["O_T_U"][:3, 3]) < 30.0
    assert 0.0 < 1e3 * clock_offset_s < 10.0


def test_a_file_that_is_not_a_trial_is_an_error_naming_it(tmp_path):
    pytest.importorskip("h5py", reason="h5py (requirements.txt) is needed to read BROAD")
    bad = tmp_path / "bad.hdf5"
    bad.write_text("not hdf5\n")
    with pytest.raises(ValueError, match="bad.hdf5: not a BROAD trial"):
        broad.read_broad(bad)
    r = run([sys.executable, "-m", "mocomp.broad", "--in", bad, "--out", tmp_path / "s"],
            env={**os.environ, "PYTHONPATH": str(ROOT / "python")})
    assert r.returncode == 2 and "bad.hdf5: not a BROAD trial" in r.stderr
