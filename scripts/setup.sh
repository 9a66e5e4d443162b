#!/usr/bin/env bash
# Installs everything mocomp needs on a fresh Debian machine: the C++ stack from Debian's
# packages and the Python packages into a virtual environment at .venv. Safe to run twice.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

apt_packages=(
  build-essential cmake ninja-build pkg-config git ccache
  libeigen3-dev libceres-dev libbullet-dev libbullet-extras-dev
  libopencv-dev
  libyaml-cpp-dev libcli11-dev nlohmann-json3-dev libfast-float-dev libbenchmark-dev libgtest-dev libgmock-dev
  pybind11-dev python3-dev python3-venv
  clang libclang-rt-14-dev libopenigtlink-dev
)

missing=()
for p in "${apt_packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get update -qq
  $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# The venv uses Debian's python3 so that the bindings build against the python3-dev above.
venv="$here/.venv"
if [ ! -x "$venv/bin/python" ]; then
  /usr/bin/python3 -m venv "$venv"
fi
"$venv/bin/python" -m pip install -q --upgrade pip
"$venv/bin/python" -m pip install -q -r "$here/requirements.txt"
# The source tree's package in development mode: `.venv/bin/python -m mocomp.report RUN` works
# without PYTHONPATH (the CMake build puts the extension into python/mocomp).
site="$("$venv/bin/python" -c 'import sysconfig; print(sysconfig.get_paths()["purelib"])')"
echo "$here/python" > "$site/mocomp-source-tree.pth"
echo "setup: ok ($(cmake --version | head -1), venv at $venv)"
