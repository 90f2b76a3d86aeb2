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
  if (s.shepherds < 0) return Bad("shepherds", "must be >= 0", s.shepherds);
  if (s.sheep < 0) return Bad("sheep", "must be >= 0", s.sheep);
  if (s.control_steps < 0) return Bad("control_steps", "must be >= 0", s.control_steps);
  if (!PositiveFinite(s.control_period)) {
    return Bad("control_period", "must be a positive number of seconds", s.control_period);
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
  return absl::OkStatus();
}

}  // namespace shepherd
