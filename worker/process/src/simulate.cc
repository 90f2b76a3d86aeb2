// The worker's real evaluator: protocol messages -> eval::Evaluate (the simulator).
#include "absl/strings/str_cat.h"
#include "shepherd/worker/worker.h"

#include "shepherd/eval/evaluate.h"
#include "shepherd/job/settings_proto.h"

namespace shepherd::worker {

absl::StatusOr<eval::EvaluationOutcome> Simulate(const proto::Evaluation& e,
                                                 const proto::SimulationSettings& s,
                                                 const std::atomic<bool>* stop) {
  auto request = eval::MakeEvaluationRequest(e.instance(), e.controller(), e.seed(),
                                             SimulationSettingsFromProto(s), stop);
  if (!request.ok()) return request.status();
  return eval::Evaluate(*request);
}

EvaluateFn SimulatorEvaluator() {
  return [](const proto::Evaluation& e,
            const proto::SimulationSettings& s) -> absl::StatusOr<eval::EvaluationOutcome> {
    return Simulate(e, s, nullptr);
  };
}

}  // namespace shepherd::worker
