#!/usr/bin/env bash
# Configures and builds mocomp into build/ (Release, 2 parallel jobs). Extra arguments go to
# CMake, e.g. `bash scripts/build.sh -DMOCOMP_SANITIZE=ON`.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${MOCOMP_BUILD_DIR:-$here/build}"
generator=()
command -v ninja >/dev/null && [ ! -f "$build/CMakeCache.txt" ] && generator=(-G Ninja)
cmake -S "$here" -B "$build" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release "$@"
cmake --build "$build" -j 2
