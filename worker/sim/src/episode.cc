#include "shepherd/sim/episode.h"

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "shepherd/common/seeds.h"
#include "shepherd/sim/missions.h"
#include "shepherd/sim/placement.h"
#include "shepherd/sim/world.h"

namespace shepherd::sim {

EpisodeLayout MissionLayout(Mission mission, double scale) {
  return EpisodeLayout{MissionArena(mission, scale), StartRadius(mission, scale)};
}

absl::StatusOr<EpisodeResult> RunEpisode(const Scenario& scenario,
                                         const SimulationSettings& settings, std::uint64_t seed,
                                         const ControllerFactory& shepherds,
                                         const ControllerFactory& sheep,
                                         EpisodeObserver* observer,
                                         const std::atomic<bool>* stop) {
  return RunEpisode(scenario, MissionLayout(scenario.mission), settings, seed, shepherds, sheep,
                    observer, stop);
}

absl::StatusOr<EpisodeResult> RunEpisode(const Scenario& scenario, const EpisodeLayout& layout,
                                         const SimulationSettings& settings, std::uint64_t seed,
                                         const ControllerFactory& shepherds,
                                         const ControllerFactory& sheep,
                                         EpisodeObserver* observer,
                                         const std::atomic<bool>* stop) {
  if (absl::Status s = ValidateSimulationSettings(settings); !s.ok()) return s;
  if (!shepherds || !sheep) return absl::InvalidArgumentError("missing controller factory");
  EpisodeSetup setup;
  setup.arena = layout.arena;
  const StartRegion start{{}, layout.start_radius};
  setup.groups.push_back({"shepherds", Role::kShepherd, settings.shepherds, start, Led::kOff, shepherds});
  setup.groups.push_back({"sheep", Role::kSheep, settings.sheep, start, Led::kYellow, sheep});
  setup.objective = MissionObjective(scenario.mission);
  return RunEpisode(setup, settings, seed, observer, stop);
}

absl::StatusOr<EpisodeResult> RunEpisode(const EpisodeSetup& setup, const SimulationSettings& settings,
                                         std::uint64_t seed, EpisodeObserver* observer,
                                         const std::atomic<bool>* stop) {
  // The settings' rule, with the setup's robots in place of settings.shepherds and sheep.
  SimulationSettings counted = settings;
  std::int64_t shepherds = 0, others = 0;
  std::vector<PlacementGroup> placement;
  for (const RobotGroup& g : setup.groups) {
    if (g.count < 0) return absl::InvalidArgumentError("group " + g.name + ": count must be >= 0");
    (g.role == Role::kShepherd ? shepherds : others) += g.count;
    if (shepherds + others > kMaxRobots) {
      return absl::InvalidArgumentError("more than " + std::to_string(kMaxRobots) + " robots");
    }
    if (g.count > 0 && !g.controllers) {
      return absl::InvalidArgumentError("group " + g.name + ": missing controller factory");
    }
    placement.push_back({g.start.centre, g.start.radius, g.count});
  }
  const int objective_group = setup.objective.group;
  if (objective_group < 0 || objective_group >= static_cast<int>(setup.groups.size())) {
    return absl::InvalidArgumentError("the objective's group is not a group of the episode");
  }
  counted.shepherds = static_cast<int>(shepherds);
  counted.sheep = static_cast<int>(others);
  if (absl::Status s = ValidateSimulationSettings(counted); !s.ok()) return s;
  const int total = counted.shepherds + counted.sheep;
  absl::StatusOr<std::vector<Pose>> poses =
      PlaceGroups(setup.arena, placement, DeriveSeed(seed, "placement", 0));
  if (!poses.ok()) return poses.status();

  World world(setup.arena, settings);
  std::vector<std::unique_ptr<Controller>> controllers;
  controllers.reserve(total);
  int scored_from = 0, scored_count = 0;
  for (int g = 0, i = 0; g < static_cast<int>(setup.groups.size()); ++g) {
    const RobotGroup& group = setup.groups[g];
    if (g == objective_group) scored_from = i, scored_count = group.count;
    for (int k = 0; k < group.count; ++k, ++i) {
      const Pose& pose = (*poses)[i];
      world.AddRobot(group.role, pose.position, pose.heading, DeriveSeed(seed, "noise", i), group.led);
      controllers.push_back(group.controllers(k, DeriveSeed(seed, "controller", i)));
      if (!controllers.back()) {
        return absl::InvalidArgumentError("controller factory returned no controller for robot " +
                                          std::to_string(i));
      }
    }
  }

  std::vector<RobotSnapshot> snapshots(total);
  auto report = [&](int step) {
    if (observer == nullptr) return;
    for (int i = 0; i < total; ++i) snapshots[i] = world.Snapshot(i);
    observer->OnStep(step, snapshots);
  };
  std::vector<Vec2> scored(scored_count);
  auto value = [&] {
    for (int k = 0; k < scored_count; ++k) scored[k] = world.position(scored_from + k);
    return ObjectiveValue(setup.objective, setup.arena, scored);
  };
  const bool mean_over_time = setup.objective.mean_over_time;
  double sum = 0.0;
  report(0);
  for (int step = 1; step <= settings.control_steps; ++step) {
    if (stop != nullptr && stop->load(std::memory_order_relaxed)) {
      return absl::CancelledError("stopped before control step " + std::to_string(step));
    }
    for (int i = 0; i < total; ++i) world.SetReads(i, controllers[i]->Reads());
    world.Sense();
    for (int i = 0; i < total; ++i) {
      Actuators act;
      controllers[i]->Step(world.readings(i), act);
      world.SetActuators(i, act);
    }
    world.Advance();
    report(step);
    if (mean_over_time) sum += value();
  }

  double score = 0.0;
  if (!mean_over_time || settings.control_steps == 0) {
    score = value();
  } else {
    score = sum / settings.control_steps;
  }
  return EpisodeResult{score, setup.objective.maximise ? -score : score};
}

}  // namespace shepherd::sim
