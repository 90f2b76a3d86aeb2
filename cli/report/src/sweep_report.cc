// The budget sweep's table in its three forms: the summary's text section, sweep.csv and the
// report page's table (the figure is sweep_plot.cc).
#include "sweep_report.h"

#include <utility>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "layout.h"
#include "shepherd/common/exact_double.h"
#include "shepherd/report/svg.h"

namespace shepherd::experiment {
namespace {

std::string PValue(const RankSumResult& r) {
  return absl::StrFormat("%.4g (%s)", r.p_value, r.exact ? "exact" : "normal approx.");
}

}  // namespace

// Per scenario, the references and each method's points, then the budgets that pass Manual.
std::string SweepText(const std::vector<SweepScenario>& sweep) {
  std::string out =
      "\nBudget sweep (assessed cost, lower is better; a design's point is the mean of its "
      "assessments; p: one-sided Wilcoxon rank-sum test of the method's points against "
      "Manual's assessments)\n\n";
  absl::StrAppend(&out, absl::StrFormat("%-16s %-11s %9s %4s %10s %10s %10s  %s\n", "scenario",
                                        "method", "budget", "n", "median", "q1", "q3", "p vs Manual"));
  for (const SweepScenario& s : sweep) {
    for (const auto& [band, method] : {std::pair{&s.rwalk, "rwalk"}, std::pair{&s.manual, "manual"}}) {
      if (!*band) continue;
      absl::StrAppend(&out, absl::StrFormat("%-16s %-11s %9s %4d %10.4g %10.4g %10.4g\n", s.scenario,
                                            DisplayLabel(method), "-", (*band)->n, (*band)->median,
                                            (*band)->q1, (*band)->q3));
    }
    for (const SweepMethod& m : s.automatic) {
      for (const SweepPoint& p : m.points) {
        absl::StrAppend(&out, absl::StrFormat("%-16s %-11s %9d %4d %10.4g %10.4g %10.4g  %s\n", s.scenario,
                                              DisplayLabel(m.method), p.budget, p.cost.n, p.cost.median,
                                              p.cost.q1, p.cost.q3, s.manual ? PValue(p.versus_manual) : "-"));
      }
    }
  }
  absl::StrAppend(&out, "\n  Smallest budget at which the median beats Manual's:\n");
  for (const SweepScenario& s : sweep) {
    for (const SweepMethod& m : s.automatic) {
      std::string what = "never within the sweep";
      if (!s.manual) what = "no Manual assessments";
      if (m.passes_manual_at) {
        what = absl::StrFormat("%d, p = %s, confidence %.4g", *m.passes_manual_at, PValue(m.passes_test),
                               1.0 - m.passes_test.p_value);
      }
      absl::StrAppend(&out, absl::StrFormat("    %-16s %-11s %s\n", s.scenario, DisplayLabel(m.method), what));
    }
  }
  return out;
}

std::string SweepCsv(const std::vector<SweepScenario>& sweep) {
  std::string out = "scenario,method,budget,n,median,q1,q3,p_vs_manual,exact,passes_manual_at\n";
  for (const SweepScenario& s : sweep) {
    for (const auto& [band, method] : {std::pair{&s.rwalk, "rwalk"}, std::pair{&s.manual, "manual"}}) {
      if (!*band) continue;
      absl::StrAppend(&out, s.scenario, ",", method, ",0,", (*band)->n, ",", Exact17g((*band)->median), ",",
                      Exact17g((*band)->q1), ",", Exact17g((*band)->q3), ",,,\n");
    }
    for (const SweepMethod& m : s.automatic) {
      for (const SweepPoint& p : m.points) {
        absl::StrAppend(&out, s.scenario, ",", m.method, ",", p.budget, ",", p.cost.n, ",",
                        Exact17g(p.cost.median), ",", Exact17g(p.cost.q1), ",", Exact17g(p.cost.q3), ",",
                        s.manual ? Exact17g(p.versus_manual.p_value) : "", ",",
                        s.manual ? (p.versus_manual.exact ? "1" : "0") : "", ",",
                        m.passes_manual_at ? absl::StrCat(*m.passes_manual_at) : "", "\n");
      }
    }
  }
  return out;
}

std::string SweepHtmlTable(const std::vector<SweepScenario>& sweep) {
  std::string h;
  absl::StrAppend(&h, "<table id=\"sweep-table\">\n<tr><th>scenario</th><th>method</th><th>budget</th>"
                      "<th>n</th><th>median cost</th><th>q1</th><th>q3</th><th>p vs Manual</th></tr>\n");
  for (const SweepScenario& s : sweep) {
    for (const auto& [band, method] : {std::pair{&s.rwalk, "rwalk"}, std::pair{&s.manual, "manual"}}) {
      if (!*band) continue;
      absl::StrAppend(&h, "<tr><td>", s.scenario, "</td><td>", XmlEscape(DisplayLabel(method)),
                      "</td><td>-</td><td>", (*band)->n, "</td><td>", Num((*band)->median, 4), "</td><td>",
                      Num((*band)->q1, 4), "</td><td>", Num((*band)->q3, 4), "</td><td>-</td></tr>\n");
    }
    for (const SweepMethod& m : s.automatic) {
      for (const SweepPoint& p : m.points) {
        const bool first = m.passes_manual_at && *m.passes_manual_at == p.budget;
        absl::StrAppend(&h, "<tr><td>", s.scenario, "</td><td>", XmlEscape(DisplayLabel(m.method)), "</td><td>",
                        p.budget, "</td><td>", p.cost.n, "</td><td>", first ? "<b>" : "", Num(p.cost.median, 4),
                        first ? "</b>" : "", "</td><td>", Num(p.cost.q1, 4), "</td><td>", Num(p.cost.q3, 4),
                        "</td><td>",
                        s.manual ? absl::StrFormat("%.3g%s", p.versus_manual.p_value,
                                                   p.versus_manual.exact ? "" : " (normal)")
                                 : "-",
                        "</td></tr>\n");
      }
    }
  }
  absl::StrAppend(&h, "</table>\n<p>Bold: the smallest budget whose median cost is below Manual's "
                      "median. p: one-sided Wilcoxon rank-sum (Mann-Whitney) test of the method's "
                      "design points against Manual's assessments (exact without ties when both "
                      "samples are below 50, else the normal approximation with the ties "
                      "correction, marked \"normal\"); its confidence is 1 - p. Manual and R-Walk: all "
                      "their assessments, as the figure's bands.</p>\n");
  return h;
}

}  // namespace shepherd::experiment
