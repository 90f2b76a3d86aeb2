#include "shepherd/control/fsm_string.h"

#include <string>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "shepherd/common/rng.h"
#include "shepherd/control/design_space.h"
#include "shepherd/control/fsm.h"
#include "random_fsm.h"

namespace shepherd::control {
namespace {

using ::testing::HasSubstr;

constexpr char kSpecExample[] =
    "--nstates 2 --s0 0 --rwm0 50 --cle0 5 --n0 1 --n0x0 0 --c0x0 7 --p0x0 0.5 --l0x0 4 "
    "--s1 8 --clr1 4 --cle1 6 --n1 1 --n1x0 0 --c1x0 5 --p1x0 0.1";

TEST(FsmStringTest, ParsesSpecExample) {
  auto fsm = ParseFsm(kSpecExample);
  ASSERT_TRUE(fsm.ok()) << fsm.status();
  ASSERT_EQ(fsm->states.size(), 2u);
  const FsmState& s0 = fsm->states[0];
  EXPECT_EQ(s0.behaviour, BehaviourId::kExploration);
  EXPECT_EQ(s0.rwm, 50);
  EXPECT_EQ(s0.led, kCodeMagenta);
  ASSERT_EQ(s0.transitions.size(), 1u);
  EXPECT_EQ(s0.transitions[0].target, 1);  // k = 0 >= i = 0 -> state 1
  EXPECT_EQ(s0.transitions[0].condition, ConditionId::kColorDetection);
  EXPECT_EQ(s0.transitions[0].probability, 0.5);
  EXPECT_EQ(s0.transitions[0].color, kCodeYellow);
  const FsmState& s1 = fsm->states[1];
  EXPECT_EQ(s1.behaviour, BehaviourId::kColorFollowing);
  EXPECT_EQ(s1.color, kCodeYellow);
  EXPECT_EQ(s1.led, kCodeCyan);
  EXPECT_EQ(s1.transitions[0].target, 0);  // k = 0 < i = 1 -> state 0
  EXPECT_EQ(s1.transitions[0].condition, ConditionId::kFixedProbability);
  EXPECT_EQ(s1.transitions[0].color, 0);
  EXPECT_EQ(PrintFsm(*fsm), kSpecExample);
}

TEST(FsmStringTest, TargetIndexSkipsTheSourceState) {
  auto fsm = ParseFsm(
      "--nstates 3 --s0 1 --cle0 0 --n0 1 --n0x0 1 --c0x0 5 --p0x0 1 "
      "--s1 1 --cle1 0 --n1 2 --n1x0 0 --c1x0 5 --p1x0 1 --n1x1 1 --c1x1 5 --p1x1 1 "
      "--s2 1 --cle2 0 --n2 1 --n2x0 1 --c2x0 5 --p2x0 1");
  ASSERT_TRUE(fsm.ok()) << fsm.status();
  EXPECT_EQ(fsm->states[0].transitions[0].target, 2);
  EXPECT_EQ(fsm->states[1].transitions[0].target, 0);
  EXPECT_EQ(fsm->states[1].transitions[1].target, 2);
  EXPECT_EQ(fsm->states[2].transitions[0].target, 1);
}

TEST(FsmStringTest, AnyOrderAndVelAcceptedPrintedCanonically) {
  auto fsm = ParseFsm("  --cle0 4 --vel0 1.0 --rwm0 7\t--s0 0 --nstates 1\n");
  ASSERT_TRUE(fsm.ok()) << fsm.status();
  EXPECT_EQ(PrintFsm(*fsm), "--nstates 1 --s0 0 --rwm0 7 --cle0 4");
  auto circ = ParseFsm("--nstates 1 --s0 6 --ang0 -45.50 --cle0 0");
  ASSERT_TRUE(circ.ok()) << circ.status();
  EXPECT_EQ(PrintFsm(*circ), "--nstates 1 --s0 6 --ang0 -45.5 --cle0 0");
  // print(parse(s)) is a fixed point.
  EXPECT_EQ(PrintFsm(*ParseFsm(PrintFsm(*circ))), PrintFsm(*circ));
}

TEST(FsmStringTest, RoundTripOfRandomMachines) {
  Rng rng(2024);
  for (int trial = 0; trial < 2000; ++trial) {
    const Fsm fsm = RandomFsm(rng);
    ASSERT_TRUE(ValidateFsm(fsm).ok()) << ValidateFsm(fsm);
    const std::string text = PrintFsm(fsm);
    auto back = ParseFsm(text);
    ASSERT_TRUE(back.ok()) << back.status() << "\n" << text;
    ASSERT_EQ(*back, fsm) << text;
    ASSERT_EQ(PrintFsm(*back), text);
  }
}

TEST(FsmStringTest, RandomMachinesMatchTheDesignSpace) {
  // The irace command line of the configuration is the same text as the FSM string.
  Rng rng(7);
  for (int trial = 0; trial < 500; ++trial) {
    const Fsm fsm = RandomFsm(rng, /*decimals=*/4);
    auto config = ConfigurationFromFsm(fsm);
    ASSERT_TRUE(config.ok()) << config.status() << "\n" << PrintFsm(fsm);
    ASSERT_TRUE(PistacchioSpace().Validate(*config).ok());
    EXPECT_EQ(PistacchioSpace().ToCommandLine(*config), PrintFsm(fsm));
    auto back = FsmFromConfiguration(*config);
    ASSERT_TRUE(back.ok()) << back.status();
    ASSERT_EQ(*back, fsm);
  }
}

struct InvalidCase {
  const char* text;
  const char* error;
};

TEST(FsmStringTest, RejectsInvalidStringsNamingTheField) {
  const InvalidCase cases[] = {
      {"", "empty"},
      {"   ", "empty"},
      {"nstates 1", "expected a switch (--name), got 'nstates'"},
      {"--nstates", "--nstates: has no value"},
      {"--nstates --s0 1", "--nstates: has no value"},
      {"--s0 1 --cle0 0", "--nstates: missing"},
      {"--nstates 0 --s0 1 --cle0 0", "--nstates: 0 is out of range 1..4"},
      {"--nstates 5 --s0 1 --cle0 0", "--nstates: 5 is out of range 1..4"},
      {"--nstates two --s0 1 --cle0 0", "--nstates: 'two' is not an integer"},
      {"--nstates 1.0 --s0 1 --cle0 0", "--nstates: '1.0' is not an integer"},
      {"--nstates 1 --cle0 0", "--s0: missing"},
      {"--nstates 1 --s0 3 --cle0 0", "--s0: 3 is not one of 0, 1, 6, 8, 9"},
      {"--nstates 1 --s0 1", "--cle0: missing"},
      {"--nstates 1 --s0 1 --cle0 3", "--cle0: 3 is not one of 0, 4, 5, 6"},
      {"--nstates 1 --s0 0 --cle0 0", "--rwm0: missing"},
      {"--nstates 1 --s0 0 --rwm0 0 --cle0 0", "--rwm0: 0 is out of range 1..100"},
      {"--nstates 1 --s0 0 --rwm0 101 --cle0 0", "--rwm0: 101 is out of range 1..100"},
      {"--nstates 1 --s0 1 --rwm0 5 --cle0 0", "--rwm0: not allowed: state 0 runs stop"},
      {"--nstates 1 --s0 6 --cle0 0", "--ang0: missing"},
      {"--nstates 1 --s0 6 --ang0 90.5 --cle0 0", "--ang0: 90.5 is out of range [-90, 90]"},
      {"--nstates 1 --s0 6 --ang0 nan --cle0 0", "--ang0: 'nan' is not a number"},
      {"--nstates 1 --s0 6 --ang0 0x10 --cle0 0", "--ang0: '0x10' is not a number"},
      {"--nstates 1 --s0 0 --rwm0 5 --ang0 5 --cle0 0",
       "--ang0: not allowed: state 0 runs exploration"},
      {"--nstates 1 --s0 8 --cle0 0", "--clr0: missing"},
      {"--nstates 1 --s0 9 --clr0 0 --cle0 0", "--clr0: 0 is not one of 4, 5, 6"},
      {"--nstates 1 --s0 1 --clr0 4 --cle0 0", "--clr0: not allowed: state 0 runs stop"},
      {"--nstates 1 --s0 1 --cle0 0 --vel0 fast", "--vel0: 'fast' is not a number"},
      {"--nstates 1 --s0 1 --cle0 0 --n0 1", "--n0: not allowed: a machine of one state"},
      {"--nstates 1 --s0 1 --cle0 0 --n0x0 0", "--n0x0: a machine of one state has no"},
      {"--nstates 1 --s0 1 --cle0 0 --s1 1", "--s1: state 1 does not exist (--nstates 1)"},
      {"--nstates 1 --s0 1 --cle0 0 --cle0 0", "--cle0: given twice"},
      {"--nstates 1 --s0 1 --cle0 0 --foo 1", "--foo: unknown field"},
      {"--nstates 1 --s0 1 --cle0 0 --s01 1", "--s01: unknown field"},
      {"--nstates 1 --s0 1 --cle0 0 --c0 1", "--c0: unknown field"},
      {"--nstates 1 --s0 1 --cle0 0 --p0x0x1 1", "--p0x0x1: unknown field"},
      {"--nstates 2 --s0 1 --cle0 0 --s1 1 --cle1 0 --n1 1 --n1x0 0 --c1x0 5 --p1x0 1",
       "--n0: missing"},
      {"--nstates 2 --s0 1 --cle0 0 --n0 0 --s1 1 --cle1 0 --n1 1 --n1x0 0 --c1x0 5 --p1x0 1",
       "--n0: 0 is out of range 1..4"},
      {"--nstates 2 --s0 1 --cle0 0 --n0 5 --s1 1 --cle1 0 --n1 1 --n1x0 0 --c1x0 5 --p1x0 1",
       "--n0: 5 is out of range 1..4"},
      {"--nstates 2 --s0 1 --cle0 0 --n0 1 --c0x0 5 --p0x0 1 --s1 1 --cle1 0 --n1 1 --n1x0 0 "
       "--c1x0 5 --p1x0 1",
       "--n0x0: missing"},
      {"--nstates 2 --s0 1 --cle0 0 --n0 1 --n0x0 1 --c0x0 5 --p0x0 1 --s1 1 --cle1 0 --n1 1 "
       "--n1x0 0 --c1x0 5 --p1x0 1",
       "--n0x0: 1 is out of range 0..0"},
      {"--nstates 2 --s0 1 --cle0 0 --n0 1 --n0x0 0 --c0x0 3 --p0x0 1 --s1 1 --cle1 0 --n1 1 "
       "--n1x0 0 --c1x0 5 --p1x0 1",
       "--c0x0: 3 is not one of 0, 1, 2, 5, 7"},
      {"--nstates 2 --s0 1 --cle0 0 --n0 1 --n0x0 0 --c0x0 5 --s1 1 --cle1 0 --n1 1 "
       "--n1x0 0 --c1x0 5 --p1x0 1",
       "--p0x0: missing"},
      {"--nstates 2 --s0 1 --cle0 0 --n0 1 --n0x0 0 --c0x0 5 --p0x0 1.5 --s1 1 --cle1 0 --n1 1 "
       "--n1x0 0 --c1x0 5 --p1x0 1",
       "--p0x0: 1.5 is out of range [0, 1]"},
      {"--nstates 2 --s0 1 --cle0 0 --n0 1 --n0x0 0 --c0x0 5 --p0x0 -0.1 --s1 1 --cle1 0 "
       "--n1 1 --n1x0 0 --c1x0 5 --p1x0 1",
       "--p0x0: -0.1 is out of range [0, 1]"},
      {"--nstates 2 --s0 1 --cle0 0 --n0 1 --n0x0 0 --c0x0 7 --p0x0 1 --s1 1 --cle1 0 --n1 1 "
       "--n1x0 0 --c1x0 5 --p1x0 1",
       "--l0x0: missing"},
      {"--nstates 2 --s0 1 --cle0 0 --n0 1 --n0x0 0 --c0x0 7 --p0x0 1 --l0x0 0 --s1 1 --cle1 0 "
       "--n1 1 --n1x0 0 --c1x0 5 --p1x0 1",
       "--l0x0: 0 is not one of 4, 5, 6"},
      {"--nstates 2 --s0 1 --cle0 0 --n0 1 --n0x0 0 --c0x0 5 --p0x0 1 --l0x0 4 --s1 1 --cle1 0 "
       "--n1 1 --n1x0 0 --c1x0 5 --p1x0 1",
       "--l0x0: not allowed: condition 5 is fixed-probability"},
      {"--nstates 2 --s0 1 --cle0 0 --n0 1 --n0x0 0 --c0x0 5 --p0x0 1 --n0x1 0 --s1 1 --cle1 0 "
       "--n1 1 --n1x0 0 --c1x0 5 --p1x0 1",
       "--n0x1: transition 1 does not exist (--n0 1)"},
  };
  for (const auto& c : cases) {
    auto r = ParseFsm(c.text);
    ASSERT_FALSE(r.ok()) << "accepted: " << c.text;
    EXPECT_THAT(r.status().message(), HasSubstr(c.error)) << c.text;
    EXPECT_EQ(r.status().code(), absl::StatusCode::kInvalidArgument);
  }
}

TEST(FsmStringTest, ValidateFsmRejectsInconsistentMachines) {
  Fsm fsm = *ParseFsm(kSpecExample);
  EXPECT_TRUE(ValidateFsm(fsm).ok());
  Fsm self_loop = fsm;
  self_loop.states[0].transitions[0].target = 0;
  EXPECT_THAT(ValidateFsm(self_loop).message(), HasSubstr("state 0: transition 0: target"));
  Fsm stray = fsm;
  stray.states[1].rwm = 3;
  EXPECT_THAT(ValidateFsm(stray).message(), HasSubstr("state 1: rwm"));
  Fsm prob = fsm;
  prob.states[1].transitions[0].probability = 2.0;
  EXPECT_THAT(ValidateFsm(prob).message(), HasSubstr("p: 2"));
  EXPECT_FALSE(ValidateFsm(Fsm{}).ok());
}

TEST(FsmStringTest, DotRendering) {
  const std::string dot = FsmToDot(*ParseFsm(kSpecExample), "example");
  EXPECT_THAT(dot, HasSubstr("digraph \"example\" {"));
  EXPECT_THAT(dot, HasSubstr("s0 [label=\"start: S0 exploration\\ntau = 50\\nLEDs magenta\""));
  EXPECT_THAT(dot, HasSubstr("s1 [label=\"S1 color-following\\nyellow\\nLEDs cyan\""));
  EXPECT_THAT(dot, HasSubstr("s0 -> s1 [label=\"color-detection yellow\\np = 0.5\"]"));
  EXPECT_THAT(dot, HasSubstr("s1 -> s0 [label=\"fixed-probability\\np = 0.1\"]"));
  EXPECT_EQ(dot.back(), '\n');
}

}  // namespace
}  // namespace shepherd::control
