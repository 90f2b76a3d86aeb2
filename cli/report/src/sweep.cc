#include "shepherd/report/sweep.h"

#include <algorithm>
#include <map>
#include <tuple>

#include "shepherd/common/scenario.h"
#include "shepherd/report/analysis.h"
#include "shepherd/report/method.h"

namespace shepherd::experiment {
namespace {

bool Automatic(const std::string& method) {
  auto m = ParseMethod(method);
  return m.ok() && IsAutomatic(*m);
}

CostSpread SpreadOf(const std::vector<double>& values) {
  const BoxStats b = ComputeBoxStats(values);
  return {b.n, b.median, b.lower_hinge, b.upper_hinge};
}

// (method, scenario, budget, run) -> the assessment rows of that design, in file order.
using DesignKey = std::tuple<std::string, std::string, std::int64_t, int>;
std::map<DesignKey, std::vector<const AssessmentRow*>> ByDesign(const ResultsTables& t) {
  std::map<DesignKey, std::vector<const AssessmentRow*>> out;
  for (const AssessmentRow& a : t.assessments) out[{a.method, a.scenario, a.budget, a.run}].push_back(&a);
  return out;
}

std::vector<std::string> ScenarioOrder(const ResultsTables& t) {
  std::vector<std::string> names;
  for (const shepherd::Scenario& s : shepherd::AllScenarios()) names.push_back(shepherd::ScenarioName(s));
  for (const AssessmentRow& a : t.assessments) {
    if (std::find(names.begin(), names.end(), a.scenario) == names.end()) names.push_back(a.scenario);
  }
  return names;
}

}  // namespace

std::int64_t LargestBudget(const ResultsTables& t) {
  std::int64_t largest = 0;
  for (const DesignRow& d : t.designs) {
    if (Automatic(d.method)) largest = std::max(largest, d.budget);
  }
  return largest;
}

std::vector<SweepScenario> BudgetSweep(const ResultsTables& t) {
  const auto designs = ByDesign(t);
  const std::vector<std::string> methods = MethodsOf(t);
  std::vector<SweepScenario> out;
  for (const std::string& scenario : ScenarioOrder(t)) {
    SweepScenario s;
    s.scenario = scenario;
    // method -> budget -> the design points (mean cost of each design's assessments), by run.
    std::map<std::string, std::map<std::int64_t, std::vector<double>>> points;
    std::map<std::string, std::vector<double>> fixed;  // manual, rwalk: every assessment's cost
    for (const auto& [key, rows] : designs) {
      const auto& [method, design_scenario, budget, run] = key;
      if (design_scenario != scenario) continue;
      if (Automatic(method)) {
        double sum = 0;
        for (const AssessmentRow* a : rows) sum += a->cost;
        points[method][budget].push_back(sum / static_cast<double>(rows.size()));
      } else {
        for (const AssessmentRow* a : rows) fixed[method].push_back(a->cost);
      }
    }
    if (points.empty()) continue;
    if (fixed.count("manual")) s.manual = SpreadOf(fixed["manual"]);
    if (fixed.count("rwalk")) s.rwalk = SpreadOf(fixed["rwalk"]);
    for (const std::string& method : methods) {
      auto found = points.find(method);
      if (found == points.end()) continue;
      SweepMethod m;
      m.method = method;
      for (const auto& [budget, values] : found->second) {
        SweepPoint p;
        p.budget = budget;
        p.points = values;
        p.cost = SpreadOf(values);
        if (s.manual) p.versus_manual = RankSumLess(values, fixed["manual"]);
        if (s.manual && !m.passes_manual_at && p.cost.median < s.manual->median) {
          m.passes_manual_at = budget;
          m.passes_test = p.versus_manual;
        }
        m.points.push_back(std::move(p));
      }
      s.automatic.push_back(std::move(m));
    }
    out.push_back(std::move(s));
  }
  return out;
}

ResultsTables ClassicView(const ResultsTables& t) {
  if (t.layout == TableLayout::kClassic) return t;
  const std::int64_t largest = LargestBudget(t);
  auto kept = [&](const std::string& method, std::int64_t budget) {
    return !Automatic(method) || budget == largest;
  };
  ResultsTables view;
  for (const EvaluationRow& r : t.evaluations) {
    if (kept(r.method, r.budget)) view.evaluations.push_back(r);
  }
  for (const DesignRow& d : t.designs) {
    if (kept(d.method, d.budget)) view.designs.push_back(d);
  }
  // Collapsed in the order of each design's first assessment row (file order).
  std::map<DesignKey, size_t> row_of;
  std::map<DesignKey, int> count;
  for (const AssessmentRow& a : t.assessments) {
    if (!kept(a.method, a.budget)) continue;
    const DesignKey key{a.method, a.scenario, a.budget, a.run};
    auto [it, inserted] = row_of.try_emplace(key, view.assessments.size());
    if (inserted) {
      AssessmentRow first = a;
      first.assessment = 1;
      view.assessments.push_back(first);
    } else {
      view.assessments[it->second].score += a.score;
      view.assessments[it->second].cost += a.cost;
    }
    ++count[key];
  }
  for (auto& [key, index] : row_of) {
    view.assessments[index].score /= count[key];
    view.assessments[index].cost /= count[key];
  }
  return view;
}

}  // namespace shepherd::experiment
