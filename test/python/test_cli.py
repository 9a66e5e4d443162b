"""End-to-end tests of the `mocomp` command."""
import json

import pytest

from conftest import ROOT, run


def test_task_space_experiment_writes_the_contract_files(mocomp_bin, shared_dir, tmp_path):
    out = tmp_path / "run"
    r = run([mocomp_bin, "simulate", "--experiment", "task-space", "--seed", "3", "--out", out])
    assert r.returncode == 0, r.stderr
    assert "steady error mm" in r.stdout and "fast  observer" in r.stdout
    c = run(["python3", shared_dir / "tools" / "check_contracts.py", "summary",
             out / "summary.json", "task-space"])
    assert c.returncode == 0, c.stdout
    s = json.loads((out / "summary.json").read_text())
    # The figures the issue asks for, on this seed.
    assert 0.5 < s["fast"]["no_observer"]["steady_error_mm"] < 2.0
    assert s["fast"]["observer"]["steady_error_mm"] < 0.05
    assert s["fast"]["observer"]["settle_time_s"] < 0.3
    for name in ("slow_observer.csv", "fast_no_observer.csv", "fig4_task_space.png",
                 "fig5_fast_errors.png", "fig5_slow_errors.png"):
        assert (out / name).stat().st_size > 0, name
    # Python's run and summary.json come from one description of a run's figures.
    from mocomp import sim
    py_run = sim.RunTaskSpaceMove(speed_mps=0.1, use_observer=True, seed=3)
    figures = {k: v for k, v in py_run.items() if k not in ("t_s", "error_m", "error_rad")}
    cli = s["per_seed"][0]["fast"]["observer"]
    assert set(figures) == set(cli)
    for key, value in figures.items():
        assert value == pytest.approx(cli[key], rel=1e-9), key


def test_main_job_runs_both_modes_and_writes_the_contract_files(mocomp_bin, shared_dir, tmp_path):
    out = tmp_path / "results"
    r = run([mocomp_bin, "simulate", "--out", out])
    assert r.returncode == 0, r.stderr
    assert "paper " in r.stdout and "predictive " in r.stdout
    c = run(["python3", shared_dir / "tools" / "check_contracts.py", "summary",
             out / "summary.json", "motion-comp"])
    assert c.returncode == 0, c.stdout
    s = json.loads((out / "summary.json").read_text())
    # The paper's order of magnitude in paper mode, and predictive mode clearly better.
    assert s["paper"]["tool_error_mm"]["max"] < 5.0
    assert s["paper"]["tool_error_deg"]["max"] < 1.0
    assert s["predictive"]["tool_error_mm"]["rms"] < s["paper"]["tool_error_mm"]["rms"]
    assert s["predictive"]["tool_error_deg"]["max"] < 0.3
    assert 50 <= s["paper"]["motion_range_mm"] <= 200
    # The settings that produced the figures are part of the summary.
    assert s["compensator"]["adaptive_velocity_gain"] == 0.95
    assert s["compensator"]["respiratory_prediction"] is False  # the main job's is off
    assert "mode" not in s["compensator"]  # both modes ran
    assert s["observer"]["lowpass_poles"] == 2
    for name in ("paper.csv", "predictive.csv", "fig6_paper.png", "fig6_predictive.png"):
        assert (out / name).stat().st_size > 0, name


def test_config_round_trips_through_the_command(mocomp_bin, tmp_path):
    r = run([mocomp_bin, "config"])
    assert r.returncode == 0, r.stderr
    f = tmp_path / "c.yaml"
    f.write_text(r.stdout)
    again = run([mocomp_bin, "config", "--config", f])
    assert again.returncode == 0 and again.stdout == r.stdout


def test_malformed_config_names_file_and_line_and_exits_2(mocomp_bin, tmp_path):
    f = tmp_path / "bad.yaml"
    f.write_text("observer:\n  cutoff_hz: 0.5\n  cutof_hz: 2\n")
    r = run([mocomp_bin, "simulate", "--config", f, "--out", tmp_path / "o", "--no-plots"])
    assert r.returncode == 2
    assert f"{f}:3: unknown key 'cutof_hz'" in r.stderr
    f.write_text("ots: {latency_s: .nan}\n")
    r = run([mocomp_bin, "simulate", "--config", f, "--out", tmp_path / "o", "--no-plots"])
    assert r.returncode == 2 and "finite" in r.stderr


def test_unknown_experiment_is_refused(mocomp_bin, tmp_path):
    r = run([mocomp_bin, "simulate", "--experiment", "nope", "--out", tmp_path])
    assert r.returncode == 2


@pytest.mark.parametrize("experiment,option,says", [
    ("calibration", ["--seeds", "3"], "--seeds is not read by --experiment calibration"),
    ("tracking", ["--scenario", ROOT / "config" / "scenarios" / "fast.yaml"], "--scenario is for"),
    ("task-space", ["--snap-density", "2"], "--snap-density, --motion-bank and"),
    ("task-space", ["--motion-bank", "jerk-state:3"], "--motion-bank and --process-noise"),
    ("calibration", ["--process-noise-time-constant", "0.05"],
     "--process-noise-time-constant are for --experiment motion-comp and tracking"),
    ("calibration", ["--ots-latency", "0.01"], "--ots-latency is not read by --experiment calib"),
    ("task-space", ["--accel-noise-density", "0.002"], "--accel-noise-density is for"),
])
def test_an_option_the_experiment_does_not_read_is_refused(mocomp_bin, tmp_path, experiment,
                                                           option, says):
    """Never a run that silently ignores what it was asked."""
    r = run([mocomp_bin, "simulate", "--experiment", experiment, *option, "--out", tmp_path])
    assert r.returncode == 2 and says in r.stderr, r.stderr


@pytest.mark.parametrize("args,says", [
    (["evaluate", "--session", "s", "--estimate", "e.tum", "--window", "1"],
     "--window requires --cross-check"),
    (["evaluate", "--session", "s", "--estimate", "e.tum", "--mode", "loose"],
     "--mode requires --hidden-markers"),
    (["evaluate", "--session", "s", "--cross-check", "--hide-every", "2"],
     "--hide-every requires --hidden-markers"),
    (["smooth", "--session", "s", "--out", "s.tum", "--solve-every", "0.5"],
     "--solve-every requires --window"),
    (["calibrate", "--target-session", "t", "--holdout", "0.2", "--out", "c.yaml"],
     "--holdout requires --session"),
    (["calibrate", "--unknown-geometry", "--out", "c.yaml"],
     "--unknown-geometry requires --target-session"),
    (["calibrate", "--tabb", "t", "--invert-a", "--out", "c.yaml"], "--invert-a requires --a-poses"),
])
def test_an_option_without_the_one_it_qualifies_is_refused(mocomp_bin, tmp_path, args, says):
    """Refused while parsing, before any file is read (the paths here do not exist)."""
    r = run([mocomp_bin, *args], cwd=tmp_path)
    assert r.returncode == 2 and says in r.stderr, r.stderr


def test_plots_are_made_without_a_shell_whatever_the_folder_is_called(mocomp_bin, tmp_path):
    # Quotes, a command separator, `$`, spaces and non-ASCII: a shell would run `touch injected`.
    out = tmp_path / 'x"; touch injected; " $HOME ü'
    r = run([mocomp_bin, "simulate", "--experiment", "task-space", "--out", out], cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert "plots not written" not in r.stderr
    assert (out / "fig4_task_space.png").stat().st_size > 0
    assert not (tmp_path / "injected").exists()


@pytest.mark.parametrize("latency_s", [0.0, 0.3, 1.0])
def test_every_experiment_runs_with_an_ots_latency_from_0_to_1_s(mocomp_bin, tmp_path, latency_s):
    """The latency is set once; every buffer that must span it follows (EKF, observer)."""
    lat = ["--ots-latency", str(latency_s), "--no-plots"]
    out = {e: tmp_path / e for e in ("task-space", "tracking", "motion-comp")}
    for e, d in out.items():
        r = run([mocomp_bin, "simulate", "--experiment", e, *lat, "--out", d])
        assert r.returncode == 0, (e, r.stderr)
    # The observer's history spans the latency: frames are matched, the error converges.
    ts = json.loads((out["task-space"] / "summary.json").read_text())
    assert ts["fast"]["observer"]["steady_error_mm"] < 0.05
    # The EKF's buffer spans it: every frame is fused at its time, the filter stays consistent
    # and beats the OTS alone.
    tr = json.loads((out["tracking"] / "summary.json").read_text())
    assert tr["tight"]["nees_in_bounds"] >= 0.9
    assert tr["tight"]["rms_mm"] < tr["ots-only"]["rms_mm"]
    # The compensator: within its bounds at any latency; with a long prediction the target is
    # too uncertain (sigma > 2 mm) and the supervisor holds the robot instead of following.
    mc = json.loads((out["motion-comp"] / "summary.json").read_text())
    for mode in ("paper", "predictive"):
        assert mc[mode]["max_command_speed_mps"] <= 0.5
        assert mc[mode]["max_command_accel_mps2"] <= 5.0 + 1e-9
    if latency_s == 0.0:
        assert mc["predictive"]["hold_time_s"] == 0.0
        assert mc["predictive"]["tool_error_mm"]["rms"] < mc["paper"]["tool_error_mm"]["rms"]
    else:
        assert mc["predictive"]["hold_time_s"] > 25.0  # of the 30 s
