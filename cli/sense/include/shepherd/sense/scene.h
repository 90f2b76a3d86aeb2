// `shepherd sense`'s model check: a hand-placed scene (proto/shepherd/scene.proto) built into a
// noise-free simulated world, every robot's sensor readings before any motion, and every
// robot's pose tick by tick under fixed wheel speeds. The same World, Sense and Advance as an
// episode (worker/sim), so what this reports is what controllers get.
// Pure functions of their arguments: thread-safe. Errors: InvalidArgument, one line naming the
// field (a file's errors start with its path).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "absl/status/statusor.h"
#include "shepherd/scene.pb.h"
#include "shepherd/control_interface/robot_io.h"
#include "shepherd/sim/world.h"

namespace shepherd::sense {

// Parses and checks a scene: at least one robot, at most kMaxRobots; finite numbers; discs of
// radius > 0; apothem >= 0; with the octagon, every robot's body inside the walls.
absl::StatusOr<proto::Scene> ParseScene(std::string_view text, std::string_view source_name);
absl::StatusOr<proto::Scene> LoadSceneFile(const std::string& path);

// One robot's noise-free readings in a scene.
struct RobotSense {
  int id = 0;
  sim::Role role = sim::Role::kShepherd;
  sim::Vec2 position{};  // m
  double heading = 0.0;  // rad
  sim::Led led = sim::Led::kOff;
  sim::Readings readings;          // ground: the filter once its 5 steps all hold this place
  std::vector<sim::Blob> blobs;    // every LED its camera sees
};

// Every robot's readings after placing them, before any motion (Sense is run 5 times, so that
// the ground filter's history is this place's samples; nothing moves in between).
absl::StatusOr<std::vector<RobotSense>> SenseScene(const proto::Scene& scene);

// Every robot's pose after each tick (tick 1..steps) with both wheel targets of every robot at
// left, right (m/s, each in [-0.12, 0.12]) from rest; steps in [1, kMaxSenseSteps].
inline constexpr int kMaxSenseSteps = 100'000;
struct Pose {
  int tick = 0;
  int robot = 0;
  sim::Vec2 position{};  // m
  double yaw = 0.0;      // rad, unwrapped: the start heading plus every tick's turn
};
absl::StatusOr<std::vector<Pose>> DriveScene(const proto::Scene& scene, int steps, double left,
                                             double right);

// The reports: text for people, one JSON object for programs. Numbers in JSON are exact
// (shortest round-trip); text rounds readings to 3 decimals and poses to 0.1 micrometre.
std::string SenseText(const std::vector<RobotSense>& robots);
std::string SenseJson(const std::vector<RobotSense>& robots);
std::string PosesText(const std::vector<Pose>& poses);
std::string PosesJson(const std::vector<Pose>& poses);

}  // namespace shepherd::sense
