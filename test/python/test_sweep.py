"""mocomp.sweep on a Dask LocalCluster: its rows are `mocomp simulate`'s for the same cells, an
interrupted sweep resumes, and a failed run is recorded with its error."""
import json
import os
import sys

import pytest

from conftest import ROOT, run

pytest.importorskip("dask.distributed", reason="dask[distributed] (requirements.txt) runs sweeps")
pytest.importorskip("pyarrow", reason="pyarrow (requirements.txt) writes the sweep's Parquet")
from mocomp import sweep  # noqa: E402
from mocomp.sweep import plot  # noqa: E402

FIGURES = ["tool_error_mm.rms", "tool_error_mm.max", "tool_error_deg.max", "ots_error_mm.max",
           "estimate_error_mm.rms", "hold_time_s", "holds", "max_command_accel_mps2"]


@pytest.fixture
def short(tmp_path):
    scenario = tmp_path / "short.yaml"
    scenario.write_text("description: short\nscenario:\n  duration_s: 2\n")
    return scenario


def test_a_four_cell_sweep_gives_the_rows_of_mocomp_simulate(mocomp_bin, tmp_path, short):
    grid = tmp_path / "grid.yaml"
    grid.write_text("scenarios: [short.yaml]\n"
                    "parameters: {accel_noise_density: [0.01, 0.04]}\n"
                    "modes: [paper, predictive]\nseeds: [2]\n")
    out = tmp_path / "out"
    table = sweep.run_sweep(grid, out, workers=2, progress=False)
    assert len(table) == 4 and (table["error"] == "").all()
    for density in (0.01, 0.04):
        d = tmp_path / f"simulate_{density}"
        r = run([mocomp_bin, "simulate", "--scenario", short, "--seed", "2",
                 "--accel-noise-density", density, "--no-plots", "--out", d])
        assert r.returncode == 0, r.stderr
        per_seed = json.loads((d / "summary.json").read_text())["per_seed"][0]
        for mode in ("paper", "predictive"):
            row = table[(table["mode"] == mode) & (table["accel_noise_density"] == density)]
            assert len(row) == 1
            for key in FIGURES:
                expected = per_seed[mode]
                for k in key.split("."):
                    expected = expected[k]
                # The same code in the command and in the extension: the same numbers.
                assert row.iloc[0][key] == pytest.approx(expected, rel=1e-9, abs=1e-12), key
    # The two densities differ (the parameter reached the run).
    p = table[table["mode"] == "predictive"].set_index("accel_noise_density")
    assert p.loc[0.01, "tool_error_mm.rms"] != p.loc[0.04, "tool_error_mm.rms"]

    # Resumed: nothing is run again, the table is the same.
    parts = {f: f.stat().st_mtime_ns for f in (out / "runs").glob("*.parquet")}
    again = sweep.run_sweep(grid, out, workers=1, progress=False)
    assert {f: f.stat().st_mtime_ns for f in (out / "runs").glob("*.parquet")} == parts
    assert again.equals(table)
    written = plot.plot_sweep(out)
    assert (out / "sweep_accel_noise_density.png").stat().st_size > 10000
    assert written[-1].name == "best_settings.md" and "| predictive | 0.01 |" in written[-1].read_text()


def test_a_failed_run_is_recorded_with_its_error_and_the_others_land(tmp_path, short):
    grid = tmp_path / "grid.yaml"
    grid.write_text("scenarios: [short.yaml]\n"
                    "parameters: {acceleration_model: [jerk-state, no-such-model]}\n"
                    "modes: [predictive]\nseeds: [1]\n")
    out = tmp_path / "out"
    r = run([sys.executable, "-m", "mocomp.sweep", grid, "--out", out, "--workers", "1",
             "--no-plots"], cwd=tmp_path, env={**os.environ, "PYTHONPATH": str(ROOT / "python")})
    assert r.returncode == 1, r.stderr
    assert "2 runs" in r.stdout and "1 failed" in r.stdout, r.stdout
    import pandas as pd

    table = pd.read_parquet(out / "runs.parquet")
    bad = table[table["acceleration_model"] == "no-such-model"].iloc[0]
    assert "unknown acceleration model 'no-such-model'" in bad["error"]
    good = table[table["acceleration_model"] == "jerk-state"].iloc[0]
    assert good["error"] == "" and good["tool_error_mm.rms"] > 0
    assert len(list((out / "failures").glob("*.json"))) == 1


def test_a_bad_grid_names_the_file_and_the_problem(tmp_path, short):
    grid = tmp_path / "grid.yaml"
    grid.write_text("scenarios: [short.yaml]\nparameters: {accel_noise: [1]}\n")
    with pytest.raises(ValueError, match="grid.yaml: parameters: 'accel_noise' is neither"):
        sweep.read_grid(grid)
    grid.write_text("scenarios: [short.yaml]\nparameters: {compensator.no_such_key: [1]}\n")
    with pytest.raises(ValueError, match=r"scenario_.*\.yaml:\d+: unknown key 'no_such_key'"):
        sweep.run_sweep(grid, tmp_path / "out", workers=1, progress=False)
    # A key given twice: PyYAML would keep the second without a word.
    grid.write_text("scenarios: [short.yaml]\nseeds: [1]\nseeds: [2]\n")
    with pytest.raises(ValueError,
                       match=r"grid.yaml:3: key 'seeds' is given twice \(first on line 2\)"):
        sweep.read_grid(grid)


def test_the_example_grid_is_the_sensitivity_study():
    runs = sweep.read_grid(ROOT / "examples" / "sensitivity_grid.yaml")
    assert len(runs) == 3 * 3 * 2 * 3
    assert {dict(r.parameters)["ots_latency_s"] for r in runs} == {0.0, 0.03, 0.06}
