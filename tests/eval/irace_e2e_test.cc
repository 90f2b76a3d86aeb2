// End to end: the real irace (Debian's r-cran-irace 3.5) tunes a Pistacchio state machine
// for a small budget, driving Shepherd's simulator through configs/irace/target-runner and
// `shepherd evaluate`. Needs R and irace (scripts/install-deps.sh --with-extras).
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "shepherd/control/design_space.h"
#include "shepherd/control/fsm_string.h"
#include "shepherd/eval/evaluate.h"

namespace shepherd {
namespace {

std::string Env(const char* name, const char* fallback) {
  const char* v = std::getenv(name);
  return v ? v : fallback;
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream s(text);
  for (std::string line; std::getline(s, line);) out.push_back(line);
  return out;
}

TEST(IraceEndToEndTest, IraceTunesAnFsmThroughShepherdEvaluate) {
  // Found at configure time (tests/CMakeLists.txt; the test is labelled "irace").
  const std::string irace = Env("SHEPHERD_IRACE", "");
  ASSERT_FALSE(irace.empty()) << "irace not found at configure time: run "
                                 "scripts/install-deps.sh --with-extras, then cmake again";
  ASSERT_EQ(access(irace.c_str(), X_OK), 0) << irace << " is not executable";
  const std::string source = Env("SHEPHERD_SOURCE_DIR", ".");
  const std::string binary = Env("SHEPHERD_BINARY_DIR", "build") + "/cli/shepherd";
  ASSERT_EQ(access(binary.c_str(), X_OK), 0) << binary << " not built";
  char dir_template[] = "/tmp/shepherd-irace-XXXXXX";
  ASSERT_NE(mkdtemp(dir_template), nullptr);
  const std::string dir = dir_template;

  // A wrapper that records each call, then runs the shipped target runner.
  const std::string wrapper = dir + "/target-runner";
  {
    std::ofstream w(wrapper);
    w << "#!/bin/sh\necho \"$@\" >> " << dir << "/calls.txt\nexec " << source
      << "/configs/irace/target-runner \"$@\"\n";
  }
  chmod(wrapper.c_str(), 0755);
  {
    std::ofstream s(dir + "/scenario.txt");
    s << "parameterFile = \"" << source << "/configs/pistacchio/parameters.txt\"\n"
      << "targetRunner = \"" << wrapper << "\"\n"
      << "trainInstancesFile = \"" << source << "/configs/irace/instances.txt\"\n"
      << "trainInstancesDir = \"\"\n"
      << "execDir = \"" << dir << "\"\n"
      << "logFile = \"" << dir << "/irace.Rdata\"\n"
      // A small budget: two short iterations.
      << "maxExperiments = 100\nnbIterations = 2\nminNbSurvival = 2\nfirstTest = 4\n"
      << "nbConfigurations = 10\nseed = 12345\n";
  }
  const std::string command = "cd " + dir + " && SHEPHERD_BIN=" + binary + " " + irace +
                              " --scenario scenario.txt > irace.log 2>&1";
  const int status = std::system(command.c_str());
  const std::string log = ReadFile(dir + "/irace.log");
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << log;

  // irace called the runner within its budget, with valid FSM strings of the design space.
  const std::vector<std::string> calls = Lines(ReadFile(dir + "/calls.txt"));
  EXPECT_GE(calls.size(), 40u);
  EXPECT_LE(calls.size(), 100u);
  for (const std::string& call : calls) {
    std::stringstream words(call);
    std::string id, instance_id, seed, instance;
    words >> id >> instance_id >> seed >> instance;
    EXPECT_EQ(instance, "herding-c1");
    std::string switches;
    std::getline(words, switches);
    auto config = control::PistacchioSpace().FromCommandLine(switches);
    ASSERT_TRUE(config.ok()) << config.status() << ": " << call;
    ASSERT_TRUE(control::FsmFromConfiguration(*config).ok()) << call;
  }

  // Its answer is a machine Shepherd can run.
  const auto lines = Lines(log);
  size_t k = 0;
  while (k < lines.size() && lines[k].find("Best configurations as commandlines") == std::string::npos) {
    ++k;
  }
  ASSERT_LT(k + 1, lines.size()) << log;
  const std::string best = lines[k + 1];
  const size_t start = best.find("--nstates");
  ASSERT_NE(start, std::string::npos) << best;
  auto fsm = control::ParseFsm(best.substr(start));
  ASSERT_TRUE(fsm.ok()) << fsm.status() << ": " << best;
  eval::EvaluationRequest request;
  request.controller = control::PrintFsm(*fsm);
  request.scenario = {shepherd::Mission::kHerding, shepherd::SheepKind::kAttraction};
  request.seed = 1;
  auto outcome = eval::Evaluate(request);
  ASSERT_TRUE(outcome.ok()) << outcome.status();
  EXPECT_GE(outcome->cost, 0.0);
  EXPECT_LE(outcome->cost, 10.0);
  std::system(("rm -rf " + dir).c_str());
}

}  // namespace
}  // namespace shepherd
