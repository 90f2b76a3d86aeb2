// What the world keeps of one robot between control steps: its pose as Box2D last left it,
// its actuators, its own noise generator and its sensor readings with the ground filter.
// Shared by the physics (physics.h) and the sensors (sensors.h); private to shepherd_sim.
#pragma once

#include <array>

#include "shepherd/common/rng.h"
#include "shepherd/sim/geometry.h"
#include "shepherd/sim/robot_io.h"
#include "shepherd/sim/world.h"

namespace shepherd::sim {

struct RobotState {
  Role role = Role::kShepherd;
  Vec2 position{};
  double cos_heading = 1.0, sin_heading = 0.0;
  Led led = Led::kOff;
  double target_left = 0.0, target_right = 0.0;  // m/s, clamped
  Rng noise;
  Readings readings;
  std::array<double, kGroundHistorySteps * kNumGround> ground_history{};
  int ground_cursor = 0;
};

}  // namespace shepherd::sim
