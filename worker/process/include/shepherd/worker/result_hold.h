// When a worker sends the results it has finished: the one rule of the worker's loop
// (evaluation_queue.cc) and of its emulator (worker/process/testing). Finished results are held
// and sent together while the worker still has at least one queued evaluation a thread, for at
// most `linger_ms` after the oldest of them finished and at most `capacity` of them; they go at
// once when a thread would otherwise run dry.
#pragma once

#include <cstddef>
#include <cstdint>

namespace shepherd::worker {

// How long the `held` results (the oldest finished at `first_done_ms`) may still wait at
// `now_ms`: 0 when they must go now, -1 when none are held.
inline std::int64_t ResultsMayWaitMs(bool force, std::size_t held, std::size_t queued, int threads,
                                     int capacity, std::int64_t first_done_ms, int linger_ms,
                                     std::int64_t now_ms) {
  if (held == 0) return -1;
  const bool running_low = queued < static_cast<std::size_t>(threads);
  const std::int64_t wait = first_done_ms + linger_ms - now_ms;
  if (force || wait <= 0 || running_low || held >= static_cast<std::size_t>(capacity)) return 0;
  return wait;
}

}  // namespace shepherd::worker
