#include "shepherd/control/sheep.h"

#include "gtest/gtest.h"

namespace shepherd::control {
namespace {

using sim::Actuators;
using sim::CameraColor;
using sim::Led;
using sim::Readings;
using shepherd::SheepKind;
using sim::Vec2;

Readings Seeing(CameraColor c, Vec2 v) {
  Readings in;
  in.camera[static_cast<int>(c)] = {true, v};
  return in;
}

Actuators StepOnce(SheepKind kind, const Readings& in) {
  Sheep sheep(kind);
  Actuators out;
  sheep.Step(in, out);
  return out;
}

TEST(SheepTest, StandsStillAndYellowWhenNothingHappens) {
  for (SheepKind k : {SheepKind::kAttraction, SheepKind::kRepulsion,
                      SheepKind::kAttractionRepulsion}) {
    const Actuators out = StepOnce(k, Readings{});
    EXPECT_EQ(out.left_speed, 0.0);
    EXPECT_EQ(out.right_speed, 0.0);
    EXPECT_EQ(out.led, Led::kYellow);
  }
}

TEST(SheepTest, AttractedSheepTurnsTowardMagentaOnItsLeft) {
  const Readings in = Seeing(CameraColor::kMagenta, {0.0, 0.05});
  const Actuators c1 = StepOnce(SheepKind::kAttraction, in);
  EXPECT_LT(c1.left_speed, c1.right_speed);
  // C2 ignores magenta.
  const Actuators c2 = StepOnce(SheepKind::kRepulsion, in);
  EXPECT_EQ(c2.left_speed, 0.0);
  EXPECT_EQ(c2.right_speed, 0.0);
}

TEST(SheepTest, RepelledSheepTurnsAwayFromCyanOnItsLeft) {
  const Readings in = Seeing(CameraColor::kCyan, {0.0, 0.05});
  const Actuators c2 = StepOnce(SheepKind::kRepulsion, in);
  EXPECT_GT(c2.left_speed, c2.right_speed);
  const Actuators c1 = StepOnce(SheepKind::kAttraction, in);
  EXPECT_EQ(c1.left_speed, 0.0);
}

TEST(SheepTest, RepulsionComesBeforeAttractionForC3) {
  Readings in = Seeing(CameraColor::kCyan, {0.05, 0.0});
  in.camera[static_cast<int>(CameraColor::kMagenta)] = {true, {0.05, 0.0}};
  const Actuators c3 = StepOnce(SheepKind::kAttractionRepulsion, in);
  // Eluding cyan straight ahead means turning on the spot.
  EXPECT_LT(c3.left_speed * c3.right_speed, 0.0);
}

TEST(SheepTest, TouchedSheepDrivesAwayFromTheContact) {
  Readings in;
  in.proximity_vector = {0.5, 0.0};  // something ahead
  const Actuators out = StepOnce(SheepKind::kAttraction, in);
  EXPECT_LT(out.left_speed * out.right_speed, 0.0);  // turns around
  in.proximity_vector = {-0.5, 0.0};                 // pushed from behind
  const Actuators ahead = StepOnce(SheepKind::kAttraction, in);
  EXPECT_EQ(ahead.left_speed, sim::kMaxWheelSpeed);
  EXPECT_EQ(ahead.right_speed, sim::kMaxWheelSpeed);
  in.proximity_vector = {-0.05, 0.0};  // below the 0.1 threshold
  const Actuators still = StepOnce(SheepKind::kAttraction, in);
  EXPECT_EQ(still.left_speed, 0.0);
}

TEST(SheepTest, WhiteFloorHaltsForGood) {
  Sheep sheep(SheepKind::kAttractionRepulsion);
  Readings white;
  white.ground = sim::FloorColor::kWhite;
  Actuators out;
  sheep.Step(white, out);
  EXPECT_TRUE(sheep.halted());
  EXPECT_EQ(out.led, Led::kOff);
  Readings lure = Seeing(CameraColor::kMagenta, {0.0, 0.05});
  lure.proximity_vector = {0.5, 0.0};
  for (int i = 0; i < 10; ++i) {
    sheep.Step(lure, out);
    EXPECT_EQ(out.left_speed, 0.0);
    EXPECT_EQ(out.right_speed, 0.0);
    EXPECT_EQ(out.led, Led::kOff);
  }
}

}  // namespace
}  // namespace shepherd::control
