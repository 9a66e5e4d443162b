#!/usr/bin/env bash
# `pip install .` into a fresh virtual environment (outside the source tree), then runs the
# examples with that installation only (issue 7). Needs the Debian packages of
# scripts/setup.sh; builds the extension once (a few minutes on two cores).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
work="$(mktemp -d -t mocomp_pip_XXXXXX)"
trap 'rm -rf "$work"' EXIT
/usr/bin/python3 -m venv "$work/venv"
"$work/venv/bin/python" -m pip install -q --upgrade pip
echo "check_pip_install: pip install $here (into $work/venv)"
# The objects of scripts/build.sh's build come from ccache when it has them (same flags).
if command -v ccache >/dev/null; then
  # scikit-build-core would take Python's x86_64-linux-gnu-g++, the same compiler under another
  # name, which ccache tells apart: the name scripts/build.sh's CMake chose.
  export CMAKE_CXX_COMPILER_LAUNCHER=ccache CCACHE_NOHASHDIR=1 CXX="${CXX:-/usr/bin/c++}"
  ccache --zero-stats >/dev/null
fi
CMAKE_BUILD_PARALLEL_LEVEL="${CMAKE_BUILD_PARALLEL_LEVEL:-2}" \
  "$work/venv/bin/python" -m pip install -q "$here" --config-settings=build-dir="$work/build"
command -v ccache >/dev/null && echo "check_pip_install: $(ccache --print-stats | grep -E '^(direct_cache_hit|preprocessed_cache_hit|cache_miss)' | tr '\t\n' '= ')"
cd "$work"  # nothing of the source tree on the path
"$work/venv/bin/python" -c "import mocomp.core, mocomp.calib, mocomp.sim, mocomp.io, mocomp.eval, mocomp.plot, mocomp.report, mocomp.broad"
"$work/venv/bin/python" "$here/examples/calibrate_from_python.py" >/dev/null
"$work/venv/bin/python" "$here/examples/default_experiment.py" --duration 2 --out "$work/out" >/dev/null
euroc="${MOCOMP_SHARED_DIR:-$here/../shared}/data/real/euroc_v2_03_difficult"
if [ -d "$euroc" ]; then
  "$work/venv/bin/python" "$here/examples/ekf_on_euroc.py" --euroc "$euroc" --no-smoother >/dev/null
else
  echo "check_pip_install: $euroc not found: examples/ekf_on_euroc.py not run"
fi
echo "check_pip_install: ok (the package imports and the examples run from the installed wheel)"
