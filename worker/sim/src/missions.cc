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
