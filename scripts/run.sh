#!/usr/bin/env bash
# The main job on a fresh machine: installs what is missing, builds, and runs the default
# simulated experiment (`mocomp simulate`), which prints its summary table and writes
# results/. Extra arguments go to `mocomp simulate`.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$here/scripts/setup.sh"
bash "$here/scripts/build.sh" > "${TMPDIR:-/tmp}/mocomp_build.log" 2>&1 ||
  { tail -50 "${TMPDIR:-/tmp}/mocomp_build.log"; exit 1; }
cd "$here"
exec "${MOCOMP_BUILD_DIR:-$here/build}/tools/mocomp" simulate "$@"
