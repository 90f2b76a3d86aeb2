#include "shepherd/common/simulation_settings.h"

#include <cmath>

#include "absl/strings/str_cat.h"

namespace shepherd {
namespace {

absl::Status Bad(const char* field, const char* rule, double value) {
  return absl::InvalidArgumentError(absl::StrCat("simulation.", field, " ", rule, ", got ", value));
}

absl::Status InRange(const char* field, int value, int low, int high) {
  if (value >= low && value <= high) return absl::OkStatus();
  return absl::InvalidArgumentError(
      absl::StrCat("simulation.", field, " must be in [", low, ", ", high, "], got ", value));
}

bool PositiveFinite(double value) { return value > 0.0 && std::isfinite(value); }

}  // namespace

absl::Status ValidateSimulationSettings(const SimulationSettings& s) {
  for (absl::Status st :
       {InRange("shepherds", s.shepherds, 0, kMaxRobots),
        InRange("sheep", s.sheep, 0, kMaxRobots),
        InRange("control_steps", s.control_steps, 0, kMaxControlSteps)}) {
    if (!st.ok()) return st;
  }
  const int robots = s.shepherds + s.sheep;  // no overflow: each is at most kMaxRobots
  if (robots > kMaxRobots) {
    return absl::InvalidArgumentError(absl::StrCat("simulation.shepherds + sheep must be at most ",
                                                   kMaxRobots, ", got ", robots));
  }
  if (!PositiveFinite(s.control_period) || s.control_period > kMaxControlPeriod) {
    return Bad("control_period",
               absl::StrCat("must be in (0, ", kMaxControlPeriod, "] seconds").c_str(),
               s.control_period);
  }
  for (absl::Status st :
       {InRange("physics_substeps", s.physics_substeps, 1, kMaxPhysicsSubsteps),
        InRange("velocity_iterations", s.velocity_iterations, 1, kMaxSolverIterations),
        InRange("position_iterations", s.position_iterations, 0, kMaxSolverIterations)}) {
    if (!st.ok()) return st;
  }
  if (!PositiveFinite(s.camera_range)) {
    return Bad("camera_range", "must be a positive number of metres", s.camera_range);
  }
  const std::int64_t work = static_cast<std::int64_t>(s.control_steps) * robots *
                            s.physics_substeps;  // at most 1e6 x 1000 x 100: no overflow
  if (work > kMaxRobotSubsteps) {
    return absl::InvalidArgumentError(absl::StrCat(
        "simulation.control_steps x (shepherds + sheep) x physics_substeps must be at most ",
        kMaxRobotSubsteps, " (about five minutes an evaluation), got ", work));
  }
  return absl::OkStatus();
}

}  // namespace shepherd
