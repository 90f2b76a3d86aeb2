// Scenario files (proto/shepherd/scenario.proto, configs/scenarios/*.txtpb) and the one rule a
// scenario must follow so that every episode of it can be placed and scored. The client checks
// a file before it sends it, the master at submit (ValidateJobSpec) and the worker before it
// builds a world of it (worker/eval scenario_world.h): all three call ResolveScenario.
// Pure functions: thread-safe.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "shepherd/common/scenario.h"
#include "shepherd/common/simulation_settings.h"
#include "shepherd/job.pb.h"
#include "shepherd/scenario.pb.h"

namespace shepherd {

inline constexpr std::size_t kMaxScenarioTextBytes = 64 * 1024;
inline constexpr int kMaxArenaSides = kMaxArenaWalls;  // walls of a regular or convex arena
inline constexpr int kMaxOtherGroups = 16;
inline constexpr int kMaxFloorPatches = 64;    // discs and rectangles together (each costs every robot a test a step)
inline constexpr double kMaxArenaRadius = 50.0;  // m, centre to the farthest corner

// The text of one of the paper's nine (configs/scenarios/NAME.txtpb, built in).
std::string_view PaperScenarioText(const Scenario& scenario);

// Whether a scenario argument names a file rather than one of the nine: it holds a '/' or ends
// in ".txtpb".
bool IsScenarioPath(std::string_view arg);

// A scenario as given: its text and where it came from.
struct ScenarioSource {
  std::string name;    // the scenario's own `name`
  std::string text;    // the file's text (a built-in one's for a name of the nine)
  std::string origin;  // the path, or the name of the nine
};

// A name of the nine or the path of a scenario file (read with ReadBoundedFile, at most
// kMaxScenarioTextBytes), parsed and checked with default simulation settings. Errors: as
// ParseScenario for a bad name, a missing or unreadable file, or as ResolveScenario.
absl::StatusOr<ScenarioSource> ReadScenarioArg(std::string_view arg);

// The world of a scenario with a job's settings.
struct ResolvedScenario {
  // The scenario with the job's simulation overrides applied (ApplySimulationOverrides).
  proto::ScenarioSpec spec;
  // The episode's settings: shepherds = the designed group's count, sheep = the other groups'
  // robots, control steps and period and the robot model from the scenario, the numerical
  // settings (physics sub-steps, solver iterations) from the job.
  SimulationSettings settings;
};

// Parses `text` (named `source_name` in errors), applies `simulation` (ApplySimulationOverrides)
// and checks the result (ValidateScenario, ValidateSimulationSettings). Errors: InvalidArgument
// in one line, "SOURCE:LINE:COLUMN: message" for a syntax error, "SOURCE:LINE:COLUMN: FIELD:
// message" for a rule (the position of the field, or of the nearest enclosing one the text
// holds), e.g. "two.txtpb:7:3: others[0].start: the start disc of radius 2 m does not fit
// the arena".
absl::StatusOr<ResolvedScenario> ResolveScenario(std::string_view text, std::string_view source_name,
                                                 const proto::SimulationSettings& simulation = {});

// The rules, on a parsed scenario: a name; an arena (regular: 3..64 sides, apothem > 0; convex:
// 3..64 corners counter-clockwise, strictly convex, around (0, 0)) within kMaxArenaRadius;
// finite patches (at most kMaxFloorPatches); a designed group without software and at most
// kMaxOtherGroups others with software, each with a count >= 0 and a start disc inside the
// arena; groups that share a start disc (the same centre and radius) fit it together
// (common/start_disc.h), different start discs do not overlap; unique group names; EvoCMY
// genomes well formed; an objective term over a named group, and for OUTSIDE_PATCHES some
// patch of its colour. Error: InvalidArgument "FIELD: message".
absl::Status ValidateScenario(const proto::ScenarioSpec& spec);

// A job's `simulation` fields that are set, written into the scenario: shepherds -> the
// designed group's count, sheep -> the first other group's count, control_steps,
// control_period, noise and camera_range -> the scenario's.
void ApplySimulationOverrides(const proto::SimulationSettings& simulation, proto::ScenarioSpec& spec);

// ResolvedScenario::settings for a scenario (overrides applied) and the job's simulation.
SimulationSettings ScenarioSettings(const proto::ScenarioSpec& spec,
                                    const proto::SimulationSettings& simulation);

// The groups' names with their defaults filled in ("shepherds", "sheep", "group2", ...).
std::string GroupName(const proto::ScenarioSpec& spec, int group);  // 0: designed, 1..: others

}  // namespace shepherd
