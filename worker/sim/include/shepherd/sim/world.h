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

#include <array>
#include <cstdint>
#include <memory>
#include <span>

#include "shepherd/sim/arena.h"
#include "shepherd/sim/episode.h"
#include "shepherd/control_interface/robot_io.h"

namespace shepherd::sim {

inline constexpr double kRobotRadius = 0.035;       // m (SPEC 1)
inline constexpr double kRobotMass = 0.2;           // kg
inline constexpr double kWheelDistance = 0.053;     // m, between the wheels
inline constexpr double kProximityRayStart = 0.036; // m from the centre, where each ray starts
inline constexpr double kProximityRange = 0.05;     // m, from the ray's start
inline constexpr double kProximityNoise = 0.05;     // uniform +- this
inline constexpr double kGroundNoise = 0.05;        // uniform +- this
inline constexpr double kWheelNoiseSd = 0.05;       // actual = target (1 + N(0, sd))
inline constexpr int kGroundHistorySteps = 5;
// The camera and the LEDs (SPEC 1): heights above the floor, the aperture, and the LEDs' body
// offsets (m, x ahead, y left). The horizontal range that follows, sqrt((0.122 tan 73)^2 -
// (0.122 - 0.0765)^2) = 0.39644 m, is SimulationSettings::camera_range's default.
inline constexpr double kCameraHeight = 0.122;
inline constexpr double kLedHeight = 0.0765;
inline constexpr double kCameraApertureDegrees = 73.0;
inline constexpr int kNumLeds = 3;
inline constexpr std::array<Vec2, kNumLeds> kLedOffsets = {
    Vec2{0.018, 0.03118}, Vec2{0.018, -0.03118}, Vec2{-0.036, 0.0}};
// The wheels' drive, the reference simulator's (docs/simulator.md, "Wheels"; the code is
// drive.h): a control period is kDriveSubsteps equal sub-steps; in each the body first moves
// with the velocity it has, then its velocity moves toward the wheels' (set once a period, along
// the period's start heading) by at most kWheelAcceleration x the sub-step, and its turn rate
// goes to the wheels' at once. From rest at 0.12 m/s the first period covers 0.945 cm.
inline constexpr int kDriveSubsteps = 10;
inline constexpr double kWheelAcceleration = 3.75;  // m/s^2: 0.0375 m/s a sub-step of 0.01 s

// API angles of the proximity readings (rad, counter-clockwise from the heading; SPEC 1): the
// angle a_i that P gives reading i, not the ray's direction.
std::span<const double> ProximityAngles();
// Body angles of the proximity rays (rad): 11.25 + 45 i degrees.
std::span<const double> ProximityRayAngles();
// The proximity reading for an obstacle at distance d (m) from a ray's start, before noise.
double ProximityValue(double d);
// A camera's horizontal LED range (m) for the given heights and aperture: the 3-D distance
// camera-LED below kCameraHeight tan(aperture).
double CameraLedRange(double camera_height, double led_height, double aperture_degrees);

// Whether Box2D's per-step profiling timer is switched off (see box2d_timer.cc); for tests.
bool Box2dTimerDisabled();

// One LED a camera sees (SPEC 1): what the camera's blob list would hold. Recorded only for
// inspection (World::RecordBlobs); controllers get the sums in Readings::camera.
struct Blob {
  int robot = 0;             // whose LED
  int led = 0;               // which of its kNumLeds LEDs
  CameraColor colour = CameraColor::kCyan;
  double distance_cm = 0.0;  // horizontal, from the viewer's centre to the LED
  double angle = 0.0;        // rad, counter-clockwise from the viewer's heading
};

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
  // With `on`, every later Sense() also keeps each robot's blobs (in the order the neighbour
  // pass meets them), read by blobs(id). Off by default (it costs a vector append per blob).
  void RecordBlobs(bool on);
  std::span<const Blob> blobs(int id) const;

  // What robot `id`'s readings of the next Sense() need (Controller::Reads; default all): the
  // rest stays empty (SensorReads) and costs nothing but its noise draws.
  void SetReads(int id, SensorReads reads);

  // Sets robot `id`'s wheel targets (clamped to +-kMaxWheelSpeed) and LED.
  void SetActuators(int id, const Actuators& actuators);

  // Runs the physics for one control period: draws each robot's wheel noise once, then
  // settings.physics_substeps Box2D steps with velocities set from the wheels at each; one step
  // instead when settings.substep_only_near_contact, Sense() ran since the last Advance (its
  // near lists describe these poses) and no body can touch another body or a wall in this period.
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
  // How many Advance calls took one Box2D step because no contact could happen (for tests and
  // measurements).
  std::int64_t single_step_periods() const;

 private:
  // The robots, the physics, the neighbour grid and the sensors (world_state.h).
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace shepherd::sim
