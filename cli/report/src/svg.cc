#include "shepherd/report/svg.h"

#include <cmath>
#include <algorithm>
#include <cstdio>

namespace shepherd::experiment {

std::string XmlEscape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string Num(double value, int decimals) {
  if (!std::isfinite(value)) return "0";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  std::string s = buffer;
  if (s.find('.') != std::string::npos) {
    while (!s.empty() && s.back() == '0') s.pop_back();
    if (!s.empty() && s.back() == '.') s.pop_back();
  }
  if (s == "-0") s = "0";
  return s;
}

Svg::Svg(double width, double height, std::string_view unit)
    : width_(width), height_(height), unit_(unit) {}

void Svg::Rect(double x, double y, double w, double h, std::string_view style) {
  shapes_.push_back({Shape::Kind::kRect, {{x, y}, {w, h}}, std::string(style), "", "", 0.0});
  body_ += "<rect x=\"" + Num(x) + "\" y=\"" + Num(y) + "\" width=\"" + Num(w) + "\" height=\"" +
           Num(h) + "\" " + std::string(style) + "/>\n";
}

void Svg::Line(double x1, double y1, double x2, double y2, std::string_view style) {
  shapes_.push_back({Shape::Kind::kLine, {{x1, y1}, {x2, y2}}, std::string(style), "", "", 0.0});
  body_ += "<line x1=\"" + Num(x1) + "\" y1=\"" + Num(y1) + "\" x2=\"" + Num(x2) + "\" y2=\"" +
           Num(y2) + "\" " + std::string(style) + "/>\n";
}

void Svg::Circle(double cx, double cy, double r, std::string_view style) {
  shapes_.push_back({Shape::Kind::kCircle, {{cx, cy}, {r, 0}}, std::string(style), "", "", 0.0});
  body_ += "<circle cx=\"" + Num(cx) + "\" cy=\"" + Num(cy) + "\" r=\"" + Num(r) + "\" " +
           std::string(style) + "/>\n";
}

namespace {
std::string PointList(const std::vector<Svg::Point>& points) {
  std::string s;
  for (const auto& p : points) {
    if (!s.empty()) s += ' ';
    s += Num(p.x) + "," + Num(p.y);
  }
  return s;
}
}  // namespace

void Svg::Polyline(const std::vector<Point>& points, std::string_view style) {
  shapes_.push_back({Shape::Kind::kPolyline, points, std::string(style), "", "", 0.0});
  body_ += "<polyline points=\"" + PointList(points) + "\" " + std::string(style) + "/>\n";
}

void Svg::Polygon(const std::vector<Point>& points, std::string_view style) {
  shapes_.push_back({Shape::Kind::kPolygon, points, std::string(style), "", "", 0.0});
  body_ += "<polygon points=\"" + PointList(points) + "\" " + std::string(style) + "/>\n";
}

void Svg::Text(double x, double y, std::string_view text, std::string_view style,
               std::string_view anchor, double rotate) {
  shapes_.push_back({Shape::Kind::kText, {{x, y}}, std::string(style), std::string(text), std::string(anchor),
                     rotate});
  body_ += "<text x=\"" + Num(x) + "\" y=\"" + Num(y) + "\" text-anchor=\"" + std::string(anchor) +
           "\"";
  if (rotate != 0.0) {
    body_ += " transform=\"rotate(" + Num(rotate) + " " + Num(x) + " " + Num(y) + ")\"";
  }
  // Appended piece by piece: `"literal" + std::string&&` trips GCC 12's -Wrestrict false
  // positive at -O3.
  if (!style.empty()) body_.append(" ").append(style);
  body_.append(">").append(XmlEscape(text)).append("</text>\n");
}

void Svg::Raw(std::string_view markup) { body_ += markup; }

void Svg::BeginGroup(std::string_view attributes) {
  body_ += "<g " + std::string(attributes) + ">\n";
}

void Svg::EndGroup() { body_ += "</g>\n"; }

std::string Svg::Finish(std::string_view extra_root_attributes) const {
  std::string out = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + Num(width_) + unit_ +
                    "\" height=\"" + Num(height_) + unit_ + "\" viewBox=\"0 0 " + Num(width_) + " " +
                    Num(height_) + "\" font-family=\"sans-serif\" font-size=\"12\"";
  if (!extra_root_attributes.empty()) out.append(" ").append(extra_root_attributes);
  out.append(">\n").append(body_).append("</svg>\n");
  return out;
}

std::vector<double> NiceTicks(double lo, double hi, int target) {
  std::vector<double> ticks;
  if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi)) {
    ticks.push_back(lo);
    return ticks;
  }
  const double raw = (hi - lo) / std::max(1, target);
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double step = magnitude;
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    step = m * magnitude;
    if (step >= raw) break;
  }
  const double first = std::ceil(lo / step - 1e-9) * step;
  for (double v = first; v <= hi + step * 1e-9; v += step) {
    ticks.push_back(std::abs(v) < step * 1e-9 ? 0.0 : v);
  }
  return ticks;
}

}  // namespace shepherd::experiment
