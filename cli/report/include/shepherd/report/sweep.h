// The budget sweep of a results folder in the sweep layout (results.h): per scenario, each
// automatic method's assessed cost against its design budget, Manual and R-Walk as references,
// and the smallest budget at which a method's median beats Manual's with the confidence of that
// claim. Computed from the tables alone; pure functions.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "shepherd/common/statistics.h"
#include "shepherd/report/results.h"

namespace shepherd::experiment {

// Median and hinges (Tukey's, as the box-plots and the summary table) of some costs.
struct CostSpread {
  int n = 0;
  double median = 0, q1 = 0, q3 = 0;
};

struct SweepPoint {
  std::int64_t budget = 0;
  CostSpread cost;                  // over the design points (one per design run)
  std::vector<double> points;       // each design's mean assessment cost, by run
  RankSumResult versus_manual;      // RankSumLess(points, Manual's assessment costs)
};

struct SweepMethod {
  std::string method;
  std::vector<SweepPoint> points;   // by increasing budget
  // The smallest budget whose median cost is below Manual's median (nullopt: none, or no
  // Manual), and its test against Manual.
  std::optional<std::int64_t> passes_manual_at;
  RankSumResult passes_test;
};

struct SweepScenario {
  std::string scenario;
  std::vector<SweepMethod> automatic;  // display order (EvoCMY, Pistacchio)
  // Over every individual assessment of the method in the scenario (its runs x assessments).
  std::optional<CostSpread> manual, rwalk;
};

// Costs throughout (lower is better in every mission: F1, -F1, F2). Scenarios in the paper's
// order; a scenario without an automatic design is left out.
std::vector<SweepScenario> BudgetSweep(const ResultsTables& t);

// The tables the classic figures (box-plots, Friedman, convergence, summary) are drawn from
// for a sweep-layout folder: automatic designs at the largest budget only (with their
// evaluations), and each design's (or manual/rwalk run's) assessments collapsed into one row,
// their mean score and mean cost (seed: the first assessment's). A classic folder comes back
// unchanged.
ResultsTables ClassicView(const ResultsTables& t);
// The largest budget of an automatic design in `t` (0 if none).
std::int64_t LargestBudget(const ResultsTables& t);

}  // namespace shepherd::experiment
