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

// A group to place: `count` robots in the disc of `radius` about `centre`.
struct PlacementGroup {
  Vec2 centre{};
  double radius = 0.25;
  int count = 0;
};

// PlaceRobots for several groups from one generator: the groups in order, each robot uniform
// in its group's disc, rejecting overlaps with every robot placed before it (of any group) and
// with the walls. One group about (0, 0) gives PlaceRobots' poses. The robots of groups that
// share a disc (the same centre and radius) must fit it together (common/start_disc.h).
absl::StatusOr<std::vector<Pose>> PlaceGroups(const ArenaModel& arena,
                                              const std::vector<PlacementGroup>& groups,
                                              std::uint64_t seed);

}  // namespace shepherd::sim
