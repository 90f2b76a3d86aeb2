// An episode recorded step by step (every robot's pose and LED, what it sensed and its FSM
// state, the mission's score over time), for the replay viewer. Recording runs the real simulator (sim::RunEpisode) with an
// observer; nothing here changes what the episode does.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "shepherd/sim/arena.h"
#include "shepherd/sim/episode.h"
#include "shepherd/control_interface/robot_io.h"
#include "shepherd/common/scenario.h"

namespace shepherd::experiment {

// What one robot's controller read at a control step, and the state its state machine was in
// after that step (-1: the controller is not a state machine).
struct RobotSensed {
  sim::Readings in;
  int fsm_state = -1;
};

struct EpisodeTrace {
  std::string name;  // the scenario's
  sim::Objective objective;   // what `score` measures
  std::string score_label;    // the objective in words (ObjectiveLabel)
  sim::ArenaModel arena;
  std::string controller;  // the shepherds' controller as the user gave it (label only)
  std::uint64_t seed = 0;
  int shepherds = 0;  // robots of the designed group
  int sheep = 0;      // robots of the other groups
  int scored_first = 0, scored_count = 0;  // the objective's group: robots [first, first + count)
  double control_period = 0.1;  // s
  // steps[t][i]: robot i after control step t (t = 0 is the initial placement).
  std::vector<std::vector<sim::RobotSnapshot>> steps;
  // sensed[t][i]: robot i's readings at control step t (sensed[0]: none yet, all default), in
  // the order of `steps`. Recorded by wrapping the controllers; the episode is unchanged.
  std::vector<std::vector<RobotSensed>> sensed;
  // The objective's value computed from its group's positions at every step (so score.back()
  // equals result.score unless the objective is a mean over time).
  std::vector<double> score;
  sim::EpisodeResult result;
};

// Runs the episode with the paper's layout of the scenario's mission, the sheep of its kind
// and `shepherds`, recording every step. Errors: RunEpisode's.
absl::StatusOr<EpisodeTrace> RecordEpisode(const shepherd::Scenario& scenario,
                                           const sim::SimulationSettings& settings,
                                           std::uint64_t seed,
                                           const sim::ControllerFactory& shepherds,
                                           std::string controller_label);

// The same for any setup (a scenario file's world, its designed group's controllers set), named
// `name`. Errors: RunEpisode's.
absl::StatusOr<EpisodeTrace> RecordEpisode(const sim::EpisodeSetup& setup,
                                           const sim::SimulationSettings& settings,
                                           std::uint64_t seed, std::string name,
                                           std::string controller_label);

// An objective in words over the groups of `setup`, e.g. "F2: sheep outside the white discs,
// lower is better".
std::string ObjectiveLabel(const sim::EpisodeSetup& setup);

}  // namespace shepherd::experiment
