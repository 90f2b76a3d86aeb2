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
  return PlaceGroups(arena, {PlacementGroup{{}, radius, count}}, seed);
}

absl::StatusOr<std::vector<Pose>> PlaceGroups(const ArenaModel& arena,
                                              const std::vector<PlacementGroup>& groups,
                                              std::uint64_t seed) {
  int total = 0;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const PlacementGroup& group = groups[g];
    if (group.count < 0) return absl::InvalidArgumentError("robot count must be >= 0");
    if (!(group.radius > 0.0)) return absl::InvalidArgumentError("start radius must be > 0");
    if (group.count > kMaxRobots) return absl::InvalidArgumentError("too many robots");
    total += group.count;
    if (total > kMaxRobots) return absl::InvalidArgumentError("too many robots");
    // More robots than the start disc's rule allows would fail here more often than not.
    int together = 0;
    bool first = true;
    for (std::size_t h = 0; h < groups.size(); ++h) {
      if (groups[h].centre == group.centre && groups[h].radius == group.radius) {
        together += groups[h].count;
        first = first && h >= g;
      }
    }
    if (!first) continue;
    if (absl::Status fits = CheckRobotsFitStartDisc(together, group.radius); !fits.ok()) return fits;
  }
  const std::vector<Wall> walls = arena.Walls();
  Rng rng(seed);
  std::vector<Pose> poses;
  poses.reserve(total);
  for (const PlacementGroup& group : groups) {
    const bool about_centre = group.centre == Vec2{};
    for (int i = 0; i < group.count; ++i) {
      bool placed = false;
      for (int attempt = 0; attempt < kPlacementTries && !placed; ++attempt) {
        // sqrt of a uniform gives a uniform density over the disc's area.
        const double r = group.radius * std::sqrt(rng.Uniform());
        const double a = rng.Uniform(0.0, 2.0 * std::numbers::pi);
        const double heading = rng.Uniform(-std::numbers::pi, std::numbers::pi);
        const Vec2 p = about_centre ? r * Vec2::FromAngle(a) : group.centre + r * Vec2::FromAngle(a);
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
            "cannot place robot " + std::to_string(poses.size()) + " of " + std::to_string(total) +
            " in the start disc of radius " + std::to_string(group.radius) + " m after " +
            std::to_string(kPlacementTries) + " tries");
      }
    }
  }
  return poses;
}

}  // namespace shepherd::sim
