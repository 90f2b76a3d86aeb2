// The budget-sweep figure of one scenario: median assessed cost against the design budget (log
// axis) per automatic method with its interquartile range as error bars, Manual and R-Walk as
// horizontal bands (median line, hinges), and where each method's median passes Manual's.
#include <algorithm>
#include <cmath>
#include <limits>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "layout.h"
#include "plots.h"
#include "shepherd/report/svg.h"

namespace shepherd::experiment {
namespace {

constexpr double kWidth = 640, kHeight = 310, kLeft = 70, kTop = 34, kPlotW = 330, kPlotH = 230;

std::string MissionOf(const std::string& scenario, std::string* sheep) {
  auto s = shepherd::ParseScenario(scenario);
  if (!s.ok()) return scenario;
  *sheep = SheepTitle(s->sheep);
  return MeasureName(s->mission, true);
}

}  // namespace

std::string SweepSvg(const SweepScenario& s) {
  Svg svg(kWidth, kHeight);
  svg.Rect(0, 0, kWidth, kHeight, "fill=\"#ffffff\"");
  std::string sheep;
  const std::string measure = MissionOf(s.scenario, &sheep);
  svg.Text(kLeft + kPlotW / 2, 20, absl::StrCat(s.scenario, sheep.empty() ? "" : " (" + sheep + ")"),
           "font-size=\"13\" font-weight=\"bold\"", "middle");
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  std::int64_t bmin = std::numeric_limits<std::int64_t>::max(), bmax = 1;
  auto extend = [&](double v) {
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  };
  for (const auto* band : {&s.manual, &s.rwalk}) {
    if (*band) extend((*band)->q1), extend((*band)->q3), extend((*band)->median);
  }
  for (const SweepMethod& m : s.automatic) {
    for (const SweepPoint& p : m.points) {
      extend(p.cost.q1), extend(p.cost.q3), extend(p.cost.median);
      bmin = std::min(bmin, p.budget), bmax = std::max(bmax, p.budget);
    }
  }
  if (!(hi >= lo)) lo = 0, hi = 1;
  if (hi - lo < 1e-9) lo -= 0.5, hi += 0.5;
  const double pad = 0.06 * (hi - lo);
  lo -= pad, hi += pad;
  bmin = std::min(bmin, bmax);
  // Log axis, a factor 1.5 of margin either side of the budgets.
  const double lx0 = std::log10(static_cast<double>(bmin) / 1.5);
  const double lx1 = std::log10(static_cast<double>(bmax) * 1.5);
  auto X = [&](double budget) { return kLeft + kPlotW * (std::log10(budget) - lx0) / (lx1 - lx0); };
  auto Y = [&](double v) { return kTop + kPlotH * (1.0 - (v - lo) / (hi - lo)); };
  svg.Rect(kLeft, kTop, kPlotW, kPlotH, "fill=\"#ffffff\" stroke=\"#909090\"");
  for (double t : NiceTicks(lo, hi, 5)) {
    if (t < lo || t > hi) continue;
    svg.Line(kLeft, Y(t), kLeft + kPlotW, Y(t), "stroke=\"#e4e4e4\"");
    svg.Text(kLeft - 5, Y(t) + 3.5, Num(t, 3), "font-size=\"9\"", "end");
  }
  svg.Text(22, kTop + kPlotH / 2, absl::StrCat("median assessed cost: ", measure), "font-size=\"10\"",
           "middle", -90);
  std::vector<std::int64_t> budgets;
  for (const SweepMethod& m : s.automatic) {
    for (const SweepPoint& p : m.points) budgets.push_back(p.budget);
  }
  std::sort(budgets.begin(), budgets.end());
  budgets.erase(std::unique(budgets.begin(), budgets.end()), budgets.end());
  for (std::int64_t b : budgets) {
    svg.Line(X(b), kTop + kPlotH, X(b), kTop + kPlotH + 3, "stroke=\"#909090\"");
    svg.Text(X(b), kTop + kPlotH + 14, absl::StrCat(b), "font-size=\"9\"", "middle");
  }
  svg.Text(kLeft + kPlotW / 2, kTop + kPlotH + 30, "design budget (simulations, log scale)",
           "font-size=\"10\"", "middle");
  // Bands: hinges as a translucent rectangle, the median as a dashed line.
  for (const auto& [band, method] : {std::pair{&s.rwalk, "rwalk"}, std::pair{&s.manual, "manual"}}) {
    if (!*band) continue;
    const CostSpread& c = **band;
    svg.Rect(kLeft, Y(c.q3), kPlotW, std::max(0.5, Y(c.q1) - Y(c.q3)),
             absl::StrCat("class=\"band\" data-method=\"", method, "\" fill=\"", PaintOf(method).line,
                          "\" fill-opacity=\"0.15\" stroke=\"none\""));
    svg.Line(kLeft, Y(c.median), kLeft + kPlotW, Y(c.median),
             absl::StrCat("class=\"band-median\" data-method=\"", method, "\" stroke=\"",
                          PaintOf(method).line, "\" stroke-width=\"1.5\" stroke-dasharray=\"6 3\""));
  }
  // Methods: side by side around each budget so their bars do not hide each other.
  const double spread = 6;
  for (size_t i = 0; i < s.automatic.size(); ++i) {
    const SweepMethod& m = s.automatic[i];
    const double dx = (static_cast<double>(i) - (s.automatic.size() - 1) / 2.0) * spread;
    const std::string color = PaintOf(m.method).line;
    std::vector<Svg::Point> line;
    svg.BeginGroup(absl::StrCat("class=\"sweep-method\" data-method=\"", m.method, "\""));
    for (const SweepPoint& p : m.points) {
      const double x = X(static_cast<double>(p.budget)) + dx;
      line.push_back({x, Y(p.cost.median)});
      svg.Line(x, Y(p.cost.q1), x, Y(p.cost.q3), absl::StrCat("stroke=\"", color, "\" stroke-width=\"1.3\""));
      svg.Line(x - 3, Y(p.cost.q1), x + 3, Y(p.cost.q1), absl::StrCat("stroke=\"", color, "\""));
      svg.Line(x - 3, Y(p.cost.q3), x + 3, Y(p.cost.q3), absl::StrCat("stroke=\"", color, "\""));
    }
    svg.Polyline(line, absl::StrCat("fill=\"none\" stroke=\"", color, "\" stroke-width=\"1.8\""));
    for (size_t k = 0; k < line.size(); ++k) {
      svg.Circle(line[k].x, line[k].y, 3.2,
                 absl::StrCat("class=\"point\" data-budget=\"", m.points[k].budget, "\" fill=\"", color,
                              "\" stroke=\"#ffffff\" stroke-width=\"0.8\""));
    }
    if (m.passes_manual_at) {  // a ring around the first point below Manual's median
      for (const SweepPoint& p : m.points) {
        if (p.budget != *m.passes_manual_at) continue;
        svg.Circle(X(static_cast<double>(p.budget)) + dx, Y(p.cost.median), 6.5,
                   absl::StrCat("class=\"passes\" fill=\"none\" stroke=\"", color, "\" stroke-width=\"1.5\""));
      }
    }
    svg.EndGroup();
  }
  // Legend, right of the plot: one line a method, what passes Manual where.
  double ly = kTop + 8;
  const double lx = kLeft + kPlotW + 14;
  for (const SweepMethod& m : s.automatic) {
    svg.Line(lx, ly - 4, lx + 20, ly - 4, absl::StrCat("stroke=\"", PaintOf(m.method).line, "\" stroke-width=\"2\""));
    svg.Text(lx + 26, ly, DisplayLabel(m.method), "font-size=\"11\"");
    ly += 14;
    std::string claim = "never below Manual";
    if (!s.manual) claim = "no Manual to compare";
    if (m.passes_manual_at) {
      claim = absl::StrFormat("below Manual from %d (p = %.2g)", *m.passes_manual_at, m.passes_test.p_value);
    }
    svg.Text(lx + 26, ly, claim, "font-size=\"9\" fill=\"#444444\"");
    ly += 18;
  }
  for (const auto& [band, method] : {std::pair{&s.manual, "manual"}, std::pair{&s.rwalk, "rwalk"}}) {
    if (!*band) continue;
    svg.Rect(lx, ly - 9, 20, 10, absl::StrCat("fill=\"", PaintOf(method).line, "\" fill-opacity=\"0.15\""));
    svg.Line(lx, ly - 4, lx + 20, ly - 4,
             absl::StrCat("stroke=\"", PaintOf(method).line, "\" stroke-width=\"1.5\" stroke-dasharray=\"6 3\""));
    svg.Text(lx + 26, ly, absl::StrCat(DisplayLabel(method), " (n = ", (*band)->n, ")"), "font-size=\"11\"");
    ly += 18;
  }
  svg.Text(lx, ly + 6, "bars, bands: hinges (IQR)", "font-size=\"9\" fill=\"#444444\"");
  svg.Text(lx, ly + 18, "ring: first median below Manual's", "font-size=\"9\" fill=\"#444444\"");
  svg.Text(lx, ly + 30, "p: one-sided rank-sum test", "font-size=\"9\" fill=\"#444444\"");
  return svg.Finish(absl::StrCat("id=\"sweep-", s.scenario, "\" class=\"sweep\""));
}

}  // namespace shepherd::experiment
