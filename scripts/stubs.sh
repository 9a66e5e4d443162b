#!/usr/bin/env bash
# Regenerates the type stubs of the extension (python/mocomp/_mocomp/*.pyi) from the built
# module with pybind11-stubgen. Run after changing a binding; the test suite checks that the
# committed stubs match the extension.
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-python}"
tmp="$(mktemp -d)"
PYTHONPATH=python .venv/bin/pybind11-stubgen mocomp._mocomp -o "$tmp" \
  --numpy-array-remove-parameters >/dev/null 2>&1
mkdir -p "$out/mocomp/_mocomp"
cp "$tmp"/mocomp/_mocomp/*.pyi "$out/mocomp/_mocomp/"
rm -rf "$tmp"
