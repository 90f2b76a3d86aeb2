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
#include <vector>

#include "shepherd/common/rng.h"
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

// Whether Box2D's per-step profiling timer is switched off (see world.cc); for tests.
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

  int num_robots() const { return static_cast<int>(robots_.size()); }
  const ArenaModel& arena() const { return arena_; }
  const SimulationSettings& settings() const { return settings_; }

  // Computes every robot's readings for this control step (draws sensor noise, advances the
  // ground filter). Allocates nothing after the first call.
  void Sense();
  const Readings& readings(int id) const { return robots_[id].readings; }

  // Sets robot `id`'s wheel targets (clamped to +-kMaxWheelSpeed) and LED.
  void SetActuators(int id, const Actuators& actuators);

  // Runs the physics for one control period: draws each robot's wheel noise once, then
  // settings.physics_substeps Box2D steps with velocities set from the wheels at each.
  void Advance();

  Vec2 position(int id) const { return robots_[id].position; }
  double heading(int id) const;  // rad, in (-pi, pi]
  Led led(int id) const { return robots_[id].led; }
  Role role(int id) const { return robots_[id].role; }
  RobotSnapshot Snapshot(int id) const;
  // Whether Box2D has put the robot's body to sleep (it stood still with nothing moving it).
  bool IsAsleep(int id) const;

  // Largest overlap (m) between two robots or between a robot and the outside of the arena
  // (0 if none); for physics tests.
  double MaxOverlap() const;

 private:
  struct Robot {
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
  struct Physics;  // the Box2D world and bodies (world.cc)

  void ReadPoses();
  void BuildGrid();
  void FindNeighbours();
  void VisitPair(int i, int j);
  void SenseRobot(int id);
  // Noise-free reading of ray k of a robot at p with heading (c, s) against the given walls
  // and robots.
  double RayReading(Vec2 p, double c, double s, int k, std::span<const int> wall_ids,
                    std::span<const int> near) const;

  ArenaModel arena_;
  SimulationSettings settings_;
  std::vector<Wall> walls_;
  double wall_free_radius2_ = 0.0;  // inside this radius (squared) no ray reaches a wall
  double base_floor_value_ = 0.5;
  std::vector<Robot> robots_;
  std::unique_ptr<Physics> physics_;
  bool started_ = false;

  // Uniform grid of robot centres for neighbour queries, rebuilt at each Sense().
  double grid_origin_x_ = 0.0, grid_origin_y_ = 0.0, grid_cell_ = 1.0;
  int grid_width_ = 1, grid_height_ = 1;
  std::vector<int> cell_of_robot_;
  std::vector<int> cell_start_;  // size cells + 1
  std::vector<int> cell_items_;  // robot ids sorted by cell
  std::vector<std::array<int, 2>> forward_cells_;  // (dx, dy) of the cells a cell pairs with

  // Per robot, for the neighbour pass (compact copies for cache-friendly pair loops).
  static constexpr int kMaxNear = 24;
  double camera_range2_ = 0.0;
  std::vector<Vec2> positions_;
  std::vector<std::int8_t> colours_;  // CameraColor index of the LED, -1 when off
  std::vector<std::array<ColorSignal, kNumColors>> cameras_;
  std::vector<int> near_count_;
  std::vector<int> near_;  // kMaxNear slots a robot: robots that may cut its rays
};

}  // namespace shepherd::sim
