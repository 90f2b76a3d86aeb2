// One episode of a scenario: place the robots, run 120 s of control steps, score it.
// This is the simulator's "loop function" (ARGoS3's term): it sets up the arena, drives
// every robot's controller, and computes the mission's score and cost.
#pragma once

#include <atomic>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "shepherd/sim/arena.h"
#include "shepherd/control_interface/robot_io.h"
#include "shepherd/common/scenario.h"
#include "shepherd/common/simulation_settings.h"

namespace shepherd::sim {

// The settings and their bounds are common vocabulary (the master checks them at submit);
// RunEpisode refuses what shepherd::ValidateSimulationSettings refuses.
using shepherd::SimulationSettings;

enum class Role : std::uint8_t { kShepherd = 0, kSheep = 1 };

// The pose and LED of one robot after a control step (for traces and replays).
struct RobotSnapshot {
  int id = 0;  // shepherds first (0..shepherds-1), then sheep
  Role role = Role::kShepherd;
  double x = 0.0, y = 0.0, heading = 0.0;  // m, m, rad
  Led led = Led::kOff;
};

// Receives every robot's state after each control step (step 0 is the initial placement,
// before any control). Called on the episode's thread.
class EpisodeObserver {
 public:
  virtual ~EpisodeObserver() = default;
  virtual void OnStep(int step, std::span<const RobotSnapshot> robots) = 0;
};

struct EpisodeResult {
  double score = 0.0;  // the paper's objective: F1 (metres) or F2 (sheep out of the discs)
  double cost = 0.0;   // what every optimizer minimizes: F1, -F1 or F2 (SPEC 2)
};

// Runs one episode. Same arguments (and the same controllers' behaviour) give the same result
// bit for bit. Errors: invalid settings, or a placement that cannot be found; Cancelled when
// `stop` (if given) is true before a control step (a cancelled job's evaluation, a stopping
// worker: checked between steps, so it returns within one step's time).
// Thread-safe: episodes share nothing, so any number may run at once on different threads.
absl::StatusOr<EpisodeResult> RunEpisode(const Scenario& scenario,
                                         const SimulationSettings& settings, std::uint64_t seed,
                                         const ControllerFactory& shepherds,
                                         const ControllerFactory& sheep,
                                         EpisodeObserver* observer = nullptr,
                                         const std::atomic<bool>* stop = nullptr);

// A disc in which a group's robots start.
struct StartRegion {
  Vec2 centre{};
  double radius = 0.25;  // m
};

// A group of robots: how many, where they start, their LEDs' colour at the start and their
// control software.
struct RobotGroup {
  std::string name;
  Role role = Role::kSheep;  // kShepherd: the designed group (for traces); kSheep: any other
  int count = 0;
  StartRegion start;
  Led led = Led::kOff;
  ControllerFactory controllers;
};

// What an episode scores (proto/shepherd/scenario.proto, ObjectiveSpec).
enum class ObjectiveTerm : std::uint8_t {
  kMeanDistanceToCentroid,  // the paper's F1 (m)
  kOutsidePatches,          // the paper's F2: robots on no patch of `patch_color`
};

struct Objective {
  ObjectiveTerm term = ObjectiveTerm::kMeanDistanceToCentroid;
  int group = 1;                 // index into EpisodeSetup::groups
  bool maximise = false;         // cost = -score
  bool mean_over_time = false;   // the mean over the control steps (after each), not the end
  FloorColor patch_color = FloorColor::kWhite;
};

// Everything an episode happens in (a scenario, built: worker/eval scenario_world.h).
struct EpisodeSetup {
  ArenaModel arena;
  std::vector<RobotGroup> groups;  // robots are numbered group by group, in this order
  Objective objective;
};

// Runs one episode of `setup`: the groups' counts are the setup's (settings.shepherds and
// settings.sheep are not read); the rest of `settings` as in RunEpisode above. Robots are
// placed group by group (PlaceGroups, one generator DeriveSeed(seed, "placement", 0)); robot i
// (numbered over all groups) has noise seed DeriveSeed(seed, "noise", i) and controller seed
// DeriveSeed(seed, "controller", i), and its group's factory gets its index within the group.
absl::StatusOr<EpisodeResult> RunEpisode(const EpisodeSetup& setup, const SimulationSettings& settings,
                                         std::uint64_t seed, EpisodeObserver* observer = nullptr,
                                         const std::atomic<bool>* stop = nullptr);

// Where an episode happens: the arena and the radius of the start disc about its centre.
struct EpisodeLayout {
  ArenaModel arena;
  double start_radius = 0.25;  // m
};

// The paper's layout of a mission (SPEC 2); `scale` multiplies every length, for larger swarms
// at the same density (scale = sqrt(robots / 15)).
EpisodeLayout MissionLayout(Mission mission, double scale = 1.0);

// RunEpisode in a given layout (the scenario still picks the score and the sheep's kind is
// only informative: `sheep` makes their controllers). Robots 0..shepherds-1 are shepherds
// (LEDs off at the start), the rest sheep (yellow at the start). Seeds (seeds.h): placement
// DeriveSeed(seed, "placement", 0); robot i's noise DeriveSeed(seed, "noise", i) and its
// controller's DeriveSeed(seed, "controller", i); factories get the index within the group.
absl::StatusOr<EpisodeResult> RunEpisode(const Scenario& scenario, const EpisodeLayout& layout,
                                         const SimulationSettings& settings, std::uint64_t seed,
                                         const ControllerFactory& shepherds,
                                         const ControllerFactory& sheep,
                                         EpisodeObserver* observer = nullptr,
                                         const std::atomic<bool>* stop = nullptr);

}  // namespace shepherd::sim
