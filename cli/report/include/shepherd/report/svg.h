// A tiny SVG writer for the report's figures and the replay's stills: numbers printed with a
// fixed, locale-free format, text escaped, elements appended in order. Output is well-formed
// XML (the tests parse it as such). Every shape is also kept as a Shape, so that one drawing
// can be rendered again elsewhere (figure.h: PDF and PNG through cairo). Not thread-safe; one
// figure per object.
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
  // A figure of width x height user units, origin at the top left. `unit` is the physical size
  // of a user unit in the root's width and height ("pt": a figure for print, 1/72 in); empty:
  // pixels.
  Svg(double width, double height, std::string_view unit = "");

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

  // The shapes drawn so far, in order (groups and Raw markup are not shapes).
  struct Shape {
    enum class Kind { kRect, kLine, kCircle, kPolyline, kPolygon, kText };
    Kind kind;
    std::vector<Point> points;  // rect: corner and (w, h); line: ends; circle: centre and (r, 0)
    std::string style;          // the attribute text given
    std::string text, anchor;   // text only
    double rotate = 0.0;        // text only
  };
  const std::vector<Shape>& shapes() const { return shapes_; }

 private:
  double width_, height_;
  std::string unit_;
  std::string body_;
  std::vector<Shape> shapes_;
};

// Picks about `target` round tick values covering [lo, hi] (1, 2, 5 x 10^k steps).
std::vector<double> NiceTicks(double lo, double hi, int target = 5);

}  // namespace shepherd::experiment
