// Scenes shared by the tests and the benchmarks: hand-placed worlds and the scaled arenas
// for larger swarms. One place, so that tests and benchmarks measure the same things.
// Test code: target shepherd_sim_testing, linked by tests/ and bench/ only.
#pragma once

#include <memory>
#include <span>

#include "shepherd/sim/arena.h"
#include "shepherd/sim/episode.h"
#include "shepherd/sim/world.h"

namespace shepherd::sim {

// The default settings with all noise off (ideal sensors and wheels).
SimulationSettings NoiselessSettings();

// One hand-placed robot of a scene.
struct ScenePlacement {
  Role role = Role::kShepherd;
  Vec2 position{};
  double heading = 0.0;
  Led led = Led::kOff;
};

// A world with the given robots (ids in order), each with noise seed = its id.
std::unique_ptr<World> MakeScene(const ArenaModel& arena, std::span<const ScenePlacement> robots,
                                 const SimulationSettings& settings = NoiselessSettings());

// The length scale that keeps the paper's density (15 robots in 2.72 m^2) for `robots`.
double DensityScale(int robots);

// The mission's layout scaled for `robots` robots at the paper's density, and settings with
// a third of them (rounded down) shepherds and the rest sheep. robots = 15 is the paper's.
EpisodeLayout ScaledLayout(Mission mission, int robots);
SimulationSettings ScaledSettings(int robots);

}  // namespace shepherd::sim
