#include "shepherd/report/report.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "layout.h"
#include "plots.h"
#include "sweep_report.h"
#include "shepherd/common/scenario.h"
#include "shepherd/report/method.h"
#include "shepherd/report/svg.h"
#include "shepherd/report/sweep.h"

namespace shepherd::experiment {
namespace {

std::string SummaryText(const ResultsTables& t, const std::vector<std::string>& methods,
                        const absl::StatusOr<FriedmanSummary>& friedman) {
  const AssessmentCells cells = GroupAssessments(t, false);
  std::string out = "Assessment scores per scenario (score: F1 in m for aggregation and dispersion, "
                    "F2 in sheep for herding)\n\n";
  absl::StrAppend(&out, absl::StrFormat("%-16s %-11s %4s %10s %10s %10s %10s\n", "scenario", "method",
                                        "n", "median", "q1", "q3", "mean"));
  std::vector<std::string> scenarios;
  for (const shepherd::Scenario& s : shepherd::AllScenarios()) {
    if (cells.count(shepherd::ScenarioName(s))) scenarios.push_back(shepherd::ScenarioName(s));
  }
  for (const auto& [name, by_method] : cells) {
    if (std::find(scenarios.begin(), scenarios.end(), name) == scenarios.end()) scenarios.push_back(name);
  }
  for (const auto& scenario : scenarios) {
    for (const auto& m : methods) {
      auto it = cells.at(scenario).find(m);
      if (it == cells.at(scenario).end() || it->second.empty()) continue;
      const BoxStats s = ComputeBoxStats(it->second);
      absl::StrAppend(&out, absl::StrFormat("%-16s %-11s %4d %10.4g %10.4g %10.4g %10.4g\n", scenario,
                                            DisplayLabel(m), s.n, s.median, s.lower_hinge, s.upper_hinge, s.mean));
    }
  }
  absl::StrAppend(&out, "\n");
  if (!friedman.ok()) {
    absl::StrAppend(&out, "Friedman test: not possible (", std::string(friedman.status().message()), ")\n");
    return out;
  }
  const FriedmanSummary& f = *friedman;
  absl::StrAppend(&out, absl::StrFormat(
                            "Friedman test across %d scenarios (blocks; value: a method's median "
                            "cost there), %d methods:\n  chi-squared = %.4g, p-value = %.4g, "
                            "Conover critical difference of rank sums (%.0f%%) = %.4g\n\n",
                            f.scenarios.size(), f.methods.size(), f.statistic, f.p_value,
                            100 * f.confidence, f.critical_difference));
  absl::StrAppend(&out, absl::StrFormat("  %-11s %9s   %s\n", "method", "rank sum", "interval (rank sum +- CD/2)"));
  for (size_t i = 0; i < f.methods.size(); ++i) {
    absl::StrAppend(&out, absl::StrFormat("  %-11s %9.4g   [%.4g, %.4g]\n", DisplayLabel(f.methods[i]),
                                          f.rank_sums[i], f.intervals[i].first, f.intervals[i].second));
  }
  absl::StrAppend(&out, "\n  Significant differences (intervals do not overlap):\n");
  bool any = false;
  for (size_t i = 0; i < f.methods.size(); ++i) {
    for (size_t j = 0; j < f.methods.size(); ++j) {
      if (i == j || !(f.rank_sums[i] < f.rank_sums[j])) continue;
      if (f.rank_sums[j] - f.rank_sums[i] > f.critical_difference && std::isfinite(f.p_value) &&
          f.p_value < 1 - f.confidence) {
        absl::StrAppend(&out, "    ", DisplayLabel(f.methods[i]), " better than ", DisplayLabel(f.methods[j]), "\n");
        any = true;
      }
    }
  }
  if (!any) absl::StrAppend(&out, "    none\n");
  return out;
}

}  // namespace

Report BuildReport(const ResultsTables& all_tables, double confidence, const std::string& title) {
  Report report;
  const ResultsTables tables = ClassicView(all_tables);
  const bool sweep = all_tables.layout == TableLayout::kSweep;
  std::vector<SweepScenario> sweep_scenarios;
  if (sweep) sweep_scenarios = BudgetSweep(all_tables);
  const std::vector<std::string> methods = MethodsOf(tables);
  report.figures.push_back(BoxplotsFigure(tables, methods));
  report.boxplots_svg = report.figures.back().SvgText();
  const auto friedman = FriedmanAcrossScenarios(tables, confidence);
  if (friedman.ok()) {
    report.figures.push_back(FriedmanFigure(*friedman));
    report.friedman_svg = report.figures.back().SvgText();
  }
  report.figures.push_back(ConvergenceFigure(ConvergenceCurves(tables)));
  report.convergence_svg = report.figures.back().SvgText();
  report.summary_text = SummaryText(tables, methods, friedman);
  if (sweep) {
    for (const SweepScenario& s : sweep_scenarios) {
      report.figures.push_back(SweepFigure(s));
      report.sweep_svgs.push_back({s.scenario, report.figures.back().SvgText()});
    }
    report.sweep_csv = SweepCsv(sweep_scenarios);
    absl::StrAppend(&report.summary_text, SweepText(sweep_scenarios));
  }

  std::string& h = report.html;
  h = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\"/>\n<title>";
  absl::StrAppend(&h, XmlEscape(title),
                  "</title>\n<style>body{font-family:sans-serif;margin:20px;max-width:1000px;color:#202020}"
                  "h1{font-size:20px}h2{font-size:16px;margin-top:28px}pre{background:#f4f4f4;padding:10px;"
                  "font-size:12px;overflow-x:auto}table{border-collapse:collapse;font-size:12px}"
                  "td,th{border:1px solid #ccc;padding:2px 8px;text-align:right}"
                  "#boxplots,#convergence{width:100%;height:auto}#friedman,.sweep{width:60%;height:auto}</style>\n</head>\n<body>\n");
  absl::StrAppend(&h, "<h1>", XmlEscape(title), "</h1>\n<p>", all_tables.assessments.size(),
                  " assessments, ", all_tables.designs.size(), " designs, ", all_tables.evaluations.size(),
                  " design simulations. Everything below is computed from the folder's CSV files.</p>\n");
  if (sweep) {
    absl::StrAppend(&h, "<p id=\"sweep-note\">A budget sweep. The box-plots, the Friedman test, the "
                        "convergence curves and the summary table show the largest budget (",
                    LargestBudget(all_tables), " simulations), one point a design: the mean of its "
                    "assessments (and of a Manual or R-Walk run's).</p>\n");
  }
  if (std::find(methods.begin(), methods.end(), MethodName(Method::kManual)) != methods.end()) {
    absl::StrAppend(&h, "<p id=\"manual-note\">", XmlEscape(std::string(kManualBaselineNote)), "</p>\n");
  }
  if (sweep) {
    absl::StrAppend(&h, "<h2 id=\"budget-sweep\">Assessed cost against budget</h2>\n");
    for (const auto& [scenario, svg] : report.sweep_svgs) absl::StrAppend(&h, svg, "\n");
    absl::StrAppend(&h, SweepHtmlTable(sweep_scenarios));
  }
  absl::StrAppend(&h, "<h2 id=\"scores\">Scores per scenario</h2>\n", report.boxplots_svg);
  absl::StrAppend(&h, "<h2 id=\"ranks\">Friedman test across scenarios</h2>\n");
  if (friedman.ok()) {
    absl::StrAppend(&h, report.friedman_svg);
  } else {
    absl::StrAppend(&h, "<p>Not possible: ", XmlEscape(std::string(friedman.status().message())), "</p>\n");
  }
  absl::StrAppend(&h, "<h2 id=\"convergence-curves\">Convergence of the design runs</h2>\n",
                  report.convergence_svg);
  absl::StrAppend(&h, "<h2 id=\"summary\">Summary</h2>\n<table id=\"summary-table\">\n<tr><th>scenario</th>"
                      "<th>method</th><th>n</th><th>median</th><th>q1</th><th>q3</th><th>mean</th></tr>\n");
  const AssessmentCells cells = GroupAssessments(tables, false);
  for (const shepherd::Scenario& s : shepherd::AllScenarios()) {
    auto it = cells.find(shepherd::ScenarioName(s));
    if (it == cells.end()) continue;
    for (const auto& m : methods) {
      auto v = it->second.find(m);
      if (v == it->second.end() || v->second.empty()) continue;
      const BoxStats b = ComputeBoxStats(v->second);
      absl::StrAppend(&h, "<tr><td>", it->first, "</td><td>", XmlEscape(DisplayLabel(m)), "</td><td>", b.n,
                      "</td><td>", Num(b.median, 4), "</td><td>", Num(b.lower_hinge, 4), "</td><td>",
                      Num(b.upper_hinge, 4), "</td><td>", Num(b.mean, 4), "</td></tr>\n");
    }
  }
  absl::StrAppend(&h, "</table>\n<pre>", XmlEscape(report.summary_text), "</pre>\n</body>\n</html>\n");
  return report;
}

absl::StatusOr<std::string> WriteReport(const std::string& results_dir, const std::string& out_dir,
                                        double confidence) {
  auto tables = ReadResults(results_dir, /*require_all=*/true);
  if (!tables.ok()) return tables.status();
  if (tables->assessments.empty()) {
    return absl::FailedPreconditionError(absl::StrCat(results_dir, "/assessment.csv has no rows"));
  }
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) return absl::InternalError(absl::StrCat("cannot create ", out_dir, ": ", ec.message()));
  const std::string title =
      absl::StrCat("Shepherd experiment report: ", std::filesystem::path(results_dir).filename().string());
  const Report report = BuildReport(*tables, confidence, title);
  for (const Figure& figure : report.figures) {
    if (absl::Status s = WriteFigureFiles(figure, out_dir); !s.ok()) return s;
  }
  const std::vector<std::pair<std::string, const std::string*>> files{
      {"summary.txt", &report.summary_text}, {"report.html", &report.html}, {"sweep.csv", &report.sweep_csv}};
  for (const auto& [name, text] : files) {
    if (text->empty()) continue;
    std::ofstream out(std::filesystem::path(out_dir) / name, std::ios::binary | std::ios::trunc);
    out << *text;
    out.close();
    if (!out) return absl::InternalError(absl::StrCat("cannot write ", out_dir, "/", name));
  }
  return report.summary_text;
}

}  // namespace shepherd::experiment
