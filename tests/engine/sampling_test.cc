#include "shepherd/engine/sampling.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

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

// The pairwise definition of similarity, written out here as the oracle for the sorted sweep.
std::vector<int> PairwiseSimilar(const ParameterSpace& space, const std::vector<Configuration>& c,
                                 double threshold) {
  auto similar_pair = [&](const Configuration& x, const Configuration& y) {
    for (int i = 0; i < space.size(); ++i) {
      const Parameter& p = space.parameters()[i];
      if (p.fixed) continue;
      const bool xi = IsInactive(x[i]), yi = IsInactive(y[i]);
      if (xi != yi) return false;
      if (xi) continue;
      if (p.type == ParameterType::kCategorical || p.type == ParameterType::kOrdinal) {
        if (x[i] != y[i]) return false;
        continue;
      }
      const double xl = space.Lower(i, x), xr = space.Upper(i, x) - xl;
      const double yl = space.Lower(i, y), yr = space.Upper(i, y) - yl;
      const double d = (p.lower_expr || p.upper_expr)
                           ? std::fabs((xr == 0 ? 0 : (x[i] - xl) / xr) - (yr == 0 ? 0 : (y[i] - yl) / yr))
                           : std::fabs((x[i] - y[i]) / xr);
      if (d > threshold) return false;
    }
    return true;
  };
  std::vector<bool> mark(c.size(), false);
  for (size_t a = 0; a < c.size(); ++a) {
    for (size_t b = a + 1; b < c.size(); ++b) {
      if (similar_pair(c[a], c[b])) mark[a] = mark[b] = true;
    }
  }
  std::vector<int> out;
  for (size_t i = 0; i < c.size(); ++i) {
    if (mark[i]) out.push_back(static_cast<int>(i));
  }
  return out;
}

TEST(ModelTest, SimilarConfigurationsEqualsThePairwiseCheck) {
  // Near-duplicates around a few bases (numeric values moved by up to 200 thresholds,
  // sometimes another categorical value), so that many pairs sit on either side of it.
  const ParameterSpace space = Space();
  const int alpha = space.IndexOf("alpha"), beta = space.IndexOf("beta"), algo = space.IndexOf("algo");
  int found = 0, total = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    Rng rng(seed);
    std::vector<Configuration> bases;
    for (int b = 0; b < 6; ++b) bases.push_back(SampleUniform(space, rng));
    std::vector<Configuration> c;
    for (int k = 0; k < 400; ++k) {
      Configuration x = bases[static_cast<size_t>(rng.UniformInt(0, 5))];
      if (!IsInactive(x[alpha])) x[alpha] += rng.Uniform(-2e-2, 2e-2) * 4.0;
      x[beta] = std::clamp(x[beta] + rng.Uniform(-2e-2, 2e-2) * (10 - 0.001), 0.001, 10.0);
      if (rng.Bernoulli(0.05) && !IsInactive(x[algo]) && x[algo] == 2) x[algo] = 1;  // cat -> bee
      c.push_back(std::move(x));
    }
    if (seed % 2 == 0) c.push_back(SampleUniform(space, rng));
    const std::vector<int> want = PairwiseSimilar(space, c, 1e-4);
    found += static_cast<int>(want.size());
    total += static_cast<int>(c.size());
    EXPECT_EQ(SimilarConfigurations(space, c, 1e-4), want) << "seed " << seed;
  }
  EXPECT_GT(found, total / 10);  // both kinds are common
  EXPECT_LT(found, total * 9 / 10);
}

// Marginals of 40 000 configurations sampled about one elite of bench/synthetic/mixed8.txt
// (every parameter type, conditions, two log scales) after irace's first model update,
// against the same from irace 3.5 itself (set.seed(42); readParameters(digits = 4);
// initialiseModel; updateModel(iteration 2 of 5, 20 new, elitist); sampleModel, 40 000
// configurations). Tolerances are about 4 standard errors of the difference of two samples.
TEST(ModelTest, SamplingAboutAnEliteMatchesIraceMarginals) {
  auto parsed = ParameterSpace::ParseIrace(R"(
algo  "--algo "  c (sa, ga, ts)
temp  "--temp "  r,log (0.01, 100)   | algo == "sa"
pop   "--pop "   i (10, 500)         | algo == "ga"
mut   "--mut "   r (0, 1)            | algo == "ga"
tabu  "--tabu "  i (1, 50)           | algo == "ts"
ls    "--ls "    c (none, first, best)
iters "--iters " i,log (1, 1000)
level "--level " o (low, mid, high)
)");
  ASSERT_TRUE(parsed.ok()) << parsed.status();
  const ParameterSpace& space = *parsed;
  auto elite = space.FromCommandLine("--algo ga --pop 300 --mut 0.5 --ls first --iters 50 --level high");
  ASSERT_TRUE(elite.ok()) << elite.status();
  const Model model = UpdateModel(space, *elite, InitialModel(space, *elite), true, 2, 5, 20);
  const int algo = space.IndexOf("algo"), temp = space.IndexOf("temp"), pop = space.IndexOf("pop"),
            mut = space.IndexOf("mut"), tabu = space.IndexOf("tabu"), ls = space.IndexOf("ls"),
            iters = space.IndexOf("iters"), level = space.IndexOf("level");
  EXPECT_NEAR(model[pop][0], 168.4757, 1e-4);  // irace's model: 245 * (1/20)^(1/8)
  EXPECT_NEAR(model[algo][1], 0.4666667, 1e-7);
  struct Moments {
    double n = 0, sum = 0, sum2 = 0;
    void Add(double x) { n += 1; sum += x; sum2 += x * x; }
    double Mean() const { return sum / n; }
    double Sd() const { return std::sqrt((sum2 - sum * sum / n) / (n - 1)); }
  };
  Moments m_pop, m_mut, m_temp, m_tabu, m_iters;
  std::vector<double> p_algo(3), p_ls(3), p_level(3);
  Rng rng(42);
  const int n = 40000;
  for (int i = 0; i < n; ++i) {
    const Configuration c = SampleAround(space, *elite, model, rng);
    ASSERT_TRUE(space.Validate(c).ok()) << space.Validate(c);
    p_algo[static_cast<int>(c[algo])] += 1.0 / n;
    p_ls[static_cast<int>(c[ls])] += 1.0 / n;
    p_level[static_cast<int>(c[level])] += 1.0 / n;
    m_iters.Add(std::log10(c[iters]));
    if (c[algo] == 0) m_temp.Add(std::log10(c[temp]));
    if (c[algo] == 1) {
      m_pop.Add(c[pop]);
      m_mut.Add(c[mut]);
    }
    if (c[algo] == 2) m_tabu.Add(c[tabu]);
  }
  const std::vector<double> irace_algo = {0.2671, 0.4657, 0.2671}, irace_ls = {0.2645, 0.4678, 0.2676},
                            irace_level = {0.0194, 0.2873, 0.6933};
  for (int v = 0; v < 3; ++v) {
    EXPECT_NEAR(p_algo[v], irace_algo[v], 0.013) << "algo " << v;
    EXPECT_NEAR(p_ls[v], irace_ls[v], 0.013) << "ls " << v;
    EXPECT_NEAR(p_level[v], irace_level[v], 0.013) << "level " << v;
  }
  EXPECT_NEAR(m_pop.Mean(), 279.2527, 5.0);   // integer about 300 + 0.5, sd 168, on [10, 501)
  EXPECT_NEAR(m_pop.Sd(), 121.3092, 3.5);
  EXPECT_NEAR(m_mut.Mean(), 0.5042, 0.011);
  EXPECT_NEAR(m_mut.Sd(), 0.2499, 0.008);
  EXPECT_NEAR(m_temp.Mean(), -0.0039, 0.065);  // inactive in the elite: uniform in the log
  EXPECT_NEAR(m_temp.Sd(), 1.1591, 0.035);
  EXPECT_NEAR(m_tabu.Mean(), 25.4776, 0.8);    // inactive in the elite: uniform on 1..50
  EXPECT_NEAR(m_tabu.Sd(), 14.4500, 0.4);
  EXPECT_NEAR(m_iters.Mean(), 1.5845, 0.022);  // log-scale integer, upper bound log(1001)
  EXPECT_NEAR(m_iters.Sd(), 0.7742, 0.016);
}

}  // namespace
}  // namespace shepherd::engine
