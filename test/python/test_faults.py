"""Faults in the closed loop (issue 20): each scenario of config/scenarios/faults, one seed.
The figures over three seeds are in docs/faults.md (scripts/docs/fault_table.py)."""
import json

import pytest

from conftest import ROOT, run

FAULTS = sorted((ROOT / "config" / "scenarios" / "faults").glob("*.yaml"))
# Faults the supervisor must hold for: the estimate's time is not to be trusted.
MUST_HOLD = {"imu_dropout_500ms", "imu_clock_jump_plus", "imu_clock_jump_minus"}
# Faults the filter takes as they come, without a counter moving during them.
ABSORBED = {"imu_dropout_50ms", "ots_late"}


@pytest.mark.parametrize("scenario", FAULTS, ids=[f.stem for f in FAULTS])
def test_fault_is_detected_or_absorbed_and_tracking_recovers(mocomp_bin, tmp_path, scenario):
    r = run([mocomp_bin, "simulate", "--scenario", scenario, "--no-plots", "--out", tmp_path])
    assert r.returncode == 0, r.stderr
    s = json.loads((tmp_path / "summary.json").read_text())
    fault = s["faults"][0]
    for mode in ("paper", "predictive"):
        # The command never leaves the supervisor's bounds (to the rounding of the differences).
        assert s[mode]["max_command_speed_mps"] <= 0.5 * (1 + 1e-9)
        assert s[mode]["max_command_accel_mps2"] <= 5.0 * (1 + 1e-9)
        assert s[mode]["covariance_ok"] == 1
    p = s["predictive"]
    if scenario.stem in MUST_HOLD:
        assert p["hold_time_s"] > 0.0
    else:
        assert p["hold_time_s"] == 0.0, "a hold the fault does not call for"
    if scenario.stem in ABSORBED:
        assert p["tool_error_mm"]["max"] < 2.0  # no-fault run: 1.16 mm
    else:
        assert p["fault_detected_after_s"] is not None
        assert p["fault_detected_after_s"] <= fault["duration_s"] + 0.1
    # Tracking recovers: the error of the last 0.5 s is the no-fault run's (0.69 mm).
    assert p["final_error_mm"] < 1.0
