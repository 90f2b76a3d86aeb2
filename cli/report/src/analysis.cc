#include "shepherd/report/analysis.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <set>
#include <tuple>

#include "shepherd/common/scenario.h"
#include "shepherd/common/statistics.h"
#include "shepherd/report/method.h"

namespace shepherd::experiment {

std::vector<std::string> MethodsOf(const ResultsTables& t) {
  std::vector<std::string> seen;
  auto add = [&](const std::string& m) {
    if (std::find(seen.begin(), seen.end(), m) == seen.end()) seen.push_back(m);
  };
  for (const auto& a : t.assessments) add(a.method);
  for (const auto& d : t.designs) add(d.method);
  std::vector<std::string> ordered;
  for (Method m : AllMethods()) {
    if (std::find(seen.begin(), seen.end(), MethodName(m)) != seen.end()) ordered.push_back(MethodName(m));
  }
  for (const auto& m : seen) {
    if (std::find(ordered.begin(), ordered.end(), m) == ordered.end()) ordered.push_back(m);
  }
  return ordered;
}

AssessmentCells GroupAssessments(const ResultsTables& t, bool cost) {
  AssessmentCells cells;
  for (const auto& a : t.assessments) cells[a.scenario][a.method].push_back(cost ? a.cost : a.score);
  return cells;
}

BoxStats ComputeBoxStats(std::vector<double> v) {
  BoxStats s;
  std::sort(v.begin(), v.end());
  const int n = static_cast<int>(v.size());
  s.n = n;
  if (n == 0) return s;
  // fivenum: hinges at positions d = (1, n4, (n+1)/2, n+1-n4, n), 1-based, n4 = floor((n+3)/2)/2.
  const double n4 = std::floor((n + 3) / 2.0) / 2.0;
  auto at = [&](double d) { return 0.5 * (v[static_cast<int>(std::floor(d)) - 1] + v[static_cast<int>(std::ceil(d)) - 1]); };
  s.lower_hinge = at(n4);
  s.median = at((n + 1) / 2.0);
  s.upper_hinge = at(n + 1 - n4);
  const double iqr = s.upper_hinge - s.lower_hinge;
  const double low_fence = s.lower_hinge - 1.5 * iqr, high_fence = s.upper_hinge + 1.5 * iqr;
  s.lower_whisker = s.lower_hinge;
  s.upper_whisker = s.upper_hinge;
  bool have_low = false, have_high = false;
  double sum = 0;
  for (double x : v) {
    sum += x;
    if (x < low_fence || x > high_fence) {
      s.outliers.push_back(x);
      continue;
    }
    if (!have_low || x < s.lower_whisker) s.lower_whisker = x, have_low = true;
    if (!have_high || x > s.upper_whisker) s.upper_whisker = x, have_high = true;
  }
  s.mean = sum / n;
  const double notch = 1.58 * iqr / std::sqrt(static_cast<double>(n));
  s.notch_low = s.median - notch;
  s.notch_high = s.median + notch;
  return s;
}

absl::StatusOr<FriedmanSummary> FriedmanAcrossScenarios(const ResultsTables& tables,
                                                        double confidence) {
  FriedmanSummary f;
  f.confidence = confidence;
  f.methods = MethodsOf(tables);
  if (f.methods.size() < 2) return absl::FailedPreconditionError("fewer than 2 methods assessed");
  const AssessmentCells cells = GroupAssessments(tables, true);
  std::vector<std::string> order;
  for (const shepherd::Scenario& s : shepherd::AllScenarios()) order.push_back(shepherd::ScenarioName(s));
  for (const auto& [name, by_method] : cells) {
    if (std::find(order.begin(), order.end(), name) == order.end()) order.push_back(name);
  }
  for (const auto& scenario : order) {
    auto it = cells.find(scenario);
    if (it == cells.end()) continue;
    std::vector<double> row;
    for (const auto& m : f.methods) {
      auto v = it->second.find(m);
      if (v == it->second.end() || v->second.empty()) break;
      row.push_back(Quantile(v->second, 0.5));
    }
    if (row.size() != f.methods.size()) continue;
    f.scenarios.push_back(scenario);
    f.values.push_back(std::move(row));
  }
  if (f.scenarios.empty()) {
    return absl::FailedPreconditionError("no scenario in which every method was assessed");
  }
  const FriedmanResult r = FriedmanTest(f.values, confidence);
  f.rank_sums = r.rank_sums;
  f.statistic = r.statistic;
  f.p_value = r.p_value;
  f.critical_difference = std::isfinite(r.critical_difference) ? r.critical_difference : 0.0;
  for (double sum : f.rank_sums) {
    f.intervals.push_back({sum - f.critical_difference / 2, sum + f.critical_difference / 2});
  }
  return f;
}

std::vector<ConvergenceCurve> ConvergenceCurves(const ResultsTables& tables, int max_points) {
  using Key = std::tuple<std::string, std::string, int>;
  std::map<Key, std::vector<const EvaluationRow*>> runs;
  for (const auto& e : tables.evaluations) runs[{e.method, e.scenario, e.run}].push_back(&e);
  std::vector<ConvergenceCurve> curves;
  for (auto& [key, rows] : runs) {
    std::sort(rows.begin(), rows.end(), [](auto* a, auto* b) { return a->task < b->task; });
    std::map<std::uint64_t, int> final_count;
    int most = 0;
    for (auto* r : rows) most = std::max(most, ++final_count[r->candidate]);
    const int needed = std::min(5, most);
    std::map<std::uint64_t, std::pair<double, int>> sums;  // candidate -> (sum, count)
    std::multiset<double> eligible;                        // means of candidates with >= needed
    ConvergenceCurve curve;
    std::tie(curve.method, curve.scenario, curve.run) = key;
    const size_t stride = std::max<size_t>(1, rows.size() / std::max(1, max_points));
    for (size_t i = 0; i < rows.size(); ++i) {
      auto& [sum, count] = sums[rows[i]->candidate];
      if (count >= needed) eligible.erase(eligible.find(sum / count));
      sum += rows[i]->cost;
      ++count;
      if (count >= needed) eligible.insert(sum / count);
      const bool sample = (i + 1) % stride == 0 || i + 1 == rows.size();
      if (sample && !eligible.empty()) curve.points.push_back({double(i + 1), *eligible.begin()});
    }
    curves.push_back(std::move(curve));
  }
  return curves;
}

}  // namespace shepherd::experiment
