#include "shepherd/sim/placement.h"

#include <cmath>
#include <numbers>
#include <string>

#include "shepherd/common/rng.h"
#include "shepherd/common/start_disc.h"
#include "shepherd/sim/world.h"

namespace shepherd::sim {

static_assert(kRobotRadius == kRobotBodyRadius, "the start disc's rule is for this robot");

absl::StatusOr<std::vector<Pose>> PlaceRobots(const ArenaModel& arena, double radius, int count,
                                              std::uint64_t seed) {
  if (count < 0) return absl::InvalidArgumentError("robot count must be >= 0");
  if (!(radius > 0.0)) return absl::InvalidArgumentError("start radius must be > 0");
  // More robots than the start disc's rule allows would fail here more often than not.
  if (absl::Status fits = CheckRobotsFitStartDisc(count, radius); !fits.ok()) return fits;
  const std::vector<Wall> walls = arena.Walls();
  Rng rng(seed);
  std::vector<Pose> poses;
  poses.reserve(count);
  for (int i = 0; i < count; ++i) {
    bool placed = false;
    for (int attempt = 0; attempt < kPlacementTries && !placed; ++attempt) {
      // sqrt of a uniform gives a uniform density over the disc's area.
      const double r = radius * std::sqrt(rng.Uniform());
      const double a = rng.Uniform(0.0, 2.0 * std::numbers::pi);
      const double heading = rng.Uniform(-std::numbers::pi, std::numbers::pi);
      const Vec2 p = r * Vec2::FromAngle(a);
      bool free = true;
      for (const Wall& w : walls) {
        if (Dot(w.normal, p) + kRobotRadius > w.offset) free = false;
      }
      for (const Pose& other : poses) {
        if ((other.position - p).SquaredLength() < 4.0 * kRobotRadius * kRobotRadius) {
          free = false;
          break;
        }
      }
      if (free) {
        poses.push_back({p, heading});
        placed = true;
      }
    }
    if (!placed) {
      return absl::FailedPreconditionError(
          "cannot place robot " + std::to_string(i) + " of " + std::to_string(count) +
          " in the start disc of radius " + std::to_string(radius) + " m after " +
          std::to_string(kPlacementTries) + " tries");
    }
  }
  return poses;
}

}  // namespace shepherd::sim
