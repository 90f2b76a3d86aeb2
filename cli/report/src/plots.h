// Private to shepherd_report: the report's figures, laid out in points for print (figure.h),
// each with its data as a tidy CSV.
#pragma once

#include <string>
#include <vector>

#include "shepherd/report/analysis.h"
#include "shepherd/report/figure.h"
#include "shepherd/report/results.h"
#include "shepherd/report/sweep.h"

namespace shepherd::experiment {

// Notched box-plots of the assessment scores in the 3 x 3 grid, one box per method of
// `methods` (display order) that was assessed in a scenario, with its n. Two columns wide.
// CSV: scenario,method,seed,score (one row an assessment).
Figure BoxplotsFigure(const ResultsTables& t, const std::vector<std::string>& methods);
// Each method's rank sum and interval, first method on top (the paper's Fig. 3). One column.
// CSV: method,rank_sum,interval_low,interval_high (one row a method).
Figure FriedmanFigure(const FriedmanSummary& f);
// Every design run's curve in its scenario's cell of the 3 x 3 grid. Two columns.
// CSV: scenario,method,run,simulations,best_cost (one row a plotted point).
Figure ConvergenceFigure(const std::vector<ConvergenceCurve>& curves);
// One scenario's budget sweep (sweep_plot.cc). One column. CSV: sweep.csv's rows of the scenario.
Figure SweepFigure(const SweepScenario& s);

}  // namespace shepherd::experiment
