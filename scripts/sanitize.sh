#!/usr/bin/env bash
# The C++ test suites and the readers' fuzz targets under AddressSanitizer and
# UndefinedBehaviorSanitizer, built with clang in build-fuzz/ (libFuzzer comes with clang).
# Any sanitizer report fails the test that made it. Then every fuzz target runs for
# MOCOMP_FUZZ_SECONDS (default 20) from its corpus (scripts/fuzz.sh). Needs scripts/setup.sh.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${MOCOMP_FUZZ_BUILD_DIR:-$here/build-fuzz}"
generator=()
if [ ! -f "$build/CMakeCache.txt" ]; then
  command -v ninja >/dev/null && generator=(-G Ninja)
  command -v ccache >/dev/null && generator+=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
# Line tables are all a sanitizer report needs, and much cheaper to build than full debug info.
CC=clang CXX=clang++ cmake -S "$here" -B "$build" "${generator[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -gline-tables-only -DNDEBUG" \
  -DMOCOMP_SANITIZE=ON -DMOCOMP_FUZZ=ON -DMOCOMP_BUILD_PYTHON=OFF -DMOCOMP_BUILD_TOOLS=OFF \
  -DMOCOMP_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build "$build" -j 2
# A report stops the process with an error: the test fails and names it.
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1:${ASAN_OPTIONS:-}"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:${UBSAN_OPTIONS:-}"
# Left out: the statistical tests that repeat a solve over many seeds (the same code paths as the
# single-seed tests beside them, and the longest tests under ASan: 7 minutes for one of them), and
# the target bootstrap at the nominal noise (the code path of its linear test, three times slower)
# and the target's second gate with a quiet IMU (the code path of its first test).
repeats='ReportedSigmasMatch|SigmasCoverTheirErrors|TheBootstrapWidens|TheGateIsSetAgain'
ctest --test-dir "$build" --output-on-failure -j 2 -E "readme_target_graph|io_links_core_only|$repeats"
MOCOMP_FUZZ_BUILD_DIR="$build" bash "$here/scripts/fuzz.sh" "${MOCOMP_FUZZ_SECONDS:-20}"
