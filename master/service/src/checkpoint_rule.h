// When a running job's engine state is worth checkpointing again (the interval aside).
#pragma once

#include <cstdint>

namespace shepherd::service {

// True once a job has `results` and its last checkpoint held `at_last_checkpoint` (-1: none
// yet): at least one new result, and at least a quarter more than the last checkpoint held.
// Why: an engine's state grows with its results (an F-race state is its log of results), so a
// checkpoint every interval would cost O(results) each time, O(results^2) over a job; this rule
// keeps the checkpoints' total size O(results) and leaves at most that quarter to replay from
// the journal after a crash.
inline bool CheckpointWorthIt(std::int64_t results, std::int64_t at_last_checkpoint) {
  const std::int64_t since = results - at_last_checkpoint;
  return since > 0 && since >= at_last_checkpoint / 4;
}

}  // namespace shepherd::service
