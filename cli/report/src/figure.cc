#include "shepherd/report/figure.h"

#include <cairo-pdf.h>
#include <cairo.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <vector>

#include "absl/strings/str_cat.h"

namespace shepherd::experiment {
namespace {

// The drawing's style attributes (name="value" pairs as the plots write them).
std::map<std::string, std::string> Attributes(std::string_view style) {
  std::map<std::string, std::string> out;
  size_t i = 0;
  while (i < style.size()) {
    while (i < style.size() && style[i] == ' ') ++i;
    const size_t eq = style.find("=\"", i);
    if (eq == std::string_view::npos) break;
    const size_t end = style.find('"', eq + 2);
    if (end == std::string_view::npos) break;
    out[std::string(style.substr(i, eq - i))] = std::string(style.substr(eq + 2, end - eq - 2));
    i = end + 1;
  }
  return out;
}

struct Rgb {
  double r = 0, g = 0, b = 0;
};
// "#rrggbb"; false for "none" (or anything else).
bool ParseColor(const std::string& text, Rgb& c) {
  if (text.size() != 7 || text[0] != '#') return false;
  const long v = std::strtol(text.c_str() + 1, nullptr, 16);
  c = {((v >> 16) & 0xff) / 255.0, ((v >> 8) & 0xff) / 255.0, (v & 0xff) / 255.0};
  return true;
}

double Number(const std::map<std::string, std::string>& a, const char* name, double otherwise) {
  auto it = a.find(name);
  return it == a.end() ? otherwise : std::strtod(it->second.c_str(), nullptr);
}

// SVG's painting of one shape (its path already set): fill (default black where `fills`), then
// stroke (default none).
void Paint(cairo_t* cr, const std::map<std::string, std::string>& a, bool fills) {
  Rgb c;
  auto fill = a.find("fill");
  const bool has_fill = fill == a.end() ? fills : ParseColor(fill->second, c);
  if (fill == a.end()) c = {};
  auto stroke = a.find("stroke");
  Rgb s;
  const bool has_stroke = stroke != a.end() && ParseColor(stroke->second, s);
  if (has_fill && fills) {
    cairo_set_source_rgba(cr, c.r, c.g, c.b, Number(a, "fill-opacity", 1));
    has_stroke ? cairo_fill_preserve(cr) : cairo_fill(cr);
  }
  if (has_stroke) {
    cairo_set_source_rgba(cr, s.r, s.g, s.b, Number(a, "stroke-opacity", 1));
    cairo_set_line_width(cr, Number(a, "stroke-width", 1));
    std::vector<double> dashes;
    if (auto d = a.find("stroke-dasharray"); d != a.end()) {
      const char* p = d->second.c_str();
      char* end = nullptr;
      for (double v = std::strtod(p, &end); end != p; v = std::strtod(p, &end)) {
        dashes.push_back(v);
        p = end;
        while (*p == ' ' || *p == ',') ++p;
      }
    }
    cairo_set_dash(cr, dashes.data(), static_cast<int>(dashes.size()), 0);
    cairo_stroke(cr);
  }
  cairo_new_path(cr);
}

void DrawText(cairo_t* cr, const Svg::Shape& t, const std::map<std::string, std::string>& a) {
  auto family = a.find("font-family");
  auto weight = a.find("font-weight");
  cairo_select_font_face(cr, family != a.end() && family->second == "monospace" ? "monospace" : "sans-serif",
                         CAIRO_FONT_SLANT_NORMAL,
                         weight != a.end() && weight->second == "bold" ? CAIRO_FONT_WEIGHT_BOLD
                                                                        : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, Number(a, "font-size", 12));
  cairo_text_extents_t e;
  cairo_text_extents(cr, t.text.c_str(), &e);
  double dx = 0;
  if (t.anchor == "middle") dx = -e.x_advance / 2;
  if (t.anchor == "end") dx = -e.x_advance;
  Rgb c;
  auto fill = a.find("fill");
  if (fill == a.end() || !ParseColor(fill->second, c)) c = {};
  cairo_save(cr);
  cairo_translate(cr, t.points[0].x, t.points[0].y);
  cairo_rotate(cr, t.rotate * M_PI / 180);
  cairo_move_to(cr, dx, 0);
  cairo_set_source_rgb(cr, c.r, c.g, c.b);
  cairo_show_text(cr, t.text.c_str());
  cairo_new_path(cr);
  cairo_restore(cr);
}

void Draw(const Svg& drawing, cairo_t* cr) {
  for (const Svg::Shape& s : drawing.shapes()) {
    const auto a = Attributes(s.style);
    const auto& p = s.points;
    switch (s.kind) {
      case Svg::Shape::Kind::kRect:
        cairo_rectangle(cr, p[0].x, p[0].y, p[1].x, p[1].y);
        Paint(cr, a, true);
        break;
      case Svg::Shape::Kind::kLine:
        cairo_move_to(cr, p[0].x, p[0].y);
        cairo_line_to(cr, p[1].x, p[1].y);
        Paint(cr, a, false);
        break;
      case Svg::Shape::Kind::kCircle:
        cairo_new_sub_path(cr);
        cairo_arc(cr, p[0].x, p[0].y, p[1].x, 0, 2 * M_PI);
        Paint(cr, a, true);
        break;
      case Svg::Shape::Kind::kPolyline:
      case Svg::Shape::Kind::kPolygon:
        for (size_t i = 0; i < p.size(); ++i) {
          i == 0 ? cairo_move_to(cr, p[i].x, p[i].y) : cairo_line_to(cr, p[i].x, p[i].y);
        }
        if (s.kind == Svg::Shape::Kind::kPolygon) cairo_close_path(cr);
        Paint(cr, a, true);
        break;
      case Svg::Shape::Kind::kText:
        DrawText(cr, s, a);
        break;
    }
  }
}

absl::Status CairoError(cairo_status_t status, const std::string& path) {
  return absl::InternalError(absl::StrCat("cannot write ", path, ": ", cairo_status_to_string(status)));
}

}  // namespace

absl::Status RenderFigure(const Svg& drawing, std::string_view format, const std::string& path) {
  if (!(drawing.width() > 0 && drawing.height() > 0)) {
    return absl::InvalidArgumentError(absl::StrCat("cannot write ", path, ": the figure is empty"));
  }
  cairo_surface_t* surface = nullptr;
  double scale = 1;
  if (format == "pdf") {
    surface = cairo_pdf_surface_create(path.c_str(), drawing.width(), drawing.height());
    // No creation date: the same results folder gives the same PDF, byte for byte.
    cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_CREATE_DATE, "");
  } else if (format == "png") {
    scale = kPngDpi / 72;
    surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, static_cast<int>(std::ceil(drawing.width() * scale)),
                                         static_cast<int>(std::ceil(drawing.height() * scale)));
  } else {
    return absl::InvalidArgumentError(absl::StrCat("unknown figure format '", std::string(format), "'"));
  }
  cairo_t* cr = cairo_create(surface);
  cairo_scale(cr, scale, scale);
  cairo_set_source_rgb(cr, 1, 1, 1);  // PNG: white under the figure (it has no alpha)
  cairo_paint(cr);
  Draw(drawing, cr);
  cairo_show_page(cr);
  cairo_status_t status = cairo_status(cr);
  cairo_destroy(cr);
  if (status == CAIRO_STATUS_SUCCESS && format == "png") status = cairo_surface_write_to_png(surface, path.c_str());
  cairo_surface_finish(surface);
  if (status == CAIRO_STATUS_SUCCESS) status = cairo_surface_status(surface);
  cairo_surface_destroy(surface);
  if (status != CAIRO_STATUS_SUCCESS) return CairoError(status, path);
  return absl::OkStatus();
}

absl::Status WriteFigureFiles(const Figure& figure, const std::string& dir) {
  const std::filesystem::path base = std::filesystem::path(dir) / figure.name;
  for (const auto& [ext, text] : {std::pair<const char*, std::string>{".svg", figure.SvgText()},
                                  std::pair<const char*, std::string>{".csv", figure.csv}}) {
    const std::string path = base.string() + ext;
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << text;
    out.close();
    if (!out) return absl::InternalError(absl::StrCat("cannot write ", path));
  }
  for (const char* format : {"pdf", "png"}) {
    if (absl::Status s = RenderFigure(figure.drawing, format, base.string() + "." + format); !s.ok()) return s;
  }
  return absl::OkStatus();
}

}  // namespace shepherd::experiment
