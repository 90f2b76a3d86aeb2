#include "shepherd/engine/elimination.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "shepherd/common/statistics.h"

namespace shepherd::engine {

RaceTestResult RaceTest(const std::vector<std::vector<double>>& rows, double confidence) {
  RaceTestResult result;
  const size_t k = rows.empty() ? 0 : rows[0].size();
  result.survives.assign(k, true);
  const double alpha = 1.0 - confidence;
  if (k < 2) return result;
  if (k == 2) {
    std::vector<double> v1, v2;
    for (const auto& row : rows) {
      v1.push_back(row[0]);
      v2.push_back(row[1]);
    }
    bool first_no_worse = true, second_no_worse = true;
    for (size_t i = 0; i < v1.size(); ++i) {
      if (v1[i] > v2[i]) first_no_worse = false;
      if (v2[i] > v1[i]) second_no_worse = false;
    }
    result.dropped_any = true;
    result.p_value = 0.0;
    if (first_no_worse) {
      result.best = 0;
    } else if (second_no_worse) {
      result.best = 1;
    } else {
      const WilcoxonResult w = WilcoxonSignedRank(v1, v2);
      result.p_value = w.p_value;
      if (w.p_value >= alpha) result.dropped_any = false;
      result.best = w.estimate <= 0 ? 0 : 1;
    }
    if (result.dropped_any) result.survives[1 - result.best] = false;
    return result;
  }
  return FriedmanElimination(FriedmanTest(rows, confidence), confidence);
}

RaceTestResult FriedmanElimination(const FriedmanResult& f, double confidence) {
  RaceTestResult result;
  const size_t k = f.rank_sums.size();
  result.survives.assign(k, true);
  const double alpha = 1.0 - confidence;
  std::vector<size_t> order(k);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return f.rank_sums[a] < f.rank_sums[b]; });
  result.best = static_cast<int>(order[0]);
  result.p_value = f.p_value;
  if (!std::isnan(f.p_value) && f.p_value < alpha) {
    result.survives.assign(k, false);
    result.survives[order[0]] = true;
    for (size_t j = 1; j < k; ++j) {
      if (std::fabs(f.rank_sums[order[j]] - f.rank_sums[order[0]]) > f.critical_difference) break;
      result.survives[order[j]] = true;
    }
    result.dropped_any = true;
  }
  return result;
}

}  // namespace shepherd::engine
