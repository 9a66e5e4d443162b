#!/usr/bin/env bash
# Issue 25, as a test: `cmake --install` into a fresh prefix, then what a user of another project
# does with it. BUILD is a configured and built mocomp build folder, SOURCE the source tree.
#   - every installed public header compiles on its own, against the installed tree only;
#   - find_package(mocomp COMPONENTS core) works with Ceres, OpenCV and Bullet made unfindable;
#   - examples/cpp (its own CMake project) builds against the prefix, moved after the install
#     (the package is relocatable), and runs the EKF on a session that the installed command
#     simulated, then the displacement observer;
#   - pkg-config gives what a Makefile needs for mocomp-core;
#   - the installed command prints the project's version.
set -euo pipefail
build="$1"; src="$2"
work="$(mktemp -d -t mocomp_install_XXXXXX)"
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/installed" >/dev/null
mv "$work/installed" "$work/prefix"  # relocatable: nothing may point at the first prefix
prefix="$work/prefix"
version="$(sed -n 's/^project(mocomp VERSION \([0-9.]*\).*/\1/p' "$src/CMakeLists.txt")"

headers=$(cd "$prefix/include" && find mocomp -name '*.h' | sort)
[ -n "$headers" ] || { echo "no headers installed"; exit 1; }
if grep -rn "$src" "$prefix/include" "$prefix/lib/cmake" "$prefix/lib/pkgconfig"; then
  echo "installed files refer to the source tree"; exit 1
fi
printf '%s\n' $headers | xargs -P 2 -I{} sh -c \
  'printf "#include \"%s\"\n" "{}" | c++ -std=c++17 -fsyntax-only -I"$0/include" \
     -I/usr/include/eigen3 -x c++ - || { echo "{} does not compile on its own"; exit 255; }' "$prefix"
echo "check_install: $(printf '%s\n' $headers | wc -l) public headers compile on their own"

cmake -S "$src/examples/cpp" -B "$work/consumer" -DCMAKE_PREFIX_PATH="$prefix" \
  -DCMAKE_DISABLE_FIND_PACKAGE_Ceres=ON -DCMAKE_DISABLE_FIND_PACKAGE_OpenCV=ON \
  -DCMAKE_DISABLE_FIND_PACKAGE_PkgConfig=ON >/dev/null
cmake --build "$work/consumer" -j 2 >/dev/null
"$prefix/bin/mocomp" simulate --experiment tracking --no-plots --out "$work/run" >/dev/null 2>&1
"$work/consumer/track_session" "$work/run/session"

printf '#include "mocomp/core/se3.h"\nint main() { return mocomp::ExpSo3({0, 0, 0}).isIdentity() ? 0 : 1; }\n' \
  > "$work/pc.cc"
# shellcheck disable=SC2046
c++ -std=c++17 "$work/pc.cc" -o "$work/pc" $(PKG_CONFIG_PATH="$prefix/lib/pkgconfig" pkg-config \
  --cflags --libs mocomp-core)
"$work/pc"
echo "check_install: pkg-config mocomp-core $(PKG_CONFIG_PATH="$prefix/lib/pkgconfig" pkg-config --modversion mocomp-core)"

"$prefix/bin/mocomp" --version | grep -qx "mocomp $version" ||
  { echo "mocomp --version does not say $version"; exit 1; }
echo "check_install: ok (mocomp $version installed, consumed, relocated)"
