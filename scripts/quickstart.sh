#!/usr/bin/env bash
# The README's main command: installs the packages, builds, and designs a shepherding swarm
# with a quick Pistacchio job on this machine (a master and local workers, started and stopped
# by `shepherd run`). Environment: BUILD_DIR (default build), JOBS (default: cores),
# JOB (default configs/jobs/quick.txtpb).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
build_dir=${BUILD_DIR:-build}
jobs=${JOBS:-$(nproc)}
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo
cmake --build "$build_dir" -j "$jobs" --target shepherd shepherd-master shepherd-worker
exec "$build_dir/cli/shepherd" run "${JOB:-configs/jobs/quick.txtpb}"
