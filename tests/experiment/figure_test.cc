// The report's figures for print: beside every SVG a PDF and a PNG of the same drawing at the
// stated physical width (3.5 in or 7.16 in; PNG at 300 dpi), no text under 7 pt, and the
// figure's data as a tidy CSV. Drawn from the fixed results folder data/small.
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <tuple>

#include "gtest/gtest.h"
#include "shepherd/report/figure.h"
#include "shepherd/report/report.h"
#include "test_util.h"
#include "xml_check.h"

namespace shepherd::experiment {
namespace {

using testing::ParseXml;
using testing::ReadFile;

const std::string kData = testing::SourceDir() + "/tests/experiment/data/small";

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  size_t start = 0;
  while (start < text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    lines.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  return lines;
}

struct Png {
  int width = 0, height = 0;
  int white = 0, empty_cell_grey = 0, total = 0;
};
Png ReadPng(const std::filesystem::path& path) {
  Png png;
  cairo_surface_t* s = cairo_image_surface_create_from_png(path.c_str());
  if (cairo_surface_status(s) == CAIRO_STATUS_SUCCESS) {
    png.width = cairo_image_surface_get_width(s);
    png.height = cairo_image_surface_get_height(s);
    const int stride = cairo_image_surface_get_stride(s);
    const unsigned char* data = cairo_image_surface_get_data(s);
    for (int y = 0; y < png.height; ++y) {
      const auto* row = reinterpret_cast<const std::uint32_t*>(data + y * stride);
      for (int x = 0; x < png.width; ++x) {
        const std::uint32_t rgb = row[x] & 0xffffff;
        png.white += rgb == 0xffffff;
        png.empty_cell_grey += rgb == 0xf6f6f6;
        ++png.total;
      }
    }
  }
  cairo_surface_destroy(s);
  return png;
}

TEST(Figures, EverySvgHasAPdfAPngAndACsvAtItsStatedWidth) {
  const auto out = testing::TempFolder("figures");
  ASSERT_TRUE(WriteReport(kData, out.string()).ok());
  const std::vector<std::pair<std::string, double>> figures{
      {"boxplots", kTwoColumnsPt}, {"friedman", kOneColumnPt}, {"convergence", kTwoColumnsPt}};
  int svgs = 0;
  for (const auto& entry : std::filesystem::directory_iterator(out)) svgs += entry.path().extension() == ".svg";
  EXPECT_EQ(svgs, 3);
  for (const auto& [name, width_pt] : figures) {
    SCOPED_TRACE(name);
    const auto svg = ParseXml(ReadFile(out / (name + ".svg")));
    ASSERT_EQ(svg.error, "");
    const auto& root = svg.elements.at(0);
    ASSERT_EQ(root.name, "svg");
    EXPECT_EQ(root.attributes.at("width"), Num(width_pt) + "pt");
    const double height_pt = std::stod(root.attributes.at("height"));
    // No text under 7 pt (user units are points).
    int texts = 0;
    for (const auto& e : svg.elements) {
      if (e.name != "text") continue;
      ++texts;
      ASSERT_TRUE(e.attributes.count("font-size")) << e.text;
      EXPECT_GE(std::stod(e.attributes.at("font-size")), 7.0) << e.text;
    }
    EXPECT_GT(texts, 5);

    // The PDF: one page of the stated size.
    const std::string pdf = ReadFile(out / (name + ".pdf"));
    EXPECT_EQ(pdf.rfind("%PDF-", 0), 0u);
    EXPECT_NE(pdf.find("/MediaBox [ 0 0 " + Num(width_pt) + " " + Num(height_pt) + " ]"), std::string::npos);
    EXPECT_NE(pdf.find("DejaVuSans"), std::string::npos);  // the text is text, with its font embedded

    // The PNG: 300 dpi of the same size, mostly white paper with the drawing on it.
    const Png png = ReadPng(out / (name + ".png"));
    EXPECT_EQ(png.width, static_cast<int>(std::ceil(width_pt * 300 / 72)));
    EXPECT_EQ(png.height, static_cast<int>(std::ceil(height_pt * 300 / 72)));
    EXPECT_GT(png.white, png.total / 3);
    EXPECT_LT(png.white, png.total - png.total / 50);  // at least 2% ink
    if (name == "boxplots") {
      EXPECT_GT(png.empty_cell_grey, png.total / 10);  // the 6 "not run" cells
    }
  }

  // The CSVs: tidy, one row an observation (box-plots), a method (Friedman), a point (curves).
  const auto box = Lines(ReadFile(out / "boxplots.csv"));
  ASSERT_FALSE(box.empty());
  EXPECT_EQ(box[0], "scenario,method,run,seed,score");
  EXPECT_EQ(box.size(), 1u + 24u);  // the folder's 24 assessments
  const auto friedman = Lines(ReadFile(out / "friedman.csv"));
  ASSERT_EQ(friedman.size(), 1u + 4u);
  EXPECT_EQ(friedman[0], "method,rank_sum,interval_low,interval_high");
  double rank_total = 0;
  for (size_t i = 1; i < friedman.size(); ++i) {
    const size_t a = friedman[i].find(','), b = friedman[i].find(',', a + 1);
    rank_total += std::stod(friedman[i].substr(a + 1, b - a - 1));
  }
  EXPECT_DOUBLE_EQ(rank_total, 3 * (4 * 5 / 2.0));
  const auto curves = Lines(ReadFile(out / "convergence.csv"));
  ASSERT_GT(curves.size(), 12u);
  EXPECT_EQ(curves[0], "scenario,method,run,simulations,best_cost");
  std::set<std::tuple<std::string, std::string, std::string>> runs;
  for (size_t i = 1; i < curves.size(); ++i) {
    const auto& l = curves[i];
    const size_t a = l.find(','), b = l.find(',', a + 1), c = l.find(',', b + 1);
    runs.insert({l.substr(0, a), l.substr(a + 1, b - a - 1), l.substr(b + 1, c - b - 1)});
  }
  EXPECT_EQ(runs.size(), 12u);  // the 12 curves of convergence.svg
  const auto conv_svg = ParseXml(ReadFile(out / "convergence.svg"));
  EXPECT_EQ(conv_svg.CountWith("polyline", "class", "curve"), 12);
}

TEST(Figures, TheBoxPlotsSayNAndTheAxesHaveTitles) {
  const Report r = BuildReport(*ReadResults(kData, true), 0.95, "t");
  const auto box = ParseXml(r.boxplots_svg);
  int n_labels = 0;
  for (const auto& e : box.elements) n_labels += e.name == "text" && e.text == "n = 2";
  EXPECT_EQ(n_labels, 12);  // one under each box
  const auto conv = ParseXml(r.convergence_svg);
  int x_titles = 0, y_titles = 0;
  for (const auto& e : conv.elements) {
    x_titles += e.name == "text" && e.text == "simulations used";
    y_titles += e.name == "text" && e.text.rfind("best ", 0) == 0;
  }
  EXPECT_EQ(x_titles, 3);   // under each cell that has curves
  EXPECT_GE(y_titles, 3);   // each row's measure (wrapped over lines)
}

// No date or other run-dependent byte in any file: a report can be rebuilt and compared.
TEST(Figures, TheSameFolderGivesTheSameFilesByteForByte) {
  const auto a = testing::TempFolder("figures-a"), b = testing::TempFolder("figures-b");
  ASSERT_TRUE(WriteReport(kData, a.string()).ok());
  ASSERT_TRUE(WriteReport(kData, b.string()).ok());
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(a)) {
    ++files;
    EXPECT_EQ(ReadFile(entry.path()), ReadFile(b / entry.path().filename())) << entry.path().filename();
  }
  EXPECT_EQ(files, 3 * 4 + 2);  // 3 figures x (svg, pdf, png, csv), report.html, summary.txt
}

TEST(Figures, AnEmptyDrawingOrAnUnwritablePathIsAnError) {
  EXPECT_FALSE(RenderFigure(Svg(0, 0, "pt"), "pdf", "/tmp/never.pdf").ok());
  Svg svg(10, 10, "pt");
  svg.Rect(0, 0, 10, 10, "fill=\"#000000\"");
  const auto bad = RenderFigure(svg, "png", "/nonexistent/folder/f.png");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(std::string(bad.message()).find("/nonexistent/folder/f.png"), std::string::npos);
  EXPECT_FALSE(RenderFigure(svg, "gif", "/tmp/f.gif").ok());
}

}  // namespace
}  // namespace shepherd::experiment
