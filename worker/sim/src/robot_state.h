// What the world keeps of one robot between control steps: its pose as Box2D last left it,
// its actuators, its own noise generator and its sensor readings with the ground filter.
// Shared by the physics (physics.h) and the sensors (sensors.h); private to shepherd_sim.
#pragma once

#include <array>

#include "shepherd/common/rng.h"
#include "shepherd/control_interface/geometry.h"
#include "shepherd/control_interface/robot_io.h"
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
  // How many samples of ground_history read black (< 0.1) and white (> 0.8): kept up to date
  // as samples come and go (PushGroundSample), so the filter needs no pass over them.
  int ground_black = 0, ground_white = 0;

  // Fills the whole history with `value` (a new robot's) and counts it.
  void FillGroundHistory(double value) {
    ground_history.fill(value);
    ground_black = value < kGroundBlackBelow ? static_cast<int>(ground_history.size()) : 0;
    ground_white = value > kGroundWhiteAbove ? static_cast<int>(ground_history.size()) : 0;
  }
  // Replaces the oldest sample by `value`.
  void PushGroundSample(double value) {
    const double old = ground_history[ground_cursor];
    ground_black += (value < kGroundBlackBelow) - (old < kGroundBlackBelow);
    ground_white += (value > kGroundWhiteAbove) - (old > kGroundWhiteAbove);
    ground_history[ground_cursor] = value;
    if (++ground_cursor == static_cast<int>(ground_history.size())) ground_cursor = 0;
  }

  static constexpr double kGroundBlackBelow = 0.1, kGroundWhiteAbove = 0.8;
};

}  // namespace shepherd::sim
