// A tiny SVG writer for the report's figures and the replay's stills: numbers printed with a
// fixed, locale-free format, text escaped, elements appended in order. Output is well-formed
// XML (the tests parse it as such). Not thread-safe; one figure per object.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace shepherd::experiment {

// Escapes &, <, >, " and ' for XML text and attribute values.
std::string XmlEscape(std::string_view text);

// `value` with at most `decimals` decimals, trailing zeros removed ("-0" printed as "0").
std::string Num(double value, int decimals = 2);

class Svg {
 public:
  // A figure of width x height user units (pixels), origin at the top left.
  Svg(double width, double height);

  double width() const { return width_; }
  double height() const { return height_; }

  // `style` is raw attribute text, e.g. R"(fill="#fff" stroke="#000")".
  void Rect(double x, double y, double w, double h, std::string_view style);
  void Line(double x1, double y1, double x2, double y2, std::string_view style);
  void Circle(double cx, double cy, double r, std::string_view style);
  struct Point {
    double x, y;
  };
  void Polyline(const std::vector<Point>& points, std::string_view style);
  void Polygon(const std::vector<Point>& points, std::string_view style);
  // anchor: "start", "middle" or "end"; rotate in degrees about (x, y).
  void Text(double x, double y, std::string_view text, std::string_view style = "",
            std::string_view anchor = "start", double rotate = 0.0);
  // Raw, already well-formed SVG markup (e.g. a <g> of another figure).
  void Raw(std::string_view markup);
  // Groups: everything between Begin and End goes into <g attributes>.
  void BeginGroup(std::string_view attributes);
  void EndGroup();

  // The complete <svg> element (with xmlns), ready for a file or to inline in HTML.
  std::string Finish(std::string_view extra_root_attributes = "") const;

 private:
  double width_, height_;
  std::string body_;
};

// Picks about `target` round tick values covering [lo, hi] (1, 2, 5 x 10^k steps).
std::vector<double> NiceTicks(double lo, double hi, int target = 5);

}  // namespace shepherd::experiment
