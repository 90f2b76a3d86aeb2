// Initial placement (SPEC 2): each robot uniform in a disc about the arena's centre with a
// uniform heading, rejecting overlaps with robots placed before it and with the walls.
#pragma once

#include <cstdint>
#include <vector>

#include "absl/status/statusor.h"
#include "shepherd/sim/arena.h"
#include "shepherd/control_interface/geometry.h"

namespace shepherd::sim {

struct Pose {
  Vec2 position{};
  double heading = 0.0;  // rad
};

inline constexpr int kPlacementTries = 1000;

// `count` poses from `seed`, in order (robot 0 first). A robot that cannot be placed in
// kPlacementTries tries: FailedPrecondition naming the robot, the radius and the count.
// InvalidArgument for count < 0 or radius <= 0.
absl::StatusOr<std::vector<Pose>> PlaceRobots(const ArenaModel& arena, double radius, int count,
                                              std::uint64_t seed);

}  // namespace shepherd::sim
