// The simulation settings of an episode and the one rule on their values. The simulator
// (worker/sim RunEpisode) refuses settings this validator refuses, and the master refuses a job
// whose settings it refuses at submit (common/job), so a job that is accepted can be evaluated.
// Pure data and a pure function: thread-safe.
#pragma once

#include <cstdint>

#include "absl/status/status.h"

namespace shepherd {

// Everything about an episode other than the scenario, the seed and the controllers.
// Defaults are SPEC section 1-2's values. Bounds (inclusive; checked by
// ValidateSimulationSettings, listed in docs/simulator.md):
//   shepherds, sheep         >= 0, shepherds + sheep <= kMaxRobots (an empty group is valid)
//   control_steps            [0, kMaxControlSteps] (0: score the initial placement)
//   control_period           (0, kMaxControlPeriod] s
//   physics_substeps         [1, kMaxPhysicsSubsteps]
//   velocity_iterations      [1, kMaxSolverIterations]
//   position_iterations      [0, kMaxSolverIterations] (0: Box2D skips position correction)
//   camera_range             finite, > 0 m
//   noise, sleeping, substep_only_near_contact   any
//   proximity_noise, ground_noise, wheel_noise   [0, 1]
//   proximity_range          (0, kMaxProximityRange] m
//   max_wheel_speed          (0, 1] m/s
//   control_steps x (shepherds + sheep) x physics_substeps <= kMaxRobotSubsteps
// The maxima bound what one evaluation may cost (a worker's thread is busy that long).
struct SimulationSettings {
  int shepherds = 5;
  int sheep = 10;
  int control_steps = 1200;       // T = 120 s at 0.1 s a step
  double control_period = 0.1;    // s
  int physics_substeps = 2;       // Box2D world steps per control step
  int velocity_iterations = 4;
  int position_iterations = 2;
  bool noise = true;              // wheel, proximity and ground noise
  // m: an LED is seen iff its horizontal distance from the camera (the robot's centre) is below
  // this. Default: the reference's 3-D test, 0.122 m x tan 73 deg from a camera 0.122 m up to
  // LEDs 0.0765 m up (worker/sim world.h, CameraLedRange).
  double camera_range = 0.39644152086134266;
  bool sleeping = true;           // let Box2D put resting bodies to sleep (docs/simulator.md)
  // One Box2D step instead of physics_substeps in a control step in which no two bodies (and no
  // body and wall) can touch: the same motion up to float rounding (docs/simulator.md). Not on
  // the wire, like `sleeping` (for measurements).
  bool substep_only_near_contact = true;
  // The robot model (SPEC 1's e-puck; a scenario's `robot` block, proto/shepherd/scenario.proto).
  double proximity_noise = 0.05;  // uniform +- this on each proximity reading (with `noise`)
  double ground_noise = 0.05;     // uniform +- this on each ground sample (with `noise`)
  double wheel_noise = 0.05;      // actual wheel speed = target (1 + N(0, this)) (with `noise`)
  double proximity_range = 0.05;  // m from a ray's start (the reading's curve is stretched to it)
  double max_wheel_speed = 0.12;  // m/s: the simulator clamps each wheel's target to +- this
};

inline constexpr int kMaxRobots = 1000;
inline constexpr int kMaxControlSteps = 1'000'000;
inline constexpr double kMaxControlPeriod = 10.0;  // s
inline constexpr int kMaxPhysicsSubsteps = 100;
inline constexpr int kMaxSolverIterations = 100;
// m: within it no more robots fit about one than the simulator's near lists hold (sensors.h).
inline constexpr double kMaxProximityRange = 0.06;
// Walls of an arena (a regular or convex polygon; scenario files).
inline constexpr int kMaxArenaWalls = 64;
inline constexpr double kMaxWheelSpeedLimit = 1.0;  // m/s
// Robot-substeps of one episode (the defaults: 1200 x 15 x 2 = 36 000, about 50 ms on one core;
// the maximum is about five minutes).
inline constexpr std::int64_t kMaxRobotSubsteps = 200'000'000;

// OK, or InvalidArgument naming the first field out of range in one line, e.g.
// "simulation.physics_substeps must be in [1, 100], got 1000".
absl::Status ValidateSimulationSettings(const SimulationSettings& settings);

}  // namespace shepherd
