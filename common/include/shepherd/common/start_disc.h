// The start disc of a mission (SPEC 2): the disc about the arena's centre in which an episode's
// robots are placed, and the one rule on how many fit. The simulator's placement
// (worker/sim PlaceRobots) refuses a count this rule refuses, and the master refuses at submit a
// job whose robots do not fit the start disc of its scenario or of any of its instances
// (common/job), so an accepted job is not failed by its first placement.
// Pure functions: thread-safe.
#pragma once

#include "absl/status/status.h"
#include "shepherd/common/scenario.h"

namespace shepherd {

inline constexpr double kRobotBodyRadius = 0.035;  // m (SPEC 1; the simulator's kRobotRadius)

// The start disc's radius in m: 0.80 for aggregation, 0.25 otherwise, times `scale` (larger
// swarms at the same density).
double StartDiscRadius(Mission mission, double scale = 1.0);

// At most this share of the disc of radius (start radius + body radius), which holds every
// robot's body, may be covered by robots. Random placement (1 000 tries a robot) starts to fail
// at about 0.39 (herding, 26 robots: 1 episode in 400) and always fails by 0.54; below 0.36 no
// failure was seen in 400 seeds (docs/simulator.md).
inline constexpr double kMaxStartDiscCover = 0.35;

// The most robots the rule lets into a start disc of `radius` m (0 for a radius <= 0).
int MaxRobotsInStartDisc(double radius);

// OK, or FailedPrecondition in one line when `robots` exceed MaxRobotsInStartDisc(radius), e.g.
// "1000 robots do not fit the start disc of radius 0.25 m (at most 23)".
absl::Status CheckRobotsFitStartDisc(int robots, double radius);

}  // namespace shepherd
