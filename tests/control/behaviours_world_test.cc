// Pistacchio's behaviours, run by one-state machines on a robot in hand-placed scenes of the
// simulated world (noise off): the motion each produces and the LED each shows.
#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

#include "gtest/gtest.h"
#include "shepherd/control/fsm.h"
#include "shepherd/control/fsm_string.h"
#include "shepherd/sim/testing/scenes.h"
#include "shepherd/sim/world.h"

namespace shepherd::control {
namespace {

using sim::Led;
using sim::Role;
using sim::ScenePlacement;
using sim::Vec2;

// Robot 0 runs `fsm_text`; every other robot stands still showing its LED. Calls
// `each_step(world)` after every step.
template <typename F>
void RunMachine(sim::World& world, const char* fsm_text, int steps, F each_step) {
  auto fsm = ParseFsm(fsm_text);
  ASSERT_TRUE(fsm.ok()) << fsm.status();
  FsmController controller(std::make_shared<const Fsm>(*fsm), 1);
  for (int t = 0; t < steps; ++t) {
    world.Sense();
    sim::Actuators act;
    controller.Step(world.readings(0), act);
    world.SetActuators(0, act);
    for (int i = 1; i < world.num_robots(); ++i) {
      world.SetActuators(i, sim::Actuators{0.0, 0.0, world.led(i)});
    }
    world.Advance();
    each_step(world);
  }
}

void RunMachine(sim::World& world, const char* fsm_text, int steps) {
  RunMachine(world, fsm_text, steps, [](sim::World&) {});
}

std::unique_ptr<sim::World> Scene(std::vector<ScenePlacement> robots) {
  return sim::MakeScene(sim::ArenaModel{}, robots);
}

TEST(BehaviourWorldTest, ExplorationTurnsAwayFromAWall) {
  // Wall 0 is the vertical wall at x = 0.905. The robot faces it at a slant, the wall on its
  // right (heading +0.4 rad): it must turn left (counter-clockwise), never press into the
  // wall, and end up away from it. tau = 5 keeps each turn below about 2.3 rad.
  auto world = Scene({{Role::kShepherd, {0.78, 0.0}, 0.4, Led::kOff}});
  double max_x = 0.0;
  double first_turn = 0.0;
  RunMachine(*world, "--nstates 1 --s0 0 --rwm0 5 --cle0 0", 150, [&](sim::World& w) {
    max_x = std::max(max_x, w.position(0).x);
    if (first_turn == 0.0 && std::abs(w.heading(0) - 0.4) > 1e-6) first_turn = w.heading(0) - 0.4;
  });
  EXPECT_LT(max_x, 0.905 - sim::kRobotRadius);  // never touched the wall
  EXPECT_GT(first_turn, 0.0);                    // turned left, away from the wall
  EXPECT_LT(world->position(0).x, 0.6);          // and went away from it
}

TEST(BehaviourWorldTest, ExplorationGoesStraightInTheOpen) {
  auto world = Scene({{Role::kShepherd, {-0.3, 0.0}, 0.0, Led::kOff}});
  RunMachine(*world, "--nstates 1 --s0 0 --rwm0 50 --cle0 0", 40);
  EXPECT_NEAR(world->position(0).x, -0.3 + 40 * 0.1 * sim::kMaxWheelSpeed, 0.005);
  EXPECT_NEAR(world->position(0).y, 0.0, 1e-6);
}

double DistanceAfter(const char* fsm_text, Vec2 start, double heading, Led other_led,
                     Vec2 other, int steps) {
  auto world = Scene({{Role::kShepherd, start, heading, Led::kOff},
                      {Role::kShepherd, other, 0.0, other_led}});
  RunMachine(*world, fsm_text, steps);
  return (world->position(0) - world->position(1)).Length();
}

TEST(BehaviourWorldTest, FollowingApproachesARobotOfItsColour) {
  const char* follow_magenta = "--nstates 1 --s0 8 --clr0 5 --cle0 0";
  // The other robot is 0.3 m to the right of a robot heading up (+y).
  const double start = 0.3;
  EXPECT_LT(DistanceAfter(follow_magenta, {0, 0}, std::numbers::pi / 2, Led::kMagenta,
                          {0.3, 0}, 40),
            0.12);
  // A robot of another colour is not followed: it drives straight on (+y), away.
  EXPECT_GT(DistanceAfter(follow_magenta, {0, 0}, std::numbers::pi / 2, Led::kCyan, {0.3, 0},
                          40),
            start + 0.1);
}

TEST(BehaviourWorldTest, ElusionLeavesARobotOfItsColour) {
  const char* elude_cyan = "--nstates 1 --s0 9 --clr0 6 --cle0 0";
  // Facing the other robot 0.2 m ahead: it turns round and leaves beyond camera range.
  EXPECT_GT(DistanceAfter(elude_cyan, {-0.1, 0}, 0.0, Led::kCyan, {0.1, 0}, 60), 0.39);
  // Another colour is not eluded: it keeps driving ahead, toward it (then avoids it).
  EXPECT_LT(DistanceAfter(elude_cyan, {-0.1, 0}, 0.0, Led::kMagenta, {0.1, 0}, 8), 0.12);
}

// Least-squares circle through points (Kasa's fit): returns centre and radius.
struct Circle {
  Vec2 centre;
  double radius = 0.0;
};

Circle FitCircle(const std::vector<Vec2>& points) {
  // Minimise sum (x^2 + y^2 + a x + b y + c)^2: normal equations in (a, b, c).
  double m[3][4] = {};
  for (const Vec2& p : points) {
    const double row[3] = {p.x, p.y, 1.0};
    const double rhs = -(p.x * p.x + p.y * p.y);
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) m[i][j] += row[i] * row[j];
      m[i][3] += row[i] * rhs;
    }
  }
  for (int i = 0; i < 3; ++i) {  // Gauss-Jordan
    for (int k = 0; k < 3; ++k) {
      if (k == i) continue;
      const double f = m[k][i] / m[i][i];
      for (int j = 0; j < 4; ++j) m[k][j] -= f * m[i][j];
    }
  }
  const double a = m[0][3] / m[0][0], b = m[1][3] / m[1][1], c = m[2][3] / m[2][2];
  Circle circle;
  circle.centre = {-a / 2, -b / 2};
  circle.radius = std::sqrt(circle.centre.SquaredLength() - c);
  return circle;
}

TEST(BehaviourWorldTest, CirclingRadiusMatchesTheWheelRatio) {
  for (double theta : {60.0, 40.0, -45.0}) {
    // Wheels: the outer one at full speed, the inner at cos(theta) of it; a differential
    // drive of axle L then turns on a circle of radius (L / 2) (1 + c) / (1 - c).
    const double c = std::cos(theta * std::numbers::pi / 180.0);
    const double expected = sim::kWheelDistance / 2 * (1 + c) / (1 - c);
    const std::string text = "--nstates 1 --s0 6 --ang0 " + std::to_string(theta) + " --cle0 0";
    auto world = Scene({{Role::kShepherd, {0.0, 0.0}, 0.0, Led::kOff}});
    std::vector<Vec2> points;
    RunMachine(*world, text.c_str(), 400, [&](sim::World& w) { points.push_back(w.position(0)); });
    const Circle fit = FitCircle(points);
    EXPECT_NEAR(fit.radius, expected, 0.03 * expected) << "theta " << theta;
    // theta > 0 curves left: the centre lies on the robot's left (+y) at the start.
    EXPECT_GT(fit.centre.y * theta, 0.0) << "theta " << theta;
  }
}

TEST(BehaviourWorldTest, StopStands) {
  auto world = Scene({{Role::kShepherd, {0.1, -0.2}, 1.0, Led::kOff},
                      {Role::kShepherd, {0.3, -0.2}, 0.0, Led::kMagenta}});
  RunMachine(*world, "--nstates 1 --s0 1 --cle0 5", 50);
  // Box2D stores poses in single precision.
  EXPECT_NEAR(world->position(0).x, 0.1, 1e-7);
  EXPECT_NEAR(world->position(0).y, -0.2, 1e-7);
  EXPECT_NEAR(world->heading(0), 1.0, 1e-7);
}

TEST(BehaviourWorldTest, EveryBehaviourShowsItsLed) {
  const struct {
    const char* text;
    Led led;
  } cases[] = {
      {"--nstates 1 --s0 0 --rwm0 10 --cle0 4", Led::kYellow},
      {"--nstates 1 --s0 1 --cle0 5", Led::kMagenta},
      {"--nstates 1 --s0 6 --ang0 20 --cle0 6", Led::kCyan},
      {"--nstates 1 --s0 8 --clr0 4 --cle0 0", Led::kOff},
      {"--nstates 1 --s0 9 --clr0 6 --cle0 5", Led::kMagenta},
  };
  for (const auto& c : cases) {
    auto world = Scene({{Role::kShepherd, {0.0, 0.0}, 0.0, Led::kYellow == c.led ? Led::kCyan
                                                                                  : Led::kYellow},
                        {Role::kShepherd, {0.25, 0.1}, 0.0, Led::kCyan}});
    RunMachine(*world, c.text, 10, [&](sim::World& w) { EXPECT_EQ(w.led(0), c.led) << c.text; });
  }
}

}  // namespace
}  // namespace shepherd::control
