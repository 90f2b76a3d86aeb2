// The missions' start discs, scores and costs (SPEC 2).
#pragma once

#include <span>

#include "shepherd/sim/arena.h"
#include "shepherd/sim/episode.h"
#include "shepherd/control_interface/geometry.h"
#include "shepherd/common/scenario.h"

namespace shepherd::sim {

// Radius (m) of the disc about the centre in which the robots start, for the paper's arena;
// multiplied by `scale` for a scaled arena (see MissionArena). common/start_disc.h's
// StartDiscRadius, where the master's submit check reads it too.
double StartRadius(Mission mission, double scale = 1.0);

// F1: mean distance (m) of the points to their centre of mass; 0 for no points.
double MeanDistanceToCentroid(std::span<const Vec2> points);

// F2: how many points lie inside no white disc of the arena's floor.
int CountOutsideWhiteDiscs(std::span<const Vec2> points, const ArenaModel& arena);

// F2 for any colour: how many points lie inside no disc and no rectangle of `color`.
int CountOutsidePatches(std::span<const Vec2> points, const ArenaModel& arena, FloorColor color);

// The paper's objective of a mission over the sheep (group 1): aggregation minimises F1,
// dispersion maximises it, herding minimises F2 over the white patches (SPEC 2).
Objective MissionObjective(Mission mission);

// The value of an objective's term for its group's positions (Objective in episode.h).
double ObjectiveValue(const Objective& objective, const ArenaModel& arena,
                      std::span<const Vec2> group);

// The mission's score (the paper's objective) and cost (what optimizers minimize) for the
// sheep's final positions: aggregation F1 / F1, dispersion F1 / -F1, herding F2 / F2.
EpisodeResult ScoreMission(Mission mission, const ArenaModel& arena,
                           std::span<const Vec2> sheep);

}  // namespace shepherd::sim
