// The statistics of the report, computed from a results folder's tables alone: box-plot
// statistics per scenario and method, the Friedman test across scenarios (the paper's Fig. 3)
// and the convergence curves of the design runs.
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "absl/status/statusor.h"
#include "shepherd/report/results.h"

namespace shepherd::experiment {

// The methods of `t` (assessed or designed) in display order: the paper's four first
// (R-Walk, Manual, EvoCMY, Pistacchio), then any other name in order of appearance.
std::vector<std::string> MethodsOf(const ResultsTables& t);

// Scenario name -> method -> the values (cost if `cost`, else score) of its assessments,
// in file order.
using AssessmentCells = std::map<std::string, std::map<std::string, std::vector<double>>>;
AssessmentCells GroupAssessments(const ResultsTables& t, bool cost);

// R's boxplot.stats (coef 1.5): Tukey's hinges (fivenum), whiskers at the most extreme data
// within 1.5 IQR of the hinges, notches at median +- 1.58 IQR / sqrt(n).
struct BoxStats {
  int n = 0;
  double lower_whisker = 0, lower_hinge = 0, median = 0, upper_hinge = 0, upper_whisker = 0;
  double notch_low = 0, notch_high = 0;
  double mean = 0;
  std::vector<double> outliers;
};
// Requires at least one value.
BoxStats ComputeBoxStats(std::vector<double> values);

// The Friedman test across scenarios: one block per scenario in which every method has at
// least one assessment, the value of a method being the median of its assessment costs there
// (lower is better for every mission); ties get average ranks. A method's interval is its
// rank sum +- half of Conover's critical difference, so two methods differ significantly at
// the given confidence exactly when their intervals do not overlap.
struct FriedmanSummary {
  std::vector<std::string> methods;    // display order (R-Walk, Manual, EvoCMY, Pistacchio)
  std::vector<std::string> scenarios;  // the blocks
  std::vector<std::vector<double>> values;  // [scenario][method]: median cost
  std::vector<double> rank_sums;
  std::vector<std::pair<double, double>> intervals;
  double critical_difference = 0;
  double statistic = 0;
  double p_value = 1;
  double confidence = 0.95;
};
// Error: FailedPrecondition when fewer than 2 methods or no complete scenario.
absl::StatusOr<FriedmanSummary> FriedmanAcrossScenarios(const ResultsTables& tables,
                                                        double confidence);

// One design run's convergence: after each simulation (in task order), the lowest mean cost
// among its candidates with at least min(5, m) evaluations so far, m being the most
// evaluations any of its candidates has at the end; at most `max_points` points.
struct ConvergenceCurve {
  std::string method, scenario;
  int run = 0;
  std::vector<std::pair<double, double>> points;  // (simulations used, best mean cost)
};
std::vector<ConvergenceCurve> ConvergenceCurves(const ResultsTables& tables, int max_points = 200);

}  // namespace shepherd::experiment
