// The three subcommands through the real `shepherd` binary: they work, and bad input gets one
// clear line on stderr and a non-zero exit.
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <unistd.h>
#include <filesystem>
#include <string>

#include "gtest/gtest.h"
#include "test_util.h"

namespace shepherd::experiment {
namespace {

struct CliRun {
  int code = -1;
  std::string out, err;
};

CliRun Shepherd(const std::string& args) {
  const char* bin = std::getenv("SHEPHERD_BINARY_DIR");
  static const std::filesystem::path dir = test_support::UniqueTempDir("cli");
  const std::string command = std::string(bin) + "/cli/shepherd " + args + " > " + (dir / "out").string() +
                              " 2> " + (dir / "err").string();
  const int status = std::system(command.c_str());
  CliRun r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = testing::ReadFile(dir / "out");
  r.err = testing::ReadFile(dir / "err");
  return r;
}

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    // ctest sets SHEPHERD_BINARY_DIR and builds shepherd first (a dependency of this test).
    const char* bin = std::getenv("SHEPHERD_BINARY_DIR");
    ASSERT_NE(bin, nullptr) << "SHEPHERD_BINARY_DIR is not set (run through ctest)";
    ASSERT_TRUE(std::filesystem::exists(std::string(bin) + "/cli/shepherd"))
        << "no shepherd binary in " << bin;
  }
};

TEST_F(Cli, ReportPrintsTheSummaryAndWritesThePage) {
  const auto out = testing::TempFolder("cli-report");
  const CliRun r = Shepherd("report " + testing::SourceDir() + "/tests/experiment/data/small --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("Friedman test across 3 scenarios"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(out / "report.html"));
  const CliRun missing = Shepherd("report /nonexistent");
  EXPECT_NE(missing.code, 0);
  EXPECT_EQ(std::count(missing.err.begin(), missing.err.end(), '\n'), 1) << missing.err;
  EXPECT_NE(missing.err.find("/nonexistent"), std::string::npos);
}

TEST_F(Cli, ReplayWritesHtmlAndSvgAndNamesBadInput) {
  const auto out = testing::TempFolder("cli-replay");
  const CliRun html = Shepherd("replay --scenario dispersion-c2 --shepherd rwalk --seed 3 --out " +
                            (out / "r.html").string());
  ASSERT_EQ(html.code, 0) << html.err;
  EXPECT_NE(testing::ReadFile(out / "r.html").find("<svg"), std::string::npos);
  const CliRun svg = Shepherd("replay --scenario dispersion-c2 --shepherd manual --seed 3 --out " +
                           (out / "r.svg").string());
  ASSERT_EQ(svg.code, 0) << svg.err;
  const CliRun bad_out = Shepherd("replay --scenario dispersion-c2 --out " + (out / "r.png").string());
  EXPECT_NE(bad_out.code, 0);
  EXPECT_NE(bad_out.err.find("--out"), std::string::npos);
  const CliRun bad_fsm = Shepherd("replay --scenario herding-c1 --shepherd '--nstates 7' --out " +
                               (out / "r.svg").string());
  EXPECT_NE(bad_fsm.code, 0);
  EXPECT_NE(bad_fsm.err.find("--nstates"), std::string::npos);
  EXPECT_EQ(std::count(bad_fsm.err.begin(), bad_fsm.err.end(), '\n'), 1) << bad_fsm.err;
}

TEST_F(Cli, ExperimentNamesABadFile) {
  const auto dir = testing::TempFolder("cli-experiment");
  std::ofstream(dir / "bad.txtpb") << "runs: 3\nmethods: [\"human\"]\n";
  const CliRun r = Shepherd("experiment " + (dir / "bad.txtpb").string() + " --out " + (dir / "out").string());
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.err.find("bad.txtpb: methods:"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1);
}

TEST_F(Cli, ATinySweepThroughTheBinaryAndItsReport) {
  // One scenario, both automatic methods at budgets 60 and 120, 2 runs, 2 assessments a design.
  const auto dir = testing::TempFolder("cli-sweep");
  std::ofstream(dir / "sweep.txtpb") << R"(name: "tiny-sweep"
seed: 3
scenarios: ["dispersion-c1"]
runs: 2
budgets: [60, 120]
assessments_per_design: 2
frace { iterations: 1 }
evolution { population: 6 elites: 2 seeds_per_generation: 2 }
simulation { control_steps: 200 }
)";
  const std::string run = "experiment " + (dir / "sweep.txtpb").string() + " --local --threads 2 --out " +
                          (dir / "out").string();
  const CliRun first = Shepherd(run);
  ASSERT_EQ(first.code, 0) << first.err;
  const std::string assessment = testing::ReadFile(dir / "out" / "assessment.csv");
  EXPECT_EQ(assessment.rfind("method,scenario,budget,run,assessment,seed,score,cost\n", 0), 0u);
  // 2 runs x (2 automatic methods x 2 budgets + manual + rwalk) x 2 assessments, and a header.
  EXPECT_EQ(std::count(assessment.begin(), assessment.end(), '\n'), 1 + 2 * 6 * 2);
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "designs" / "pistacchio-dispersion-c1-b120-2.fsm"));
  // Running it again finds everything done and changes nothing.
  const CliRun again = Shepherd(run);
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_NE(again.out.find("12 runs planned, 12 already done"), std::string::npos) << again.out;
  EXPECT_EQ(testing::ReadFile(dir / "out" / "assessment.csv"), assessment);

  const CliRun report = Shepherd("report " + (dir / "out").string());
  ASSERT_EQ(report.code, 0) << report.err;
  EXPECT_NE(report.out.find("Budget sweep"), std::string::npos) << report.out;
  EXPECT_NE(report.out.find("Smallest budget at which the median beats Manual's"), std::string::npos);
  EXPECT_NE(report.out.find("budget sweep: sweep-SCENARIO.{svg,pdf,png,csv}, sweep.csv"), std::string::npos)
      << report.out;
  for (const char* ext : {".svg", ".pdf", ".png", ".csv"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / "out" / "report" / (std::string("sweep-dispersion-c1") + ext))) << ext;
  }
  const std::string html = testing::ReadFile(dir / "out" / "report" / "report.html");
  EXPECT_NE(html.find("id=\"sweep-dispersion-c1\""), std::string::npos);
  const std::string csv = testing::ReadFile(dir / "out" / "report" / "sweep.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 2 + 4);  // header, 2 bands, 2 x 2 points

  std::ofstream(dir / "bad.txtpb") << "budgets: [4000, 1000]\n";
  const CliRun bad = Shepherd("experiment " + (dir / "bad.txtpb").string() + " --out " + (dir / "bad").string());
  EXPECT_NE(bad.code, 0);
  EXPECT_NE(bad.err.find("bad.txtpb: budgets must be strictly increasing: 1000 follows 4000"), std::string::npos)
      << bad.err;
  EXPECT_EQ(std::count(bad.err.begin(), bad.err.end(), '\n'), 1);
}

}  // namespace
}  // namespace shepherd::experiment
