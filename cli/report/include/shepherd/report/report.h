// The report of a results folder (`shepherd report`), rebuilt from the CSVs alone: notched
// box-plots per scenario in the paper's 3 x 3 grid, the Friedman test across scenarios with
// each method's rank sum and 95% interval (the paper's Fig. 3), convergence curves of every
// design run, one self-contained HTML page with all of them, and a plain-text summary; for a
// budget sweep (sweep.h) also a figure per scenario of cost against budget and its table.
// Every figure is laid out for print (figure.h): SVG, PDF and PNG of one drawing, and its CSV.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "absl/status/statusor.h"
#include "shepherd/report/analysis.h"  // the statistics, for callers of the report
#include "shepherd/report/figure.h"
#include "shepherd/report/results.h"

namespace shepherd::experiment {

struct Report {
  std::string boxplots_svg;
  std::string friedman_svg;     // empty when the test cannot be made
  std::string convergence_svg;
  // Sweep-layout folders only: one figure per scenario (file sweep-<scenario>.svg) and the
  // table of sweep.csv (scenario, method, budget, n, median, q1, q3, p against Manual).
  std::vector<std::pair<std::string, std::string>> sweep_svgs;  // (scenario, SVG)
  std::string sweep_csv;
  std::string summary_text;
  std::string html;
  // Every figure above, as drawn (the SVG strings are their SvgText()), for the other formats.
  std::vector<Figure> figures;
};
Report BuildReport(const ResultsTables& tables, double confidence, const std::string& title);

// Reads `results_dir`'s CSVs and writes boxplots, friedman and convergence (each as .svg, .pdf,
// .png and its data as .csv), report.html and summary.txt into `out_dir` (created), and for a
// budget sweep sweep-<scenario> (the same four files) and sweep.csv. Returns the summary text. The classic figures of a sweep
// are drawn from ClassicView (sweep.h): the largest budget, a design's assessments averaged.
absl::StatusOr<std::string> WriteReport(const std::string& results_dir, const std::string& out_dir,
                                        double confidence = 0.95);

}  // namespace shepherd::experiment
