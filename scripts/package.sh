#!/usr/bin/env bash
# The Debian package (issue 25): `cpack -G DEB` in the build folder of scripts/build.sh, then
# what a fresh Debian 12 machine would do with it, without touching this one: its declared
# dependencies must resolve (apt-get's simulation), and the package unpacked into a scratch
# root must hold the command, the libraries, the headers and the CMake package, and run.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${MOCOMP_BUILD_DIR:-$here/build}"
(cd "$build" && cpack -G DEB >/dev/null)
deb="$(ls -t "$build"/mocomp_*.deb | head -1)"
echo "package: $deb"
dpkg-deb --field "$deb" Package Version Depends
root="$(mktemp -d -t mocomp_deb_XXXXXX)"
trap 'rm -rf "$root"' EXIT
dpkg-deb -x "$deb" "$root"
for f in bin/mocomp libmocomp_core.a mocomp/core/ots_imu_ekf.h mocompConfig.cmake mocomp-core.pc; do
  find "$root/usr" -path "*/$f" | grep -q . || { echo "package: no $f"; dpkg-deb -c "$deb"; exit 1; }
done
"$root/usr/bin/mocomp" --version
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
$sudo apt-get install --simulate -qq "$deb" >/dev/null ||
  { echo "package: its dependencies do not resolve"; exit 1; }
echo "package: ok ($(dpkg-deb -c "$deb" | wc -l) files; dependencies resolve)"
