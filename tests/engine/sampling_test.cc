#include "shepherd/engine/sampling.h"

#include <gtest/gtest.h>

#include <cmath>

namespace shepherd::engine {
namespace {

// Five free parameters of every kind, with conditions and a dependent domain.
constexpr char kSpace[] = R"(
algo   "--algo "   c (ant, bee, cat)
n      "--n "      i (1, 4)
k      "--k "      i (0, n - 1)            | algo %in% c("ant", "bee")
alpha  "--alpha "  r (0.5, 4.5)            | algo == "ant"
beta   "--beta "   r,log (0.001, 10)
level  "--level "  o (low, mid, high, max)
fixed  "--fixed "  c (only)
)";

ParameterSpace Space() {
  auto s = ParameterSpace::ParseIrace(kSpace);
  EXPECT_TRUE(s.ok()) << s.status();
  return *s;
}

TEST(TruncatedNormalTest, StaysInsideAndIsCentred) {
  Rng rng(1);
  double sum = 0;
  for (int i = 0; i < 20000; ++i) {
    const double x = TruncatedNormal(rng, 2.0, 1.0, 0.0, 4.0);
    ASSERT_GE(x, 0.0);
    ASSERT_LE(x, 4.0);
    sum += x;
  }
  EXPECT_NEAR(sum / 20000, 2.0, 0.03);
  // Far in a tail (exponential rejection) and a narrow interval (uniform rejection).
  for (int i = 0; i < 2000; ++i) {
    const double t = TruncatedNormal(rng, 0.0, 1.0, 6.0, 1e300);
    ASSERT_GE(t, 6.0);
    const double u = TruncatedNormal(rng, 0.0, 1.0, 1.0, 1.1);
    ASSERT_GE(u, 1.0);
    ASSERT_LE(u, 1.1);
    const double v = TruncatedNormal(rng, 0.0, 1.0, -9.0, -8.0);
    ASSERT_GE(v, -9.0);
    ASSERT_LE(v, -8.0);
  }
}

TEST(SamplingTest, UniformRespectsConditionsAndRanges) {
  const ParameterSpace space = Space();
  ASSERT_EQ(space.NumFreeParameters(), 6);
  Rng rng(2);
  const int algo = space.IndexOf("algo"), k = space.IndexOf("k"), alpha = space.IndexOf("alpha");
  const int beta = space.IndexOf("beta");
  int ants = 0, log_small = 0;
  for (int i = 0; i < 3000; ++i) {
    const Configuration c = SampleUniform(space, rng);
    ASSERT_TRUE(space.Validate(c).ok()) << space.Validate(c) << " " << space.ToCommandLine(c);
    EXPECT_EQ(IsInactive(c[alpha]), c[algo] != 0);
    EXPECT_EQ(IsInactive(c[k]), c[algo] == 2);
    ants += c[algo] == 0;
    log_small += c[beta] < 0.1;  // log-uniform: half of the mass below 0.1 (the log midpoint)
  }
  EXPECT_NEAR(ants / 3000.0, 1.0 / 3, 0.03);
  EXPECT_NEAR(log_small / 3000.0, 0.5, 0.03);
}

TEST(SamplingTest, AroundParentRespectsConditionsAndRanges) {
  const ParameterSpace space = Space();
  Rng rng(3);
  for (int i = 0; i < 300; ++i) {
    const Configuration parent = SampleUniform(space, rng);
    const Model model = InitialModel(space, parent);
    for (int j = 0; j < 10; ++j) {
      const Configuration c = SampleAround(space, parent, model, rng);
      ASSERT_TRUE(space.Validate(c).ok()) << space.Validate(c) << " " << space.ToCommandLine(c);
    }
  }
}

TEST(ModelTest, InitialModel) {
  const ParameterSpace space = Space();
  Configuration elite = {0, 3, 1, 2.5, 0.1, 2, 0};
  // The space's order may differ from the file's: place values by name.
  Configuration c(space.size(), kInactive);
  const char* names[] = {"algo", "n", "k", "alpha", "beta", "level", "fixed"};
  for (int i = 0; i < 7; ++i) c[space.IndexOf(names[i])] = elite[i];
  ASSERT_TRUE(space.Validate(c).ok()) << space.Validate(c);
  const Model m = InitialModel(space, c);
  EXPECT_EQ(m[space.IndexOf("algo")], (ParameterModel{1.0 / 3, 1.0 / 3, 1.0 / 3}));
  EXPECT_EQ(m[space.IndexOf("n")], (ParameterModel{1.5, 3}));
  EXPECT_EQ(m[space.IndexOf("k")], (ParameterModel{0.5, 1}));  // dependent: in [0, 1] units
  EXPECT_EQ(m[space.IndexOf("alpha")], (ParameterModel{2.0, 2.5}));
  EXPECT_EQ(m[space.IndexOf("beta")], (ParameterModel{0.5, 0.1}));  // log scale: [0, 1] units
  EXPECT_EQ(m[space.IndexOf("level")], (ParameterModel{1.5}));
  EXPECT_TRUE(m[space.IndexOf("fixed")].empty());
}

TEST(ModelTest, UpdateMovesProbabilitiesAndShrinksDeviations) {
  const ParameterSpace space = Space();
  Rng rng(4);
  Configuration c = SampleUniform(space, rng);
  const int algo = space.IndexOf("algo"), n = space.IndexOf("n"), level = space.IndexOf("level");
  c[algo] = 1;  // bee
  c[space.IndexOf("alpha")] = kInactive;
  c[space.IndexOf("k")] = 0;
  ASSERT_TRUE(space.Validate(c).ok()) << space.Validate(c);
  const Model m0 = InitialModel(space, c);
  // Iteration 2 of 4, 10 new configurations, N_param = 6.
  const Model m1 = UpdateModel(space, c, m0, true, 2, 4, 10);
  EXPECT_NEAR(m1[algo][0], 0.25, 1e-15);
  EXPECT_NEAR(m1[algo][1], 0.5, 1e-15);
  EXPECT_NEAR(m1[algo][2], 0.25, 1e-15);
  const double shrink = std::pow(0.1, 1.0 / 6);
  EXPECT_NEAR(m1[n][0], 1.5 * shrink, 1e-15);
  EXPECT_NEAR(m1[level][0], 1.5 * shrink, 1e-15);
  // Iteration 4 of 4: 0.5 * 0.25 + 0.75 = 0.875, above the elitist cap 0.2^(1/6) = 0.7647:
  // capped, then renormalized.
  const Model m2 = UpdateModel(space, c, m1, true, 4, 4, 10);
  const double cap = std::pow(0.2, 1.0 / 6);
  const double total = cap + 2 * 0.0625;
  EXPECT_NEAR(m2[algo][1], cap / total, 1e-12);
  EXPECT_NEAR(m2[algo][0], 0.0625 / total, 1e-12);
  EXPECT_NEAR(m2[n][0], 1.5 * shrink * shrink, 1e-15);
  // An inactive categorical value leaves the probabilities alone; a new elite takes its
  // parent's model and its own numeric values.
  Configuration child = c;
  child[n] = 2;
  const Model m3 = UpdateModel(space, child, m0, false, 2, 4, 10);
  EXPECT_EQ(m3[n][1], 2);
}

TEST(ModelTest, SampledCategoricalFrequenciesFollowTheModel) {
  const ParameterSpace space = Space();
  Rng rng(5);
  Configuration c = SampleUniform(space, rng);
  const int algo = space.IndexOf("algo");
  c[algo] = 2;  // cat: alpha and k inactive
  c[space.IndexOf("alpha")] = kInactive;
  c[space.IndexOf("k")] = kInactive;
  ASSERT_TRUE(space.Validate(c).ok()) << space.Validate(c);
  const Model m = UpdateModel(space, c, InitialModel(space, c), true, 3, 4, 10);
  std::vector<int> counts(3);
  for (int i = 0; i < 30000; ++i) counts[static_cast<int>(SampleAround(space, c, m, rng)[algo])]++;
  for (int v = 0; v < 3; ++v) EXPECT_NEAR(counts[v] / 30000.0, m[algo][v], 0.01) << v;
}

TEST(ModelTest, NumericSamplesConcentrateAsTheDeviationShrinks) {
  const ParameterSpace space = Space();
  Rng rng(6);
  Configuration c = SampleUniform(space, rng);
  const int algo = space.IndexOf("algo"), alpha = space.IndexOf("alpha");
  c[algo] = 0;
  c[alpha] = 2.5;
  c[space.IndexOf("k")] = 0;
  ASSERT_TRUE(space.Validate(c).ok()) << space.Validate(c);
  Model m = InitialModel(space, c);
  m[algo] = {1.0, 0.0, 0.0};
  m[alpha][0] = 0.1;
  double sum = 0, sum2 = 0;
  for (int i = 0; i < 20000; ++i) {
    const double a = SampleAround(space, c, m, rng)[alpha];
    sum += a;
    sum2 += a * a;
  }
  const double mean = sum / 20000, sd = std::sqrt(sum2 / 20000 - mean * mean);
  EXPECT_NEAR(mean, 2.5, 0.005);
  EXPECT_NEAR(sd, 0.1, 0.005);
}

TEST(ModelTest, SoftRestart) {
  const ParameterSpace space = Space();
  Rng rng(7);
  const Configuration c = SampleUniform(space, rng);
  Model m = InitialModel(space, c);
  const int algo = space.IndexOf("algo"), n = space.IndexOf("n");
  m[algo] = {0.8, 0.15, 0.05};
  m[n][0] = 0.01;
  const Model r = RestartModel(space, m, 10);
  const double total = 0.9 * 1.0 + 3 * 0.08;
  EXPECT_NEAR(r[algo][0], (0.72 + 0.08) / total, 1e-15);
  EXPECT_NEAR(r[algo][2], (0.045 + 0.08) / total, 1e-15);
  EXPECT_NEAR(r[n][0], std::min(0.01 * std::pow(10.0, 2.0 / 6), 1.5 * std::pow(0.1, 1.0 / 6)), 1e-15);
}

TEST(ModelTest, SimilarConfigurations) {
  const ParameterSpace space = Space();
  Rng rng(8);
  const Configuration a = SampleUniform(space, rng);
  Configuration b = a;
  const int beta = space.IndexOf("beta");
  Configuration far = a;
  far[beta] = a[beta] > 5 ? 0.001 : 10;
  Configuration near = a;
  near[beta] = a[beta] + (a[beta] < 5 ? 1e-4 : -1e-4);  // 1e-4 / range < 1e-4
  const auto s = SimilarConfigurations(space, {a, far, near}, 1e-4);
  EXPECT_EQ(s, (std::vector<int>{0, 2}));
  EXPECT_TRUE(SimilarConfigurations(space, {a, far}, 1e-4).empty());
  EXPECT_EQ(SimilarConfigurations(space, {a, b}, 1e-4), (std::vector<int>{0, 1}));
}

}  // namespace
}  // namespace shepherd::engine
