// RM 3.3 sensors and the differential drive against hand-placed scenes (SPEC 1).
#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

#include "gtest/gtest.h"
#include "shepherd/common/rng.h"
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

// Reading of ray k of a robot at p facing `heading` against the wall x = 0.905 (SPEC 1: the
// ray starts at 0.036 m at 11.25 + 45 k degrees; a start beyond the wall line reads 0).
double WallZeroReading(Vec2 p, double heading, int k) {
  const double a = heading + ProximityRayAngles()[k];
  const double start = p.x + kProximityRayStart * std::cos(a);
  if (start >= 0.905 || std::cos(a) <= 0.0) return 0.0;
  const double along = (0.905 - start) / std::cos(a);
  return along <= kProximityRange ? ProximityValue(along) : 0.0;
}

TEST(ProximityTest, RaysLeaveAt11Point25PlusMultiplesOf45Degrees) {
  for (int k = 0; k < kNumProximity; ++k) {
    EXPECT_NEAR(ProximityRayAngles()[k], (11.25 + 45.0 * k) * kDeg, 1e-12) << k;
  }
  const double api[] = {17, 50, 90, 150, 210, 270, 310, 343};
  for (int k = 0; k < kNumProximity; ++k) EXPECT_NEAR(ProximityAngles()[k], api[k] * kDeg, 1e-12);
}

TEST(ProximityTest, WallAheadAtKnownDistance) {
  // Wall 0 is x = 0.905. The robot faces it with its front 2 cm away.
  const double x = 0.905 - kR - 0.02;
  auto world = Scene({{Role::kShepherd, {x, 0.0}, 0.0}});
  world->Sense();
  const Readings& in = world->readings(0);
  for (int k = 0; k < kNumProximity; ++k) {
    EXPECT_NEAR(in.proximity[k], WallZeroReading({x, 0.0}, 0.0, k), 1e-6) << k;
  }
  EXPECT_GT(in.proximity[0], in.proximity[7]);  // ray 0 at 11.25, ray 7 at -33.75 degrees
  for (int k = 2; k <= 5; ++k) EXPECT_EQ(in.proximity[k], 0.0) << k;
  EXPECT_GT(in.proximity_vector.x, 0.2);
}

TEST(ProximityTest, NothingWithinRangeReadsZero) {
  auto world = Scene({{Role::kShepherd, {0.0, 0.0}, 0.3}});
  world->Sense();
  for (double p : world->readings(0).proximity) EXPECT_EQ(p, 0.0);
  EXPECT_EQ(world->readings(0).proximity_vector, (Vec2{0.0, 0.0}));
}

TEST(ProximityTest, RobotOnRayTwoAtKnownDistances) {
  const double a = ProximityRayAngles()[2];  // 101.25 degrees
  for (double gap : {0.005, 0.02, 0.03, 0.045}) {
    // Ray 2 starts at 0.036 (cos a, sin a) and meets the other disc after `gap`.
    auto world = Scene({{Role::kShepherd, {0.0, 0.0}, 0.0},
                        {Role::kSheep, (kProximityRayStart + gap + kR) * Vec2::FromAngle(a), 1.0}});
    world->Sense();
    const Readings& in = world->readings(0);
    EXPECT_NEAR(in.proximity[2], ProximityValue(gap), 1e-5) << gap;  // float poses
    // P = sum prox_i (cos a_i, sin a_i) with the API angles, not the rays'.
    Vec2 expected{};
    for (int k = 0; k < kNumProximity; ++k) {
      expected += in.proximity[k] * Vec2::FromAngle(ProximityAngles()[k]);
    }
    EXPECT_NEAR(in.proximity_vector.x, expected.x, 1e-12);
    EXPECT_NEAR(in.proximity_vector.y, expected.y, 1e-12);
    EXPECT_GT(in.proximity_vector.y, 0.0);
  }
  auto far = Scene({{Role::kShepherd, {0.0, 0.0}, 0.0},
                    {Role::kSheep, (kProximityRayStart + 0.051 + kR) * Vec2::FromAngle(a), 1.0}});
  far->Sense();
  for (double p : far->readings(0).proximity) EXPECT_EQ(p, 0.0);
}

// Every ray against robots in every direction and at every distance within reach, some
// overlapping the viewer: the readings match a plain ray-disc test of every ray against every
// robot (the sensors test only the rays that can meet each robot, sensors.cc).
TEST(ProximityTest, EveryRayMeetsTheRobotsAroundIt) {
  Rng rng(2024);
  int hits = 0;
  for (int scene = 0; scene < 400; ++scene) {
    std::vector<ScenePlacement> robots = {{Role::kShepherd, {0.0, 0.0}, 6.283 * rng.Uniform()}};
    const int others = 1 + static_cast<int>(rng.UniformInt(0, 3));
    for (int i = 0; i < others; ++i) {
      const double d = 0.055 + (kProximityRayStart + kProximityRange + kR - 0.055) * rng.Uniform();
      robots.push_back({Role::kSheep, d * Vec2::FromAngle(6.283 * rng.Uniform()), 0.0});
    }
    auto world = Scene(robots);
    world->Sense();
    const double heading = world->heading(0);
    for (int k = 0; k < kNumProximity; ++k) {
      const Vec2 u = Vec2::FromAngle(heading + ProximityRayAngles()[k]);
      const Vec2 o = world->position(0) + kProximityRayStart * u;
      double t = 1e9;
      bool borderline = false;
      for (int j = 1; j < world->num_robots(); ++j) {
        const Vec2 w = o - world->position(j);
        const double b = Dot(w, u), cc = w.SquaredLength() - kR * kR, disc = b * b - cc;
        borderline = borderline || std::abs(disc) < 1e-9 || std::abs(cc) < 1e-9;
        if (cc > 0.0 && b < 0.0 && disc >= 0.0) t = std::min(t, -b - std::sqrt(disc));
      }
      if (borderline || std::abs(t - kProximityRange) < 1e-6) continue;  // float poses decide
      const double expected = t <= kProximityRange ? ProximityValue(t) : 0.0;
      hits += expected > 0.0;
      EXPECT_NEAR(world->readings(0).proximity[k], expected, 1e-5) << "scene " << scene << " ray " << k;
    }
  }
  EXPECT_GT(hits, 400);
}

TEST(ProximityTest, RotatedRobotUsesItsOwnFrame) {
  // Heading 90 degrees: the other robot 9 cm "north" is straight ahead: sensor 0 only.
  auto world = Scene({{Role::kShepherd, {0.0, 0.0}, 90 * kDeg},
                      {Role::kSheep, {0.0, 0.09}, 0.0}});
  world->Sense();
  const Readings& in = world->readings(0);
  EXPECT_NEAR(in.proximity[0], 0.415, 1e-3);
  for (int k = 1; k < kNumProximity; ++k) EXPECT_EQ(in.proximity[k], 0.0) << k;
  EXPECT_NEAR(in.proximity_vector.Angle(), 17 * kDeg, 1e-9);
}

TEST(ProximityTest, ARayStartingInsideARobotDoesNotSeeIt) {
  // Overlapping by 2 mm straight ahead: ray 0's start (0.0353 ahead) lies inside the other.
  // Ray 0 is the only one that meets it: the robot reads nothing at all; 4 mm further it reads 0.99.
  auto world = Scene({{Role::kShepherd, {0.0, 0.0}, 0.0}, {Role::kSheep, {0.068, 0.0}, 0.0}});
  world->Sense();
  for (double p : world->readings(0).proximity) EXPECT_EQ(p, 0.0);
  auto apart = Scene({{Role::kShepherd, {0.0, 0.0}, 0.0}, {Role::kSheep, {0.072, 0.0}, 0.0}});
  apart->Sense();
  EXPECT_GT(apart->readings(0).proximity[0], 0.98);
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

TEST(CameraTest, DefaultRangeIsTheApertureTest) {
  const double range = CameraLedRange(kCameraHeight, kLedHeight, kCameraApertureDegrees);
  EXPECT_NEAR(range, 0.39644, 1e-5);
  EXPECT_NEAR(SimulationSettings{}.camera_range, range, 1e-15);
}

TEST(CameraTest, SeesEachLedWithinRange) {
  // The other robot faces away: its rear LED is 3.6 cm nearer than its front two.
  const double range = SimulationSettings{}.camera_range;
  for (Led led : {Led::kCyan, Led::kMagenta, Led::kYellow}) {
    const CameraColor colour = static_cast<CameraColor>(static_cast<int>(led) - 1);
    for (auto [x, blobs] : {std::pair{0.30, 3}, {range + 0.03, 1}, {range + 0.037, 0}}) {
      auto world = Scene({{Role::kSheep, {0.0, 0.0}, 0.0}, {Role::kShepherd, {x, 0.0}, 0.0, led}});
      world->RecordBlobs(true);
      world->Sense();
      EXPECT_EQ(static_cast<int>(world->blobs(0).size()), blobs) << x;
      EXPECT_EQ(Signal(*world, 0, colour).seen, blobs > 0) << x;
      if (blobs == 0) {
        EXPECT_EQ(Signal(*world, 0, colour).vector, (Vec2{0.0, 0.0}));
      }
      EXPECT_TRUE(world->blobs(1).empty());  // robot 0 is unlit; nobody sees its own LEDs
    }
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
  // Observer at (0.1, -0.2) facing 30 degrees; two magenta robots and one cyan, each 3 LEDs.
  const Vec2 o{0.1, -0.2};
  const double heading = 30 * kDeg;
  const std::vector<std::pair<Vec2, double>> magenta = {{{0.3, -0.1}, 1.0}, {{-0.1, 0.05}, -2.0}};
  auto world = Scene({{Role::kSheep, o, heading},
                      {Role::kShepherd, magenta[0].first, magenta[0].second, Led::kMagenta},
                      {Role::kShepherd, magenta[1].first, magenta[1].second, Led::kMagenta},
                      {Role::kShepherd, {0.1, 0.1}, 0.0, Led::kCyan}});
  world->Sense();
  Vec2 expected{};
  for (auto [m, h] : magenta) {
    for (Vec2 led : kLedOffsets) {
      const Vec2 d = m + Vec2{std::cos(h) * led.x - std::sin(h) * led.y,
                              std::sin(h) * led.x + std::cos(h) * led.y} - o;
      expected += (1.0 / (100 * d.Length() + 1.0)) * Vec2::FromAngle(d.Angle() - heading);
    }
  }
  const ColorSignal& s = Signal(*world, 0, CameraColor::kMagenta);
  EXPECT_TRUE(s.seen);
  EXPECT_NEAR(s.vector.x, expected.x, 1e-6);
  EXPECT_NEAR(s.vector.y, expected.y, 1e-6);
  EXPECT_TRUE(Signal(*world, 0, CameraColor::kCyan).seen);
}

TEST(CameraTest, BlobsCloserThan6cmAreSeenButNotSummed) {
  // Touching side by side, the other facing away: its rear LED is 3.5 cm from the centre.
  auto world = Scene({{Role::kSheep, {0.0, 0.0}, 0.0},
                      {Role::kShepherd, {0.0, 0.07}, 90 * kDeg, Led::kCyan}});
  world->RecordBlobs(true);
  world->Sense();
  Vec2 expected{};
  int near = 0;
  for (const Blob& b : world->blobs(0)) {
    if (b.distance_cm < 6.0) {
      ++near;
      continue;
    }
    expected += (1.0 / (b.distance_cm + 1.0)) * Vec2::FromAngle(b.angle);
  }
  EXPECT_EQ(near, 1);
  EXPECT_EQ(world->blobs(0).size(), 3u);
  EXPECT_TRUE(Signal(*world, 0, CameraColor::kCyan).seen);
  EXPECT_NEAR(Signal(*world, 0, CameraColor::kCyan).vector.x, expected.x, 1e-9);
  EXPECT_NEAR(Signal(*world, 0, CameraColor::kCyan).vector.y, expected.y, 1e-9);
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
  for (double g : behind->readings(0).ground_samples) EXPECT_EQ(g, 127.0 / 255.0);
}

TEST(DriveTest, ASteadyTickMovesOneSubStepAlongTheOldVelocityAndNineAlongTheNew) {
  // After a first tick the robot keeps driving: the second tick's first sub-step (a tenth of
  // it) still goes along the first tick's velocity (the start heading 0), the other nine along
  // the second tick's start heading; it turns w dt.
  auto world = Scene({{Role::kShepherd, {0.0, 0.0}, 0.0}});
  const double left = 0.06, right = 0.12;
  world->SetActuators(0, Actuators{left, right, Led::kOff});
  world->Advance();
  const Vec2 p = world->position(0);
  const double h = world->heading(0);
  world->SetActuators(0, Actuators{left, right, Led::kOff});
  world->Advance();
  const double v = 0.5 * (left + right), w = (right - left) / kWheelDistance;
  const Vec2 expected = p + 0.01 * v * (Vec2::FromAngle(0.0) + 9.0 * Vec2::FromAngle(h));
  EXPECT_NEAR(world->position(0).x, expected.x, 1e-6);
  EXPECT_NEAR(world->position(0).y, expected.y, 1e-6);
  EXPECT_NEAR(world->heading(0), h + w * 0.1, 1e-6);
}

TEST(DriveTest, TargetsAreClampedToTheMaximumSpeed) {
  auto world = Scene({{Role::kShepherd, {0.0, 0.0}, 0.0}});
  auto full = Scene({{Role::kShepherd, {0.0, 0.0}, 0.0}});
  for (int step = 0; step < 10; ++step) {
    world->SetActuators(0, Actuators{0.5, 0.7, Led::kOff});
    world->Advance();
    full->SetActuators(0, Actuators{kMaxWheelSpeed, kMaxWheelSpeed, Led::kOff});
    full->Advance();
  }
  EXPECT_EQ(world->position(0), full->position(0));
  EXPECT_NEAR(world->position(0).y, 0.0, 1e-6);
}

TEST(DriveTest, OnlyATickFromRestIsShort) {
  // Stop for one step, then go again: the tick after the stop is short again.
  auto world = Scene({{Role::kShepherd, {0.0, 0.0}, 0.0}});
  const double steps[] = {0.12, 0.12, 0.0, 0.12};
  std::vector<double> x;
  for (double v : steps) {
    world->SetActuators(0, Actuators{v, v, Led::kOff});
    world->Advance();
    x.push_back(world->position(0).x);
  }
  // From rest the velocity grows by kWheelAcceleration x 0.01 s a sub-step, after a first
  // sub-step at rest: 0, 0.0375, 0.075, 0.1125, then 6 x 0.12 m/s, 0.945 cm in all.
  const double short_tick = 0.00945;
  EXPECT_NEAR(x[0], short_tick, 1e-7);
  EXPECT_NEAR(x[1] - x[0], 0.012, 1e-7);
  EXPECT_EQ(x[2], x[1]);
  EXPECT_NEAR(x[3] - x[2], short_tick, 1e-7);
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
