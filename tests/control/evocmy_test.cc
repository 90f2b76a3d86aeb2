#include "shepherd/control/evocmy.h"

#include <cmath>
#include <numbers>
#include <string>

#include "gtest/gtest.h"
#include "shepherd/common/rng.h"

namespace shepherd::control {
namespace {

double Sigmoid(double s) { return 1.0 / (1.0 + std::exp(-4.924273 * s)); }

TEST(EvoCmyTest, InputsFollowSpec) {
  sim::Readings in;
  for (int i = 0; i < 8; ++i) in.proximity[i] = 0.1 * i;
  in.ground = sim::FloorColor::kWhite;
  // Cyan straight ahead-left at 45 degrees with |V| = 0.5; magenta unseen; yellow behind.
  in.camera[0].seen = true;
  in.camera[0].vector = 0.5 * sim::Vec2::FromAngle(std::numbers::pi / 4);
  in.camera[2].seen = true;
  in.camera[2].vector = {-0.2, 0.0};
  const EvoCmyInputVector x = EvoCmyInputs(in);
  for (int i = 0; i < 8; ++i) EXPECT_DOUBLE_EQ(x[i], 0.1 * i);
  EXPECT_EQ(x[8], 1.0);
  EXPECT_EQ(x[9], 1.0);
  EXPECT_EQ(x[10], 1.0);
  const double cyan_len = 2.0 / (1.0 + std::exp(-0.5)) - 1.0;
  EXPECT_NEAR(x[11], cyan_len, 1e-12);  // on the 45 degree axis
  EXPECT_NEAR(x[12], 0.0, 1e-12);       // orthogonal to 135
  EXPECT_EQ(x[13], 0.0);                // 225: negative projection clipped
  EXPECT_NEAR(x[14], 0.0, 1e-12);
  for (int i = 15; i < 19; ++i) EXPECT_EQ(x[i], 0.0);  // magenta
  const double yellow_len = 2.0 / (1.0 + std::exp(-0.2)) - 1.0;
  EXPECT_EQ(x[19], 0.0);                                    // 45
  EXPECT_NEAR(x[20], yellow_len * std::sqrt(0.5), 1e-12);   // 135
  EXPECT_NEAR(x[21], yellow_len * std::sqrt(0.5), 1e-12);   // 225
  EXPECT_EQ(x[22], 0.0);                                    // 315
  EXPECT_EQ(x[23], 1.0);
  in.ground = sim::FloorColor::kGray;
  EXPECT_EQ(EvoCmyInputs(in)[9], 0.5);
  in.ground = sim::FloorColor::kBlack;
  EXPECT_EQ(EvoCmyInputs(in)[10], 0.0);
}

// The table of the colour inputs' directions holds what the maths library returns at run time
// (what the inputs used before the table), not what the compiler would fold.
TEST(EvoCmyTest, QuadrantDirectionsAreTheLibrarysCosAndSin) {
  for (int q = 0; q < 4; ++q) {
    volatile double angle = (45.0 + 90.0 * q) * std::numbers::pi / 180.0;
    EXPECT_EQ(EvoCmyQuadrantDirections()[q].x, std::cos(angle)) << q;
    EXPECT_EQ(EvoCmyQuadrantDirections()[q].y, std::sin(angle)) << q;
  }
}

// The outputs' packed sums are the plain loop's, bit for bit, for random weights and inputs.
TEST(EvoCmyTest, OutputsAreThePlainSums) {
  Rng rng(3);
  for (int round = 0; round < 200; ++round) {
    EvoCmyGenome genome(kEvoWeights);
    for (double& w : genome) w = rng.Uniform(-kEvoWeightBound, kEvoWeightBound);
    EvoCmyInputVector x{};
    for (double& v : x) v = rng.Bernoulli(0.3) ? 0.0 : rng.Uniform(0.0, 1.0);
    const EvoCmyOutputVector o = EvoCmyOutputs(genome, x);
    for (int k = 0; k < kEvoOutputs; ++k) {
      double sum = 0.0;
      for (int i = 0; i < kEvoInputs; ++i) sum += genome[k * kEvoInputs + i] * x[i];
      EXPECT_EQ(o[k], 1.0 / (1.0 + std::exp(-4.924273 * sum))) << round << " " << k;
    }
  }
}

TEST(EvoCmyTest, OutputsForKnownWeights) {
  EvoCmyGenome w(kEvoWeights, 0.0);
  // o1: bias weight 1 -> sigmoid(1); o2: prox_1 weight -2 with prox_1 = 0.5 -> sigmoid(-1).
  w[0 * 24 + 23] = 1.0;
  w[1 * 24 + 0] = -2.0;
  // o3 = o4 = sigmoid(0) = 0.5: right wheel 0.
  EvoCmyInputVector x{};
  x[0] = 0.5;
  x[23] = 1.0;
  const EvoCmyOutputVector o = EvoCmyOutputs(w, x);
  EXPECT_DOUBLE_EQ(o[0], Sigmoid(1.0));
  EXPECT_DOUBLE_EQ(o[1], Sigmoid(-1.0));
  EXPECT_DOUBLE_EQ(o[2], 0.5);
  sim::Actuators a;
  EvoCmyActuators(o, a);
  EXPECT_DOUBLE_EQ(a.left_speed, 0.12 * (Sigmoid(1.0) - Sigmoid(-1.0)));
  EXPECT_DOUBLE_EQ(a.right_speed, 0.0);
  EXPECT_EQ(a.led, sim::Led::kOff);  // o5..o8 all 0.5: tie -> the first (off)
}

TEST(EvoCmyTest, LedArgmaxAndTieRule) {
  struct Case {
    EvoCmyOutputVector o;
    sim::Led led;
  } cases[] = {
      {{0, 0, 0, 0, 0.9, 0.1, 0.1, 0.1}, sim::Led::kOff},
      {{0, 0, 0, 0, 0.1, 0.9, 0.1, 0.1}, sim::Led::kCyan},
      {{0, 0, 0, 0, 0.1, 0.1, 0.9, 0.1}, sim::Led::kMagenta},
      {{0, 0, 0, 0, 0.1, 0.1, 0.1, 0.9}, sim::Led::kYellow},
      {{0, 0, 0, 0, 0.1, 0.7, 0.7, 0.7}, sim::Led::kCyan},     // tie: the first
      {{0, 0, 0, 0, 0.1, 0.2, 0.7, 0.7}, sim::Led::kMagenta},  // tie: the first
      {{0, 0, 0, 0, 0.5, 0.5, 0.5, 0.5}, sim::Led::kOff},
  };
  for (const auto& c : cases) {
    sim::Actuators a;
    EvoCmyActuators(c.o, a);
    EXPECT_EQ(a.led, c.led);
  }
  sim::Actuators a;
  EvoCmyActuators({1, 0, 0, 1, 0, 0, 0, 0}, a);
  EXPECT_DOUBLE_EQ(a.left_speed, 0.12);
  EXPECT_DOUBLE_EQ(a.right_speed, -0.12);
}

TEST(EvoCmyTest, ControllerRunsTheNetwork) {
  EvoCmyGenome w(kEvoWeights, 0.0);
  w[0 * 24 + 23] = 5.0;   // o1 ~ 1
  w[1 * 24 + 23] = -5.0;  // o2 ~ 0
  w[2 * 24 + 23] = 5.0;
  w[3 * 24 + 23] = -5.0;
  w[7 * 24 + 23] = 1.0;  // yellow wins
  auto factory = EvoCmyControllerFactory(w);
  auto c = factory(0, 1);
  sim::Readings in;
  sim::Actuators out;
  c->Step(in, out);
  EXPECT_NEAR(out.left_speed, 0.12, 1e-9);
  EXPECT_NEAR(out.right_speed, 0.12, 1e-9);
  EXPECT_EQ(out.led, sim::Led::kYellow);
}

}  // namespace
}  // namespace shepherd::control
