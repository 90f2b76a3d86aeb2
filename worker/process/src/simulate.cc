// The worker's real evaluator: protocol messages -> eval::Evaluate (the simulator).
#include "shepherd/eval/scenario_world.h"
#include "shepherd/worker/worker.h"

#include "shepherd/eval/evaluate.h"
#include "shepherd/job/settings_proto.h"

namespace shepherd::worker {
namespace {

// The worlds of the scenarios this process's batches carried, by content.
eval::ScenarioCache& Worlds() {
  static eval::ScenarioCache cache;
  return cache;
}

}  // namespace

absl::StatusOr<eval::EvaluationOutcome> Simulate(const proto::Evaluation& e,
                                                 const BatchSettings& s,
                                                 const std::atomic<bool>* stop) {
  auto world = Worlds().Get(e.instance(), s.scenario_text, s.simulation);
  if (!world.ok()) return world.status();
  eval::EvaluationRequest request;
  request.controller = e.controller();
  request.world = *std::move(world);
  request.seed = e.seed();
  request.stop = stop;
  return eval::Evaluate(request);
}

EvaluateFn SimulatorEvaluator() {
  return [](const proto::Evaluation& e,
            const BatchSettings& s) -> absl::StatusOr<eval::EvaluationOutcome> {
    return Simulate(e, s, nullptr);
  };
}

}  // namespace shepherd::worker
