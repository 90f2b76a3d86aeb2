#include "frace_plan.h"

#include <algorithm>
#include <limits>
#include <numeric>

namespace shepherd::engine {

std::int64_t MinimumBudget(const FRaceOptions& options, int iterations) {
  const auto mul = [](std::int64_t a, std::int64_t b) {
    std::int64_t out;
    return __builtin_mul_overflow(a, b, &out) ? std::numeric_limits<std::int64_t>::max() : out;
  };
  const auto add = [](std::int64_t a, std::int64_t b) {
    std::int64_t out;
    return __builtin_add_overflow(a, b, &out) ? std::numeric_limits<std::int64_t>::max() : out;
  };
  const std::int64_t mu = std::max(options.mu, options.first_test);
  const std::int64_t each = options.each_test, fresh = options.elitist_new_instances;
  const std::int64_t iters = iterations;
  std::int64_t minimum = mul(std::int64_t{options.min_survivors} + 1, iters);
  if (iters > 5) {
    minimum = mul(minimum, add(add(mu + each, mul(iters - 5, fresh)), mul(5, std::max(each, fresh))));
  } else {
    minimum = mul(minimum, add(mu + each, mul(iters - 1, std::max(each, fresh))));
  }
  return minimum;
}

std::int64_t NbConfigurations(const FRaceOptions& options, std::int64_t budget, int iteration,
                              std::int64_t n_elites, std::int64_t n_old, std::int64_t n_new) {
  const std::int64_t mu = std::max(options.mu, options.first_test);
  const std::int64_t each = options.each_test;
  const std::int64_t n = std::max<std::int64_t>(mu + each * std::min(5, iteration),
                                                CeilDiv(n_old + n_new, each) * each);
  return std::min<std::int64_t>((budget + n_elites * n_old) / n, options.max_configurations);
}

void AddInstanceRows(int k, std::int64_t n, bool sample, bool deterministic, Rng& rng,
                     std::vector<InstanceRow>& rows) {
  const std::int64_t blocks = deterministic ? 1 : CeilDiv(n, k);
  rows.reserve(rows.size() + static_cast<size_t>(blocks * k));
  std::vector<int> perm(k);
  for (std::int64_t b = 0; b < blocks; ++b) {
    std::iota(perm.begin(), perm.end(), 0);
    if (sample) {
      for (int i = k - 1; i > 0; --i) std::swap(perm[i], perm[rng.UniformInt(0, i)]);
    }
    for (int i : perm) rows.push_back({i, 0});
  }
  for (size_t r = rows.size() - static_cast<size_t>(blocks * k); r < rows.size(); ++r) {
    rows[r].seed = static_cast<std::uint32_t>(rng.UniformInt(1, 2147483647));
  }
}

}  // namespace shepherd::engine
