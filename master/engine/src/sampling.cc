#include "shepherd/engine/sampling.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <numbers>
#include <optional>

namespace shepherd::engine {
namespace {

bool IsNumeric(const Parameter& p) {
  return p.type == ParameterType::kInteger || p.type == ParameterType::kReal;
}
bool IsDependent(const Parameter& p) { return p.lower_expr != nullptr || p.upper_expr != nullptr; }

double Exponential(Rng& rng, double rate) { return -std::log(1.0 - rng.Uniform()) / rate; }

// Samples a standard normal restricted to [a, b].
double StandardTruncatedNormal(Rng& rng, double a, double b) {
  const double sqrt_2pi = std::sqrt(2.0 * std::numbers::pi);
  const bool normal_rejection = (a < 0 && std::isinf(b)) || (std::isinf(a) && b > 0) ||
                                (std::isfinite(a) && std::isfinite(b) && a < 0 && b > 0 && b - a > sqrt_2pi);
  if (normal_rejection) {
    for (;;) {
      const double z = rng.Normal();
      if (z >= a && z <= b) return z;
    }
  }
  // Exponential rejection is efficient when the interval starts in a tail and is long enough.
  auto exponential_worth = [](double lo, double hi) {
    const double root = std::sqrt(lo * lo + 4.0);
    return hi > lo + 2.0 * std::sqrt(std::exp(1.0)) / (lo + root) * std::exp((2.0 * lo - lo * root) / 4.0);
  };
  if (a >= 0 && exponential_worth(a, b)) {
    const double alpha = (a + std::sqrt(a * a + 4.0)) / 2.0;
    for (;;) {
      const double z = Exponential(rng, alpha) + a;
      const double u = rng.Uniform();
      if (u <= std::exp(-(z - alpha) * (z - alpha) / 2.0) && z <= b) return z;
    }
  }
  if (b <= 0 && exponential_worth(-b, -a)) {
    const double alpha = (-b + std::sqrt(b * b + 4.0)) / 2.0;
    for (;;) {
      const double z = Exponential(rng, alpha) - b;
      const double u = rng.Uniform();
      if (u <= std::exp(-(z - alpha) * (z - alpha) / 2.0) && z <= -a) return -z;
    }
  }
  for (;;) {
    const double z = rng.Uniform(a, b);
    const double rho = a > 0 ? std::exp((a * a - z * z) / 2.0)
                             : (b < 0 ? std::exp((b * b - z * z) / 2.0) : std::exp(-z * z / 2.0));
    if (rng.Uniform() <= rho) return z;
  }
}

struct Domain {
  double lower = 0, upper = 0;
  bool log = false;
  double log_lower = 0, log_upper = 0;  // log(lower), log(upper) (+1 on integers)
};

Domain NumericDomain(const ParameterSpace& space, int i, const Configuration& config) {
  const Parameter& p = space.parameters()[i];
  Domain d;
  d.lower = space.Lower(i, config);
  d.upper = space.Upper(i, config);
  d.log = p.log_scale;
  if (d.log) {
    d.log_lower = std::log(d.lower);
    d.log_upper = std::log(p.type == ParameterType::kInteger ? d.upper + 1.0 : d.upper);
  }
  return d;
}

// irace's numeric_value_round: integers floor (the top edge upper + 1 folds back to upper),
// reals to their digits; kept within the domain.
double RoundNumeric(const ParameterSpace& space, int i, double v, const Domain& d) {
  const Parameter& p = space.parameters()[i];
  if (p.type == ParameterType::kInteger) {
    v = std::floor(v);
    if (v >= d.upper + 1.0) v = d.upper;
  } else {
    v = space.Round(i, v);
  }
  return std::clamp(v, d.lower, d.upper);
}

double SampleNumericUniform(const ParameterSpace& space, int i, const Domain& d, Rng& rng) {
  const bool integer = space.parameters()[i].type == ParameterType::kInteger;
  double v;
  if (d.log) {
    v = std::exp(d.log_lower + (d.log_upper - d.log_lower) * rng.Uniform());
  } else {
    v = rng.Uniform(d.lower, integer ? d.upper + 1.0 : d.upper);
  }
  return RoundNumeric(space, i, v, d);
}

double SampleNumericNormal(const ParameterSpace& space, int i, double mean, double sd,
                           const Domain& d, Rng& rng) {
  const bool integer = space.parameters()[i].type == ParameterType::kInteger;
  const double upper = integer ? d.upper + 1.0 : d.upper;
  if (integer) mean += 0.5;
  double v;
  if (d.log) {
    const double t = (std::log(mean) - d.log_lower) / (d.log_upper - d.log_lower);
    const double s = TruncatedNormal(rng, t, sd, 0.0, 1.0);
    v = std::exp(d.log_lower + (d.log_upper - d.log_lower) * s);
  } else {
    v = TruncatedNormal(rng, mean, sd, d.lower, upper);
  }
  return RoundNumeric(space, i, v, d);
}

int SampleIndex(const std::vector<double>& probabilities, Rng& rng) {
  double total = 0;
  for (double p : probabilities) total += p;
  const double u = rng.Uniform() * total;
  double cumulative = 0;
  for (size_t k = 0; k < probabilities.size(); ++k) {
    cumulative += probabilities[k];
    if (u < cumulative) return static_cast<int>(k);
  }
  // Rounding at the very top: the last value with a positive probability.
  for (size_t k = probabilities.size(); k-- > 0;) {
    if (probabilities[k] > 0) return static_cast<int>(k);
  }
  return 0;
}

double InitialDeviation(const Parameter& p) {
  if (p.type == ParameterType::kOrdinal) return (static_cast<double>(p.values.size()) - 1.0) / 2.0;
  if (IsDependent(p) || p.log_scale) return 0.5;
  return (p.upper - p.lower) / 2.0;
}

}  // namespace

double TruncatedNormal(Rng& rng, double mean, double sd, double lower, double upper) {
  if (!(sd > 0.0)) return std::clamp(mean, lower, upper);
  const double z = StandardTruncatedNormal(rng, (lower - mean) / sd, (upper - mean) / sd);
  return std::clamp(mean + sd * z, lower, upper);
}

Configuration SampleUniform(const ParameterSpace& space, Rng& rng) {
  Configuration c(space.size(), kInactive);
  for (int i = 0; i < space.size(); ++i) {
    const Parameter& p = space.parameters()[i];
    if (!space.IsActive(i, c)) continue;
    if (p.fixed) {
      c[i] = 0;
    } else if (IsNumeric(p)) {
      const Domain d = NumericDomain(space, i, c);
      if (std::isnan(d.lower) || std::isnan(d.upper)) continue;
      c[i] = SampleNumericUniform(space, i, d, rng);
    } else {
      c[i] = static_cast<double>(rng.UniformInt(0, static_cast<std::int64_t>(p.values.size()) - 1));
    }
  }
  return c;
}

Configuration SampleAround(const ParameterSpace& space, const Configuration& parent,
                           const Model& model, Rng& rng) {
  Configuration c(space.size(), kInactive);
  for (int i = 0; i < space.size(); ++i) {
    const Parameter& p = space.parameters()[i];
    if (!space.IsActive(i, c)) continue;
    if (p.fixed) {
      c[i] = 0;
      continue;
    }
    const ParameterModel& m = model[i];
    if (IsNumeric(p)) {
      const Domain d = NumericDomain(space, i, c);
      if (std::isnan(d.lower) || std::isnan(d.upper)) continue;
      double mean = parent[i];
      if (IsInactive(mean)) mean = m[1];
      if (IsInactive(mean) || mean < d.lower || mean > d.upper) {
        c[i] = SampleNumericUniform(space, i, d, rng);
      } else {
        const double sd = IsDependent(p) ? (d.upper - d.lower) * m[0] : m[0];
        c[i] = SampleNumericNormal(space, i, mean, sd, d, rng);
      }
    } else if (p.type == ParameterType::kOrdinal) {
      const auto n = static_cast<double>(p.values.size());
      if (IsInactive(parent[i])) {
        c[i] = static_cast<double>(rng.UniformInt(0, static_cast<std::int64_t>(p.values.size()) - 1));
      } else {
        const double mean = parent[i] + 1.0;  // 1-based as in irace
        double v = std::floor(TruncatedNormal(rng, mean + 0.5, m[0], 1.0, n + 1.0));
        if (v >= n + 1.0) v = n;
        c[i] = v - 1.0;
      }
    } else {
      c[i] = SampleIndex(m, rng);
    }
  }
  return c;
}

std::optional<Configuration> SampleUniformAllowed(const ParameterSpace& space,
                                                  const ForbiddenConfigurations& forbidden, Rng& rng) {
  for (int t = 0; t < kForbiddenDraws; ++t) {
    Configuration c = SampleUniform(space, rng);
    if (!forbidden.Forbids(space, c)) return c;
  }
  return std::nullopt;
}

std::optional<std::pair<int, Configuration>> SampleAroundElites(
    const ParameterSpace& space, const std::vector<EliteModel>& elites,
    const ForbiddenConfigurations& forbidden, Rng& rng) {
  const int k = static_cast<int>(elites.size());
  std::vector<double> weights(k);
  for (int i = 0; i < k; ++i) weights[i] = static_cast<double>(k - i) / (k * (k + 1) / 2.0);
  for (int t = 0; t < kForbiddenDraws; ++t) {
    const double u = rng.Uniform();
    double cumulative = 0;
    int pick = k - 1;
    for (int i = 0; i < k; ++i) {
      cumulative += weights[i];
      if (u < cumulative) {
        pick = i;
        break;
      }
    }
    Configuration c = SampleAround(space, *elites[pick].config, *elites[pick].model, rng);
    if (!forbidden.Forbids(space, c)) return std::make_pair(pick, std::move(c));
  }
  return std::nullopt;
}

Model InitialModel(const ParameterSpace& space, const Configuration& elite) {
  Model model(space.size());
  for (int i = 0; i < space.size(); ++i) {
    const Parameter& p = space.parameters()[i];
    if (p.fixed) continue;
    if (p.type == ParameterType::kCategorical) {
      model[i].assign(p.values.size(), 1.0 / static_cast<double>(p.values.size()));
    } else if (p.type == ParameterType::kOrdinal) {
      model[i] = {InitialDeviation(p)};
    } else {
      model[i] = {InitialDeviation(p), elite[i]};
    }
  }
  return model;
}

Model UpdateModel(const ParameterSpace& space, const Configuration& elite, Model base, bool own,
                  int iteration, int iterations, int new_configurations) {
  const double n_param = space.NumFreeParameters();
  const double step = static_cast<double>(iteration - 1) / iterations;
  const double shrink = std::pow(1.0 / new_configurations, 1.0 / n_param);
  for (int i = 0; i < space.size(); ++i) {
    const Parameter& p = space.parameters()[i];
    if (p.fixed) continue;
    ParameterModel& m = base[i];
    if (!own && IsNumeric(p) && !IsInactive(elite[i])) m[1] = elite[i];
    if (p.type == ParameterType::kCategorical) {
      if (IsInactive(elite[i])) continue;
      for (double& x : m) x *= 1.0 - step;
      m[static_cast<size_t>(elite[i])] += step;
      double total = 0;
      for (double x : m) total += x;
      const double cap = std::pow(0.2, 1.0 / n_param);
      for (double& x : m) x = std::min(x / total, cap);
      total = 0;
      for (double x : m) total += x;
      for (double& x : m) x /= total;
    } else {
      m[0] *= shrink;
    }
  }
  return base;
}

Model RestartModel(const ParameterSpace& space, Model model, int new_configurations) {
  const double n_param = space.NumFreeParameters();
  const double n = new_configurations;
  for (int i = 0; i < space.size(); ++i) {
    const Parameter& p = space.parameters()[i];
    if (p.fixed) continue;
    ParameterModel& m = model[i];
    if (p.type == ParameterType::kCategorical) {
      const double top = *std::max_element(m.begin(), m.end());
      double total = 0;
      for (double& x : m) {
        x = 0.9 * x + 0.1 * top;
        total += x;
      }
      for (double& x : m) x /= total;
    } else {
      m[0] = std::min(m[0] * std::pow(n, 2.0 / n_param),
                      InitialDeviation(p) * std::pow(1.0 / n, 1.0 / n_param));
    }
  }
  return model;
}

namespace {

// irace's similarity of two configurations: equal categorical/ordinal values and every numeric
// value within `threshold` of its range (both inactive counts as equal). Symmetric.
bool Similar(const ParameterSpace& space, const Configuration& x, const Configuration& y,
             double threshold) {
  for (int i = 0; i < space.size(); ++i) {
    const Parameter& p = space.parameters()[i];
    if (p.fixed || IsNumeric(p)) continue;
    const bool xi = IsInactive(x[i]), yi = IsInactive(y[i]);
    if (xi != yi || (!xi && x[i] != y[i])) return false;
  }
  for (int i = 0; i < space.size(); ++i) {
    const Parameter& p = space.parameters()[i];
    if (p.fixed || !IsNumeric(p)) continue;
    const bool xi = IsInactive(x[i]), yi = IsInactive(y[i]);
    if (xi && yi) continue;
    if (xi != yi) return false;
    const double xl = space.Lower(i, x), xr = space.Upper(i, x) - xl;
    double d;
    if (IsDependent(p)) {
      const double yl = space.Lower(i, y), yr = space.Upper(i, y) - yl;
      const double dx = xr == 0 ? 0 : (x[i] - xl) / xr;
      const double dy = yr == 0 ? 0 : (y[i] - yl) / yr;
      d = std::fabs(dx - dy);
    } else {
      d = std::fabs((x[i] - y[i]) / xr);
    }
    if (d > threshold) return false;
  }
  return true;
}

// What two configurations must share to be similar: their active categorical/ordinal values
// and which numeric parameters are inactive. SimilarityHash is a hash of it, or nullopt when
// the configuration can be similar to none (an active discrete value that is NaN never
// compares equal); SameSimilarityKey compares it (-0 == 0, as the pairwise check says).
std::optional<std::uint64_t> SimilarityHash(const ParameterSpace& space, const Configuration& x) {
  std::uint64_t h = 1469598103934665603ull;
  const auto mix = [&h](std::uint64_t v) { h = (h ^ v) * 1099511628211ull; };
  for (int i = 0; i < space.size(); ++i) {
    const Parameter& p = space.parameters()[i];
    if (p.fixed) continue;
    const bool inactive = IsInactive(x[i]);
    mix(inactive ? 1 : 0);
    if (IsNumeric(p) || inactive) continue;
    if (std::isnan(x[i])) return std::nullopt;
    const double v = x[i] == 0 ? 0.0 : x[i];
    std::uint64_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    mix(bits);
  }
  return h;
}

bool SameSimilarityKey(const ParameterSpace& space, const Configuration& x, const Configuration& y) {
  for (int i = 0; i < space.size(); ++i) {
    const Parameter& p = space.parameters()[i];
    if (p.fixed) continue;
    const bool xi = IsInactive(x[i]), yi = IsInactive(y[i]);
    if (xi != yi) return false;
    if (!IsNumeric(p) && !xi && x[i] != y[i]) return false;
  }
  return true;
}

}  // namespace

std::vector<int> SimilarConfigurations(const ParameterSpace& space,
                                       const std::vector<Configuration>& configurations,
                                       double threshold) {
  std::vector<const Configuration*> pointers;
  pointers.reserve(configurations.size());
  for (const Configuration& c : configurations) pointers.push_back(&c);
  return SimilarConfigurations(space, pointers, threshold);
}

std::vector<int> SimilarConfigurations(const ParameterSpace& space,
                                       const std::vector<const Configuration*>& config_pointers,
                                       double threshold) {
  // The same answer as checking every pair with Similar(), in O(n log n) for sampled
  // configurations: only configurations with one similarity key can be similar, and within such a
  // group, along one independent numeric parameter of positive range, |x - y| / range must be at
  // most `threshold`; so a sweep over the group sorted by that parameter meets only the pairs
  // that can be similar (differences of sorted values grow monotonically, rounding included).
  struct ByIndex {
    const std::vector<const Configuration*>& c;
    const Configuration& operator[](int a) const { return *c[static_cast<size_t>(a)]; }
  } configurations{config_pointers};
  const int n = static_cast<int>(config_pointers.size());
  std::vector<bool> similar(n, false);
  // The groups of one key, each in increasing index: sorted by (hash, index), then a run of one
  // hash split by the exact key (a collision puts two keys in one run).
  std::vector<std::pair<std::uint64_t, int>> hashed;
  hashed.reserve(static_cast<size_t>(n));
  for (int a = 0; a < n; ++a) {
    if (auto h = SimilarityHash(space, configurations[a])) hashed.emplace_back(*h, a);
  }
  std::sort(hashed.begin(), hashed.end());
  std::vector<std::vector<int>> groups;
  for (size_t s = 0; s < hashed.size();) {
    size_t e = s + 1;
    while (e < hashed.size() && hashed[e].first == hashed[s].first) ++e;
    if (e - s >= 2) {
      std::vector<int> run;
      for (size_t r = s; r < e; ++r) run.push_back(hashed[r].second);
      while (!run.empty()) {
        std::vector<int> group, rest;
        for (int a : run) {
          (SameSimilarityKey(space, configurations[run[0]], configurations[a]) ? group : rest).push_back(a);
        }
        groups.push_back(std::move(group));
        run = std::move(rest);
      }
    }
    s = e;
  }
  auto check = [&](int a, int b) {
    if (similar[a] && similar[b]) return;
    if (Similar(space, configurations[a], configurations[b], threshold)) similar[a] = similar[b] = true;
  };
  for (const std::vector<int>& members : groups) {
    const int m = static_cast<int>(members.size());
    if (m < 2) continue;
    // The sweep's parameter: the one that leaves the fewest candidate pairs.
    int best = -1;
    std::int64_t best_pairs = std::int64_t{m} * (m - 1) / 2;
    std::vector<int> best_order;
    for (int i = 0; i < space.size(); ++i) {
      const Parameter& p = space.parameters()[i];
      if (p.fixed || !IsNumeric(p) || IsDependent(p)) continue;
      const double range = p.upper - p.lower;
      if (!(range > 0) || !std::isfinite(range)) continue;
      bool finite = true;
      for (int a : members) finite = finite && std::isfinite(configurations[a][i]);
      if (!finite) continue;  // inactive in this group, or a value the sweep cannot order
      std::vector<int> order = members;
      std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
        return configurations[a][i] < configurations[b][i];
      });
      std::int64_t pairs = 0;
      for (int s = 0, e = 0; s < m; ++s) {
        e = std::max(e, s + 1);
        while (e < m && (configurations[order[e]][i] - configurations[order[s]][i]) / range <= threshold) ++e;
        pairs += e - s - 1;
      }
      if (best < 0 || pairs < best_pairs) {
        best = i;
        best_pairs = pairs;
        best_order = std::move(order);
      }
    }
    if (best < 0) {
      for (int s = 0; s < m; ++s) {
        for (int t = s + 1; t < m; ++t) check(members[s], members[t]);
      }
      continue;
    }
    const double range = space.parameters()[best].upper - space.parameters()[best].lower;
    for (int s = 0; s < m; ++s) {
      const double v = configurations[best_order[s]][best];
      for (int t = s + 1; t < m && (configurations[best_order[t]][best] - v) / range <= threshold; ++t) {
        check(best_order[s], best_order[t]);
      }
    }
  }
  std::vector<int> out;
  for (int i = 0; i < n; ++i) {
    if (similar[i]) out.push_back(i);
  }
  return out;
}

}  // namespace shepherd::engine
