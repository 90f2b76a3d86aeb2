// The simulator as a task evaluator.
#include "shepherd/local/local_runner.h"

#include "shepherd/eval/evaluate.h"
#include "shepherd/common/scenario.h"

namespace shepherd::local {

TaskEvaluator SimulatorEvaluator(const sim::SimulationSettings& settings) {
  return [settings](const engine::EvaluationTask& task) -> absl::StatusOr<engine::EvaluationResult> {
    auto scenario = shepherd::ParseScenario(task.instance);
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
}

TaskEvaluator SimulatorEvaluator(std::shared_ptr<const eval::ScenarioWorld> world) {
  return [world = std::move(world)](
             const engine::EvaluationTask& task) -> absl::StatusOr<engine::EvaluationResult> {
    eval::EvaluationRequest request;
    request.controller = task.controller;
    request.world = world;
    request.seed = task.seed;
    auto outcome = eval::Evaluate(request);
    if (!outcome.ok()) return outcome.status();
    engine::EvaluationResult r;
    r.task_id = task.id;
    r.cost = outcome->cost;
    r.score = outcome->score;
    return r;
  };
}

}  // namespace shepherd::local
