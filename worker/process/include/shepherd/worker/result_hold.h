// When a worker sends the results it has finished: the one rule of the worker's loop
// (evaluation_queue.cc) and of its emulator (worker/process/testing). Finished results are held
// and sent together while the worker still has at least one queued evaluation a thread, for at
// most `linger_ms` after the oldest of them finished and while they hold less than half of its
// `capacity` (its slots: each result gives one back); they go at once when a thread would
// otherwise run dry. The linger is shorter on a worker whose threads finish results fast
// (EffectiveLingerMs). The half keeps half the slots queued while the master answers: with the
// whole capacity, a busy master (hundreds of workers) answered after the queue ran dry.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>

namespace shepherd::worker {

// The linger a worker applies: `linger_ms`, or the time its `threads` take to finish about
// kResultsPerMessage results at `mean_evaluation_ms` each when that is shorter (0: not known
// yet). A node of 32 cores at 8 ms an evaluation holds results 8 ms, not 100: a design run's
// generation or race step does not wait for its last results, and messages still carry about
// 32 results; a one-thread worker keeps the whole linger (its messages would carry one).
inline constexpr int kResultsPerMessage = 32;
inline int EffectiveLingerMs(int linger_ms, int threads, double mean_evaluation_ms) {
  if (!(mean_evaluation_ms > 0) || threads <= 0) return linger_ms;
  const double ms = std::ceil(kResultsPerMessage * mean_evaluation_ms / threads);
  return ms < linger_ms ? static_cast<int>(ms) : linger_ms;
}

inline bool ResultsHoldHalfTheSlots(std::size_t held, int capacity) {
  return 2 * held >= static_cast<std::size_t>(capacity);
}

// How long the `held` results (the oldest finished at `first_done_ms`) may still wait at
// `now_ms`: 0 when they must go now, -1 when none are held.
inline std::int64_t ResultsMayWaitMs(bool force, std::size_t held, std::size_t queued, int threads,
                                     int capacity, std::int64_t first_done_ms, int linger_ms,
                                     std::int64_t now_ms) {
  if (held == 0) return -1;
  const bool running_low = queued < static_cast<std::size_t>(threads);
  const std::int64_t wait = first_done_ms + linger_ms - now_ms;
  if (force || wait <= 0 || running_low || ResultsHoldHalfTheSlots(held, capacity)) return 0;
  return wait;
}

}  // namespace shepherd::worker
