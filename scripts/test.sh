#!/usr/bin/env bash
# All tests on a fresh machine: installs what is missing, builds, and runs the GoogleTest
# suites and the pytest suite (bindings, plots, end-to-end CLI) through CTest.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$here/scripts/setup.sh"
bash "$here/scripts/build.sh"
ctest --test-dir "${MOCOMP_BUILD_DIR:-$here/build}" --output-on-failure -j 2
