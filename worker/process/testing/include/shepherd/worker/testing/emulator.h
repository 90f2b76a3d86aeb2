// An emulated cluster of zero-cost workers in one thread: `nodes` worker connections of
// `threads` emulated cores each, speaking the worker's protocol to a real master. Each
// evaluation is answered `evaluation_ms` after a core took it, from one timer queue (no thread
// and no sleep a core), with the zero-cost worker's result (SyntheticCost, ResultOf), sent
// by the worker's rule of when results go (result_hold.h). So one process on a small share of
// one core stands for thousands of cores, and a job's result is the one real zero-cost
// workers give. Test and benchmark code (bench/master_bench cluster, docs/performance.md).
//
// Time: a core that finishes takes its node's next queued evaluation at the finishing instant
// (or when it arrived, if later), whenever the loop gets to it: the loop's own lateness delays
// when results are sent, never the emulated cores' clock.
// Not emulated: reconnection (a master silent for `liveness` intervals ends Run with an
// error), resending unacknowledged results, failing evaluations.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>

#include "absl/status/status.h"

namespace shepherd::worker::testing {

struct EmulatorOptions {
  std::string master_endpoint = "tcp://127.0.0.1:5555";
  int nodes = 1;              // worker connections (one a machine)
  int threads = 32;           // emulated cores a node
  int prefetch = 8;           // evaluations held a core (the worker's default)
  double evaluation_ms = 8;   // emulated time of every evaluation
  int result_linger_ms = 100; // as WorkerOptions::result_linger_ms
  int heartbeat_interval_ms = 1000;  // until the master's Welcome says otherwise
  int liveness = 3;
  std::string id_prefix;      // nodes are PREFIX-0, PREFIX-1, ...; empty: emulator:PID
  std::string numeric_platform;  // sent in every Hello (empty: unchecked)
  // Where EndWindow() writes the window's figures ("key value" lines, written whole: a
  // temporary file renamed). Empty: nowhere.
  std::string stats_file;
};

// What a measurement window saw (StartWindow .. EndWindow).
struct EmulatorStats {
  double window_seconds = 0;
  std::int64_t cores = 0;
  std::int64_t evaluations = 0;     // finished within the window
  double busy_core_seconds = 0;     // emulated cores' busy time within the window
  std::int64_t messages_in = 0, messages_out = 0;
  // Time from a node's result message to the next evaluation batch it receives, in ms.
  std::int64_t gaps = 0;
  double gap_median_ms = 0, gap_p99_ms = 0;
  // How late the loop handled a finished evaluation (after its emulated end), in ms.
  double late_median_ms = 0, late_p99_ms = 0;
};

class Emulator {
 public:
  explicit Emulator(EmulatorOptions options);
  ~Emulator();
  // Serves until `stop` is true (checked at least every 50 ms), then says goodbye on every
  // node. Errors (one line): invalid options, an unusable address, a master that refuses the
  // nodes or falls silent.
  absl::Status Run(const std::atomic<bool>& stop);
  // Async-signal-safe: a measurement window starts / ends at the loop's next turn; at its end
  // the figures go to `stats_file` and to last_stats().
  void StartWindow() { start_window_.store(true); }
  void EndWindow() { end_window_.store(true); }
  EmulatorStats last_stats() const;
  std::int64_t evaluations_sent() const { return evaluations_sent_.load(); }

 private:
  class Impl;
  EmulatorOptions options_;
  std::atomic<bool> start_window_{false};
  std::atomic<bool> end_window_{false};
  std::atomic<std::int64_t> evaluations_sent_{0};
  std::unique_ptr<Impl> impl_;
};

}  // namespace shepherd::worker::testing
