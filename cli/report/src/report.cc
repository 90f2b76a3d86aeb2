#include "shepherd/report/report.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <set>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "shepherd/common/exact_double.h"
#include "shepherd/common/scenario.h"
#include "shepherd/common/statistics.h"
#include "shepherd/report/method.h"
#include "shepherd/report/svg.h"

namespace shepherd::experiment {
namespace {

// Methods in display order: the paper's four first (R-Walk, Manual, EvoCMY, Pistacchio),
// then any other name in order of appearance.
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

std::string Label(const std::string& method) {
  auto m = ParseMethod(method);
  return m.ok() ? MethodLabel(*m) : method;
}

// Grey levels of the paper's Fig. 2, then colours for other methods.
std::string BoxFill(const std::string& method) {
  if (method == "rwalk") return "#404040";
  if (method == "manual") return "#a6a6a6";
  if (method == "evocmy") return "#808080";
  if (method == "pistacchio") return "#ffffff";
  return "#c8d8f0";
}

std::string LineColor(const std::string& method) {
  if (method == "pistacchio") return "#1f5fbf";
  if (method == "evocmy") return "#d0451b";
  if (method == "manual") return "#2a9d3a";
  return "#7a3fb0";
}

constexpr double kCellW = 290, kCellH = 200, kLeft = 70, kTop = 40;

const std::vector<shepherd::Mission>& Missions();

std::string MissionTitle(shepherd::Mission m) {
  switch (m) {
    case shepherd::Mission::kAggregation: return "Aggregation";
    case shepherd::Mission::kDispersion: return "Dispersion";
    case shepherd::Mission::kHerding: break;
  }
  return "Herding";
}

// What the y axis of a row shows (score for box-plots, cost for convergence).
std::string MeasureName(shepherd::Mission m, bool cost) {
  switch (m) {
    case shepherd::Mission::kAggregation: return "F1 (m), lower is better";
    case shepherd::Mission::kDispersion: return cost ? "cost -F1 (m), lower is better" : "F1 (m), higher is better";
    case shepherd::Mission::kHerding: break;
  }
  return "F2 (sheep outside), lower is better";
}

void RowTitle(Svg& svg, size_t row, bool cost) {
  const double y = kTop + kCellH * (row + 0.5);
  svg.Text(22, y, MissionTitle(Missions()[row]), "font-size=\"13\" font-weight=\"bold\"", "middle", -90);
  svg.Text(40, y, MeasureName(Missions()[row], cost), "font-size=\"10\"", "middle", -90);
}

std::string SheepTitle(shepherd::SheepKind s) {
  switch (s) {
    case shepherd::SheepKind::kAttraction: return "C1 Attraction";
    case shepherd::SheepKind::kRepulsion: return "C2 Repulsion";
    case shepherd::SheepKind::kAttractionRepulsion: break;
  }
  return "C3 Attraction & Repulsion";
}

const std::vector<shepherd::Mission>& Missions() {
  static const std::vector<shepherd::Mission> m = {shepherd::Mission::kAggregation, shepherd::Mission::kDispersion,
                                              shepherd::Mission::kHerding};
  return m;
}
const std::vector<shepherd::SheepKind>& SheepKinds() {
  static const std::vector<shepherd::SheepKind> s = {shepherd::SheepKind::kAttraction, shepherd::SheepKind::kRepulsion,
                                                shepherd::SheepKind::kAttractionRepulsion};
  return s;
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Scenario name -> method -> values (score or cost) of its assessments.
using Cells = std::map<std::string, std::map<std::string, std::vector<double>>>;
Cells Group(const ResultsTables& t, bool cost) {
  Cells cells;
  for (const auto& a : t.assessments) cells[a.scenario][a.method].push_back(cost ? a.cost : a.score);
  return cells;
}

struct Frame {  // a plot area inside a cell
  double x, y, w, h;
  double lo, hi;  // value range on the y axis
  double Y(double v) const { return y + h * (1.0 - (v - lo) / (hi - lo)); }
};

void Axis(Svg& svg, const Frame& f, bool integer_ticks) {
  svg.Rect(f.x, f.y, f.w, f.h, "fill=\"#ffffff\" stroke=\"#909090\"");
  for (double t : NiceTicks(f.lo, f.hi, 4)) {
    if (integer_ticks && std::abs(t - std::round(t)) > 1e-9) continue;
    svg.Line(f.x, f.Y(t), f.x + f.w, f.Y(t), "stroke=\"#e4e4e4\"");
    svg.Line(f.x - 3, f.Y(t), f.x, f.Y(t), "stroke=\"#909090\"");
    svg.Text(f.x - 5, f.Y(t) + 3.5, Num(t, 3), "font-size=\"9\"", "end");
  }
}

void RangeOf(const std::vector<double>& values, double& lo, double& hi) {
  for (double v : values) {
    if (!std::isfinite(v)) continue;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
}

void PadRange(double& lo, double& hi) {
  if (!(hi >= lo)) lo = 0, hi = 1;
  if (hi - lo < 1e-9) {
    lo -= 0.5;
    hi += 0.5;
  }
  const double pad = 0.06 * (hi - lo);
  lo -= pad;
  hi += pad;
}

std::string BoxplotsSvg(const ResultsTables& t, const std::vector<std::string>& methods) {
  const Cells cells = Group(t, false);
  Svg svg(kLeft + 3 * kCellW + 10, kTop + 3 * kCellH + 40);
  svg.Rect(0, 0, svg.width(), svg.height(), "fill=\"#ffffff\"");
  for (size_t c = 0; c < 3; ++c) {
    svg.Text(kLeft + kCellW * (c + 0.5), 24, SheepTitle(SheepKinds()[c]),
             "font-size=\"13\" font-weight=\"bold\"", "middle");
  }
  for (size_t r = 0; r < 3; ++r) {
    RowTitle(svg, r, false);
    for (size_t c = 0; c < 3; ++c) {
      const std::string scenario = shepherd::ScenarioName({Missions()[r], SheepKinds()[c]});
      const double cx = kLeft + kCellW * c, cy = kTop + kCellH * r;
      svg.BeginGroup(absl::StrCat("class=\"cell\" data-scenario=\"", scenario, "\""));
      auto found = cells.find(scenario);
      if (found == cells.end()) {
        svg.Rect(cx + 40, cy + 10, kCellW - 50, kCellH - 45, "fill=\"#f6f6f6\" stroke=\"#c0c0c0\"");
        svg.Text(cx + 40 + (kCellW - 50) / 2, cy + kCellH / 2 - 10, "not run",
                 "font-size=\"11\" fill=\"#888888\"", "middle");
        svg.EndGroup();
        continue;
      }
      std::map<std::string, BoxStats> stats;
      double lo = std::numeric_limits<double>::infinity(), hi = -lo;
      for (const auto& m : methods) {
        auto v = found->second.find(m);
        if (v == found->second.end() || v->second.empty()) continue;
        BoxStats s = ComputeBoxStats(v->second);
        RangeOf({s.lower_whisker, s.upper_whisker, s.notch_low, s.notch_high}, lo, hi);
        RangeOf(s.outliers, lo, hi);
        stats[m] = std::move(s);
      }
      PadRange(lo, hi);
      const Frame f{cx + 40, cy + 10, kCellW - 50, kCellH - 45, lo, hi};
      Axis(svg, f, Missions()[r] == shepherd::Mission::kHerding);
      const double slot = f.w / std::max<size_t>(1, methods.size());
      for (size_t i = 0; i < methods.size(); ++i) {
        const double mid = f.x + slot * (i + 0.5);
        svg.Text(mid, f.y + f.h + 13, Label(methods[i]), "font-size=\"9\"", "middle");
        auto s_it = stats.find(methods[i]);
        if (s_it == stats.end()) continue;
        const BoxStats& s = s_it->second;
        const double half = slot * 0.3, indent = half * 0.45;
        const double x0 = mid - half, x1 = mid + half;
        svg.BeginGroup(absl::StrCat("class=\"box\" data-method=\"", methods[i], "\" data-n=\"", s.n,
                                    "\" data-median=\"", Exact17g(s.median), "\""));
        const std::string whisker = "stroke=\"#000000\" stroke-dasharray=\"3 2\"";
        svg.Line(mid, f.Y(s.upper_hinge), mid, f.Y(s.upper_whisker), whisker);
        svg.Line(mid, f.Y(s.lower_hinge), mid, f.Y(s.lower_whisker), whisker);
        svg.Line(mid - half / 2, f.Y(s.upper_whisker), mid + half / 2, f.Y(s.upper_whisker), "stroke=\"#000000\"");
        svg.Line(mid - half / 2, f.Y(s.lower_whisker), mid + half / 2, f.Y(s.lower_whisker), "stroke=\"#000000\"");
        svg.Polygon({{x0, f.Y(s.lower_hinge)}, {x0, f.Y(s.notch_low)}, {x0 + indent, f.Y(s.median)},
                     {x0, f.Y(s.notch_high)}, {x0, f.Y(s.upper_hinge)}, {x1, f.Y(s.upper_hinge)},
                     {x1, f.Y(s.notch_high)}, {x1 - indent, f.Y(s.median)}, {x1, f.Y(s.notch_low)},
                     {x1, f.Y(s.lower_hinge)}},
                    absl::StrCat("fill=\"", BoxFill(methods[i]), "\" stroke=\"#000000\""));
        svg.Line(x0 + indent, f.Y(s.median), x1 - indent, f.Y(s.median),
                 absl::StrCat("stroke=\"",
                              methods[i] == "rwalk" && s.upper_hinge > s.lower_hinge ? "#ffffff" : "#000000",
                              "\" stroke-width=\"2.5\""));
        for (double o : s.outliers) svg.Circle(mid, f.Y(o), 2.5, "fill=\"none\" stroke=\"#000000\"");
        svg.EndGroup();
      }
      svg.EndGroup();
    }
  }
  svg.Text(kLeft, svg.height() - 12,
           "Notched box-plots of the assessment scores; notches: median +- 1.58 IQR / sqrt(n) "
           "(R's boxplot). Each box: the observations of one method in one scenario.",
           "font-size=\"10\" fill=\"#444444\"");
  return svg.Finish("id=\"boxplots\"");
}

std::string FriedmanSvg(const FriedmanSummary& f) {
  const size_t k = f.methods.size();
  const double left = 110, right = 30, top = 20, row = 34;
  const double width = 660, height = top + row * k + 84;
  Svg svg(width, height);
  svg.Rect(0, 0, width, height, "fill=\"#ffffff\"");
  const double n = static_cast<double>(f.scenarios.size());
  double lo = n, hi = n * k;
  for (const auto& [a, b] : f.intervals) {
    lo = std::min(lo, a);
    hi = std::max(hi, b);
  }
  const double pad = 0.04 * (hi - lo + 1);
  lo -= pad;
  hi += pad;
  const double plot_w = width - left - right;
  auto X = [&](double v) { return left + plot_w * (v - lo) / (hi - lo); };
  const double plot_h = row * k;
  svg.Rect(left, top, plot_w, plot_h, "fill=\"#ffffff\" stroke=\"#909090\"");
  for (double t : NiceTicks(lo, hi, 6)) {
    svg.Line(X(t), top, X(t), top + plot_h, "stroke=\"#e4e4e4\"");
    svg.Text(X(t), top + plot_h + 14, Num(t, 1), "font-size=\"10\"", "middle");
  }
  svg.Text(left + plot_w / 2, top + plot_h + 30,
           absl::StrCat("Rank sum over ", f.scenarios.size(), " scenarios (the lower, the better)"),
           "font-size=\"11\"", "middle");
  // The paper draws R-Walk on top and Pistacchio at the bottom.
  for (size_t i = 0; i < k; ++i) {
    const double y = top + row * (i + 0.5);
    const auto [a, b] = f.intervals[i];
    svg.BeginGroup(absl::StrCat("class=\"rank\" data-method=\"", f.methods[i], "\" data-rank-sum=\"",
                                Exact17g(f.rank_sums[i]), "\""));
    svg.Text(left - 8, y + 4, Label(f.methods[i]), "font-size=\"12\" font-family=\"monospace\"", "end");
    svg.Line(X(a), y, X(b), y, "stroke=\"#000000\" stroke-width=\"1.5\"");
    svg.Line(X(a), y - 7, X(a), y + 7, "stroke=\"#000000\" stroke-width=\"1.5\"");
    svg.Line(X(b), y - 7, X(b), y + 7, "stroke=\"#000000\" stroke-width=\"1.5\"");
    svg.Circle(X(f.rank_sums[i]), y, 4, "fill=\"#000000\"");
    svg.EndGroup();
  }
  svg.Text(left, height - 24,
           absl::StrFormat("Friedman test over %d scenarios: chi-squared = %.3g, p = %.3g.",
                           f.scenarios.size(), f.statistic, f.p_value),
           "font-size=\"10\" fill=\"#444444\"");
  svg.Text(left, height - 10,
           absl::StrFormat("Intervals: rank sum +- half of Conover's critical difference (%.3g, "
                           "%.0f%%): no overlap = significant.",
                           f.critical_difference, 100 * f.confidence),
           "font-size=\"10\" fill=\"#444444\"");
  return svg.Finish("id=\"friedman\"");
}

std::string ConvergenceSvg(const std::vector<ConvergenceCurve>& curves) {
  Svg svg(kLeft + 3 * kCellW + 10, kTop + 3 * kCellH + 40);
  svg.Rect(0, 0, svg.width(), svg.height(), "fill=\"#ffffff\"");
  std::map<std::string, std::vector<const ConvergenceCurve*>> by_scenario;
  std::vector<std::string> methods;
  for (const auto& c : curves) {
    by_scenario[c.scenario].push_back(&c);
    if (std::find(methods.begin(), methods.end(), c.method) == methods.end()) methods.push_back(c.method);
  }
  for (size_t c = 0; c < 3; ++c) {
    svg.Text(kLeft + kCellW * (c + 0.5), 24, SheepTitle(SheepKinds()[c]),
             "font-size=\"13\" font-weight=\"bold\"", "middle");
  }
  for (size_t r = 0; r < 3; ++r) {
    RowTitle(svg, r, true);
    for (size_t c = 0; c < 3; ++c) {
      const std::string scenario = shepherd::ScenarioName({Missions()[r], SheepKinds()[c]});
      const double cx = kLeft + kCellW * c, cy = kTop + kCellH * r;
      svg.BeginGroup(absl::StrCat("class=\"cell\" data-scenario=\"", scenario, "\""));
      auto found = by_scenario.find(scenario);
      if (found == by_scenario.end()) {
        svg.Rect(cx + 40, cy + 10, kCellW - 50, kCellH - 45, "fill=\"#f6f6f6\" stroke=\"#c0c0c0\"");
        svg.Text(cx + 40 + (kCellW - 50) / 2, cy + kCellH / 2 - 10, "no design runs",
                 "font-size=\"11\" fill=\"#888888\"", "middle");
        svg.EndGroup();
        continue;
      }
      double lo = std::numeric_limits<double>::infinity(), hi = -lo, xmax = 1;
      for (const ConvergenceCurve* curve : found->second) {
        for (const auto& [x, y] : curve->points) {
          RangeOf({y}, lo, hi);
          xmax = std::max(xmax, x);
        }
      }
      PadRange(lo, hi);
      const Frame f{cx + 40, cy + 10, kCellW - 50, kCellH - 45, lo, hi};
      Axis(svg, f, false);
      for (double t : NiceTicks(0, xmax, 4)) {
        const double x = f.x + f.w * t / xmax;
        svg.Line(x, f.y + f.h, x, f.y + f.h + 3, "stroke=\"#909090\"");
        svg.Text(x, f.y + f.h + 13, Num(t, 0), "font-size=\"9\"", "middle");
      }
      for (const ConvergenceCurve* curve : found->second) {
        std::vector<Svg::Point> points;
        for (const auto& [x, y] : curve->points) points.push_back({f.x + f.w * x / xmax, f.Y(y)});
        svg.Polyline(points, absl::StrCat("class=\"curve\" data-method=\"", curve->method, "\" data-run=\"",
                                          curve->run, "\" fill=\"none\" stroke=\"", LineColor(curve->method),
                                          "\" stroke-opacity=\"0.75\" stroke-width=\"1.3\""));
      }
      svg.EndGroup();
    }
  }
  double lx = kLeft;
  const double ly = svg.height() - 14;
  for (const auto& m : methods) {
    svg.Line(lx, ly - 4, lx + 24, ly - 4, absl::StrCat("stroke=\"", LineColor(m), "\" stroke-width=\"2\""));
    svg.Text(lx + 30, ly, Label(m), "font-size=\"11\"");
    lx += 110;
  }
  svg.Text(lx + 10, ly,
           "x: simulations used; y: best mean cost so far of a candidate with >= min(5, m) evaluations",
           "font-size=\"10\" fill=\"#444444\"");
  return svg.Finish("id=\"convergence\"");
}

std::string SummaryText(const ResultsTables& t, const std::vector<std::string>& methods,
                        const absl::StatusOr<FriedmanSummary>& friedman) {
  const Cells cells = Group(t, false);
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
                                            Label(m), s.n, s.median, s.lower_hinge, s.upper_hinge, s.mean));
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
    absl::StrAppend(&out, absl::StrFormat("  %-11s %9.4g   [%.4g, %.4g]\n", Label(f.methods[i]),
                                          f.rank_sums[i], f.intervals[i].first, f.intervals[i].second));
  }
  absl::StrAppend(&out, "\n  Significant differences (intervals do not overlap):\n");
  bool any = false;
  for (size_t i = 0; i < f.methods.size(); ++i) {
    for (size_t j = 0; j < f.methods.size(); ++j) {
      if (i == j || !(f.rank_sums[i] < f.rank_sums[j])) continue;
      if (f.rank_sums[j] - f.rank_sums[i] > f.critical_difference && std::isfinite(f.p_value) &&
          f.p_value < 1 - f.confidence) {
        absl::StrAppend(&out, "    ", Label(f.methods[i]), " better than ", Label(f.methods[j]), "\n");
        any = true;
      }
    }
  }
  if (!any) absl::StrAppend(&out, "    none\n");
  return out;
}

}  // namespace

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
  const Cells cells = Group(tables, true);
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
      row.push_back(Median(v->second));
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

Report BuildReport(const ResultsTables& tables, double confidence, const std::string& title) {
  Report report;
  const std::vector<std::string> methods = MethodsOf(tables);
  report.boxplots_svg = BoxplotsSvg(tables, methods);
  const auto friedman = FriedmanAcrossScenarios(tables, confidence);
  if (friedman.ok()) report.friedman_svg = FriedmanSvg(*friedman);
  report.convergence_svg = ConvergenceSvg(ConvergenceCurves(tables));
  report.summary_text = SummaryText(tables, methods, friedman);

  std::string& h = report.html;
  h = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\"/>\n<title>";
  absl::StrAppend(&h, XmlEscape(title),
                  "</title>\n<style>body{font-family:sans-serif;margin:20px;max-width:1000px;color:#202020}"
                  "h1{font-size:20px}h2{font-size:16px;margin-top:28px}pre{background:#f4f4f4;padding:10px;"
                  "font-size:12px;overflow-x:auto}table{border-collapse:collapse;font-size:12px}"
                  "td,th{border:1px solid #ccc;padding:2px 8px;text-align:right}</style>\n</head>\n<body>\n");
  absl::StrAppend(&h, "<h1>", XmlEscape(title), "</h1>\n<p>", tables.assessments.size(),
                  " assessments, ", tables.designs.size(), " designs, ", tables.evaluations.size(),
                  " design simulations. Everything below is computed from the folder's CSV files.</p>\n");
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
  const Cells cells = Group(tables, false);
  for (const shepherd::Scenario& s : shepherd::AllScenarios()) {
    auto it = cells.find(shepherd::ScenarioName(s));
    if (it == cells.end()) continue;
    for (const auto& m : methods) {
      auto v = it->second.find(m);
      if (v == it->second.end() || v->second.empty()) continue;
      const BoxStats b = ComputeBoxStats(v->second);
      absl::StrAppend(&h, "<tr><td>", it->first, "</td><td>", XmlEscape(Label(m)), "</td><td>", b.n,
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
  for (const auto& [name, text] :
       std::vector<std::pair<std::string, const std::string*>>{{"boxplots.svg", &report.boxplots_svg},
                                                               {"friedman.svg", &report.friedman_svg},
                                                               {"convergence.svg", &report.convergence_svg},
                                                               {"summary.txt", &report.summary_text},
                                                               {"report.html", &report.html}}) {
    if (text->empty()) continue;
    std::ofstream out(std::filesystem::path(out_dir) / name, std::ios::binary | std::ios::trunc);
    out << *text;
    out.close();
    if (!out) return absl::InternalError(absl::StrCat("cannot write ", out_dir, "/", name));
  }
  return report.summary_text;
}

}  // namespace shepherd::experiment
