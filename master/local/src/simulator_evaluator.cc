// The simulator as a task evaluator (when shepherd_eval is part of the build).
#include "shepherd/local/local_runner.h"

#ifdef SHEPHERD_HAVE_EVAL
#include "shepherd/eval/evaluate.h"
#include "shepherd/sim/scenario.h"
#endif

namespace shepherd::local {

TaskEvaluator SimulatorEvaluator(const sim::SimulationSettings& settings) {
#ifdef SHEPHERD_HAVE_EVAL
  return [settings](const engine::EvaluationTask& task) -> absl::StatusOr<engine::EvaluationResult> {
    auto scenario = sim::ParseScenario(task.instance);
    if (!scenario.ok()) return scenario.status();
    eval::EvaluationRequest request;
    request.controller = task.controller;
    request.scenario = *scenario;
    request.seed = task.seed;
    request.settings = settings;
    auto outcome = eval::Evaluate(request);
    if (!outcome.ok()) return outcome.status();
    engine::EvaluationResult r;
    r.task_id = task.id;
    r.cost = outcome->cost;
    r.score = outcome->score;
    return r;
  };
#else
  (void)settings;
  return [](const engine::EvaluationTask&) -> absl::StatusOr<engine::EvaluationResult> {
    return absl::UnimplementedError("this build has no simulator (shepherd_eval)");
  };
#endif
}

}  // namespace shepherd::local
