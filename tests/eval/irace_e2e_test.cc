// End to end: the real irace (Debian's r-cran-irace 3.5) on the shipped configs/irace/ scenario
// (its test phase included, and `irace --check`) tunes a Pistacchio state machine for a small
// budget, driving Shepherd's simulator through configs/irace/target-runner and `shepherd
// evaluate`. Needs R and irace (scripts/install-deps.sh --with-extras).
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

// A copy of configs/irace/ (and the parameters file it names) in a fresh folder, its target
// runner wrapped to record each call to calls.txt; the scenario's budget cut to `extra`'s.
class IraceEndToEndTest : public ::testing::Test {
 protected:
  void SetUp() override {
    irace_ = Env("SHEPHERD_IRACE", "");
    // Found at configure time (tests/CMakeLists.txt; the test is labelled "irace").
    ASSERT_FALSE(irace_.empty()) << "irace not found at configure time: run "
                                    "scripts/install-deps.sh --with-extras, then cmake again";
    ASSERT_EQ(access(irace_.c_str(), X_OK), 0) << irace_ << " is not executable";
    source_ = Env("SHEPHERD_SOURCE_DIR", ".");
    binary_ = Env("SHEPHERD_BINARY_DIR", "build") + "/cli/shepherd";
    ASSERT_EQ(access(binary_.c_str(), X_OK), 0) << binary_ << " not built";
    char dir_template[] = "/tmp/shepherd-irace-XXXXXX";
    ASSERT_NE(mkdtemp(dir_template), nullptr);
    root_ = dir_template;
    dir_ = root_ + "/irace";
    ASSERT_EQ(std::system(("mkdir -p " + dir_ + " " + root_ + "/pistacchio && cp " + source_ +
                           "/configs/irace/* " + dir_ + " && cp " + source_ +
                           "/configs/pistacchio/parameters.txt " + root_ + "/pistacchio/")
                              .c_str()),
              0);
    std::ofstream w(dir_ + "/target-runner");
    w << "#!/bin/sh\necho \"$@\" >> " << dir_ << "/calls.txt\nexec " << source_
      << "/configs/irace/target-runner \"$@\"\n";
    w.close();
    chmod((dir_ + "/target-runner").c_str(), 0755);
  }
  void TearDown() override {
    if (!root_.empty()) std::system(("rm -rf " + root_).c_str());
  }
  // Runs irace in the copy's folder with `args`, the scenario's later lines `extra` (R reads
  // the file top to bottom: a later assignment wins). Returns its output; `status` its exit.
  std::string RunIrace(const std::string& extra, const std::string& args, int* status) {
    std::ofstream(dir_ + "/scenario.txt", std::ios::app) << extra;
    const std::string command = "cd " + dir_ + " && SHEPHERD_BIN=" + binary_ + " " + irace_ +
                                " --scenario scenario.txt " + args + " > irace.log 2>&1";
    *status = std::system(command.c_str());
    return ReadFile(dir_ + "/irace.log");
  }
  std::vector<std::string> Calls() const { return Lines(ReadFile(dir_ + "/calls.txt")); }

  std::string irace_, source_, binary_, root_, dir_;
};

// Each call's words: CONFIG_ID INSTANCE_ID SEED INSTANCE SWITCHES...; the switches must be a
// machine of Pistacchio's space.
void ExpectPistacchioCall(const std::string& call, std::string* id, std::string* instance_id) {
  std::stringstream words(call);
  std::string seed, instance;
  words >> *id >> *instance_id >> seed >> instance;
  EXPECT_EQ(instance, "herding-c1") << call;
  std::string switches;
  std::getline(words, switches);
  auto config = control::PistacchioSpace().FromCommandLine(switches);
  ASSERT_TRUE(config.ok()) << config.status() << ": " << call;
  ASSERT_TRUE(control::FsmFromConfiguration(*config).ok()) << call;
}

TEST_F(IraceEndToEndTest, IraceRunsTheShippedScenarioWithItsTestPhaseToItsEnd) {
  // The shipped scenario (with testInstancesFile) on a small budget: two short iterations.
  int status = 0;
  const std::string log = RunIrace(
      "maxExperiments = 100\nnbIterations = 2\nminNbSurvival = 2\nfirstTest = 4\n"
      "nbConfigurations = 10\nseed = 12345\n",
      "", &status);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << log;

  // The race's calls within the budget, then the test phase: the best elite on each of the
  // three test instances, which irace names 1t, 2t, 3t.
  const std::vector<std::string> calls = Calls();
  std::vector<std::string> test_ids;
  int race_calls = 0;
  for (const std::string& call : calls) {
    std::string id, instance_id;
    ExpectPistacchioCall(call, &id, &instance_id);
    if (instance_id.back() == 't') {
      test_ids.push_back(instance_id);
    } else {
      ++race_calls;
      EXPECT_TRUE(test_ids.empty()) << "a race call after the test phase began: " << call;
    }
  }
  EXPECT_GE(race_calls, 40);
  EXPECT_LE(race_calls, 100);
  EXPECT_EQ(test_ids, (std::vector<std::string>{"1t", "2t", "3t"}));
  EXPECT_NE(log.find("# Testing of elite configurations: 1"), std::string::npos) << log;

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
}

TEST_F(IraceEndToEndTest, IraceCheckPassesOnTheShippedScenario) {
  // irace --check runs two sampled configurations, "testConfig1" and "testConfig2", once each.
  int status = 0;
  const std::string log = RunIrace("", "--check", &status);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << log;
  EXPECT_NE(log.find("Check successful."), std::string::npos) << log;
  std::vector<std::string> ids;
  for (const std::string& call : Calls()) {
    std::string id, instance_id;
    ExpectPistacchioCall(call, &id, &instance_id);
    ids.push_back(id);
  }
  EXPECT_EQ(ids, (std::vector<std::string>{"testConfig1", "testConfig2"}));
}

}  // namespace
}  // namespace shepherd
