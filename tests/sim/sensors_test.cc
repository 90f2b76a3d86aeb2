// RM 3.3 sensors and the differential drive against hand-placed scenes (SPEC 1).
#include <cmath>
#include <numbers>
#include <vector>

#include "gtest/gtest.h"
#include "shepherd/sim/testing/scenes.h"
#include "shepherd/sim/world.h"

namespace shepherd::sim {
namespace {

constexpr double kR = kRobotRadius;
constexpr double kDeg = std::numbers::pi / 180.0;

ArenaModel Plain() { return ArenaModel{}; }

std::unique_ptr<World> Scene(std::vector<ScenePlacement> robots, ArenaModel arena = Plain()) {
  return MakeScene(arena, robots);
}

TEST(ProximityValueTest, MatchesTheSpecCurve) {
  EXPECT_DOUBLE_EQ(ProximityValue(0.0), 1.0);
  EXPECT_NEAR(ProximityValue(0.03), 0.244, 0.001);
  EXPECT_NEAR(ProximityValue(0.039), 0.0975, 0.001);
  EXPECT_DOUBLE_EQ(ProximityValue(0.05), 0.0);
}

TEST(ProximityTest, WallAheadAtKnownDistance) {
  // Wall 0 is x = 0.905. The robot faces it with its front 2 cm away.
  const double gap = 0.02;
  const double x = 0.905 - kR - gap;
  auto world = Scene({{Role::kShepherd, {x, 0.0}, 0.0}});
  world->Sense();
  const Readings& in = world->readings(0);
  const double a17 = 17 * kDeg;
  const double along_17 = (0.905 - (x + kR * std::cos(a17))) / std::cos(a17);
  EXPECT_NEAR(in.proximity[0], ProximityValue(along_17), 1e-6);
  EXPECT_NEAR(in.proximity[7], ProximityValue(along_17), 1e-6);
  const double a50 = 50 * kDeg;
  const double along_50 = (0.905 - (x + kR * std::cos(a50))) / std::cos(a50);
  EXPECT_NEAR(in.proximity[1], along_50 <= 0.05 ? ProximityValue(along_50) : 0.0, 1e-6);
  for (int k = 2; k <= 5; ++k) EXPECT_EQ(in.proximity[k], 0.0) << k;
  EXPECT_GT(in.proximity_vector.x, 0.2);
  EXPECT_NEAR(in.proximity_vector.y, 0.0, 1e-9);
}

TEST(ProximityTest, NothingWithinRangeReadsZero) {
  auto world = Scene({{Role::kShepherd, {0.0, 0.0}, 0.3}});
  world->Sense();
  for (double p : world->readings(0).proximity) EXPECT_EQ(p, 0.0);
  EXPECT_EQ(world->readings(0).proximity_vector, (Vec2{0.0, 0.0}));
}

TEST(ProximityTest, RobotOnTheLeftAtKnownDistances) {
  for (double gap : {0.005, 0.02, 0.03, 0.045}) {
    // Ray 2 (90 degrees) starts at (0, R) and meets the other disc after `gap`.
    auto world = Scene({{Role::kShepherd, {0.0, 0.0}, 0.0},
                        {Role::kSheep, {0.0, 2 * kR + gap}, 1.0}});
    world->Sense();
    const Readings& in = world->readings(0);
    EXPECT_NEAR(in.proximity[2], ProximityValue(gap), 1e-6) << gap;  // float poses
    // P = sum prox_i (cos a_i, sin a_i) over the rays that hit.
    Vec2 expected{};
    for (int k = 0; k < kNumProximity; ++k) {
      expected += in.proximity[k] * Vec2::FromAngle(ProximityAngles()[k]);
    }
    EXPECT_NEAR(in.proximity_vector.x, expected.x, 1e-12);
    EXPECT_NEAR(in.proximity_vector.y, expected.y, 1e-12);
    EXPECT_GT(in.proximity_vector.y, 0.0);
  }
  auto far = Scene({{Role::kShepherd, {0.0, 0.0}, 0.0}, {Role::kSheep, {0.0, 2 * kR + 0.06}, 1.0}});
  far->Sense();
  for (double p : far->readings(0).proximity) EXPECT_EQ(p, 0.0);
}

TEST(ProximityTest, RotatedRobotUsesItsOwnFrame) {
  // Heading 90 degrees: the other robot straight "north" is dead ahead (between rays 0 and 7).
  auto world = Scene({{Role::kShepherd, {0.0, 0.0}, 90 * kDeg},
                      {Role::kSheep, {0.0, 2 * kR + 0.01}, 0.0}});
  world->Sense();
  const Readings& in = world->readings(0);
  EXPECT_GT(in.proximity[0], 0.0);
  EXPECT_NEAR(in.proximity[0], in.proximity[7], 1e-6);
  EXPECT_GT(in.proximity_vector.x, 0.0);
  EXPECT_NEAR(in.proximity_vector.y, 0.0, 1e-6);
}

TEST(ProximityTest, VectorLengthIsCappedAtOne) {
  // Surrounded on all sides, touching.
  std::vector<ScenePlacement> robots = {{Role::kShepherd, {0.0, 0.0}, 0.0}};
  for (int k = 0; k < 6; ++k) {
    robots.push_back({Role::kSheep, (2 * kR + 0.001) * Vec2::FromAngle(k * 60 * kDeg + 0.3), 0});
  }
  robots.push_back({Role::kSheep, (2 * kR + 0.001) * Vec2::FromAngle(0.1), 0});
  auto world = Scene(robots);
  world->Sense();
  EXPECT_LE(world->readings(0).proximity_vector.Length(), 1.0 + 1e-12);
}

TEST(ProximityTest, NoiseStaysInRangeAndVaries) {
  SimulationSettings noisy;
  auto world = MakeScene(Plain(), std::vector<ScenePlacement>{{Role::kShepherd, {0.0, 0.0}, 0.0}},
                         noisy);
  double min = 1.0, max = 0.0;
  for (int step = 0; step < 200; ++step) {
    world->Sense();
    for (double p : world->readings(0).proximity) {
      min = std::min(min, p);
      max = std::max(max, p);
    }
  }
  EXPECT_EQ(min, 0.0);
  EXPECT_GT(max, 0.03);
  EXPECT_LE(max, 0.05);
}

const ColorSignal& Signal(const World& w, int id, CameraColor c) {
  return w.readings(id).color(c);
}

TEST(CameraTest, SeesALitRobotAt39cmButNotAt41cm) {
  for (Led led : {Led::kCyan, Led::kMagenta, Led::kYellow}) {
    const CameraColor colour = static_cast<CameraColor>(static_cast<int>(led) - 1);
    auto near = Scene({{Role::kSheep, {0.0, 0.0}, 0.0}, {Role::kShepherd, {0.39, 0.0}, 0.0, led}});
    near->Sense();
    EXPECT_TRUE(Signal(*near, 0, colour).seen);
    auto far = Scene({{Role::kSheep, {0.0, 0.0}, 0.0}, {Role::kShepherd, {0.41, 0.0}, 0.0, led}});
    far->Sense();
    EXPECT_FALSE(Signal(*far, 0, colour).seen);
    EXPECT_EQ(Signal(*far, 0, colour).vector, (Vec2{0.0, 0.0}));
  }
}

TEST(CameraTest, DoesNotSeeAnUnlitRobotNorOtherColours) {
  auto world = Scene({{Role::kSheep, {0.0, 0.0}, 0.0},
                      {Role::kShepherd, {0.2, 0.0}, 0.0, Led::kOff},
                      {Role::kShepherd, {0.0, 0.2}, 0.0, Led::kMagenta}});
  world->Sense();
  EXPECT_FALSE(Signal(*world, 0, CameraColor::kCyan).seen);
  EXPECT_FALSE(Signal(*world, 0, CameraColor::kYellow).seen);
  EXPECT_TRUE(Signal(*world, 0, CameraColor::kMagenta).seen);
}

TEST(CameraTest, SeesARobotBehindAnother) {
  auto world = Scene({{Role::kSheep, {0.0, 0.0}, 0.0},
                      {Role::kShepherd, {0.1, 0.0}, 0.0, Led::kMagenta},
                      {Role::kShepherd, {0.3, 0.0}, 0.0, Led::kCyan}});
  world->Sense();
  EXPECT_TRUE(Signal(*world, 0, CameraColor::kMagenta).seen);
  EXPECT_TRUE(Signal(*world, 0, CameraColor::kCyan).seen);
}

TEST(CameraTest, VectorMatchesTheFormula) {
  // Observer at (0.1, -0.2) facing 30 degrees; two magenta robots and one cyan.
  const Vec2 o{0.1, -0.2};
  const double heading = 30 * kDeg;
  const std::vector<Vec2> magenta = {{0.3, -0.1}, {-0.1, 0.05}};
  auto world = Scene({{Role::kSheep, o, heading},
                      {Role::kShepherd, magenta[0], 0.0, Led::kMagenta},
                      {Role::kShepherd, magenta[1], 0.0, Led::kMagenta},
                      {Role::kShepherd, {0.1, 0.1}, 0.0, Led::kCyan}});
  world->Sense();
  Vec2 expected{};
  for (Vec2 m : magenta) {
    const Vec2 d = m - o;
    const double d_cm = 100 * d.Length();
    const double theta = d.Angle() - heading;
    expected += (1.0 / (d_cm + 1.0)) * Vec2::FromAngle(theta);
  }
  const ColorSignal& s = Signal(*world, 0, CameraColor::kMagenta);
  EXPECT_TRUE(s.seen);
  EXPECT_NEAR(s.vector.x, expected.x, 1e-6);
  EXPECT_NEAR(s.vector.y, expected.y, 1e-6);
  const ColorSignal& cyan = Signal(*world, 0, CameraColor::kCyan);
  const Vec2 dc = Vec2{0.1, 0.1} - o;
  EXPECT_NEAR(cyan.vector.Length(), 1.0 / (100 * dc.Length() + 1.0), 1e-6);
  EXPECT_NEAR(cyan.vector.Angle(), dc.Angle() - heading, 1e-6);
}

TEST(CameraTest, BlobsCloserThan6cmAreSeenButNotSummed) {
  // Centres 5 cm apart (an overlap no physics step has resolved yet).
  auto world = Scene({{Role::kSheep, {0.0, 0.0}, 0.0},
                      {Role::kShepherd, {0.05, 0.0}, 0.0, Led::kCyan}});
  world->Sense();
  EXPECT_TRUE(Signal(*world, 0, CameraColor::kCyan).seen);
  EXPECT_EQ(Signal(*world, 0, CameraColor::kCyan).vector, (Vec2{0.0, 0.0}));
}

TEST(CameraTest, LedChangesAreSeenAtTheNextSense) {
  auto world = Scene({{Role::kSheep, {0.0, 0.0}, 0.0}, {Role::kShepherd, {0.2, 0.0}, 0.0}});
  world->Sense();
  EXPECT_FALSE(Signal(*world, 0, CameraColor::kCyan).seen);
  world->SetActuators(1, Actuators{0.0, 0.0, Led::kCyan});
  world->Advance();
  world->Sense();
  EXPECT_TRUE(Signal(*world, 0, CameraColor::kCyan).seen);
}

ArenaModel WithDisc(FloorColor base, FloorColor disc) {
  ArenaModel arena;
  arena.base_floor = base;
  arena.discs.push_back({{0.5, 0.0}, 0.2, disc});
  return arena;
}

TEST(GroundTest, WhiteOnlyAfterTheFilterSaysSo) {
  // Ground sensors are 3 cm ahead: at x = 0.27..0.33 they are all on the disc.
  auto world = Scene({{Role::kSheep, {0.3, 0.0}, 0.0}}, WithDisc(FloorColor::kGray,
                                                                  FloorColor::kWhite));
  for (int step = 1; step <= 5; ++step) {
    world->Sense();
    const Readings& in = world->readings(0);
    for (double g : in.ground_samples) EXPECT_EQ(g, 1.0);
    // 3 white samples a step: more than 10 of 15 from the 4th step on.
    EXPECT_EQ(in.ground, step < 4 ? FloorColor::kGray : FloorColor::kWhite) << step;
  }
}

TEST(GroundTest, BlackFloorAndBackToGray) {
  auto world = Scene({{Role::kSheep, {0.0, 0.0}, 0.0}}, WithDisc(FloorColor::kBlack,
                                                                  FloorColor::kGray));
  for (int step = 1; step <= 4; ++step) world->Sense();
  EXPECT_EQ(world->readings(0).ground, FloorColor::kBlack);
  for (double g : world->readings(0).ground_samples) EXPECT_EQ(g, 0.0);
}

TEST(GroundTest, SensorsSitAheadOfTheCentre) {
  // Centre on gray just outside the disc (x = 0.29), sensors at 0.32 on white.
  auto ahead = Scene({{Role::kSheep, {0.29, 0.0}, 0.0}}, WithDisc(FloorColor::kGray,
                                                                   FloorColor::kWhite));
  ahead->Sense();
  for (double g : ahead->readings(0).ground_samples) EXPECT_EQ(g, 1.0);
  auto behind = Scene({{Role::kSheep, {0.29, 0.0}, std::numbers::pi}},
                      WithDisc(FloorColor::kGray, FloorColor::kWhite));
  behind->Sense();
  for (double g : behind->readings(0).ground_samples) EXPECT_EQ(g, 0.5);
}

TEST(DriveTest, NoiselessWheelsFollowTheIdealDifferentialDrive) {
  auto world = Scene({{Role::kShepherd, {0.0, 0.0}, 0.0}});
  const double left = 0.06, right = 0.12;
  for (int step = 0; step < 10; ++step) {  // 1 s
    world->SetActuators(0, Actuators{left, right, Led::kOff});
    world->Advance();
  }
  const double v = 0.5 * (left + right);
  const double w = (right - left) / kWheelDistance;
  EXPECT_NEAR(world->position(0).x, v / w * std::sin(w), 1e-5);
  EXPECT_NEAR(world->position(0).y, v / w * (1 - std::cos(w)), 1e-5);
  EXPECT_NEAR(world->heading(0), w, 1e-5);
}

TEST(DriveTest, TargetsAreClampedToTheMaximumSpeed) {
  auto world = Scene({{Role::kShepherd, {0.0, 0.0}, 0.0}});
  for (int step = 0; step < 10; ++step) {
    world->SetActuators(0, Actuators{0.5, 0.7, Led::kOff});
    world->Advance();
  }
  EXPECT_NEAR(world->position(0).x, kMaxWheelSpeed, 1e-5);
  EXPECT_NEAR(world->position(0).y, 0.0, 1e-6);
}

TEST(DriveTest, WheelNoiseScattersTheDistance) {
  SimulationSettings noisy;
  double min = 1.0, max = 0.0;
  for (int seed = 0; seed < 10; ++seed) {
    World world(Plain(), noisy);
    world.AddRobot(Role::kShepherd, {0.0, 0.0}, 0.0, seed);
    for (int step = 0; step < 10; ++step) {
      world.SetActuators(0, Actuators{0.1, 0.1, Led::kOff});
      world.Advance();
    }
    const double d = world.position(0).Length();
    min = std::min(min, d);
    max = std::max(max, d);
  }
  EXPECT_GT(max - min, 1e-4);
  EXPECT_NEAR(0.5 * (max + min), 0.1, 0.01);
}

}  // namespace
}  // namespace shepherd::sim
