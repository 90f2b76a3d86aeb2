#include "shepherd/eval/evaluate.h"

#include <chrono>
#include <utility>

#include "shepherd/control/manual_designs.h"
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

absl::StatusOr<sim::ControllerFactory> DesignedFactory(std::string_view controller,
                                                       const ScenarioWorld& world) {
  if (control::StripCommentLines(controller) == "manual" && !world.paper) {
    return absl::InvalidArgumentError("manual: there is a hand-made design for the paper's nine "
                                      "scenarios only, not for '" + world.spec.name() + "'");
  }
  return control::MakeShepherdFactory(controller, world.paper.value_or(shepherd::Scenario{}));
}

absl::StatusOr<EvaluationOutcome> Evaluate(const EvaluationRequest& request) {
  absl::StatusOr<sim::ControllerFactory> shepherds =
      request.world ? DesignedFactory(request.controller, *request.world)
                    : control::MakeShepherdFactory(request.controller, request.scenario);
  if (!shepherds.ok()) return shepherds.status();
  // Wall time only describes the run; it never feeds the result.
  const auto start = std::chrono::steady_clock::now();
  absl::StatusOr<sim::EpisodeResult> result;
  if (request.world) {
    sim::EpisodeSetup setup = request.world->setup;
    setup.groups[0].controllers = *std::move(shepherds);
    result = sim::RunEpisode(setup, request.world->settings, request.seed, /*observer=*/nullptr,
                             request.stop);
  } else {
    const sim::ControllerFactory sheep = control::SheepFactory(request.scenario.sheep);
    result = sim::RunEpisode(request.scenario, request.settings, request.seed, *shepherds, sheep,
                             /*observer=*/nullptr, request.stop);
  }
  const auto stop = std::chrono::steady_clock::now();
  if (!result.ok()) return result.status();
  EvaluationOutcome outcome;
  outcome.cost = result->cost;
  outcome.score = result->score;
  outcome.wall_seconds = std::chrono::duration<double>(stop - start).count();
  return outcome;
}

}  // namespace shepherd::eval
