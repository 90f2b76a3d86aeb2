// irace's recoveryFile for `shepherd tune`: the log of an earlier run (race_log.h) that was
// stopped or killed, from which the same scenario resumes. The engine is a function of its
// configuration and its results, so a resumed run asks for the same tasks in the same order;
// each task the log holds is answered from it (after checking that it is the same
// configuration, instance and seed), the others are run. The resumed run thus ends with exactly
// the result of an uninterrupted one, and its own log holds every experiment again.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <utility>

#include "absl/status/statusor.h"
#include "shepherd/local/local_runner.h"

namespace shepherd::local {

struct RecordedExperiment {
  std::uint64_t configuration = 0;
  std::string instance_id, instance;
  std::uint64_t seed = 0;
  double cost = 0.0;
  double time = -1.0;  // < 0: none
};

struct Recovery {
  std::string path;
  std::uint64_t seed = 0;  // the run's (its "run" row)
  std::map<std::uint64_t, RecordedExperiment> race;  // by task id
  std::map<std::pair<std::uint64_t, std::string>, RecordedExperiment> test;  // (configuration, instance id)
};

// Reads the log at `path`. A last line without its newline (a write cut short) is left out.
// Errors: the file cannot be read, is not a tune log, or a row cannot be read (named by line).
absl::StatusOr<Recovery> ReadRecoveryFile(const std::string& path);

// Answers the tasks `recovery.race` holds from it and runs the others with `evaluator`; a task
// whose recorded configuration, instance or seed differs is FailedPrecondition (the log of
// another scenario).
TaskEvaluator ResumingEvaluator(const Recovery& recovery, TaskEvaluator evaluator);

}  // namespace shepherd::local
