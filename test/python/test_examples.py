"""Every script in examples/ runs (short settings where it has them)."""
import os
import pathlib
import sys

import pytest

from conftest import run

ROOT = pathlib.Path(__file__).resolve().parents[2]
ENV = {**os.environ, "PYTHONPATH": str(ROOT / "python")}


def test_calibrate_from_python():
    r = run([sys.executable, ROOT / "examples" / "calibrate_from_python.py"], env=ENV)
    assert r.returncode == 0, r.stderr
    assert "opencv shah" in r.stdout and "flagged samples [3, 28] (bumped: [3, 28])" in r.stdout


def test_default_experiment(tmp_path):
    r = run([sys.executable, ROOT / "examples" / "default_experiment.py", "--duration", "2",
             "--out", tmp_path], env=ENV)
    assert r.returncode == 0, r.stderr
    assert "predictive" in r.stdout
    assert (tmp_path / "default_experiment.png").stat().st_size > 0


def test_ekf_on_euroc(shared_dir):
    euroc = shared_dir / "data" / "real" / "euroc_v2_03_difficult"
    if not euroc.is_dir():
        pytest.skip(f"{euroc} not found: the EuRoC example is not run")
    r = run([sys.executable, ROOT / "examples" / "ekf_on_euroc.py", "--euroc", euroc], env=ENV)
    assert r.returncode == 0, r.stderr
    assert "tight EKF" in r.stdout and "batch smoother" in r.stdout and "cross-check" in r.stdout


def test_ekf_on_broad(shared_dir):
    trial = shared_dir / "data" / "real" / "broad" / "15_undisturbed_fast_translation_A.hdf5"
    if not trial.is_file():
        pytest.skip(f"{trial} not found: the BROAD example is not run")
    pytest.importorskip("h5py", reason="h5py (requirements.txt) is needed to read BROAD")
    r = run([sys.executable, ROOT / "examples" / "ekf_on_broad.py", "--trial", trial,
             "--calibration-s", "10"], env=ENV)
    assert r.returncode == 0, r.stderr
    assert "tight, calibrated" in r.stdout and "tracker as received" in r.stdout


def test_examples_say_when_the_data_is_missing(tmp_path):
    r = run([sys.executable, ROOT / "examples" / "ekf_on_euroc.py", "--euroc", tmp_path / "none"], env=ENV)
    assert r.returncode == 2 and "not found" in r.stderr
    r = run([sys.executable, ROOT / "examples" / "ekf_on_broad.py", "--trial", tmp_path / "none"], env=ENV)
    assert r.returncode == 2 and "not found" in r.stderr
