// One evaluation: a shepherd controller on a scenario with a seed -> cost and score.
// Stateless: the worker process and the local evaluator call this from any number of threads.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "absl/status/statusor.h"
#include "shepherd/sim/episode.h"
#include "shepherd/common/scenario.h"
#include "shepherd/eval/scenario_world.h"

namespace shepherd::eval {

struct EvaluationRequest {
  std::string controller;   // FSM string, EvoCMY genome line, "rwalk", "still" or "manual"
  shepherd::Scenario scenario;
  std::uint64_t seed = 0;   // the episode's seed (SPEC 1: placement, noise, controllers)
  sim::SimulationSettings settings;
  // When set, the episode happens in this world (a scenario file, or one of the nine as the
  // worker builds it) with its settings; `scenario` and `settings` are not read.
  std::shared_ptr<const ScenarioWorld> world;
  // When set and true, the episode stops between control steps: Cancelled, no outcome.
  const std::atomic<bool>* stop = nullptr;
};

struct EvaluationOutcome {
  double cost = 0.0;
  double score = 0.0;
  double wall_seconds = 0.0;  // time spent simulating (not part of the result's identity)
};

// The request of one task as the engines and the protocol name it (an instance is a scenario
// name): the one builder of requests, for the worker and for local runs. Error: an instance
// that is not a scenario (ParseScenario's message).
absl::StatusOr<EvaluationRequest> MakeEvaluationRequest(std::string_view instance,
                                                        std::string controller, std::uint64_t seed,
                                                        const sim::SimulationSettings& settings,
                                                        const std::atomic<bool>* stop = nullptr);

// The designed group's factory of a controller's text in `world` (control::MakeShepherdFactory;
// "manual" only in a world named as one of the paper's nine).
absl::StatusOr<sim::ControllerFactory> DesignedFactory(std::string_view controller,
                                                       const ScenarioWorld& world);

// Errors: a malformed controller (the parser's message), invalid settings, "manual" in a world
// that is none of the paper's nine, or Cancelled (request.stop).
absl::StatusOr<EvaluationOutcome> Evaluate(const EvaluationRequest& request);

}  // namespace shepherd::eval
