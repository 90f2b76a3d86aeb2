#!/bin/bash
# The paper's protocol orchestrated with instant (or emulated) simulations (docs/performance.md):
#   bench/protocol_run.sh EXPERIMENT.txtpb OUT_DIR [shepherd experiment flags...]
# Starts a shepherd-master (state in OUT_DIR/state) and WORKERS (2) shepherd-workers with THREADS
# (2) threads each, --zero-cost or, with EMULATE_MS=N, --emulate-ms N; runs
# `shepherd experiment EXPERIMENT --master ...` into OUT_DIR/results and prints its wall time,
# the CPU (every thread) and peak RSS of the master, each worker and the client, and the disk
# used. BUILD (default build) names
# the build tree; PORT (default 27911, below the ephemeral range, so that no TIME_WAIT
# connection of a test holds it) the master's port.
set -euo pipefail
spec=$1; out=$2; shift 2
B=${BUILD:-build}; port=${PORT:-27911}
rm -rf "$out"; mkdir -p "$out/state"
"$B/master/shepherd-master" --listen "tcp://127.0.0.1:$port" --status "tcp://127.0.0.1:$((port + 1))" \
  --state-dir "$out/state" --log-level warn > "$out/master.log" 2>&1 &
master=$!
workers=()
sleep 1
flag=(--zero-cost); [ -n "${EMULATE_MS:-}" ] && flag=(--emulate-ms "$EMULATE_MS")
for w in $(seq 1 "${WORKERS:-2}"); do
  "$B/worker/shepherd-worker" --master "tcp://127.0.0.1:$port" --threads "${THREADS:-2}" "${flag[@]}" \
    --log-level warn > "$out/worker$w.log" 2>&1 &
  workers+=($!)
done
sleep 2
start=$(date +%s.%N)
rc=0
/usr/bin/time -o "$out/client.time" -f "client cpu_s=%U+%S peak_rss_kb=%M" \
  "$B/cli/shepherd" experiment "$spec" --master "tcp://127.0.0.1:$port" --out "$out/results" "$@" \
  > "$out/experiment.log" 2>&1 || rc=$?
end=$(date +%s.%N)
echo "experiment exit=$rc wall_s=$(echo "$end - $start" | bc)"
cpu() { cat /proc/$1/task/*/schedstat | awk '{s += $1} END {print s / 1e9}'; }
echo "master cpu_s=$(cpu $master) $(grep VmHWM /proc/$master/status | tr -s ' \t' ' ')"
for w in "${workers[@]}"; do
  echo "worker cpu_s=$(cpu $w) $(grep VmHWM /proc/$w/status | tr -s ' \t' ' ')"
done
cat "$out/client.time"
du -sh "$out/state" "$out/results"
kill "${workers[@]}" "$master"
wait || true
exit $rc
