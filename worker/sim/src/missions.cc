#include "shepherd/sim/missions.h"

#include "shepherd/common/start_disc.h"

namespace shepherd::sim {

double StartRadius(Mission mission, double scale) { return StartDiscRadius(mission, scale); }

double MeanDistanceToCentroid(std::span<const Vec2> points) {
  if (points.empty()) return 0.0;
  Vec2 centre{};
  for (Vec2 p : points) centre += p;
  centre = centre * (1.0 / static_cast<double>(points.size()));
  double total = 0.0;
  for (Vec2 p : points) total += (p - centre).Length();
  return total / static_cast<double>(points.size());
}

int CountOutsideWhiteDiscs(std::span<const Vec2> points, const ArenaModel& arena) {
  int outside = 0;
  for (Vec2 p : points) {
    bool inside = false;
    for (const FloorDisc& d : arena.discs) {
      if (d.color == FloorColor::kWhite &&
          (p - d.centre).SquaredLength() <= d.radius * d.radius) {
        inside = true;
        break;
      }
    }
    outside += !inside;
  }
  return outside;
}

int CountOutsidePatches(std::span<const Vec2> points, const ArenaModel& arena, FloorColor color) {
  int outside = 0;
  for (Vec2 p : points) {
    bool inside = false;
    for (const FloorDisc& d : arena.discs) {
      if (d.color == color && (p - d.centre).SquaredLength() <= d.radius * d.radius) {
        inside = true;
        break;
      }
    }
    for (const FloorRect& r : arena.rects) {
      if (inside) break;
      inside = r.color == color && p.x >= r.min.x && p.x <= r.max.x && p.y >= r.min.y && p.y <= r.max.y;
    }
    outside += !inside;
  }
  return outside;
}

Objective MissionObjective(Mission mission) {
  Objective objective;
  objective.group = 1;
  objective.term = mission == Mission::kHerding ? ObjectiveTerm::kOutsidePatches
                                                : ObjectiveTerm::kMeanDistanceToCentroid;
  objective.maximise = mission == Mission::kDispersion;
  return objective;
}

double ObjectiveValue(const Objective& objective, const ArenaModel& arena,
                      std::span<const Vec2> group) {
  switch (objective.term) {
    case ObjectiveTerm::kMeanDistanceToCentroid: return MeanDistanceToCentroid(group);
    case ObjectiveTerm::kOutsidePatches:
      return CountOutsidePatches(group, arena, objective.patch_color);
  }
  return 0.0;
}

EpisodeResult ScoreMission(Mission mission, const ArenaModel& arena,
                           std::span<const Vec2> sheep) {
  switch (mission) {
    case Mission::kAggregation: {
      const double f1 = MeanDistanceToCentroid(sheep);
      return {f1, f1};
    }
    case Mission::kDispersion: {
      const double f1 = MeanDistanceToCentroid(sheep);
      return {f1, -f1};
    }
    case Mission::kHerding: {
      const double f2 = CountOutsideWhiteDiscs(sheep, arena);
      return {f2, f2};
    }
  }
  return {};
}

}  // namespace shepherd::sim
