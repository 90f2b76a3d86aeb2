// The report of a results folder (`shepherd report`), rebuilt from the CSVs alone: notched
// box-plots per scenario in the paper's 3 x 3 grid, the Friedman test across scenarios with
// each method's rank sum and 95% interval (the paper's Fig. 3), convergence curves of every
// design run, one self-contained HTML page with all of them, and a plain-text summary.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "absl/status/statusor.h"
#include "shepherd/report/results.h"

namespace shepherd::experiment {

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

struct Report {
  std::string boxplots_svg;
  std::string friedman_svg;     // empty when the test cannot be made
  std::string convergence_svg;
  std::string summary_text;
  std::string html;
};
Report BuildReport(const ResultsTables& tables, double confidence, const std::string& title);

// Reads `results_dir`'s CSVs and writes boxplots.svg, friedman.svg, convergence.svg,
// report.html and summary.txt into `out_dir` (created). Returns the summary text.
absl::StatusOr<std::string> WriteReport(const std::string& results_dir, const std::string& out_dir,
                                        double confidence = 0.95);

}  // namespace shepherd::experiment
