// Runs a design engine to completion in this process: its tasks are evaluated on K threads,
// either by the simulator (eval::Evaluate, when a task's instance is a scenario name) or by an
// external target runner with irace 3.x's calling convention (`shepherd tune`).
//
// The engine itself is driven from the calling thread only (engines are not thread-safe);
// evaluators are called from the worker threads and must be thread-safe.
#pragma once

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

// Runs `engine` until Done(), `threads` evaluations at a time (>= 1). Returns the engine's
// final design, or the first evaluation error (the engine is left as it was at that point).
absl::StatusOr<engine::Design> RunEngine(engine::Engine& engine, const TaskEvaluator& evaluator,
                                         int threads, const ProgressCallback& progress = nullptr,
                                         const ResultCallback& on_result = nullptr);

// irace 3.x target runner: runs `command CONFIG_ID INSTANCE_ID SEED INSTANCE switches...`
// (INSTANCE_ID 1-based, the switches split at spaces) and reads the cost as the first number
// of the last non-empty line of its standard output. A non-zero exit status or no number is
// an error quoting the command's output. Score = -cost. `working_dir` (empty: this process's)
// is the folder the command runs in (irace's execDir).
TaskEvaluator TargetRunnerEvaluator(std::string command, std::string working_dir = "");

// The simulator: eval::Evaluate(controller, ParseScenario(instance), seed, settings).
TaskEvaluator SimulatorEvaluator(const sim::SimulationSettings& settings = {});
// The simulator in a scenario file's world (every task's instance is that scenario's name).
TaskEvaluator SimulatorEvaluator(std::shared_ptr<const eval::ScenarioWorld> world);

}  // namespace shepherd::local
