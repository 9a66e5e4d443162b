"""Shared fixtures of the pytest suite: the built `mocomp` command and the shared/ folder."""
import os
import pathlib
import subprocess
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "python"))


@pytest.fixture(scope="session")
def mocomp_bin():
    path = pathlib.Path(os.environ.get("MOCOMP_BIN", ROOT / "build" / "tools" / "mocomp"))
    if not path.is_file():
        pytest.fail(f"the mocomp command is not built at {path} (set MOCOMP_BIN)")
    return path


@pytest.fixture(scope="session")
def shared_dir():
    """The shared/ folder (data/real, tools); tests that need it skip and say so when absent."""
    path = pathlib.Path(os.environ.get("MOCOMP_SHARED_DIR", ROOT.parent / "shared"))
    if not (path / "tools" / "check_contracts.py").is_file():
        pytest.skip(f"shared/ folder not found at {path}: contract checks not run")
    return path


def run(cmd, **kw):
    """Runs a command and returns the CompletedProcess (text, captured)."""
    return subprocess.run([str(c) for c in cmd], capture_output=True, text=True, timeout=600, **kw)
