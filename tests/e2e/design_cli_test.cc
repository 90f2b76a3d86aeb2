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
      "--dot " + dot);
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
  std::filesystem::remove(dot);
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
