// Scenario files through the real binaries: the nine shipped files simulate exactly as their
// names do, and a job whose scenario is a file of neither the nine (20 sheep in a hexagon, two
// black pens) runs through `shepherd run` (a master and workers, the scenario sent with the work)
// to the design `shepherd design` makes of it in-process.
#include <filesystem>
#include <fstream>
#include <string>

#include "gtest/gtest.h"
#include "process.h"
#include "shepherd/common/scenario.h"

namespace shepherd::e2e {
namespace {

TEST(ScenarioE2eTest, TheNineFilesSimulateAsTheirNames) {
  for (const Scenario& s : AllScenarios()) {
    const std::string name = ScenarioName(s);
    CommandResult by_name = RunCli("simulate --scenario " + name + " --seeds 1-20 --json");
    CommandResult by_file = RunCli("simulate --scenario " + SourceDir() + "/configs/scenarios/" +
                                   name + ".txtpb --seeds 1-20 --json");
    ASSERT_EQ(by_name.exit_code, 0) << by_name.output;
    ASSERT_EQ(by_file.exit_code, 0) << by_file.output;
    EXPECT_EQ(by_name.output, by_file.output) << name;
    EXPECT_NE(by_name.output.find("\"summary\""), std::string::npos);
  }
}

// The line after `marker` in `text`, or "" if there is none.
std::string LineAfter(const std::string& text, const std::string& marker) {
  const std::size_t at = text.find(marker);
  if (at == std::string::npos) return "";
  const std::size_t start = at + marker.size();
  return text.substr(start, text.find_first_of("\n \",", start) - start);
}

constexpr char kPens[] = R"(# 20 sheep in a hexagon, two black pens; 30 s episodes.
name: "two-pens-test"
arena { regular { sides: 6 apothem: 1.1 } }
floor {
  discs { x: 0.65 y: 0.3 radius: 0.22 color: BLACK }
  discs { x: -0.65 y: -0.3 radius: 0.22 color: BLACK }
}
designed { count: 5 start { radius: 0.3 } }
others { count: 20 start { radius: 0.3 } sheep { kind: C2 halt_on: BLACK } }
objective { term: OUTSIDE_PATCHES group: "sheep" patch_color: BLACK }
control_steps: 300
)";

TEST(ScenarioE2eTest, AJobOfAScenarioFileRunsOnWorkersAsItDoesInProcess) {
  const std::filesystem::path dir = test_support::UniqueTempDir("scenario-e2e");
  std::ofstream(dir / "pens.txtpb") << kPens;
  // 1 008 simulations: the smallest budget Iterated F-race accepts on Pistacchio's space.
  std::ofstream(dir / "job.txtpb") << "name: \"pens\"\nmethod: METHOD_PISTACCHIO\n"
                                      "scenario: \"pens.txtpb\"\nbudget: 1008\nseed: 4\n";
  CommandResult run = RunCli("run " + (dir / "job.txtpb").string() + " --workers 2 --threads 1 --state-dir " +
                             (dir / "state").string() + " 2>&1");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  CommandResult design = RunCli("design --method pistacchio --scenario " + (dir / "pens.txtpb").string() +
                                " --budget 1008 --seed 4 --threads 2 --json");
  ASSERT_EQ(design.exit_code, 0) << design.output;
  const std::string served = LineAfter(run.output, "best design: ");
  ASSERT_FALSE(served.empty()) << run.output;
  EXPECT_NE(design.output.find("\"scenario\": \"two-pens-test\""), std::string::npos) << design.output;
  // The same design and the same estimated cost, to the last digit.
  const std::size_t at = run.output.find("best design: ");
  const std::string controller = run.output.substr(at + 13, run.output.find('\n', at) - at - 13);
  EXPECT_NE(design.output.find("\"controller\": \"" + controller + "\""), std::string::npos)
      << run.output << "\n" << design.output;
  EXPECT_EQ(LineAfter(run.output, "cost: "), LineAfter(design.output, "\"estimated_cost\": "))
      << run.output << "\n" << design.output;
  // The evaluations ran in the file's world: every instance is its name.
  const std::string csv = ReadAll(LineAfter(run.output, "evaluations: "));
  EXPECT_NE(csv.find(",two-pens-test,"), std::string::npos) << csv.substr(0, 300);
  EXPECT_EQ(csv.find("herding-c2"), std::string::npos);
}

TEST(ScenarioE2eTest, ABadScenarioFileIsRefusedBeforeAnythingRuns) {
  const std::filesystem::path dir = test_support::UniqueTempDir("scenario-e2e-bad");
  std::ofstream(dir / "bad.txtpb") << "name: \"bad\"\narena { regular { sides: 6 apothem: 0.3 } }\n"
                                      "designed { count: 5 start { radius: 0.3 } }\n";
  CommandResult r = RunCli("simulate --scenario " + (dir / "bad.txtpb").string() + " --seed 1");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("bad.txtpb:3:21: designed.start: the start disc of radius 0.3 m"),
            std::string::npos)
      << r.output;
  r = RunCli("simulate --scenario " + (dir / "missing.txtpb").string() + " --seed 1");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("missing.txtpb"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace shepherd::e2e
