// World's private state (world.h): the robots, their bodies and their sensors. Private to
// shepherd_sim.
#pragma once

#include <utility>
#include <vector>

#include "physics.h"
#include "robot_state.h"
#include "sensors.h"
#include "shepherd/sim/world.h"

namespace shepherd::sim {

struct World::State {
  State(ArenaModel arena_model, const SimulationSettings& simulation)
      : arena(std::move(arena_model)),
        settings(simulation),
        physics(arena, settings),
        sensors(arena, settings) {}

  ArenaModel arena;
  SimulationSettings settings;
  std::vector<RobotState> robots;
  Physics physics;
  Sensors sensors;  // refers to `arena`
  // Whether the sensors' near lists describe the current poses (a Sense since the last
  // Advance or AddRobot): then the physics may take one step in a contact-free period.
  bool near_lists_current = false;
};

}  // namespace shepherd::sim
