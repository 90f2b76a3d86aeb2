#include "shepherd/sim/testing/scenes.h"

#include <cmath>

#include "shepherd/sim/missions.h"

namespace shepherd::sim {

SimulationSettings NoiselessSettings() {
  SimulationSettings s;
  s.noise = false;
  return s;
}

std::unique_ptr<World> MakeScene(const ArenaModel& arena, std::span<const ScenePlacement> robots,
                                 const SimulationSettings& settings) {
  auto world = std::make_unique<World>(arena, settings);
  for (const ScenePlacement& r : robots) {
    world->AddRobot(r.role, r.position, r.heading, static_cast<std::uint64_t>(world->num_robots()),
                    r.led);
  }
  return world;
}

double DensityScale(int robots) { return std::sqrt(robots / 15.0); }

EpisodeLayout ScaledLayout(Mission mission, int robots) {
  return MissionLayout(mission, DensityScale(robots));
}

SimulationSettings ScaledSettings(int robots) {
  SimulationSettings s;
  s.shepherds = robots / 3;
  s.sheep = robots - s.shepherds;
  return s;
}

}  // namespace shepherd::sim
