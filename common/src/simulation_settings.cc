#include "shepherd/common/simulation_settings.h"

#include <cmath>
#include <utility>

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
  for (auto [field, value] : {std::pair{"proximity_noise", s.proximity_noise},
                              std::pair{"ground_noise", s.ground_noise},
                              std::pair{"wheel_noise", s.wheel_noise}}) {
    if (!(value >= 0.0 && value <= 1.0)) return Bad(field, "must be in [0, 1]", value);
  }
  if (!(s.proximity_range > 0.0 && s.proximity_range <= kMaxProximityRange)) {
    return Bad("proximity_range", absl::StrCat("must be in (0, ", kMaxProximityRange, "] metres").c_str(), s.proximity_range);
  }
  if (!(s.max_wheel_speed > 0.0 && s.max_wheel_speed <= kMaxWheelSpeedLimit)) {
    return Bad("max_wheel_speed", "must be in (0, 1] metres a second", s.max_wheel_speed);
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
