// Every figure of SPEC section 1 (the reference simulator's measured e-puck), checked through
// the code path of `shepherd sense` (cli/sense: a scene's text -> world -> readings or poses).
// Tolerances: 1e-3 for readings, 0.1 mm and 0.05 degrees for poses.
#include <cmath>
#include <string>
#include <vector>

#include "gtest/gtest.h"
#include "shepherd/sense/scene.h"

namespace shepherd::sense {
namespace {

constexpr double kReading = 1e-3;
constexpr double kPoseCm = 0.01;   // 0.1 mm
constexpr double kYawDeg = 0.05;
constexpr double kDeg = 3.14159265358979323846 / 180.0;

proto::Scene Scene(const std::string& text) {
  auto scene = ParseScene(text, "test");
  EXPECT_TRUE(scene.ok()) << scene.status();
  return scene.ok() ? *scene : proto::Scene{};
}

std::vector<RobotSense> Sense(const std::string& text) {
  auto robots = SenseScene(Scene(text));
  EXPECT_TRUE(robots.ok()) << robots.status();
  return robots.ok() ? *robots : std::vector<RobotSense>{};
}

std::string TwoRobots(double ahead_m, const std::string& second = "") {
  return "arena: NONE robots { x: 0 y: 0 heading_deg: 0 } robots { x: " +
         std::to_string(ahead_m) + " y: 0 heading_deg: 180 " + second + "}";
}

TEST(SpecFiguresTest, AnEpuckStraightAheadIsSeenBySensorZeroOnly) {
  const std::vector<std::pair<double, double>> figures = {
      {0.07, 1.000}, {0.09, 0.415}, {0.11, 0.034}, {0.115, 0.0}};
  for (auto [distance, reading] : figures) {
    const std::vector<RobotSense> robots = Sense(TwoRobots(distance));
    ASSERT_EQ(robots.size(), 2u);
    const auto& prox = robots[0].readings.proximity;
    EXPECT_NEAR(prox[0], reading, kReading) << distance;
    for (int k = 1; k < 8; ++k) EXPECT_EQ(prox[k], 0.0) << distance << " sensor " << k;
    // P comes with the API angle of sensor 0, 17 degrees.
    if (reading > 0.0) {
      EXPECT_NEAR(robots[0].readings.proximity_vector.Angle(), 17 * kDeg, 1e-9) << distance;
    }
  }
}

TEST(SpecFiguresTest, AWallInContactReadsZeroOnTheRayStartingInsideIt) {
  // Touching wall 0 (x = 0.905), facing it: ray 0 (11.25 degrees) starts at x = 0.9053.
  const std::vector<RobotSense> robots =
      Sense("arena: OCTAGON robots { x: 0.87 y: 0 heading_deg: 0 }");
  ASSERT_EQ(robots.size(), 1u);
  const auto& prox = robots[0].readings.proximity;
  EXPECT_EQ(prox[0], 0.0);
  EXPECT_GT(prox[7], 0.5);  // ray 7 (-33.75 degrees) starts 5 mm short of the wall
  for (int k = 2; k <= 5; ++k) EXPECT_EQ(prox[k], 0.0) << k;
}

// The three LEDs of a robot at (x, y) facing `heading_deg`, seen from the origin facing 0.
std::vector<sim::Vec2> Leds(double x, double y, double heading_deg) {
  const double h = heading_deg * kDeg;
  const std::vector<sim::Vec2> body = {{0.018, 0.03118}, {0.018, -0.03118}, {-0.036, 0.0}};
  std::vector<sim::Vec2> out;
  for (sim::Vec2 b : body) {
    out.push_back({x + std::cos(h) * b.x - std::sin(h) * b.y, y + std::sin(h) * b.x + std::cos(h) * b.y});
  }
  return out;
}

TEST(SpecFiguresTest, CameraSeesThreeBlobsAtMidRangeAndVIsTheirSum) {
  const std::vector<RobotSense> robots = Sense(
      "arena: NONE robots { x: 0 y: 0 } robots { x: 0.15 y: 0.12 heading_deg: 40 led: MAGENTA }");
  ASSERT_EQ(robots.size(), 2u);
  const RobotSense& viewer = robots[0];
  ASSERT_EQ(viewer.blobs.size(), 3u);
  EXPECT_TRUE(robots[1].blobs.empty());  // robot 0 is unlit; no robot sees its own LEDs
  sim::Vec2 expected{};
  for (sim::Vec2 led : Leds(0.15, 0.12, 40)) {
    const double d_cm = 100.0 * led.Length();
    expected += (1.0 / (d_cm + 1.0)) * sim::Vec2::FromAngle(led.Angle());
  }
  const sim::ColorSignal& magenta = viewer.readings.color(sim::CameraColor::kMagenta);
  EXPECT_TRUE(magenta.seen);
  EXPECT_NEAR(magenta.vector.x, expected.x, kReading);
  EXPECT_NEAR(magenta.vector.y, expected.y, kReading);
  // |V| is about 3x a single blob at the centre distance (the old model's).
  const double single = 1.0 / (100.0 * std::hypot(0.15, 0.12) + 1.0);
  EXPECT_NEAR(magenta.vector.Length() / single, 3.0, 0.05);
  for (const sim::Blob& b : viewer.blobs) {
    const sim::Vec2 led = Leds(0.15, 0.12, 40)[b.led];
    EXPECT_NEAR(b.distance_cm, 100.0 * led.Length(), kReading);
    EXPECT_NEAR(b.angle, led.Angle(), 1e-6);
  }
  EXPECT_FALSE(viewer.readings.color(sim::CameraColor::kCyan).seen);
}

TEST(SpecFiguresTest, NearTheEdgeOfRangeOneOrTwoBlobsShow) {
  // The LED range is 0.39644 m (horizontal). Facing away, the rear LED is 3.6 cm nearer; facing
  // the viewer, the two front LEDs are 1.8 cm nearer.
  struct Case {
    double x, heading_deg;
    std::size_t blobs;
  };
  for (Case c : {Case{0.42, 0, 1}, Case{0.40, 180, 2}, Case{0.44, 0, 0}, Case{0.37, 0, 3}}) {
    const std::vector<RobotSense> robots = Sense(
        "arena: NONE robots { x: 0 y: 0 } robots { x: " + std::to_string(c.x) +
        " heading_deg: " + std::to_string(c.heading_deg) + " led: CYAN }");
    ASSERT_EQ(robots.size(), 2u);
    EXPECT_EQ(robots[0].blobs.size(), c.blobs) << c.x << " " << c.heading_deg;
    EXPECT_EQ(robots[0].readings.color(sim::CameraColor::kCyan).seen, c.blobs > 0);
    for (const sim::Blob& b : robots[0].blobs) EXPECT_LT(b.distance_cm, 39.6442);
  }
}

TEST(SpecFiguresTest, GrayFloorReads127Over255) {
  const std::vector<RobotSense> robots = Sense("arena: OCTAGON robots { x: 0 y: 0 }");
  ASSERT_EQ(robots.size(), 1u);
  for (double g : robots[0].readings.ground_samples) EXPECT_NEAR(g, 0.498, kReading);
  EXPECT_EQ(robots[0].readings.ground, sim::FloorColor::kGray);
}

Pose After10Ticks(double left_cm_s, double right_cm_s) {
  auto poses = DriveScene(Scene("arena: NONE robots { x: 0 y: 0 heading_deg: 0 }"), 10,
                          left_cm_s / 100.0, right_cm_s / 100.0);
  EXPECT_TRUE(poses.ok()) << poses.status();
  if (!poses.ok() || poses->size() != 10u) return Pose{};
  EXPECT_EQ(poses->back().tick, 10);
  return poses->back();
}

TEST(SpecFiguresTest, StraightAt12cmPerSecondGoes11Point745cmIn10Ticks) {
  const Pose p = After10Ticks(12, 12);
  EXPECT_NEAR(100.0 * p.position.x, 11.745, kPoseCm);
  EXPECT_NEAR(100.0 * p.position.y, 0.0, kPoseCm);
  EXPECT_NEAR(p.yaw / kDeg, 0.0, kYawDeg);
}

TEST(SpecFiguresTest, OneWheelAt12cmPerSecondEndsAtTheMeasuredPose) {
  const Pose p = After10Ticks(0, 12);
  EXPECT_NEAR(100.0 * p.position.x, 2.617, kPoseCm);
  EXPECT_NEAR(100.0 * p.position.y, 3.996, kPoseCm);
  EXPECT_NEAR(p.yaw / kDeg, 128.43, kYawDeg);
}

TEST(SpecFiguresTest, SpinningInPlaceTurnsMinus256Point86Degrees) {
  const Pose p = After10Ticks(12, -12);
  EXPECT_NEAR(p.yaw / kDeg, -256.86, kYawDeg);
  EXPECT_NEAR(100.0 * p.position.Length(), 0.0, kPoseCm);
}

}  // namespace
}  // namespace shepherd::sense
