#include "shepherd/replay/replay.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include "replay_script.h"
#include "shepherd/report/svg.h"
#include "shepherd/sim/missions.h"

namespace shepherd::experiment {
namespace {

constexpr double kPixelsPerMetre = 300.0;
constexpr double kRobotRadius = 0.035;  // m (SPEC 1)
constexpr double kMargin = 12.0;        // px around the arena

const char* FloorFill(sim::FloorColor c) {
  switch (c) {
    case sim::FloorColor::kBlack: return "#111111";
    case sim::FloorColor::kWhite: return "#ffffff";
    case sim::FloorColor::kGray: break;
  }
  return "#b4b4b4";
}

// World (m, y up) to pixels (y down), centred in a square of side ArenaSide().
struct View {
  double half = 0.0;  // px from the centre to the edge of the drawing
  double X(double x) const { return half + x * kPixelsPerMetre; }
  double Y(double y) const { return half - y * kPixelsPerMetre; }
};

View ViewOf(const sim::ArenaModel& arena) {
  return View{arena.CircumRadius() * kPixelsPerMetre + kMargin};
}

// Floor, discs and walls.
void DrawArena(const sim::ArenaModel& arena, const View& view, Svg& svg) {
  std::vector<Svg::Point> corners;
  for (const sim::Wall& wall : arena.Walls()) corners.push_back({view.X(wall.a.x), view.Y(wall.a.y)});
  svg.BeginGroup("id=\"arena\"");
  svg.Polygon(corners, absl::StrCat("fill=\"", FloorFill(arena.base_floor), "\" stroke=\"none\""));
  for (const sim::FloorDisc& disc : arena.discs) {
    svg.Circle(view.X(disc.centre.x), view.Y(disc.centre.y), disc.radius * kPixelsPerMetre,
               absl::StrCat("class=\"floor-disc\" fill=\"", FloorFill(disc.color),
                            "\" stroke=\"#888888\" stroke-width=\"0.5\""));
  }
  svg.Polygon(corners,
              "class=\"walls\" fill=\"none\" stroke=\"#303030\" stroke-width=\"5\" "
              "stroke-linejoin=\"round\"");
  svg.EndGroup();
}

std::string RobotStyle(const sim::RobotSnapshot& r) {
  const bool shepherd = r.role == sim::Role::kShepherd;
  return absl::StrCat("class=\"", shepherd ? "shepherd" : "sheep", "\" fill=\"", LedColor(r.led),
                      "\" stroke=\"", shepherd ? "#000000" : "#505050", "\" stroke-width=\"",
                      shepherd ? "3" : "1", "\"");
}

void DrawRobot(const sim::RobotSnapshot& r, const View& view, Svg& svg) {
  const double cx = view.X(r.x), cy = view.Y(r.y), radius = kRobotRadius * kPixelsPerMetre;
  svg.Circle(cx, cy, radius, RobotStyle(r));
  svg.Line(cx, cy, cx + radius * std::cos(r.heading), cy - radius * std::sin(r.heading),
           "stroke=\"#000000\" stroke-width=\"1.5\"");
}

// The score over time as a small chart; the cursor line has id "cursor".
std::string ScoreChart(const EpisodeTrace& trace, double width, double height) {
  Svg svg(width, height);
  const double left = 44, right = 10, top = 10, bottom = 30;
  const double plot_w = width - left - right, plot_h = height - top - bottom;
  double lo = 0.0, hi = 1.0;
  if (!trace.score.empty()) {
    hi = *std::max_element(trace.score.begin(), trace.score.end());
    lo = std::min(0.0, *std::min_element(trace.score.begin(), trace.score.end()));
    if (trace.objective.term == sim::ObjectiveTerm::kOutsidePatches) hi = std::max(hi, double(trace.scored_count));
    if (hi <= lo) hi = lo + 1.0;
  }
  const int steps = std::max<int>(1, static_cast<int>(trace.score.size()) - 1);
  auto px = [&](double step) { return left + plot_w * step / steps; };
  auto py = [&](double v) { return top + plot_h * (1.0 - (v - lo) / (hi - lo)); };
  svg.Rect(left, top, plot_w, plot_h, "fill=\"#ffffff\" stroke=\"#999999\"");
  for (double t : NiceTicks(lo, hi, 4)) {
    svg.Line(left - 3, py(t), left + plot_w, py(t), "stroke=\"#e0e0e0\"");
    svg.Text(left - 5, py(t) + 4, Num(t, 2), "font-size=\"10\"", "end");
  }
  const double seconds = steps * trace.control_period;
  for (double s : NiceTicks(0, seconds, 6)) {
    const double x = px(s / trace.control_period);
    svg.Line(x, top + plot_h, x, top + plot_h + 3, "stroke=\"#999999\"");
    svg.Text(x, top + plot_h + 14, Num(s, 0), "font-size=\"10\"", "middle");
  }
  svg.Text(left + plot_w / 2, height - 3, "time (s)", "font-size=\"10\"", "middle");
  std::vector<Svg::Point> line;
  for (size_t i = 0; i < trace.score.size(); ++i) line.push_back({px(double(i)), py(trace.score[i])});
  svg.Polyline(line, "id=\"score-line\" fill=\"none\" stroke=\"#1f5fbf\" stroke-width=\"1.5\"");
  svg.Line(left, top, left, top + plot_h,
           "id=\"cursor\" stroke=\"#d02020\" stroke-width=\"1.5\"");
  return svg.Finish(absl::StrCat("id=\"score-chart\" data-left=\"", Num(left), "\" data-width=\"",
                                 Num(plot_w), "\" data-steps=\"", steps, "\""));
}

// Robot r's readings at every step (trace.h's RobotSensed), "in":[[17 integers] per step] (the
// replay page's script reads them in this order: the eight proximity readings x100, the
// filtered ground 0 black 1 gray 2 white, the camera's seen bits cyan 1 magenta 2 yellow 4,
// then the three camera vectors x1000), and "fsm":[state per step] (-1: not a state machine).
std::string SensedJson(const EpisodeTrace& trace, size_t r) {
  std::string in, fsm;
  for (size_t t = 0; t < trace.steps.size(); ++t) {
    const RobotSensed none;
    const RobotSensed& s = t < trace.sensed.size() && r < trace.sensed[t].size() ? trace.sensed[t][r] : none;
    std::string v;
    for (double p : s.in.proximity) absl::StrAppend(&v, v.empty() ? "" : ",", std::lround(p * 100));
    int seen = 0;
    for (int c = 0; c < 3; ++c) seen |= s.in.camera[c].seen ? 1 << c : 0;
    absl::StrAppend(&v, ",", static_cast<int>(s.in.ground), ",", seen);
    for (int c = 0; c < 3; ++c) {
      absl::StrAppend(&v, ",", std::lround(s.in.camera[c].vector.x * 1000), ",",
                      std::lround(s.in.camera[c].vector.y * 1000));
    }
    absl::StrAppend(&in, t ? "," : "", "[", v, "]");
    absl::StrAppend(&fsm, t ? "," : "", s.fsm_state);
  }
  return absl::StrCat("\"in\":[", in, "],\"fsm\":[", fsm, "]");
}

// Positions as integers of 0.1 mm and headings in milliradians keep the page small.
std::string TraceJson(const EpisodeTrace& trace, const View& view) {
  std::string out = "{";
  absl::StrAppend(&out, "\"ppm\":", Num(kPixelsPerMetre), ",\"half\":", Num(view.half, 3),
                  ",\"radius\":", Num(kRobotRadius * kPixelsPerMetre, 3),
                  ",\"period\":", Num(trace.control_period, 6), ",\"colors\":[\"",
                  LedColor(sim::Led::kOff), "\",\"", LedColor(sim::Led::kCyan), "\",\"",
                  LedColor(sim::Led::kMagenta), "\",\"", LedColor(sim::Led::kYellow), "\"]");
  absl::StrAppend(&out, ",\"score\":[");
  for (size_t i = 0; i < trace.score.size(); ++i) {
    absl::StrAppend(&out, i ? "," : "", Num(trace.score[i], 4));
  }
  absl::StrAppend(&out, "],\"robots\":[");
  const size_t robots = trace.steps.empty() ? 0 : trace.steps[0].size();
  for (size_t r = 0; r < robots; ++r) {
    std::string xs, ys, hs, leds;
    for (size_t t = 0; t < trace.steps.size(); ++t) {
      const sim::RobotSnapshot& s = trace.steps[t][r];
      const char* sep = t ? "," : "";
      absl::StrAppend(&xs, sep, std::lround(s.x * 1e4));
      absl::StrAppend(&ys, sep, std::lround(s.y * 1e4));
      absl::StrAppend(&hs, sep, std::lround(s.heading * 1e3));
      leds.push_back(static_cast<char>('0' + static_cast<int>(s.led)));
    }
    const bool shepherd = trace.steps[0][r].role == sim::Role::kShepherd;
    absl::StrAppend(&out, r ? "," : "", "{\"id\":", trace.steps[0][r].id,
                    ",\"shepherd\":", shepherd ? "true" : "false", ",\"x\":[", xs, "],\"y\":[",
                    ys, "],\"h\":[", hs, "],\"led\":\"", leds, "\",", SensedJson(trace, r), "}");
  }
  out += "]}";
  return out;
}

}  // namespace

const char* LedColor(sim::Led led) {
  switch (led) {
    case sim::Led::kCyan: return "#00c8e6";
    case sim::Led::kMagenta: return "#e01ec8";
    case sim::Led::kYellow: return "#f5c800";
    case sim::Led::kOff: break;
  }
  return "#5a5a5a";
}

std::string RenderReplayHtml(const EpisodeTrace& trace) {
  const View view = ViewOf(trace.arena);
  const double side = 2 * view.half;
  Svg arena(side, side);
  DrawArena(trace.arena, view, arena);
  arena.Raw("<g id=\"trails\"></g>\n<g id=\"robots\"></g>\n<g id=\"ids\"></g>\n");
  const std::string& name = trace.name;
  const std::string title =
      absl::StrCat("Shepherd replay: ", name, ", seed ", trace.seed);
  std::string controller = trace.controller;
  if (controller.size() > 400) controller = controller.substr(0, 400) + "...";

  std::string html = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\"/>\n";
  absl::StrAppend(&html, "<title>", XmlEscape(title), "</title>\n<style>", kReplayStyle,
                  "</style>\n</head>\n<body>\n<h1>", XmlEscape(title), "</h1>\n");
  absl::StrAppend(&html, "<div id=\"info\">", trace.shepherds, " shepherds, ", trace.sheep,
                  " sheep, ", trace.steps.empty() ? 0 : trace.steps.size() - 1,
                  " control steps. Shepherds: <code>", XmlEscape(controller),
                  "</code>. Final score ", Num(trace.result.score, 4), ", cost ",
                  Num(trace.result.cost, 4), ".</div>\n");
  absl::StrAppend(&html, "<div id=\"controls\"><button id=\"play\" type=\"button\">Pause</button>",
                  "<input id=\"scrub\" type=\"range\" min=\"0\" max=\"",
                  trace.steps.empty() ? 0 : trace.steps.size() - 1,
                  "\" value=\"0\"/>",
                  "<label>speed <select id=\"speed\"><option value=\"1\">1x</option>"
                  "<option value=\"2\">2x</option><option value=\"4\" selected=\"selected\">4x</option>"
                  "<option value=\"8\">8x</option><option value=\"16\">16x</option></select></label>",
                  "<label>trails <select id=\"trail\"><option value=\"all\">all</option>"
                  "<option value=\"100\">last 10 s</option><option value=\"none\">none</option>"
                  "</select></label>",
                  "<label><input id=\"show-ids\" type=\"checkbox\" checked=\"checked\"/> ids</label>",
                  "<button id=\"reset-view\" type=\"button\">Reset view</button></div>\n");
  absl::StrAppend(&html, "<div id=\"main\">\n", arena.Finish("id=\"arena-view\""),
                  "<div id=\"side\">\n<div id=\"readout\"></div>\n<div id=\"inspect\"></div>\n<div>", XmlEscape(trace.score_label),
                  "</div>\n", ScoreChart(trace, 380, 190));
  absl::StrAppend(
      &html, "<div class=\"legend\"><p><span class=\"swatch\" style=\"background:",
      LedColor(sim::Led::kOff), ";border:3px solid #000\"></span>shepherd (thick ring) ",
      "<span class=\"swatch\" style=\"background:", LedColor(sim::Led::kYellow),
      ";border:1px solid #505050\"></span>sheep (thin ring)</p><p>LEDs: ",
      "<span class=\"swatch\" style=\"background:", LedColor(sim::Led::kCyan), "\"></span>cyan ",
      "<span class=\"swatch\" style=\"background:", LedColor(sim::Led::kMagenta),
      "\"></span>magenta ", "<span class=\"swatch\" style=\"background:",
      LedColor(sim::Led::kYellow), "\"></span>yellow ", "<span class=\"swatch\" style=\"background:",
      LedColor(sim::Led::kOff), "\"></span>off</p><p>Keys: space play/pause, arrows step.",
      " Open with #step=N to start paused at step N.</p></div>\n</div>\n</div>\n");
  absl::StrAppend(&html, "<script id=\"trace\" type=\"application/json\">", TraceJson(trace, view),
                  "</script>\n<script>//<![CDATA[", kReplayScript, "//]]></script>\n</body>\n</html>\n");
  return html;
}

std::string RenderReplaySvg(const EpisodeTrace& trace) {
  const View view = ViewOf(trace.arena);
  const double side = 2 * view.half;
  const double header = 40;
  Svg svg(side, side + header);
  svg.Rect(0, 0, side, side + header, "fill=\"#ffffff\"");
  svg.Text(8, 16,
           absl::StrCat(trace.name, ", seed ", trace.seed, ", final score ",
                        Num(trace.result.score, 4)),
           "font-size=\"14\"");
  std::string label = trace.controller;
  if (label.size() > 110) label = label.substr(0, 110) + "...";
  svg.Text(8, 32, label, "font-size=\"10\" fill=\"#444444\"");
  svg.BeginGroup(absl::StrCat("transform=\"translate(0 ", Num(header), ")\""));
  DrawArena(trace.arena, view, svg);
  if (!trace.steps.empty()) {
    const size_t robots = trace.steps[0].size();
    svg.BeginGroup("id=\"trails\"");
    for (size_t r = 0; r < robots; ++r) {
      std::vector<Svg::Point> points;
      for (const auto& step : trace.steps) points.push_back({view.X(step[r].x), view.Y(step[r].y)});
      const bool shepherd = trace.steps[0][r].role == sim::Role::kShepherd;
      svg.Polyline(points, absl::StrCat("class=\"trail\" fill=\"none\" stroke=\"",
                                        shepherd ? "#1d4f9a" : "#8a6a10",
                                        "\" stroke-opacity=\"0.55\" stroke-width=\"",
                                        shepherd ? "1.6" : "1.2", "\""));
    }
    svg.EndGroup();
    svg.BeginGroup("id=\"robots\"");
    for (const auto& r : trace.steps.back()) DrawRobot(r, view, svg);
    svg.EndGroup();
  }
  svg.EndGroup();
  return svg.Finish();
}

}  // namespace shepherd::experiment
