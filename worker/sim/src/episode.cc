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
  const int total = settings.shepherds + settings.sheep;
  absl::StatusOr<std::vector<Pose>> poses =
      PlaceRobots(layout.arena, layout.start_radius, total, DeriveSeed(seed, "placement", 0));
  if (!poses.ok()) return poses.status();

  World world(layout.arena, settings);
  std::vector<std::unique_ptr<Controller>> controllers;
  controllers.reserve(total);
  for (int i = 0; i < total; ++i) {
    const bool is_shepherd = i < settings.shepherds;
    const Pose& pose = (*poses)[i];
    world.AddRobot(is_shepherd ? Role::kShepherd : Role::kSheep, pose.position, pose.heading,
                   DeriveSeed(seed, "noise", i), is_shepherd ? Led::kOff : Led::kYellow);
    const std::uint64_t controller_seed = DeriveSeed(seed, "controller", i);
    controllers.push_back(is_shepherd ? shepherds(i, controller_seed)
                                      : sheep(i - settings.shepherds, controller_seed));
    if (!controllers.back()) {
      return absl::InvalidArgumentError("controller factory returned no controller for robot " +
                                        std::to_string(i));
    }
  }

  std::vector<RobotSnapshot> snapshots(total);
  auto report = [&](int step) {
    if (observer == nullptr) return;
    for (int i = 0; i < total; ++i) snapshots[i] = world.Snapshot(i);
    observer->OnStep(step, snapshots);
  };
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
  }

  std::vector<Vec2> sheep_positions;
  sheep_positions.reserve(settings.sheep);
  for (int i = settings.shepherds; i < total; ++i) sheep_positions.push_back(world.position(i));
  return ScoreMission(scenario.mission, layout.arena, sheep_positions);
}

}  // namespace shepherd::sim
