#include "shepherd/control/behaviours.h"

#include <cmath>
#include <numbers>

#include "gtest/gtest.h"
#include "shepherd/control/simple_shepherds.h"

namespace shepherd::control {
namespace {

using sim::Actuators;
using sim::CameraColor;
using sim::Readings;
using sim::Vec2;

constexpr double kV = sim::kMaxWheelSpeed;

Actuators Steer(Vec2 r) {
  Actuators out;
  SteerTowards(r, out);
  return out;
}

TEST(SteerTowardsTest, StraightAheadRunsBothWheelsAtFullSpeed) {
  const Actuators a = Steer({1.0, 0.0});
  EXPECT_DOUBLE_EQ(a.left_speed, kV);
  EXPECT_DOUBLE_EQ(a.right_speed, kV);
}

TEST(SteerTowardsTest, LeftTargetSlowsTheLeftWheel) {
  const Actuators a = Steer(Vec2::FromAngle(std::numbers::pi / 3));
  EXPECT_NEAR(a.left_speed, kV * 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(a.right_speed, kV);
}

TEST(SteerTowardsTest, RightTargetSlowsTheRightWheel) {
  const Actuators a = Steer(Vec2::FromAngle(-std::numbers::pi / 3));
  EXPECT_DOUBLE_EQ(a.left_speed, kV);
  EXPECT_NEAR(a.right_speed, kV * 0.5, 1e-12);
}

TEST(SteerTowardsTest, BehindTurnsOnTheSpot) {
  const Actuators left = Steer({-1.0, 1e-9});
  EXPECT_NEAR(left.left_speed, -kV, 1e-12);
  EXPECT_DOUBLE_EQ(left.right_speed, kV);
  const Actuators right = Steer({-1.0, -1e-9});
  EXPECT_DOUBLE_EQ(right.left_speed, kV);
  EXPECT_NEAR(right.right_speed, -kV, 1e-12);
}

TEST(DirectionsTest, CirclingAddsFiveTimesMinusP) {
  Readings in;
  in.proximity_vector = {0.1, 0.0};
  const Vec2 r = CirclingDirection(in, 90.0);
  EXPECT_NEAR(r.x, -0.5, 1e-12);
  EXPECT_NEAR(r.y, 1.0, 1e-12);
}

TEST(DirectionsTest, FollowingGoesToTheColourOrStraightWhenUnseen) {
  Readings in;
  Vec2 r = FollowingDirection(in, CameraColor::kMagenta);
  EXPECT_NEAR(r.x, 1.0, 1e-12);
  EXPECT_NEAR(r.y, 0.0, 1e-12);
  in.camera[static_cast<int>(CameraColor::kMagenta)] = {true, {0.0, 0.02}};
  in.proximity_vector = {0.0, -0.1};
  r = FollowingDirection(in, CameraColor::kMagenta);
  EXPECT_NEAR(r.x, 0.0, 1e-12);
  EXPECT_NEAR(r.y, 1.6, 1e-12);
  // Another colour does not matter.
  r = FollowingDirection(in, CameraColor::kCyan);
  EXPECT_NEAR(r.x, 1.0, 1e-12);
}

TEST(DirectionsTest, ElusionGoesAwayFromTheColourOrStraightWhenUnseen) {
  Readings in;
  in.proximity_vector = {0.2, 0.0};
  Vec2 r = ElusionDirection(in, CameraColor::kCyan);
  EXPECT_NEAR(r.x, 0.0, 1e-12);
  in.camera[static_cast<int>(CameraColor::kCyan)] = {true, {0.0, 0.05}};
  r = ElusionDirection(in, CameraColor::kCyan);
  EXPECT_NEAR(r.x, -1.0, 1e-12);
  EXPECT_NEAR(r.y, -1.0, 1e-12);
}

TEST(ExplorationTest, GoesStraightWithoutObstacle) {
  Exploration e(10);
  Rng rng(1);
  Readings in;
  Actuators out;
  e.Step(in, rng, out);
  EXPECT_DOUBLE_EQ(out.left_speed, kV);
  EXPECT_DOUBLE_EQ(out.right_speed, kV);
}

TEST(ExplorationTest, TurnsAwayForAtMostTauStepsThenGoesStraight) {
  for (int seed = 0; seed < 20; ++seed) {
    const int tau = 7;
    Exploration e(tau);
    Rng rng(seed);
    Readings obstacle_right;
    obstacle_right.proximity_vector = Vec2::FromAngle(-0.3) * 0.5;
    Actuators out;
    e.Step(obstacle_right, rng, out);
    EXPECT_LT(out.left_speed, 0.0);  // turning left, on the spot
    EXPECT_GT(out.right_speed, 0.0);
    int turning = 1;
    Readings clear;
    for (int i = 0; i < 200 && out.left_speed < 0.0; ++i) {
      e.Step(clear, rng, out);
      if (out.left_speed < 0.0) ++turning;
    }
    EXPECT_GE(turning, 1);
    EXPECT_LE(turning, tau);
    EXPECT_DOUBLE_EQ(out.left_speed, kV);
    EXPECT_DOUBLE_EQ(out.right_speed, kV);
  }
}

TEST(ExplorationTest, TurnsRightForAnObstacleOnTheLeftAndIgnoresOnesBehind) {
  Exploration e(5);
  Rng rng(3);
  Readings in;
  in.proximity_vector = Vec2::FromAngle(0.4) * 0.5;
  Actuators out;
  e.Step(in, rng, out);
  EXPECT_GT(out.left_speed, 0.0);
  EXPECT_LT(out.right_speed, 0.0);
  Exploration behind(5);
  in.proximity_vector = Vec2::FromAngle(2.5) * 0.5;
  behind.Step(in, rng, out);
  EXPECT_DOUBLE_EQ(out.left_speed, kV);
  EXPECT_DOUBLE_EQ(out.right_speed, kV);
}

TEST(ExplorationTest, TurnLengthsCoverOneToTau) {
  const int tau = 4;
  std::array<int, tau + 1> counts{};
  Rng rng(11);
  Readings obstacle;
  obstacle.proximity_vector = {0.5, -0.01};
  Readings clear;
  for (int trial = 0; trial < 400; ++trial) {
    Exploration e(tau);
    Actuators out;
    e.Step(obstacle, rng, out);
    int turning = 1;
    for (;;) {
      e.Step(clear, rng, out);
      if (out.left_speed > 0.0) break;
      ++turning;
    }
    ASSERT_LE(turning, tau);
    ++counts[turning];
  }
  for (int k = 1; k <= tau; ++k) EXPECT_GT(counts[k], 50) << k;
}

TEST(BuiltinShepherdsTest, KnowsStillAndRwalkOnly) {
  auto still = BuiltinShepherdFactory("still");
  ASSERT_TRUE(still.ok());
  auto controller = (*still)(0, 1);
  Readings in;
  Actuators out{0.1, 0.1, sim::Led::kCyan};
  controller->Step(in, out);
  EXPECT_EQ(out.left_speed, 0.0);
  EXPECT_EQ(out.led, sim::Led::kOff);

  auto rwalk = BuiltinShepherdFactory("rwalk");
  ASSERT_TRUE(rwalk.ok());
  controller = (*rwalk)(0, 1);
  controller->Step(in, out);
  EXPECT_EQ(out.left_speed, kV);
  EXPECT_EQ(out.led, sim::Led::kOff);

  auto bad = BuiltinShepherdFactory("walk");
  EXPECT_EQ(bad.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(bad.status().message().find("walk"), std::string_view::npos);
}

}  // namespace
}  // namespace shepherd::control
