// Runs a design engine to completion in this process: its tasks are evaluated on K threads,
// either by the simulator (eval::Evaluate, when a task's instance is a scenario name) or by an
// external target runner with irace 3.x's calling convention (`shepherd tune`).
//
// The engine itself is driven from the calling thread only (engines are not thread-safe);
// evaluators are called from the worker threads and must be thread-safe.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "shepherd/engine/engine.h"
#include "shepherd/eval/scenario_world.h"
#include "shepherd/sim/episode.h"

namespace shepherd::local {

// Evaluates one task; thread-safe. Errors stop the run.
using TaskEvaluator = std::function<absl::StatusOr<engine::EvaluationResult>(const engine::EvaluationTask&)>;

// Called on the driving thread after each result the engine accepted.
using ProgressCallback = std::function<void(const engine::Progress&)>;

// Called on the driving thread with each task and its result, after the engine accepted it
// (and before `progress`).
using ResultCallback =
    std::function<void(const engine::EvaluationTask&, const engine::EvaluationResult&)>;

// True when the run is to stop (read on the driving thread after each result).
using StopRequested = std::function<bool()>;

// Runs `engine` until Done(), `threads` evaluations at a time (>= 1). Returns the engine's
// final design, or the first evaluation error (the engine is left as it was at that point).
// When `stop` says so, no further task is started, the running ones are waited for (their
// results are not given to the engine) and Cancelled is returned.
absl::StatusOr<engine::Design> RunEngine(engine::Engine& engine, const TaskEvaluator& evaluator,
                                         int threads, const ProgressCallback& progress = nullptr,
                                         const ResultCallback& on_result = nullptr,
                                         const StopRequested& stop = nullptr);

// An irace 3.x target runner.
struct TargetRunner {
  std::string command;      // split at spaces: the program and its first arguments
  std::string working_dir;  // the folder it runs in (irace's execDir); empty: this process's
  int retries = 0;          // irace's targetRunnerRetries: calls again after a failure, this many times
  // irace's targetRunnerLauncher: when set, it is run instead, with launcher_args in which
  // {targetRunner} is the command and {targetRunnerArgs} the call's arguments (split at spaces).
  std::string launcher;
  std::string launcher_args = "{targetRunner} {targetRunnerArgs}";
};

// One call: `command CONFIG_ID INSTANCE_ID SEED INSTANCE switches...` (the switches split at
// spaces). irace's ids are text: "12" and "3" in a race, "testConfig1" under --check, "2t" in
// its test phase.
struct TargetRunnerCall {
  std::string configuration_id, instance_id;
  std::uint64_t seed = 0;
  std::string instance, switches;
};

struct TargetRunnerOutput {
  double cost = 0.0;
  double time = -1.0;  // < 0: the runner printed no time
};

// Runs the call and reads the cost as the first number of the last non-empty line of its
// standard output, and the time as the second, if it is a number (irace's "cost [time]"). A
// non-zero exit status or no number is an error quoting the command's output, after
// `runner.retries` more tries.
absl::StatusOr<TargetRunnerOutput> CallTargetRunner(const TargetRunner& runner,
                                                    const TargetRunnerCall& call);

// The engine's tasks through `runner`: CONFIG_ID the task's candidate, INSTANCE_ID its
// instance's 1-based position in the list followed by `instance_id_suffix` (irace's "t" of
// test instances). Score = -cost; time the runner's.
TaskEvaluator TargetRunnerEvaluator(TargetRunner runner, std::string instance_id_suffix = "");
TaskEvaluator TargetRunnerEvaluator(std::string command, std::string working_dir = "");

// The simulator: eval::Evaluate(controller, ParseScenario(instance), seed, settings).
TaskEvaluator SimulatorEvaluator(const sim::SimulationSettings& settings = {});
// The simulator in a scenario file's world (every task's instance is that scenario's name).
TaskEvaluator SimulatorEvaluator(std::shared_ptr<const eval::ScenarioWorld> world);

}  // namespace shepherd::local
