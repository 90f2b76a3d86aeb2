#!/usr/bin/env bash
# Builds the libFuzzer harnesses (fuzz/, docs/fuzzing.md) with clang in build-fuzz and runs each
# one on a copy of its seed corpus plus its regressions; fails if any harness crashes.
# Environment:
#   FUZZ_RUNS     inputs per harness (default 20000), the fixed-length run CI uses
#   FUZZ_SECONDS  if set, run each harness this many seconds instead (-max_total_time)
#   FUZZ_TARGETS  harness names to run (default: all five), e.g. "fsm_string genome"
#   BUILD_DIR     (default build-fuzz), JOBS (default 2)
#   FUZZ_KEEP     if set, keep the grown corpora in $BUILD_DIR/fuzz-work (always kept on a crash)
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${BUILD_DIR:-build-fuzz}
jobs=${JOBS:-2}
targets=(${FUZZ_TARGETS:-fsm_string genome job_file parameter_space master_frame})

CC=clang CXX=clang++ cmake -S . -B "$build_dir" -DSHEPHERD_FUZZ=ON -DSHEPHERD_BUILD_TESTS=OFF \
  -DSHEPHERD_BUILD_BENCH=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" >/dev/null
cmake --build "$build_dir" -j "$jobs" --target "${targets[@]/%/_fuzzer}"

work="$build_dir/fuzz-work"
rm -rf "$work"
mkdir -p "$work"
if [[ -n "${FUZZ_SECONDS:-}" ]]; then
  length=(-max_total_time="$FUZZ_SECONDS")
else
  length=(-runs="${FUZZ_RUNS:-20000}")
fi
failed=()
for name in "${targets[@]}"; do
  bin="$build_dir/fuzz/${name}_fuzzer"
  corpus="$work/$name"
  mkdir -p "$corpus"
  cp fuzz/corpus/"$name"/* "$corpus"/ 2>/dev/null || true
  # Every input that once crashed must pass, on its own and as a seed of the run.
  if compgen -G "fuzz/regressions/$name/*" >/dev/null; then
    if ! "$bin" fuzz/regressions/"$name"/* >"$work/$name-regressions.log" 2>&1; then
      echo "fuzz: $name: a regression input fails again (see $work/$name-regressions.log)"
      failed+=("$name")
      continue
    fi
    cp fuzz/regressions/"$name"/* "$corpus"/
  fi
  start=$(date +%s)
  if "$bin" "${length[@]}" -max_len=8192 -timeout=30 -rss_limit_mb=2048 -print_final_stats=1 \
       -artifact_prefix="$work/$name-" "$corpus" >"$work/$name.log" 2>&1; then
    stats=$(grep -E '^stat::number_of_executed_units' "$work/$name.log" | awk '{print $2}')
    cov=$(grep -oE 'cov: [0-9]+' "$work/$name.log" | tail -1)
    echo "fuzz: $name: ok, ${stats:-?} inputs in $(( $(date +%s) - start )) s, $cov, corpus $(ls "$corpus" | wc -l) files"
  else
    echo "fuzz: $name: CRASH (log $work/$name.log, input $(ls "$work/$name"-crash-* "$work/$name"-timeout-* "$work/$name"-oom-* 2>/dev/null | head -1))"
    grep -E 'ERROR|invariant failed|SUMMARY' "$work/$name.log" | head -5 || true
    failed+=("$name")
  fi
done
if [[ ${#failed[@]} -gt 0 ]]; then
  echo "fuzz: FAILED: ${failed[*]}"
  exit 1
fi
[[ -n "${FUZZ_KEEP:-}" ]] || rm -rf "$work"
echo "fuzz: all ${#targets[@]} harnesses ran without a crash"
