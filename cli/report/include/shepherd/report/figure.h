// A report figure for a paper: one drawing (an Svg in points, 1/72 in) written as SVG, PDF and
// PNG at the physical width it was laid out for, with the data it shows as a tidy CSV (one row
// an observation or a plotted point). PDF and PNG are rendered by cairo from the drawing's
// shapes, so the three files show the same figure.
#pragma once

#include <string>
#include <string_view>

#include "absl/status/status.h"
#include "shepherd/report/svg.h"

namespace shepherd::experiment {

// IEEE column widths, in points.
inline constexpr double kOneColumnPt = 3.5 * 72;     // 3.5 in
inline constexpr double kTwoColumnsPt = 7.16 * 72;   // 7.16 in
// The smallest text a figure uses, in points; every font size of a figure is at least this.
inline constexpr double kMinFontPt = 7;
// The PNG's resolution.
inline constexpr double kPngDpi = 300;

struct Figure {
  std::string name;             // file stem: boxplots, friedman, convergence, sweep-SCENARIO
  Svg drawing{0, 0, "pt"};
  std::string root_attributes;  // of the SVG root (its id, class), for the tests and the page
  std::string csv;              // the figure's data, tidy, with a header line

  std::string SvgText() const { return drawing.Finish(root_attributes); }
};

// Writes DIR/NAME.svg, NAME.pdf, NAME.png and NAME.csv.
absl::Status WriteFigureFiles(const Figure& figure, const std::string& dir);

// The drawing rendered by cairo: "pdf" or "png" bytes (tests look inside them).
absl::Status RenderFigure(const Svg& drawing, std::string_view format, const std::string& path);

}  // namespace shepherd::experiment
