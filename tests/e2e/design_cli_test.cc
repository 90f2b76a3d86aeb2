// `shepherd design` through the real binary: a short Pistacchio run prints its design and cost,
// --json is one object, --dot writes the design's graph; bad options give one line.
#include <fstream>
#include <sstream>

#include "gtest/gtest.h"
#include "process.h"
#include "shepherd/control/fsm_string.h"

namespace shepherd::e2e {
namespace {

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(DesignCliTest, PistacchioRunWritesItsStateMachineAsAGraph) {
  const std::string dot = (std::filesystem::temp_directory_path() /
                           ("shepherd-design-" + std::to_string(getpid()) + ".dot"))
                              .string();
  // 1 008 simulations: the smallest budget Iterated F-race accepts on the 89-parameter space.
  CommandResult r = RunCli(
      "design --method pistacchio --scenario aggregation-c1 --budget 1008 --seed 3 --threads 2 "
      "--dot " + dot + " --svg " + dot + ".svg");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string marker = "controller: ";
  const std::size_t at = r.output.find(marker);
  ASSERT_NE(at, std::string::npos) << r.output;
  const std::size_t end = r.output.find('\n', at);
  const std::string controller = r.output.substr(at + marker.size(), end - at - marker.size());
  auto fsm = control::ParseFsm(controller);
  ASSERT_TRUE(fsm.ok()) << fsm.status() << ": " << controller;
  // The file is the graph of exactly the design printed.
  EXPECT_EQ(ReadFile(dot), control::FsmToDot(*fsm, "design"));
  // --svg: the same graph drawn by Graphviz's library, one <g class="node"> per state.
  const std::string svg = ReadFile(dot + ".svg");
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  std::size_t nodes = 0;
  for (std::size_t p = 0; (p = svg.find("class=\"node\"", p)) != std::string::npos; ++p) ++nodes;
  EXPECT_EQ(nodes, fsm->states.size()) << svg;
  std::filesystem::remove(dot);
  std::filesystem::remove(dot + ".svg");
}

TEST(DesignCliTest, DotOfAnEvolvedNetworkIsRefusedInOneLine) {
  CommandResult r = RunCli(
      "design --method evocmy --scenario aggregation-c1 --budget 100 --seed 3 --dot -");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("--dot: only a Pistacchio design"), std::string::npos) << r.output;
}

TEST(DesignCliTest, UnknownMethodIsNamed) {
  CommandResult r = RunCli("design --method annealing --scenario herding-c2 --budget 10 --seed 1");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("'annealing' is not pistacchio or evocmy"), std::string::npos)
      << r.output;
}

}  // namespace
}  // namespace shepherd::e2e
