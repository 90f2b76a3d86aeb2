// Scores, costs and placement (SPEC 2).
#include <cmath>
#include <numbers>
#include <vector>

#include "gtest/gtest.h"
#include "shepherd/sim/missions.h"
#include "shepherd/sim/placement.h"
#include "shepherd/sim/world.h"

namespace shepherd::sim {
namespace {

TEST(ArenaTest, OctagonOfThePaper) {
  const ArenaModel arena = MissionArena(Mission::kAggregation);
  EXPECT_NEAR(arena.Area(), 2.72, 0.01);
  const std::vector<Wall> walls = arena.Walls();
  ASSERT_EQ(walls.size(), 8u);
  for (const Wall& w : walls) {
    EXPECT_NEAR((w.b - w.a).Length(), 0.75, 0.001);
    EXPECT_NEAR(Dot(w.normal, w.a), 0.905, 1e-12);
    EXPECT_NEAR(Dot(w.normal, w.b), 0.905, 1e-12);
  }
}

TEST(ArenaTest, HerdingFloorHasFourWhiteDiscs) {
  const ArenaModel arena = MissionArena(Mission::kHerding);
  ASSERT_EQ(arena.discs.size(), 4u);
  for (int k = 0; k < 4; ++k) {
    const double a = (22.5 + 90 * k) * std::numbers::pi / 180;
    EXPECT_EQ(arena.FloorAt(0.6 * Vec2::FromAngle(a)), FloorColor::kWhite);
    EXPECT_EQ(arena.FloorAt(0.89 * Vec2::FromAngle(a)), FloorColor::kWhite);
    EXPECT_EQ(arena.FloorAt(0.29 * Vec2::FromAngle(a)), FloorColor::kGray);
    EXPECT_EQ(arena.FloorAt(0.6 * Vec2::FromAngle(a + std::numbers::pi / 4)), FloorColor::kGray);
  }
  EXPECT_EQ(arena.FloorAt({0, 0}), FloorColor::kGray);
  EXPECT_TRUE(MissionArena(Mission::kDispersion).discs.empty());
}

TEST(MissionTest, F1IsTheMeanDistanceToTheCentroid) {
  const std::vector<Vec2> square = {{1.0, 2.0}, {3.0, 2.0}, {2.0, 1.0}, {2.0, 3.0}};
  EXPECT_DOUBLE_EQ(MeanDistanceToCentroid(square), 1.0);
  const std::vector<Vec2> pair = {{0.0, 0.0}, {0.3, 0.4}};
  EXPECT_DOUBLE_EQ(MeanDistanceToCentroid(pair), 0.25);
  const std::vector<Vec2> same = {{0.1, 0.1}, {0.1, 0.1}};
  EXPECT_DOUBLE_EQ(MeanDistanceToCentroid(same), 0.0);
}

TEST(MissionTest, ScoresAndCostsOfTheThreeMissions) {
  const std::vector<Vec2> sheep = {{0.0, 0.0}, {0.3, 0.4}};
  const EpisodeResult agg = ScoreMission(Mission::kAggregation, MissionArena(Mission::kAggregation), sheep);
  EXPECT_DOUBLE_EQ(agg.score, 0.25);
  EXPECT_DOUBLE_EQ(agg.cost, 0.25);
  const EpisodeResult dis = ScoreMission(Mission::kDispersion, MissionArena(Mission::kDispersion), sheep);
  EXPECT_DOUBLE_EQ(dis.score, 0.25);
  EXPECT_DOUBLE_EQ(dis.cost, -0.25);
}

TEST(MissionTest, F2CountsSheepOutsideTheWhiteDiscs) {
  const ArenaModel arena = MissionArena(Mission::kHerding);
  const double a0 = 22.5 * std::numbers::pi / 180, a1 = 112.5 * std::numbers::pi / 180;
  const std::vector<Vec2> sheep = {
      0.6 * Vec2::FromAngle(a0),          // in disc 0
      0.85 * Vec2::FromAngle(a1),         // in disc 1, near its edge
      {0.0, 0.0},                         // centre: out
      0.6 * Vec2::FromAngle(a0 + 0.8),    // between discs: out
      0.31 * Vec2::FromAngle(a1)};        // 0.29 from disc 1's centre: in
  EXPECT_EQ(CountOutsideWhiteDiscs(sheep, arena), 2);
  const EpisodeResult r = ScoreMission(Mission::kHerding, arena, sheep);
  EXPECT_EQ(r.score, 2.0);
  EXPECT_EQ(r.cost, 2.0);
  EXPECT_EQ(CountOutsideWhiteDiscs(std::vector<Vec2>{0.25 * Vec2::FromAngle(a0)}, arena), 1);
}

TEST(PlacementTest, StaysInItsDiscWithoutOverlaps) {
  for (Mission m : {Mission::kAggregation, Mission::kHerding}) {
    const ArenaModel arena = MissionArena(m);
    const double radius = StartRadius(m);
    const std::vector<Wall> walls = arena.Walls();
    for (std::uint64_t seed = 0; seed < 200; ++seed) {
      auto poses = PlaceRobots(arena, radius, 15, seed);
      ASSERT_TRUE(poses.ok()) << poses.status();
      ASSERT_EQ(poses->size(), 15u);
      for (std::size_t i = 0; i < poses->size(); ++i) {
        const Vec2 p = (*poses)[i].position;
        EXPECT_LE(p.Length(), radius);
        for (const Wall& w : walls) EXPECT_LE(Dot(w.normal, p) + kRobotRadius, w.offset);
        for (std::size_t j = 0; j < i; ++j) {
          EXPECT_GE(((*poses)[j].position - p).Length(), 2 * kRobotRadius);
        }
      }
    }
  }
}

TEST(PlacementTest, FillsTheDiscUniformly) {
  // About a quarter of the robots in the inner half radius (area ratio 1/4).
  int inner = 0, total = 0;
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    auto poses = PlaceRobots(MissionArena(Mission::kAggregation), 0.8, 5, seed);
    ASSERT_TRUE(poses.ok());
    for (const Pose& p : *poses) {
      inner += p.position.Length() < 0.4;
      ++total;
    }
  }
  EXPECT_NEAR(static_cast<double>(inner) / total, 0.25, 0.05);
}

TEST(PlacementTest, SameSeedSamePlacementDifferentSeedDifferent) {
  const ArenaModel arena = MissionArena(Mission::kHerding);
  auto a = PlaceRobots(arena, 0.25, 15, 7);
  auto b = PlaceRobots(arena, 0.25, 15, 7);
  auto c = PlaceRobots(arena, 0.25, 15, 8);
  ASSERT_TRUE(a.ok() && b.ok() && c.ok());
  for (int i = 0; i < 15; ++i) {
    EXPECT_EQ((*a)[i].position, (*b)[i].position);
    EXPECT_EQ((*a)[i].heading, (*b)[i].heading);
  }
  EXPECT_NE((*a)[0].position, (*c)[0].position);
}

TEST(PlacementTest, ImpossiblePlacementIsAClearError) {
  auto poses = PlaceRobots(MissionArena(Mission::kHerding), 0.1, 40, 1);
  ASSERT_FALSE(poses.ok());
  EXPECT_EQ(poses.status().code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_EQ(poses.status().message(), "40 robots do not fit the start disc of radius 0.1 m (at most 5)");
  EXPECT_EQ(PlaceRobots(MissionArena(Mission::kHerding), 0.0, 4, 1).status().code(),
            absl::StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace shepherd::sim
