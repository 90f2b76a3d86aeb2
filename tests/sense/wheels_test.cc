// The e-puck's wheels tick by tick through `shepherd sense`'s code path (cli/sense: a scene ->
// world -> poses), against the reference simulator (SPEC 1's wheels row).
//
// Two kinds of check. The recorded figures themselves (the first tick's length, direction and
// turn; tick 2's and the later ticks' heading lag and step length; the 10-tick poses) are
// asserted as recorded, with no model in between. Every tick 0-10 of many wheel pairs is then
// compared, within 0.1 mm and 0.05 degrees, with the reference's drive written out here sub-step
// by sub-step (a physics engine that moves each body with its velocity and then solves a
// velocity joint to the wheels' velocity of bounded force: 10 sub-steps of 0.01 s, at most
// 0.0375 m/s of change a sub-step), which reproduces every recorded figure.
#include <cmath>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "gtest/gtest.h"
#include "shepherd/sense/scene.h"
#include "shepherd/sim/testing/scenes.h"
#include "shepherd/sim/world.h"

namespace shepherd::sense {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kPoseM = 1e-4;     // 0.1 mm
constexpr double kYawDeg = 0.05;
constexpr double kTick = 0.1;       // s
constexpr double kAxle = 0.053;     // m

struct RefPose {
  double x = 0.0, y = 0.0, yaw = 0.0;  // m, m, rad (unwrapped)
};

// The reference's drive, sub-step by sub-step: poses after each tick for a sequence of wheel
// targets (m/s) from rest at (x, y, yaw).
std::vector<RefPose> Reference(RefPose start,
                               const std::vector<std::pair<double, double>>& wheels) {
  constexpr int kSub = 10;
  constexpr double h = kTick / kSub;
  constexpr double kMaxChange = 0.0375;  // m/s a sub-step
  RefPose p = start;
  double vx = 0.0, vy = 0.0, w = 0.0;
  std::vector<RefPose> out;
  for (auto [left, right] : wheels) {
    if (left == 0.0 && right == 0.0) {
      vx = vy = w = 0.0;  // standing wheels hold the body
      out.push_back(p);
      continue;
    }
    const double v = 0.5 * (left + right), target_w = (right - left) / kAxle;
    const double tx = v * std::cos(p.yaw), ty = v * std::sin(p.yaw);  // set at the tick's start
    for (int k = 0; k < kSub; ++k) {
      p.x += h * vx;  // positions first, with the velocity the body has
      p.y += h * vy;
      p.yaw += h * w;
      const double gx = tx - vx, gy = ty - vy, gap = std::hypot(gx, gy);
      const double f = gap <= kMaxChange ? 1.0 : kMaxChange / gap;
      vx += f * gx;
      vy += f * gy;
      w = target_w;
    }
    out.push_back(p);
  }
  return out;
}

std::string OneRobot(double x, double y, double heading_deg) {
  return "arena: NONE robots { x: " + std::to_string(x) + " y: " + std::to_string(y) +
         " heading_deg: " + std::to_string(heading_deg) + " }";
}

// `shepherd sense --steps N --wheels L,R` on one robot: its poses after ticks 1..N.
std::vector<Pose> Drive(double left_cm_s, double right_cm_s, int ticks = 10, double x = 0.0,
                        double y = 0.0, double heading_deg = 0.0) {
  auto scene = ParseScene(OneRobot(x, y, heading_deg), "test");
  EXPECT_TRUE(scene.ok()) << scene.status();
  if (!scene.ok()) return {};
  auto poses = DriveScene(*scene, ticks, left_cm_s / 100.0, right_cm_s / 100.0);
  EXPECT_TRUE(poses.ok()) << poses.status();
  if (!poses.ok()) return {};
  EXPECT_EQ(poses->size(), static_cast<std::size_t>(ticks));
  return *poses;
}

double Length(sim::Vec2 a, sim::Vec2 b) { return (b - a).Length(); }
double Direction(sim::Vec2 a, sim::Vec2 b) { return (b - a).Angle(); }

TEST(WheelsTest, TheFirstTickFromRestIsAsRecorded) {
  // Length (cm) of the first tick, exactly along the start heading, turning 0.90 of w dt.
  struct Case {
    double left, right, length_cm;
  };
  for (Case c : {Case{12, 12, 0.945}, Case{6, 12, 0.7425}, Case{0, 12, 0.5175}}) {
    for (double heading_deg : {0.0, 37.0, -150.0}) {
      const std::vector<Pose> poses = Drive(c.left, c.right, 1, 0.1, -0.2, heading_deg);
      ASSERT_EQ(poses.size(), 1u);
      const sim::Vec2 start{0.1, -0.2};
      // Within Box2D's float positions (0.1 um).
      EXPECT_NEAR(100.0 * Length(start, poses[0].position), c.length_cm, 1e-5)
          << c.left << "," << c.right << " from " << heading_deg;
      EXPECT_NEAR(std::remainder(Direction(start, poses[0].position) - heading_deg * kDeg,
                                 2 * std::numbers::pi),
                  0.0, 1e-5);
      const double turn = (c.right - c.left) / 100.0 / kAxle * kTick;
      EXPECT_NEAR(poses[0].yaw - heading_deg * kDeg, 0.90 * turn, 1e-6);
    }
  }
}

TEST(WheelsTest, LaterTicksLagTheStartHeadingAndStepTheRecordedChord) {
  // (0, 12) cm/s: tick 2's direction lags its start heading by 0.0895 w dt, later ticks' by
  // about 0.0995 w dt; a later tick's step is 0.59862 cm (the ideal 0.6 cm is v dt).
  const std::vector<Pose> poses = Drive(0, 12, 10);
  ASSERT_EQ(poses.size(), 10u);
  const double turn = 0.12 / kAxle * kTick;
  for (int t = 1; t < 10; ++t) {  // tick t + 1 runs from poses[t - 1] to poses[t]
    const sim::Vec2 a = poses[t - 1].position, b = poses[t].position;
    const double lag = (poses[t - 1].yaw - Direction(a, b)) / turn;
    EXPECT_NEAR(lag, t == 1 ? 0.0895 : 0.0995, 0.0005) << "tick " << t + 1;
    if (t >= 2) {
      EXPECT_NEAR(100.0 * Length(a, b), 0.59862, 1e-5) << "tick " << t + 1;
    }
    EXPECT_NEAR(poses[t].yaw - poses[t - 1].yaw, turn, 1e-6) << "tick " << t + 1;
  }
}

TEST(WheelsTest, TenTicksEndAtTheRecordedPoses) {
  const Pose straight = Drive(12, 12).back();
  EXPECT_NEAR(100.0 * straight.position.x, 11.745, 1e-6);
  EXPECT_NEAR(straight.position.y, 0.0, 1e-12);
  EXPECT_EQ(straight.yaw, 0.0);
  const Pose one_wheel = Drive(0, 12).back();
  EXPECT_NEAR(100.0 * one_wheel.position.x, 2.617, 0.001);  // the record's 3 decimals
  EXPECT_NEAR(100.0 * one_wheel.position.y, 3.996, 0.001);
  EXPECT_NEAR(one_wheel.yaw / kDeg, 128.43, 0.005);
  const Pose spin = Drive(12, -12).back();
  EXPECT_NEAR(spin.yaw / kDeg, -256.86, 0.005);
  EXPECT_LT(spin.position.Length(), 1e-9);
}

TEST(WheelsTest, EveryTickZeroToTenOfManyWheelPairsIsTheReferences) {
  const std::vector<std::pair<double, double>> pairs = {
      {12, 12}, {12, -12}, {0, 12},  {6, 12},  {12, 6},   {-12, -12}, {-12, 12}, {12, 0},
      {-6, 12}, {3, 9},    {-12, 4}, {11, -7}, {5, 5},    {0.5, 1},   {-1, -12}, {9, 10},
      {0, -12}, {-3, -9},  {12, 11}, {2, -2},  {-12, -6}, {7.5, 12}};
  struct Start {
    double x, y, heading_deg;
  };
  for (Start s : {Start{0, 0, 0}, Start{0.3, -0.25, 123.0}}) {
    // Tick 0: the placed pose, as `shepherd sense` reports it before any motion.
    auto scene = ParseScene(OneRobot(s.x, s.y, s.heading_deg), "test");
    ASSERT_TRUE(scene.ok()) << scene.status();
    auto placed = SenseScene(*scene);
    ASSERT_TRUE(placed.ok()) << placed.status();
    EXPECT_NEAR(placed->at(0).position.x, s.x, 1e-6);
    EXPECT_NEAR(placed->at(0).position.y, s.y, 1e-6);
    EXPECT_NEAR(std::remainder(placed->at(0).heading - s.heading_deg * kDeg, 2 * std::numbers::pi),
                0.0, 1e-6);
    for (auto [l, r] : pairs) {
      const std::vector<Pose> poses = Drive(l, r, 10, s.x, s.y, s.heading_deg);
      ASSERT_EQ(poses.size(), 10u);
      const std::vector<RefPose> ref = Reference(
          {s.x, s.y, s.heading_deg * kDeg},
          std::vector<std::pair<double, double>>(10, {l / 100.0, r / 100.0}));
      for (int t = 0; t < 10; ++t) {
        const std::string what = std::to_string(l) + "," + std::to_string(r) + " tick " +
                                 std::to_string(t + 1);
        EXPECT_NEAR(poses[t].position.x, ref[t].x, kPoseM) << what;
        EXPECT_NEAR(poses[t].position.y, ref[t].y, kPoseM) << what;
        EXPECT_NEAR(poses[t].yaw / kDeg, ref[t].yaw / kDeg, kYawDeg) << what;
        // The float pose is much closer than the tolerance.
        EXPECT_NEAR(poses[t].position.x, ref[t].x, 1e-5) << what;
        EXPECT_NEAR(poses[t].position.y, ref[t].y, 1e-5) << what;
      }
    }
  }
}

TEST(WheelsTest, ASpeedChangeWhileMovingRampsAsTheReferenceDrives) {
  // Not recorded (only starts from rest were); the same drive predicts it: the velocity closes
  // its gap to the new wheels' at the bounded rate, a stop holds the body at once.
  const std::vector<std::pair<double, double>> wheels = {
      {0.12, 0.12}, {0.12, 0.12}, {-0.12, 0.12}, {-0.12, 0.12}, {-0.12, -0.12}, {0.05, 0.12},
      {0.12, -0.03}, {0.0, 0.0},  {0.12, 0.12},  {0.12, 0.12},  {0.0, 0.12},    {0.12, 0.0}};
  const std::vector<sim::ScenePlacement> robot = {{sim::Role::kShepherd, {0.0, 0.0}, 0.4}};
  auto world = sim::MakeScene(sim::ArenaModel{}, robot);
  const std::vector<RefPose> ref = Reference({0.0, 0.0, 0.4}, wheels);
  double yaw = 0.4, last = world->heading(0);
  std::vector<sim::Vec2> at;
  for (std::size_t t = 0; t < wheels.size(); ++t) {
    world->SetActuators(0, sim::Actuators{wheels[t].first, wheels[t].second, sim::Led::kOff});
    world->Advance();
    yaw += std::remainder(world->heading(0) - last, 2 * std::numbers::pi);
    last = world->heading(0);
    at.push_back(world->position(0));
    EXPECT_NEAR(world->position(0).x, ref[t].x, 1e-5) << "tick " << t + 1;
    EXPECT_NEAR(world->position(0).y, ref[t].y, 1e-5) << "tick " << t + 1;
    EXPECT_NEAR(yaw, ref[t].yaw, 1e-5) << "tick " << t + 1;
  }
  // Tick 3 turns in place after driving at 0.12 m/s: the body glides 2.55 mm (0.12, 0.0825,
  // 0.045, 0.0075 m/s in its first four sub-steps) along tick 2's line.
  EXPECT_NEAR(Length(at[1], at[2]), 0.00255, 1e-6);
  EXPECT_NEAR(Direction(at[1], at[2]), Direction(at[0], at[1]), 1e-5);
  // Tick 8's standing wheels hold the body where tick 7 left it.
  EXPECT_EQ(at[7], at[6]);
}

}  // namespace
}  // namespace shepherd::sense
