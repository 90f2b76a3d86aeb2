#include "plots.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "layout.h"
#include "shepherd/common/exact_double.h"
#include "shepherd/common/scenario.h"
#include "shepherd/report/svg.h"

namespace shepherd::experiment {
namespace {

constexpr double kCellW = 290, kCellH = 200, kLeft = 70, kTop = 40;

void RowTitle(Svg& svg, size_t row, bool cost) {
  const double y = kTop + kCellH * (row + 0.5);
  svg.Text(22, y, MissionTitle(Missions()[row]), "font-size=\"13\" font-weight=\"bold\"", "middle", -90);
  svg.Text(40, y, MeasureName(Missions()[row], cost), "font-size=\"10\"", "middle", -90);
}

struct Frame {  // a plot area inside a cell
  double x, y, w, h;
  double lo, hi;  // value range on the y axis
  double Y(double v) const { return y + h * (1.0 - (v - lo) / (hi - lo)); }
};

// Ticks for counts (herding's sheep outside): integers every 1, 2, 5, 10, ... units, the
// smallest step giving at most 6 intervals over [lo, hi].
std::vector<double> CountTicks(double lo, double hi) {
  double step = 1;
  for (int k = 0; (hi - lo) / step > 6; ++k) step *= (k % 3 == 1) ? 2.5 : 2;  // 1 2 5 10 20 50
  std::vector<double> ticks;
  for (double t = std::ceil(lo / step) * step; t <= hi + 1e-9; t += step) ticks.push_back(t);
  return ticks;
}

void Axis(Svg& svg, const Frame& f, bool integer_ticks) {
  svg.Rect(f.x, f.y, f.w, f.h, "fill=\"#ffffff\" stroke=\"#909090\"");
  for (double t : integer_ticks ? CountTicks(f.lo, f.hi) : NiceTicks(f.lo, f.hi, 4)) {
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

}  // namespace

std::string BoxplotsSvg(const ResultsTables& t, const std::vector<std::string>& methods) {
  const AssessmentCells cells = GroupAssessments(t, false);
  std::vector<int> clipped_n;  // n of each box whose notches were clipped to its hinges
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
      const bool counts = Missions()[r] == shepherd::Mission::kHerding;
      if (counts) RangeOf({0.0, 10.0}, lo, hi);  // sheep outside: 0 to the paper's 10 sheep
      for (const auto& m : methods) {
        auto v = found->second.find(m);
        if (v == found->second.end() || v->second.empty()) continue;
        BoxStats s = ComputeBoxStats(v->second);
        // Notches beyond the hinges (small n: R's boxplot warns "some notches went outside
        // hinges") are drawn clipped to them, and the caption says so.
        if (s.notch_low < s.lower_hinge || s.notch_high > s.upper_hinge) {
          s.notch_low = std::max(s.notch_low, s.lower_hinge);
          s.notch_high = std::min(s.notch_high, s.upper_hinge);
          clipped_n.push_back(s.n);
        }
        RangeOf({s.lower_whisker, s.upper_whisker, s.notch_low, s.notch_high}, lo, hi);
        RangeOf(s.outliers, lo, hi);
        stats[m] = std::move(s);
      }
      PadRange(lo, hi);
      const Frame f{cx + 40, cy + 10, kCellW - 50, kCellH - 45, lo, hi};
      Axis(svg, f, counts);
      const double slot = f.w / std::max<size_t>(1, methods.size());
      for (size_t i = 0; i < methods.size(); ++i) {
        const double mid = f.x + slot * (i + 0.5);
        svg.Text(mid, f.y + f.h + 13, DisplayLabel(methods[i]), "font-size=\"9\"", "middle");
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
                    absl::StrCat("fill=\"", PaintOf(methods[i]).box, "\" stroke=\"#000000\""));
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
  if (!clipped_n.empty()) {
    const auto [lo_n, hi_n] = std::minmax_element(clipped_n.begin(), clipped_n.end());
    svg.Text(kLeft, svg.height() - 2,
             absl::StrCat("Notches reaching beyond the hinges are clipped to them (", clipped_n.size(),
                          clipped_n.size() == 1 ? " box" : " boxes", ", n = ", *lo_n,
                          *hi_n != *lo_n ? absl::StrCat("-", *hi_n) : "",
                          "): too few observations for a notch, where R warns."),
             "font-size=\"9\" fill=\"#a04000\" class=\"notch-note\"");
  }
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
    svg.Text(left - 8, y + 4, DisplayLabel(f.methods[i]), "font-size=\"12\" font-family=\"monospace\"", "end");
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
                                          curve->run, "\" fill=\"none\" stroke=\"", PaintOf(curve->method).line,
                                          "\" stroke-opacity=\"0.75\" stroke-width=\"1.3\""));
      }
      svg.EndGroup();
    }
  }
  double lx = kLeft;
  const double ly = svg.height() - 14;
  for (const auto& m : methods) {
    svg.Line(lx, ly - 4, lx + 24, ly - 4, absl::StrCat("stroke=\"", PaintOf(m).line, "\" stroke-width=\"2\""));
    svg.Text(lx + 30, ly, DisplayLabel(m), "font-size=\"11\"");
    lx += 110;
  }
  svg.Text(lx + 10, ly,
           "x: simulations used; y: best mean cost so far of a candidate with >= min(5, m) evaluations",
           "font-size=\"10\" fill=\"#444444\"");
  return svg.Finish("id=\"convergence\"");
}

}  // namespace shepherd::experiment
