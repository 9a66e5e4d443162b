#!/usr/bin/env bash
# Fuzzes every reader with libFuzzer: `bash scripts/fuzz.sh [SECONDS|-runs=N]` (default 20 s per
# target; `-runs=10000` is the mutation campaign of issue 20). Uses the fuzz build of
# scripts/sanitize.sh (build-fuzz/). New corpus entries go to a scratch folder, not the source
# tree; an input that crashes, hangs (10 s), leaks or trips a sanitizer is copied to
# test/fuzz/crashes/TARGET/ (replayed by ctest from then on) and the script fails.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${MOCOMP_FUZZ_BUILD_DIR:-$here/build-fuzz}"
budget="${1:-20}"
if [[ "$budget" == -runs=* ]]; then limit=("$budget"); else limit=(-max_total_time="$budget"); fi
work="$(mktemp -d -t mocomp_fuzz_XXXXXX)"
trap 'rm -rf "$work"' EXIT
failed=()
for exe in "$build"/test/fuzz/fuzz_*; do
  name="$(basename "$exe")"; name="${name#fuzz_}"
  mkdir -p "$work/$name/corpus" "$work/$name/artifacts"
  if "$exe" "${limit[@]}" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
      -artifact_prefix="$work/$name/artifacts/" "$work/$name/corpus" \
      "$here/test/fuzz/corpus/$name" >"$work/$name/log" 2>&1; then
    runs="$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$work/$name/log" | grep -o '[0-9]*$' || true)"
    printf 'fuzz %-22s ok   %8s inputs\n' "$name" "${runs:-?}"
  else
    printf 'fuzz %-22s FAILED\n' "$name"
    tail -40 "$work/$name/log"
    mkdir -p "$here/test/fuzz/crashes/$name"
    cp "$work/$name/artifacts/"* "$here/test/fuzz/crashes/$name/" 2>/dev/null || true
    failed+=("$name")
  fi
done
if ((${#failed[@]})); then
  echo "fuzz: failed: ${failed[*]} (inputs kept in test/fuzz/crashes/)"; exit 1
fi
echo "fuzz: ok"
