// The simulated world: an arena, e-puck bodies in a Box2D world, and their RM 3.3 sensors
// and actuators (SPEC 1). Public so that tests and benchmarks can build scenes by hand;
// RunEpisode (episode.h) is the usual way in. Box2D stays behind this interface.
//
// One control step is: Sense() (every robot's readings from the current state), then each
// controller reads readings(i) and the caller passes its choice to SetActuators(i, ...),
// then Advance() (settings.physics_substeps Box2D steps of control_period / substeps each).
// LEDs set in step t are seen by the cameras from step t + 1.
//
// Not thread-safe; different World objects are independent.
#pragma once

#include <cstdint>
#include <memory>
#include <span>

#include "shepherd/sim/arena.h"
#include "shepherd/sim/episode.h"
#include "shepherd/sim/robot_io.h"

namespace shepherd::sim {

inline constexpr double kRobotRadius = 0.035;       // m (SPEC 1)
inline constexpr double kRobotMass = 0.2;           // kg
inline constexpr double kWheelDistance = 0.053;     // m, between the wheels
inline constexpr double kProximityRange = 0.05;     // m, from the body's edge
inline constexpr double kProximityNoise = 0.05;     // uniform +- this
inline constexpr double kGroundNoise = 0.05;        // uniform +- this
inline constexpr double kWheelNoiseSd = 0.05;       // actual = target (1 + N(0, sd))
inline constexpr int kGroundHistorySteps = 5;

// Body angles of the proximity rays (rad, counter-clockwise from the heading; SPEC 1).
std::span<const double> ProximityAngles();
// The proximity reading for an obstacle at distance d (m) along a ray, before noise.
double ProximityValue(double d);

// Whether Box2D's per-step profiling timer is switched off (see box2d_timer.cc); for tests.
bool Box2dTimerDisabled();

class World {
 public:
  World(ArenaModel arena, const SimulationSettings& settings);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  // Adds a robot centred at `position` (m) facing `heading` (rad). `noise_seed` seeds its own
  // sensor and actuator noise. Returns its id (0, 1, ... in order of addition). Robots may be
  // added only before the first Sense().
  int AddRobot(Role role, Vec2 position, double heading, std::uint64_t noise_seed,
               Led led = Led::kOff);

  int num_robots() const;
  const ArenaModel& arena() const;
  const SimulationSettings& settings() const;

  // Computes every robot's readings for this control step (draws sensor noise, advances the
  // ground filter). Allocates nothing after the first call.
  void Sense();
  const Readings& readings(int id) const;

  // Sets robot `id`'s wheel targets (clamped to +-kMaxWheelSpeed) and LED.
  void SetActuators(int id, const Actuators& actuators);

  // Runs the physics for one control period: draws each robot's wheel noise once, then
  // settings.physics_substeps Box2D steps with velocities set from the wheels at each.
  void Advance();

  Vec2 position(int id) const;
  double heading(int id) const;  // rad, in (-pi, pi]
  Led led(int id) const;
  Role role(int id) const;
  RobotSnapshot Snapshot(int id) const;
  // Whether Box2D has put the robot's body to sleep (it stood still with nothing moving it).
  bool IsAsleep(int id) const;

  // Largest overlap (m) between two robots or between a robot and the outside of the arena
  // (0 if none); for physics tests.
  double MaxOverlap() const;

 private:
  // The robots, the physics, the neighbour grid and the sensors (world_state.h).
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace shepherd::sim
