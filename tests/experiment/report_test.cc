// `shepherd report`'s library on a fixed small results folder (data/small: the quick preset's
// CSVs): every file is written, parses as XML, and holds the expected elements.
#include <numeric>

#include "gtest/gtest.h"
#include "shepherd/report/report.h"
#include "shepherd/report/results.h"
#include "test_util.h"
#include "xml_check.h"

namespace shepherd::experiment {
namespace {

using testing::ParseXml;
using testing::ReadFile;

const std::string kData = testing::SourceDir() + "/tests/experiment/data/small";

TEST(Report, ReadsTheFixedFolder) {
  auto t = ReadResults(kData, true);
  ASSERT_TRUE(t.ok()) << t.status();
  EXPECT_EQ(t->assessments.size(), 24u);
  EXPECT_EQ(t->designs.size(), 24u);
  EXPECT_GT(t->evaluations.size(), 1000u);
}

TEST(Report, WritesValidFiguresWithTheExpectedElements) {
  const auto out = testing::TempFolder("report");
  auto summary = WriteReport(kData, out.string());
  ASSERT_TRUE(summary.ok()) << summary.status();

  const auto box = ParseXml(ReadFile(out / "boxplots.svg"));
  ASSERT_EQ(box.error, "");
  EXPECT_EQ(box.Count("svg"), 1);
  EXPECT_EQ(box.CountWith("g", "class", "cell"), 9);        // the 3 x 3 grid
  EXPECT_EQ(box.CountWith("g", "class", "box"), 12);        // 3 scenarios run x 4 methods
  EXPECT_EQ(box.CountWith("g", "data-n", "2"), 12);         // 2 assessments each
  for (const char* m : {"rwalk", "manual", "evocmy", "pistacchio"}) {
    EXPECT_EQ(box.CountWith("g", "data-method", m), 3) << m;
  }
  int not_run = 0;
  for (const auto& e : box.elements) not_run += e.name == "text" && e.text == "not run";
  EXPECT_EQ(not_run, 6);

  const auto friedman = ParseXml(ReadFile(out / "friedman.svg"));
  ASSERT_EQ(friedman.error, "");
  double rank_total = 0;
  int ranks = 0;
  for (const auto& e : friedman.elements) {
    if (e.name == "g" && e.attributes.count("data-rank-sum")) {
      rank_total += std::stod(e.attributes.at("data-rank-sum"));
      ++ranks;
    }
  }
  EXPECT_EQ(ranks, 4);
  EXPECT_DOUBLE_EQ(rank_total, 3 * (4 * 5 / 2.0));  // 3 blocks x (1 + 2 + 3 + 4)

  const auto convergence = ParseXml(ReadFile(out / "convergence.svg"));
  ASSERT_EQ(convergence.error, "");
  EXPECT_EQ(convergence.CountWith("polyline", "class", "curve"), 12);  // 2 methods x 3 x 2 runs

  const auto html = ParseXml(ReadFile(out / "report.html"));
  ASSERT_EQ(html.error, "");
  EXPECT_NE(html.FindById("boxplots"), nullptr);
  EXPECT_NE(html.FindById("friedman"), nullptr);
  EXPECT_NE(html.FindById("convergence"), nullptr);
  EXPECT_NE(html.FindById("summary-table"), nullptr);
  EXPECT_EQ(html.Count("tr"), 13);  // header + 12 rows
  // Manual is among the methods: the page says it is not the paper's C-Human.
  const auto* manual_note = html.FindById("manual-note");
  EXPECT_NE(manual_note, nullptr);
  const std::string page = ReadFile(out / "report.html");
  EXPECT_EQ(page.find("http://"), page.find("http://www.w3.org/2000/svg"))  // no network use
      << "the page refers to another address";
  EXPECT_EQ(page.find("https://"), std::string::npos);
  EXPECT_NE(page.find("never saw the sheep"), std::string::npos);

  const std::string text = ReadFile(out / "summary.txt");
  EXPECT_EQ(text, *summary);
  for (const char* s : {"Friedman test across 3 scenarios", "R-Walk", "Manual", "EvoCMY", "Pistacchio",
                        "herding-c3", "rank sum"}) {
    EXPECT_NE(text.find(s), std::string::npos) << s;
  }
}

// Herding's axis counts sheep: integer ticks over 0..10; with n = 2 the notches reach beyond
// the hinges and are drawn clipped, with a note (R warns there).
TEST(Report, BoxplotAxesCountSheepAndSmallNotchesAreClipped) {
  const auto out = testing::TempFolder("report-ticks");
  ASSERT_TRUE(WriteReport(kData, out.string()).ok());
  const auto box = ParseXml(ReadFile(out / "boxplots.svg"));
  ASSERT_EQ(box.error, "");
  std::vector<std::string> ticks;
  bool in_cell = false;
  for (const auto& e : box.elements) {
    if (e.name == "g" && e.attributes.count("data-scenario")) in_cell = e.attributes.at("data-scenario") == "herding-c3";
    if (in_cell && e.name == "text" && e.attributes.count("text-anchor") &&
        e.attributes.at("text-anchor") == "end") {
      ticks.push_back(e.text);
    }
  }
  EXPECT_EQ(ticks, (std::vector<std::string>{"0", "2", "4", "6", "8", "10"}));
  int notes = 0;
  for (const auto& e : box.elements) {
    if (e.name == "text" && e.attributes.count("class") && e.attributes.at("class") == "notch-note") {
      ++notes;
      EXPECT_NE(e.text.find("clipped to them"), std::string::npos) << e.text;
      EXPECT_NE(e.text.find(", n = 2)"), std::string::npos) << e.text;
    }
  }
  EXPECT_EQ(notes, 1);
}

TEST(Report, BadFolderIsNamed) {
  auto missing = WriteReport("/nonexistent/results", testing::TempFolder("report").string());
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(std::string(missing.status().message()).find("/nonexistent/results"), std::string::npos);
  const auto dir = testing::TempFolder("report-bad");
  for (const char* name : {"evaluations.csv", "designs.csv"}) {
    std::ofstream(dir / name) << ReadFile(std::filesystem::path(kData) / name);
  }
  std::ofstream(dir / "assessment.csv") << kAssessmentHeader << "\nrwalk,herding-c1,1,5,ten,10\n";
  auto bad = WriteReport(dir.string(), (dir / "out").string());
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(std::string(bad.status().message()).find("assessment.csv:2: score 'ten'"), std::string::npos)
      << bad.status();
}

TEST(Results, RowsRoundTripExactly) {
  DesignRow d{"pistacchio", "herding-c1", 3, 123, 456, 1000, 998, 0.1 + 0.2,
              "designs/pistacchio-herding-c1-3.fsm", "--nstates 1 --s0 0 --rwm0 5 --cle0 0"};
  auto fields = SplitCsvLine(FormatRow(d));
  ASSERT_TRUE(fields.ok());
  ASSERT_EQ(fields->size(), 10u);
  EXPECT_EQ(std::stod((*fields)[7]), 0.1 + 0.2);
  EXPECT_EQ((*fields)[9], d.design);
  EXPECT_EQ(CsvField("a,\"b\""), "\"a,\"\"b\"\"\"");
  auto back = SplitCsvLine(CsvField("a,\"b\""));
  ASSERT_TRUE(back.ok());
  EXPECT_EQ((*back)[0], "a,\"b\"");
}

}  // namespace
}  // namespace shepherd::experiment
