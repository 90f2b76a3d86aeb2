#!/usr/bin/env bash
# The README's test command: set up, build, run every test (ctest).
# Environment: BUILD_DIR (default build), JOBS (default: cores), SHEPHERD_WERROR (ON in CI),
# CTEST_ARGS (extra ctest arguments, e.g. "-LE slow" to leave out the slow tests).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh --with-extras
build_dir=${BUILD_DIR:-build}
jobs=${JOBS:-$(nproc)}
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSHEPHERD_WERROR="${SHEPHERD_WERROR:-OFF}"
cmake --build "$build_dir" -j "$jobs"
cd "$build_dir"
# shellcheck disable=SC2086
ctest --output-on-failure -j "$jobs" ${CTEST_ARGS:-}
