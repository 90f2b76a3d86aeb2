#include "shepherd/common/start_disc.h"

#include <cmath>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"

namespace shepherd {

double StartDiscRadius(Mission mission, double scale) {
  return (mission == Mission::kAggregation ? 0.80 : 0.25) * scale;
}

int MaxRobotsInStartDisc(double radius) {
  if (!(radius > 0.0)) return 0;
  const double outer = radius + kRobotBodyRadius;
  const double n = kMaxStartDiscCover * outer * outer / (kRobotBodyRadius * kRobotBodyRadius);
  return n >= 2e9 ? 2'000'000'000 : static_cast<int>(std::floor(n));
}

absl::Status CheckRobotsFitStartDisc(int robots, double radius) {
  const int most = MaxRobotsInStartDisc(radius);
  if (robots <= most) return absl::OkStatus();
  return absl::FailedPreconditionError(absl::StrCat(
      robots, " robots do not fit the start disc of radius ", absl::StrFormat("%g", radius),
      " m (at most ", most, ")"));
}

}  // namespace shepherd
