// The FSM controller's execution rules (SPEC 4) and its conditions, on synthetic readings.
#include "shepherd/control/fsm.h"

#include <cmath>
#include <memory>

#include "gtest/gtest.h"
#include "shepherd/control/fsm_string.h"

namespace shepherd::control {
namespace {

std::unique_ptr<FsmController> Make(const char* text, std::uint64_t seed = 1) {
  auto fsm = ParseFsm(text);
  EXPECT_TRUE(fsm.ok()) << fsm.status();
  return std::make_unique<FsmController>(std::make_shared<const Fsm>(*fsm), seed);
}

sim::Readings Floor(sim::FloorColor c) {
  sim::Readings in;
  in.ground = c;
  return in;
}

TEST(FsmControllerTest, NoConditionOnTheStepAStateIsEntered) {
  // Both states leave with probability 1: the machine alternates, spending exactly two steps
  // in each state (entering step, then the step whose test moves it).
  auto c = Make(
      "--nstates 2 --s0 1 --cle0 4 --n0 1 --n0x0 0 --c0x0 5 --p0x0 1 "
      "--s1 1 --cle1 6 --n1 1 --n1x0 0 --c1x0 5 --p1x0 1");
  sim::Readings in;
  sim::Actuators out;
  const sim::Led expected[] = {sim::Led::kYellow, sim::Led::kYellow, sim::Led::kCyan,
                               sim::Led::kCyan,   sim::Led::kYellow, sim::Led::kYellow};
  for (sim::Led led : expected) {
    c->Step(in, out);
    EXPECT_EQ(out.led, led);
  }
}

TEST(FsmControllerTest, TransitionTakesEffectNextStep) {
  auto c = Make(
      "--nstates 2 --s0 1 --cle0 0 --n0 1 --n0x0 0 --c0x0 2 --p0x0 1 "
      "--s1 0 --rwm1 5 --cle1 5 --n1 1 --n1x0 0 --c1x0 5 --p1x0 0");
  sim::Actuators out;
  c->Step(Floor(sim::FloorColor::kWhite), out);  // entering state 0: white ignored
  EXPECT_EQ(c->current_state(), 0);
  c->Step(Floor(sim::FloorColor::kWhite), out);  // state 0 runs (stop), then moves
  EXPECT_EQ(out.left_speed, 0.0);
  EXPECT_EQ(out.led, sim::Led::kOff);
  EXPECT_EQ(c->current_state(), 1);
  c->Step(Floor(sim::FloorColor::kGray), out);  // state 1: exploration, magenta
  EXPECT_EQ(out.left_speed, sim::kMaxWheelSpeed);
  EXPECT_EQ(out.right_speed, sim::kMaxWheelSpeed);
  EXPECT_EQ(out.led, sim::Led::kMagenta);
}

// Steps a 2-state machine whose state 0 has the one transition `cond` until it leaves state
// 0, returning the number of tests made; restarts it after each departure.
struct FireStats {
  int tests = 0;
  int fired = 0;
};

FireStats CountFirings(const std::string& condition, const sim::Readings& in, int tests,
                       std::uint64_t seed) {
  // State 1 returns at once (p = 1), so each round trip is: enter 0, test 0 ... fire, enter
  // 1, test 1 (returns), enter 0, ...
  const std::string text = "--nstates 2 --s0 1 --cle0 0 --n0 1 --n0x0 0 " + condition +
                           " --s1 1 --cle1 0 --n1 1 --n1x0 0 --c1x0 5 --p1x0 1";
  auto c = Make(text.c_str(), seed);
  FireStats stats;
  sim::Actuators out;
  bool entering = true;
  while (stats.tests < tests) {
    const int before = c->current_state();
    c->Step(in, out);
    if (before == 0 && !entering) {
      ++stats.tests;
      if (c->current_state() == 1) ++stats.fired;
    }
    entering = c->current_state() != before;
  }
  return stats;
}

// With n = 40000 tests the standard deviation of the rate is at most 0.0025: a tolerance
// of 0.01 (4 sd) passes for the right probability and fails for one 0.02 away.
constexpr int kTests = 40000;
constexpr double kTolerance = 0.01;

TEST(FsmConditionTest, FloorConditionsFireOnTheirFloorAtTheirProbability) {
  const struct {
    int id;
    sim::FloorColor stimulus;
  } floors[] = {{0, sim::FloorColor::kBlack},
                {1, sim::FloorColor::kGray},
                {2, sim::FloorColor::kWhite}};
  for (const auto& f : floors) {
    for (double p : {0.1, 0.35, 0.8}) {
      const std::string cond = "--c0x0 " + std::to_string(f.id) + " --p0x0 " + std::to_string(p);
      for (sim::FloorColor floor :
           {sim::FloorColor::kBlack, sim::FloorColor::kGray, sim::FloorColor::kWhite}) {
        const FireStats s = CountFirings(cond, Floor(floor), floor == f.stimulus ? kTests : 2000, 11);
        const double rate = static_cast<double>(s.fired) / s.tests;
        if (floor == f.stimulus) {
          EXPECT_NEAR(rate, p, kTolerance) << "condition " << f.id;
        } else {
          EXPECT_EQ(s.fired, 0) << "condition " << f.id << " fired without its floor";
        }
      }
    }
  }
}

TEST(FsmConditionTest, FixedProbabilityFiresAlwaysAtItsProbability) {
  for (double p : {0.05, 0.5, 0.9}) {
    for (sim::FloorColor floor : {sim::FloorColor::kBlack, sim::FloorColor::kWhite}) {
      const FireStats s = CountFirings("--c0x0 5 --p0x0 " + std::to_string(p), Floor(floor),
                                       kTests, 12);
      EXPECT_NEAR(static_cast<double>(s.fired) / s.tests, p, kTolerance);
    }
  }
}

TEST(FsmConditionTest, ColorDetectionFiresOnItsColourOnly) {
  const int codes[] = {kCodeYellow, kCodeMagenta, kCodeCyan};
  for (int code : codes) {
    const std::string cond = "--c0x0 7 --p0x0 0.3 --l0x0 " + std::to_string(code);
    for (int seen : codes) {
      sim::Readings in;
      in.camera[static_cast<int>(CameraColorOfCode(seen))].seen = true;
      const FireStats s = CountFirings(cond, in, seen == code ? kTests : 2000, 13);
      if (seen == code) {
        EXPECT_NEAR(static_cast<double>(s.fired) / s.tests, 0.3, kTolerance);
      } else {
        EXPECT_EQ(s.fired, 0) << "fired on the wrong colour";
      }
    }
    EXPECT_EQ(CountFirings(cond, sim::Readings{}, 2000, 14).fired, 0) << "fired on nothing";
  }
}

TEST(FsmConditionTest, ProbabilityZeroNeverOneAlways) {
  EXPECT_EQ(CountFirings("--c0x0 5 --p0x0 0", sim::Readings{}, 5000, 15).fired, 0);
  EXPECT_EQ(CountFirings("--c0x0 5 --p0x0 1", sim::Readings{}, 5000, 15).fired, 5000);
}

TEST(FsmControllerTest, OutgoingConditionsAreTestedInRandomOrder) {
  // Two transitions that always fire, to states 1 and 2: the first tested wins, so with a
  // random order each target is taken about half of the time (fixed order: always one).
  const char* text =
      "--nstates 3 --s0 1 --cle0 0 --n0 2 --n0x0 0 --c0x0 5 --p0x0 1 --n0x1 1 --c0x1 5 "
      "--p0x1 1 --s1 1 --cle1 0 --n1 1 --n1x0 0 --c1x0 5 --p1x0 1 "
      "--s2 1 --cle2 0 --n2 1 --n2x0 0 --c2x0 5 --p2x0 1";
  int to1 = 0, to2 = 0;
  for (int seed = 0; seed < 4000; ++seed) {
    auto c = Make(text, seed);
    sim::Actuators out;
    c->Step(sim::Readings{}, out);
    c->Step(sim::Readings{}, out);
    (c->current_state() == 1 ? to1 : to2)++;
  }
  EXPECT_NEAR(to1 / 4000.0, 0.5, 0.04);
  EXPECT_EQ(to1 + to2, 4000);
}

TEST(FsmControllerTest, SameSeedSameRun) {
  const char* text =
      "--nstates 2 --s0 0 --rwm0 50 --cle0 5 --n0 1 --n0x0 0 --c0x0 5 --p0x0 0.2 "
      "--s1 6 --ang1 30 --cle1 6 --n1 1 --n1x0 0 --c1x0 5 --p1x0 0.3";
  auto a = Make(text, 99), b = Make(text, 99);
  sim::Readings in;
  in.proximity_vector = {0.5, 0.2};
  for (int t = 0; t < 500; ++t) {
    sim::Actuators x, y;
    a->Step(in, x);
    b->Step(in, y);
    ASSERT_EQ(x.left_speed, y.left_speed);
    ASSERT_EQ(x.right_speed, y.right_speed);
    ASSERT_EQ(a->current_state(), b->current_state());
  }
}

TEST(FsmControllerTest, EveryBehaviourShowsItsLed) {
  const struct {
    const char* text;
    sim::Led led;
  } cases[] = {
      {"--nstates 1 --s0 0 --rwm0 10 --cle0 4", sim::Led::kYellow},
      {"--nstates 1 --s0 1 --cle0 5", sim::Led::kMagenta},
      {"--nstates 1 --s0 6 --ang0 20 --cle0 6", sim::Led::kCyan},
      {"--nstates 1 --s0 8 --clr0 4 --cle0 0", sim::Led::kOff},
      {"--nstates 1 --s0 9 --clr0 6 --cle0 4", sim::Led::kYellow},
  };
  for (const auto& c : cases) {
    auto ctl = Make(c.text);
    for (int t = 0; t < 3; ++t) {
      sim::Actuators out;
      out.led = sim::Led::kMagenta == c.led ? sim::Led::kCyan : sim::Led::kMagenta;
      ctl->Step(sim::Readings{}, out);
      EXPECT_EQ(out.led, c.led) << c.text;
    }
  }
}

}  // namespace
}  // namespace shepherd::control
