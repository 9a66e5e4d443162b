#!/usr/bin/env bash
# All tests on a fresh machine: installs what is missing, builds, and runs the GoogleTest
# suites and the pytest suite (bindings, plots, end-to-end CLI) through CTest.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$here/scripts/setup.sh"
bash "$here/scripts/build.sh"
shared="${MOCOMP_SHARED_DIR:-$here/../shared}"
if [ ! -d "$shared/data/real" ]; then
  echo "note: $shared/data/real not found: the tests that read real recordings or use" \
       "shared/tools/check_contracts.py are skipped (pytest -rs lists them)"
fi
ctest --test-dir "${MOCOMP_BUILD_DIR:-$here/build}" --output-on-failure -j 2
