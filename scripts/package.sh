#!/usr/bin/env bash
# Builds the Debian package of Shepherd: shepherd, shepherd-master and shepherd-worker (stripped)
# in /usr/bin, the shipped configurations in /usr/share/shepherd/configs, the systemd units in
# /usr/share/shepherd/systemd; its Depends line is computed by dpkg-shlibdeps.
# Usage: scripts/package.sh [BUILD_DIR]      (default: build-package)
#   A BUILD_DIR that is already configured (e.g. build) is used as it is; a new one is configured
#   RelWithDebInfo with -Werror and without tests and benchmarks (the flags CI tests, so the
#   programs are those the tests ran). Environment: SHEPHERD_JOBS (parallel jobs, default 2).
# Prints the path of the .deb (BUILD_DIR/shepherd_<version>_<arch>.deb). Needs the build
# dependencies (scripts/install-deps.sh) and dpkg-shlibdeps (dpkg-dev, part of build-essential).
# Install it on a node with `apt-get install ./shepherd_<version>_<arch>.deb` (docs/deploy.md).
set -euo pipefail

here=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$here/build-package}
jobs=${SHEPHERD_JOBS:-2}
command -v dpkg-shlibdeps > /dev/null || { echo "package.sh: dpkg-shlibdeps missing (apt-get install dpkg-dev)" >&2; exit 1; }

if [[ ! -f "$build/CMakeCache.txt" ]]; then
  launcher=()
  if command -v ccache > /dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
  generator=()
  if command -v ninja > /dev/null; then generator=(-G Ninja); fi
  mkdir -p "$build"
  cmake -S "$here" -B "$build" "${generator[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSHEPHERD_WERROR=ON \
    -DSHEPHERD_BUILD_TESTS=OFF -DSHEPHERD_BUILD_BENCH=OFF "${launcher[@]}" > "$build/configure.log" 2>&1 ||
    { cat "$build/configure.log" >&2; exit 1; }
fi
cmake --build "$build" -j "$jobs" --target shepherd shepherd-master shepherd-worker > "$build/package-build.log" 2>&1 ||
  { tail -n 50 "$build/package-build.log" >&2; exit 1; }
rm -f "$build"/shepherd_*.deb
(cd "$build" && cpack -G DEB > cpack.log 2>&1) || { cat "$build/cpack.log" >&2; exit 1; }
ls "$build"/shepherd_*.deb
