// The simulator as a task evaluator.
#include "shepherd/local/local_runner.h"

#include "shepherd/eval/evaluate.h"

namespace shepherd::local {
namespace {

// The engine's result of a task from the episode `request` describes.
absl::StatusOr<engine::EvaluationResult> Run(const engine::EvaluationTask& task,
                                             const eval::EvaluationRequest& request) {
  auto outcome = eval::Evaluate(request);
  if (!outcome.ok()) return outcome.status();
  engine::EvaluationResult r;
  r.task_id = task.id;
  r.cost = outcome->cost;
  r.score = outcome->score;
  return r;
}

}  // namespace

TaskEvaluator SimulatorEvaluator(const sim::SimulationSettings& settings) {
  return [settings](const engine::EvaluationTask& task) -> absl::StatusOr<engine::EvaluationResult> {
    auto request = eval::MakeEvaluationRequest(task.instance, task.controller, task.seed, settings);
    if (!request.ok()) return request.status();
    return Run(task, *request);
  };
}

TaskEvaluator SimulatorEvaluator(std::shared_ptr<const eval::ScenarioWorld> world) {
  return [world = std::move(world)](
             const engine::EvaluationTask& task) -> absl::StatusOr<engine::EvaluationResult> {
    eval::EvaluationRequest request;
    request.controller = task.controller;
    request.world = world;
    request.seed = task.seed;
    return Run(task, request);
  };
}

}  // namespace shepherd::local
