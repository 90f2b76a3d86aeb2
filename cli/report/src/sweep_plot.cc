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
#include "sweep_report.h"
#include "shepherd/report/svg.h"

namespace shepherd::experiment {
namespace {

// One column wide, in points: the plot, its axis titles, then the legend below it.
constexpr double kWidth = kOneColumnPt, kLeft = 44, kTop = 16, kPlotW = kWidth - kLeft - 8, kPlotH = 130;
const std::string kSmall = absl::StrCat("font-size=\"", kMinFontPt, "\"");
const std::string kNote = absl::StrCat("font-size=\"", kMinFontPt, "\" fill=\"#444444\"");
constexpr double kLine = kMinFontPt + 3;  // legend line height

std::string MissionOf(const std::string& scenario, std::string* sheep) {
  auto s = shepherd::ParseScenario(scenario);
  if (!s.ok()) return scenario;
  *sheep = SheepTitle(s->sheep);
  return MeasureName(s->mission, true);
}

}  // namespace

Figure SweepFigure(const SweepScenario& s) {
  const size_t legend_lines = s.automatic.size() + (s.manual ? 1 : 0) + (s.rwalk ? 1 : 0) + 2;
  const double height = kTop + kPlotH + 30 + kLine * legend_lines;
  Figure fig{"sweep-" + s.scenario, Svg(kWidth, height, "pt"),
             absl::StrCat("id=\"sweep-", s.scenario, "\" class=\"sweep\""), SweepCsv({s})};
  Svg& svg = fig.drawing;
  svg.Rect(0, 0, kWidth, height, "fill=\"#ffffff\"");
  std::string sheep;
  const std::string measure = MissionOf(s.scenario, &sheep);
  svg.Text(kLeft + kPlotW / 2, 10, absl::StrCat(s.scenario, sheep.empty() ? "" : " (" + sheep + ")"),
           "font-size=\"8\" font-weight=\"bold\"", "middle");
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
  svg.Rect(kLeft, kTop, kPlotW, kPlotH, "fill=\"#ffffff\" stroke=\"#909090\" stroke-width=\"0.5\"");
  for (double t : NiceTicks(lo, hi, 5)) {
    if (t < lo || t > hi) continue;
    svg.Line(kLeft, Y(t), kLeft + kPlotW, Y(t), "stroke=\"#e4e4e4\" stroke-width=\"0.5\"");
    svg.Line(kLeft - 2, Y(t), kLeft, Y(t), "stroke=\"#909090\" stroke-width=\"0.5\"");
    svg.Text(kLeft - 3, Y(t) + 2.5, Num(t, 3), kSmall, "end");
  }
  const auto y_title = WrapText(absl::StrCat("median assessed cost: ", measure), kPlotH, kMinFontPt);
  for (size_t i = 0; i < y_title.size(); ++i) {
    svg.Text(8 + 8 * i, kTop + kPlotH / 2, y_title[i], kSmall, "middle", -90);
  }
  std::vector<std::int64_t> budgets;
  for (const SweepMethod& m : s.automatic) {
    for (const SweepPoint& p : m.points) budgets.push_back(p.budget);
  }
  std::sort(budgets.begin(), budgets.end());
  budgets.erase(std::unique(budgets.begin(), budgets.end()), budgets.end());
  for (std::int64_t b : budgets) {
    svg.Line(X(b), kTop + kPlotH, X(b), kTop + kPlotH + 2, "stroke=\"#909090\" stroke-width=\"0.5\"");
    svg.Text(X(b), kTop + kPlotH + 9, absl::StrCat(b), kSmall, "middle");
  }
  svg.Text(kLeft + kPlotW / 2, kTop + kPlotH + 19, "design budget (simulations, log scale)", kSmall, "middle");
  // Bands: hinges as a translucent rectangle, the median as a dashed line.
  for (const auto& [band, method] : {std::pair{&s.rwalk, "rwalk"}, std::pair{&s.manual, "manual"}}) {
    if (!*band) continue;
    const CostSpread& c = **band;
    svg.Rect(kLeft, Y(c.q3), kPlotW, std::max(0.5, Y(c.q1) - Y(c.q3)),
             absl::StrCat("class=\"band\" data-method=\"", method, "\" fill=\"", PaintOf(method).line,
                          "\" fill-opacity=\"0.15\" stroke=\"none\""));
    svg.Line(kLeft, Y(c.median), kLeft + kPlotW, Y(c.median),
             absl::StrCat("class=\"band-median\" data-method=\"", method, "\" stroke=\"",
                          PaintOf(method).line, "\" stroke-width=\"1\" stroke-dasharray=\"4 2\""));
  }
  // Methods: side by side around each budget so their bars do not hide each other.
  const double spread = 4;
  for (size_t i = 0; i < s.automatic.size(); ++i) {
    const SweepMethod& m = s.automatic[i];
    const double dx = (static_cast<double>(i) - (s.automatic.size() - 1) / 2.0) * spread;
    const std::string color = PaintOf(m.method).line;
    std::vector<Svg::Point> line;
    svg.BeginGroup(absl::StrCat("class=\"sweep-method\" data-method=\"", m.method, "\""));
    for (const SweepPoint& p : m.points) {
      const double x = X(static_cast<double>(p.budget)) + dx;
      line.push_back({x, Y(p.cost.median)});
      const std::string thin = absl::StrCat("stroke=\"", color, "\" stroke-width=\"0.7\"");
      svg.Line(x, Y(p.cost.q1), x, Y(p.cost.q3), thin);
      svg.Line(x - 2, Y(p.cost.q1), x + 2, Y(p.cost.q1), thin);
      svg.Line(x - 2, Y(p.cost.q3), x + 2, Y(p.cost.q3), thin);
    }
    svg.Polyline(line, absl::StrCat("fill=\"none\" stroke=\"", color, "\" stroke-width=\"1.1\""));
    for (size_t k = 0; k < line.size(); ++k) {
      svg.Circle(line[k].x, line[k].y, 2,
                 absl::StrCat("class=\"point\" data-budget=\"", m.points[k].budget, "\" fill=\"", color,
                              "\" stroke=\"#ffffff\" stroke-width=\"0.5\""));
    }
    if (m.passes_manual_at) {  // a ring around the first point below Manual's median
      for (const SweepPoint& p : m.points) {
        if (p.budget != *m.passes_manual_at) continue;
        svg.Circle(X(static_cast<double>(p.budget)) + dx, Y(p.cost.median), 4,
                   absl::StrCat("class=\"passes\" fill=\"none\" stroke=\"", color, "\" stroke-width=\"0.8\""));
      }
    }
    svg.EndGroup();
  }
  // Legend, below the plot: one line a method with where it passes Manual, the bands, notes.
  double ly = kTop + kPlotH + 30;
  const double lx = 4;
  for (const SweepMethod& m : s.automatic) {
    svg.Line(lx, ly - 2.5, lx + 14, ly - 2.5, absl::StrCat("stroke=\"", PaintOf(m.method).line, "\" stroke-width=\"1.5\""));
    std::string claim = "never below Manual";
    if (!s.manual) claim = "no Manual to compare";
    if (m.passes_manual_at) {
      claim = absl::StrFormat("below Manual from %d (p = %.2g)", *m.passes_manual_at, m.passes_test.p_value);
    }
    svg.Text(lx + 18, ly, absl::StrCat(DisplayLabel(m.method), ": ", claim), kSmall);
    ly += kLine;
  }
  for (const auto& [band, method] : {std::pair{&s.manual, "manual"}, std::pair{&s.rwalk, "rwalk"}}) {
    if (!*band) continue;
    svg.Rect(lx, ly - 6, 14, 7, absl::StrCat("fill=\"", PaintOf(method).line, "\" fill-opacity=\"0.15\""));
    svg.Line(lx, ly - 2.5, lx + 14, ly - 2.5,
             absl::StrCat("stroke=\"", PaintOf(method).line, "\" stroke-width=\"1\" stroke-dasharray=\"4 2\""));
    svg.Text(lx + 18, ly, absl::StrCat(DisplayLabel(method), " (n = ", (*band)->n, "): median, hinges"), kSmall);
    ly += kLine;
  }
  svg.Text(lx, ly, "bars: hinges (IQR); ring: first median below Manual's;", kNote);
  svg.Text(lx, ly + kLine, "p: one-sided rank-sum test", kNote);
  return fig;
}

}  // namespace shepherd::experiment
