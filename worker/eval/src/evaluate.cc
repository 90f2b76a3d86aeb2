#include "shepherd/eval/evaluate.h"

#include <chrono>

#include "shepherd/control/sheep.h"
#include "shepherd/control/shepherd_factory.h"

namespace shepherd::eval {

absl::StatusOr<EvaluationOutcome> Evaluate(const EvaluationRequest& request) {
  auto shepherds = control::MakeShepherdFactory(request.controller, request.scenario);
  if (!shepherds.ok()) return shepherds.status();
  const sim::ControllerFactory sheep = control::SheepFactory(request.scenario.sheep);
  // Wall time only describes the run; it never feeds the result.
  const auto start = std::chrono::steady_clock::now();
  auto result =
      sim::RunEpisode(request.scenario, request.settings, request.seed, *shepherds, sheep,
                     /*observer=*/nullptr, request.stop);
  const auto stop = std::chrono::steady_clock::now();
  if (!result.ok()) return result.status();
  EvaluationOutcome outcome;
  outcome.cost = result->cost;
  outcome.score = result->score;
  outcome.wall_seconds = std::chrono::duration<double>(stop - start).count();
  return outcome;
}

}  // namespace shepherd::eval
