// Private to shepherd_report: the report's figures as standalone SVG documents.
#pragma once

#include <string>
#include <vector>

#include "shepherd/report/analysis.h"
#include "shepherd/report/results.h"
#include "shepherd/report/sweep.h"

namespace shepherd::experiment {

// Notched box-plots of the assessment scores in the 3 x 3 grid, one box per method of
// `methods` (display order) that was assessed in a scenario.
std::string BoxplotsSvg(const ResultsTables& t, const std::vector<std::string>& methods);
// Each method's rank sum and interval, first method on top (the paper's Fig. 3).
std::string FriedmanSvg(const FriedmanSummary& f);
// Every design run's curve in its scenario's cell of the 3 x 3 grid.
std::string ConvergenceSvg(const std::vector<ConvergenceCurve>& curves);
// One scenario's budget sweep (sweep_plot.cc).
std::string SweepSvg(const SweepScenario& s);

}  // namespace shepherd::experiment
