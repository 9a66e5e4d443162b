#!/usr/bin/env bash
# Configures and builds mocomp into build/ (Release, 2 parallel jobs). Extra arguments go to
# CMake, e.g. `bash scripts/build.sh -DMOCOMP_SANITIZE=ON`.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${MOCOMP_BUILD_DIR:-$here/build}"
generator=()
if [ ! -f "$build/CMakeCache.txt" ]; then
  command -v ninja >/dev/null && generator=(-G Ninja)
  # ccache: the `pip install .` check of CI compiles the same sources again.
  command -v ccache >/dev/null && generator+=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
cmake -S "$here" -B "$build" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release "$@"
cmake --build "$build" -j 2
