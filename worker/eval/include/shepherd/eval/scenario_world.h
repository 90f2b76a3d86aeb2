// A scenario built for the simulator: a scenario file's text (or one of the paper's nine) with a
// job's simulation settings -> the checked scenario, the episode's settings and the simulator's
// setup (arena, groups with their software, objective). Built once and shared: the worker keeps
// the worlds of the scenarios its batches carry by content (ScenarioCache), the client side
// builds one per command. Immutable once built: any number of threads may run episodes of it.
#pragma once

#include <cstddef>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>

#include "absl/status/statusor.h"
#include "shepherd/common/scenario.h"
#include "shepherd/job.pb.h"
#include "shepherd/job/scenario_spec.h"
#include "shepherd/scenario.pb.h"
#include "shepherd/sim/episode.h"

namespace shepherd::eval {

struct ScenarioWorld {
  proto::ScenarioSpec spec;           // checked, the job's overrides applied
  sim::SimulationSettings settings;   // the episode's (ResolvedScenario::settings)
  // groups[0] is the designed group, its controllers left empty (each evaluation's controller).
  sim::EpisodeSetup setup;
  // The paper's scenario when the scenario's name is one of the nine (for the "manual" design).
  std::optional<shepherd::Scenario> paper;
};

// The world of a resolved scenario. Errors: an other group's FSM string or genome that does not
// parse (InvalidArgument "others[i].fsm: ...").
absl::StatusOr<std::shared_ptr<const ScenarioWorld>> BuildScenarioWorld(const ResolvedScenario& resolved);

// ResolveScenario(text, source_name, simulation), then BuildScenarioWorld.
absl::StatusOr<std::shared_ptr<const ScenarioWorld>> LoadScenarioWorld(
    std::string_view text, std::string_view source_name, const proto::SimulationSettings& simulation);

// Worlds by the content of their text and settings, each built once (a worker's batches carry
// their job's scenario text every time): found by a hash of both, then compared in full. Holds
// at most kMaxWorlds; the oldest is dropped. Thread-safe.
class ScenarioCache {
 public:
  static constexpr std::size_t kMaxWorlds = 64;
  // `text` empty: `instance` names one of the paper's nine (its built-in file).
  absl::StatusOr<std::shared_ptr<const ScenarioWorld>> Get(std::string_view instance,
                                                            std::string_view text,
                                                            const proto::SimulationSettings& simulation);
  std::size_t builds() const;  // worlds built so far (for tests)

 private:
  struct Entry {
    std::size_t hash = 0;
    std::string simulation;  // serialized settings
    std::string text;
    std::shared_ptr<const ScenarioWorld> world;
  };
  mutable std::mutex mutex_;
  std::deque<Entry> worlds_;  // oldest first
  std::size_t builds_ = 0;
};

}  // namespace shepherd::eval
