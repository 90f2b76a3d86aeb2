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

// The 3 x 3 grids, two columns wide, in points: row titles left of the grid, a cell per
// scenario, its plot area inset for the tick labels (left) and the x labels (below).
constexpr double kGridW = kTwoColumnsPt, kLeft = 28, kTop = 18, kCellH = 122;
constexpr double kCellW = (kGridW - kLeft - 2) / 3;
constexpr double kInsetLeft = 21, kInsetTop = 5, kInsetBottom = 25;
const std::string kSmall = absl::StrCat("font-size=\"", kMinFontPt, "\"");
const std::string kTitle = "font-size=\"8\" font-weight=\"bold\"";
const std::string kNote = absl::StrCat("font-size=\"", kMinFontPt, "\" fill=\"#444444\"");

struct Frame {  // a plot area inside a cell
  double x, y, w, h;
  double lo, hi;  // value range on the y axis
  double Y(double v) const { return y + h * (1.0 - (v - lo) / (hi - lo)); }
};

Frame CellFrame(size_t r, size_t c, double lo, double hi) {
  const double cx = kLeft + kCellW * c, cy = kTop + kCellH * r;
  return {cx + kInsetLeft, cy + kInsetTop, kCellW - kInsetLeft - 2, kCellH - kInsetTop - kInsetBottom, lo, hi};
}

// The grid's column titles and each row's mission and y-axis title (wrapped to the row).
void GridTitles(Svg& svg, bool cost, const std::string& measure_prefix) {
  for (size_t c = 0; c < 3; ++c) {
    svg.Text(kLeft + kCellW * c + kInsetLeft + (kCellW - kInsetLeft - 2) / 2, 11, SheepTitle(SheepKinds()[c]),
             kTitle, "middle");
  }
  const double h = kCellH - kInsetTop - kInsetBottom;
  for (size_t r = 0; r < 3; ++r) {
    const double y = kTop + kCellH * r + kInsetTop + h / 2;
    svg.Text(8, y, MissionTitle(Missions()[r]), kTitle, "middle", -90);
    const auto lines = WrapText(measure_prefix + MeasureName(Missions()[r], cost), h, kMinFontPt);
    for (size_t i = 0; i < lines.size(); ++i) svg.Text(17 + 8 * i, y, lines[i], kSmall, "middle", -90);
  }
}

void EmptyCell(Svg& svg, size_t r, size_t c, const std::string& text) {
  const Frame f = CellFrame(r, c, 0, 1);
  svg.Rect(f.x, f.y, f.w, f.h, "fill=\"#f6f6f6\" stroke=\"#c0c0c0\" stroke-width=\"0.5\"");
  svg.Text(f.x + f.w / 2, f.y + f.h / 2, text, absl::StrCat(kSmall, " fill=\"#888888\""), "middle");
}

// Ticks for counts (herding's sheep outside): integers every 1, 2, 5, 10, ... units, the
// smallest step giving at most 6 intervals over [lo, hi].
std::vector<double> CountTicks(double lo, double hi) {
  double step = 1;
  for (int k = 0; (hi - lo) / step > 6; ++k) step *= (k % 3 == 1) ? 2.5 : 2;  // 1 2 5 10 20 50
  std::vector<double> ticks;
  for (double t = std::ceil(lo / step) * step; t <= hi + 1e-9; t += step) ticks.push_back(t);
  return ticks;
}

// The frame, horizontal grid lines and the y tick labels (the only end-anchored text of a cell).
void Axis(Svg& svg, const Frame& f, bool integer_ticks) {
  svg.Rect(f.x, f.y, f.w, f.h, "fill=\"#ffffff\" stroke=\"#909090\" stroke-width=\"0.5\"");
  for (double t : integer_ticks ? CountTicks(f.lo, f.hi) : NiceTicks(f.lo, f.hi, 4)) {
    svg.Line(f.x, f.Y(t), f.x + f.w, f.Y(t), "stroke=\"#e4e4e4\" stroke-width=\"0.5\"");
    svg.Line(f.x - 2, f.Y(t), f.x, f.Y(t), "stroke=\"#909090\" stroke-width=\"0.5\"");
    svg.Text(f.x - 3, f.Y(t) + 2.5, Num(t, 3), kSmall, "end");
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

// Caption lines from `y` down, wrapped to `width`; returns the y below them.
double Caption(Svg& svg, double x, double y, double width, const std::string& text,
               const std::string& style) {
  for (const std::string& line : WrapText(text, width, kMinFontPt)) {
    svg.Text(x, y, line, style);
    y += kMinFontPt + 2;
  }
  return y;
}

}  // namespace

Figure BoxplotsFigure(const ResultsTables& t, const std::vector<std::string>& methods) {
  const AssessmentCells cells = GroupAssessments(t, false);
  std::vector<int> clipped_n;  // n of each box whose notches were clipped to its hinges
  Figure fig{"boxplots", Svg(kGridW, kTop + 3 * kCellH + 44, "pt"), "id=\"boxplots\"", ""};
  Svg& svg = fig.drawing;
  svg.Rect(0, 0, svg.width(), svg.height(), "fill=\"#ffffff\"");
  GridTitles(svg, false, "score: ");
  for (size_t r = 0; r < 3; ++r) {
    for (size_t c = 0; c < 3; ++c) {
      const std::string scenario = shepherd::ScenarioName({Missions()[r], SheepKinds()[c]});
      svg.BeginGroup(absl::StrCat("class=\"cell\" data-scenario=\"", scenario, "\""));
      auto found = cells.find(scenario);
      if (found == cells.end()) {
        EmptyCell(svg, r, c, "not run");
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
      const Frame f = CellFrame(r, c, lo, hi);
      Axis(svg, f, counts);
      const double slot = f.w / std::max<size_t>(1, methods.size());
      for (size_t i = 0; i < methods.size(); ++i) {
        const double mid = f.x + slot * (i + 0.5);
        svg.Text(mid, f.y + f.h + 9, DisplayLabel(methods[i]), kSmall, "middle");
        auto s_it = stats.find(methods[i]);
        if (s_it == stats.end()) continue;
        const BoxStats& s = s_it->second;
        svg.Text(mid, f.y + f.h + 18, absl::StrCat("n = ", s.n), kNote, "middle");
        const double half = slot * 0.3, indent = half * 0.45;
        const double x0 = mid - half, x1 = mid + half;
        svg.BeginGroup(absl::StrCat("class=\"box\" data-method=\"", methods[i], "\" data-n=\"", s.n,
                                    "\" data-median=\"", Exact17g(s.median), "\""));
        const std::string whisker = "stroke=\"#000000\" stroke-width=\"0.6\" stroke-dasharray=\"2 1.5\"";
        const std::string thin = "stroke=\"#000000\" stroke-width=\"0.6\"";
        svg.Line(mid, f.Y(s.upper_hinge), mid, f.Y(s.upper_whisker), whisker);
        svg.Line(mid, f.Y(s.lower_hinge), mid, f.Y(s.lower_whisker), whisker);
        svg.Line(mid - half / 2, f.Y(s.upper_whisker), mid + half / 2, f.Y(s.upper_whisker), thin);
        svg.Line(mid - half / 2, f.Y(s.lower_whisker), mid + half / 2, f.Y(s.lower_whisker), thin);
        svg.Polygon({{x0, f.Y(s.lower_hinge)}, {x0, f.Y(s.notch_low)}, {x0 + indent, f.Y(s.median)},
                     {x0, f.Y(s.notch_high)}, {x0, f.Y(s.upper_hinge)}, {x1, f.Y(s.upper_hinge)},
                     {x1, f.Y(s.notch_high)}, {x1 - indent, f.Y(s.median)}, {x1, f.Y(s.notch_low)},
                     {x1, f.Y(s.lower_hinge)}},
                    absl::StrCat("fill=\"", PaintOf(methods[i]).box, "\" ", thin));
        svg.Line(x0 + indent, f.Y(s.median), x1 - indent, f.Y(s.median),
                 absl::StrCat("stroke=\"",
                              methods[i] == "rwalk" && s.upper_hinge > s.lower_hinge ? "#ffffff" : "#000000",
                              "\" stroke-width=\"1.5\""));
        for (double o : s.outliers) svg.Circle(mid, f.Y(o), 1.5, "fill=\"none\" " + thin);
        svg.EndGroup();
      }
      svg.EndGroup();
    }
  }
  double y = kTop + 3 * kCellH + 6;
  y = Caption(svg, kLeft, y, kGridW - kLeft,
              "Notched box-plots of the assessment scores; notches: median +- 1.58 IQR / sqrt(n) (R's "
              "boxplot). Each box: the n observations of one method in one scenario.",
              kNote);
  if (!clipped_n.empty()) {
    const auto [lo_n, hi_n] = std::minmax_element(clipped_n.begin(), clipped_n.end());
    Caption(svg, kLeft, y, kGridW - kLeft,
            absl::StrCat("Notches reaching beyond the hinges are clipped to them (", clipped_n.size(),
                         clipped_n.size() == 1 ? " box" : " boxes", ", n = ", *lo_n,
                         *hi_n != *lo_n ? absl::StrCat("-", *hi_n) : "",
                         "): too few observations for a notch, where R warns."),
            absl::StrCat(kSmall, " fill=\"#a04000\" class=\"notch-note\""));
  }
  fig.csv = "scenario,method,run,seed,score\n";
  for (const std::string& m : methods) {
    for (const AssessmentRow& a : t.assessments) {
      if (a.method != m) continue;
      absl::StrAppend(&fig.csv, a.scenario, ",", a.method, ",", a.run, ",", a.seed, ",", Exact17g(a.score), "\n");
    }
  }
  return fig;
}

Figure FriedmanFigure(const FriedmanSummary& f) {
  const size_t k = f.methods.size();
  const double width = kOneColumnPt, left = 44, right = 8, top = 6, row = 16;
  const double plot_w = width - left - right, plot_h = row * k;
  const std::string caption =
      absl::StrFormat("Friedman test over %d scenarios: chi-squared = %.3g, p = %.3g. Intervals: rank sum +- "
                      "half of Conover's critical difference (%.3g, %.0f%%): no overlap = significant.",
                      f.scenarios.size(), f.statistic, f.p_value, f.critical_difference, 100 * f.confidence);
  const auto caption_lines = WrapText(caption, width - 8, kMinFontPt);
  const double height = top + plot_h + 28 + caption_lines.size() * (kMinFontPt + 2) + 2;
  Figure fig{"friedman", Svg(width, height, "pt"), "id=\"friedman\"", ""};
  Svg& svg = fig.drawing;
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
  auto X = [&](double v) { return left + plot_w * (v - lo) / (hi - lo); };
  svg.Rect(left, top, plot_w, plot_h, "fill=\"#ffffff\" stroke=\"#909090\" stroke-width=\"0.5\"");
  for (double t : NiceTicks(lo, hi, 5)) {
    svg.Line(X(t), top, X(t), top + plot_h, "stroke=\"#e4e4e4\" stroke-width=\"0.5\"");
    svg.Line(X(t), top + plot_h, X(t), top + plot_h + 2, "stroke=\"#909090\" stroke-width=\"0.5\"");
    svg.Text(X(t), top + plot_h + 9, Num(t, 1), kSmall, "middle");
  }
  svg.Text(left + plot_w / 2, top + plot_h + 19,
           absl::StrCat("rank sum over ", f.scenarios.size(), " scenarios (the lower, the better)"), kSmall,
           "middle");
  // The paper draws R-Walk on top and Pistacchio at the bottom.
  for (size_t i = 0; i < k; ++i) {
    const double y = top + row * (i + 0.5);
    const auto [a, b] = f.intervals[i];
    svg.BeginGroup(absl::StrCat("class=\"rank\" data-method=\"", f.methods[i], "\" data-rank-sum=\"",
                                Exact17g(f.rank_sums[i]), "\""));
    svg.Text(left - 4, y + 2.5, DisplayLabel(f.methods[i]), kSmall, "end");
    svg.Line(X(a), y, X(b), y, "stroke=\"#000000\" stroke-width=\"1\"");
    svg.Line(X(a), y - 4, X(a), y + 4, "stroke=\"#000000\" stroke-width=\"1\"");
    svg.Line(X(b), y - 4, X(b), y + 4, "stroke=\"#000000\" stroke-width=\"1\"");
    svg.Circle(X(f.rank_sums[i]), y, 2.5, "fill=\"#000000\"");
    svg.EndGroup();
  }
  double y = top + plot_h + 30;
  for (const std::string& line : caption_lines) {
    svg.Text(4, y, line, kNote);
    y += kMinFontPt + 2;
  }
  fig.csv = "method,rank_sum,interval_low,interval_high\n";
  for (size_t i = 0; i < k; ++i) {
    absl::StrAppend(&fig.csv, f.methods[i], ",", Exact17g(f.rank_sums[i]), ",", Exact17g(f.intervals[i].first),
                    ",", Exact17g(f.intervals[i].second), "\n");
  }
  return fig;
}

Figure ConvergenceFigure(const std::vector<ConvergenceCurve>& curves) {
  Figure fig{"convergence", Svg(kGridW, kTop + 3 * kCellH + 40, "pt"), "id=\"convergence\"", ""};
  Svg& svg = fig.drawing;
  svg.Rect(0, 0, svg.width(), svg.height(), "fill=\"#ffffff\"");
  std::map<std::string, std::vector<const ConvergenceCurve*>> by_scenario;
  std::vector<std::string> methods;
  for (const auto& c : curves) {
    by_scenario[c.scenario].push_back(&c);
    if (std::find(methods.begin(), methods.end(), c.method) == methods.end()) methods.push_back(c.method);
  }
  GridTitles(svg, true, "best ");
  for (size_t r = 0; r < 3; ++r) {
    for (size_t c = 0; c < 3; ++c) {
      const std::string scenario = shepherd::ScenarioName({Missions()[r], SheepKinds()[c]});
      svg.BeginGroup(absl::StrCat("class=\"cell\" data-scenario=\"", scenario, "\""));
      auto found = by_scenario.find(scenario);
      if (found == by_scenario.end()) {
        EmptyCell(svg, r, c, "no design runs");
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
      const Frame f = CellFrame(r, c, lo, hi);
      Axis(svg, f, false);
      for (double t : NiceTicks(0, xmax, 3)) {
        const double x = f.x + f.w * t / xmax;
        svg.Line(x, f.y + f.h, x, f.y + f.h + 2, "stroke=\"#909090\" stroke-width=\"0.5\"");
        svg.Text(x, f.y + f.h + 9, Num(t, 0), kSmall, "middle");
      }
      svg.Text(f.x + f.w / 2, f.y + f.h + 18, "simulations used", kSmall, "middle");
      for (const ConvergenceCurve* curve : found->second) {
        std::vector<Svg::Point> points;
        for (const auto& [x, y] : curve->points) points.push_back({f.x + f.w * x / xmax, f.Y(y)});
        svg.Polyline(points, absl::StrCat("class=\"curve\" data-method=\"", curve->method, "\" data-run=\"",
                                          curve->run, "\" fill=\"none\" stroke=\"", PaintOf(curve->method).line,
                                          "\" stroke-opacity=\"0.75\" stroke-width=\"0.8\""));
      }
      svg.EndGroup();
    }
  }
  double lx = kLeft;
  const double ly = kTop + 3 * kCellH + 10;
  for (const auto& m : methods) {
    svg.Line(lx, ly - 2.5, lx + 14, ly - 2.5, absl::StrCat("stroke=\"", PaintOf(m).line, "\" stroke-width=\"1.5\""));
    svg.Text(lx + 18, ly, DisplayLabel(m), kSmall);
    lx += 60;
  }
  Caption(svg, kLeft, ly + 10, kGridW - kLeft,
          "One curve a design run. y: the best mean cost so far of a candidate with at least min(5, m) "
          "evaluations (m: the most any candidate of the run has at its end).",
          kNote);
  fig.csv = "scenario,method,run,simulations,best_cost\n";
  for (const ConvergenceCurve& c : curves) {
    for (const auto& [x, y] : c.points) {
      absl::StrAppend(&fig.csv, c.scenario, ",", c.method, ",", c.run, ",", Exact17g(x), ",", Exact17g(y), "\n");
    }
  }
  return fig;
}

}  // namespace shepherd::experiment
