#include "shepherd/eval/evaluate.h"

#include <chrono>
#include <utility>

#include "shepherd/control/sheep.h"
#include "shepherd/control/shepherd_factory.h"

namespace shepherd::eval {

absl::StatusOr<EvaluationRequest> MakeEvaluationRequest(std::string_view instance,
                                                        std::string controller, std::uint64_t seed,
                                                        const sim::SimulationSettings& settings,
                                                        const std::atomic<bool>* stop) {
  auto scenario = shepherd::ParseScenario(instance);
  if (!scenario.ok()) return scenario.status();
  EvaluationRequest request;
  request.controller = std::move(controller);
  request.scenario = *scenario;
  request.seed = seed;
  request.settings = settings;
  request.stop = stop;
  return request;
}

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
