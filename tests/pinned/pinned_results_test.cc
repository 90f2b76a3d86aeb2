// Pinned results: the exact scores of a few episodes (every scenario with R-Walk, its manual
// design and one design of the large run, tests/pinned/designs) and the task digests of
// bench/engine_bench's jobs, as recorded in tests/pinned/pinned_results.txt. Any change of a
// result then fails here, so that it is a deliberate, reviewed one.
//
// Re-record (after a change meant to change results): SHEPHERD_REPIN=1 on this test's binary
// rewrites the file with what this build computes; review its diff and say why in the commit.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "gtest/gtest.h"
#include "shepherd/common/exact_double.h"
#include "shepherd/common/scenario.h"
#include "shepherd/control/manual_designs.h"
#include "shepherd/engine/engine.h"
#include "shepherd/engine/job_config.h"
#include "shepherd/engine/testing/task_digest.h"
#include "shepherd/eval/evaluate.h"
#include "shepherd/sim/numeric_platform.h"

namespace shepherd {
namespace {

const std::string kDir = SHEPHERD_PINNED_DIR;  // tests/pinned in the source tree
const std::string kFile = kDir + "/pinned_results.txt";

constexpr const char* kHowToRecord =
    "A change of results must be deliberate. If this one is, re-record with\n"
    "  SHEPHERD_REPIN=1 build/tests/pinned/pinned_results_test\n"
    "(it rewrites tests/pinned/pinned_results.txt), review the diff, and say in the commit why "
    "the results changed.";

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// One pinned line: `episode SCENARIO SEED CONTROLLER SCORE` (CONTROLLER: rwalk, manual, or a
// design file under tests/pinned) or `engine METHOD BUDGET STEPS DIGEST`. A line `platform P`
// names the numeric platform the scores were pinned on (sim::NumericPlatform()).
struct Pin {
  std::string kind, a, b, c, value;
};

// The score (as Exact17g) of an episode row.
std::string EpisodeScore(const Pin& pin) {
  auto scenario = ParseScenario(pin.a);
  if (!scenario.ok()) return "bad scenario: " + std::string(scenario.status().message());
  eval::EvaluationRequest request;
  request.scenario = *scenario;
  request.seed = std::stoull(pin.b);
  request.controller = pin.c == "rwalk" || pin.c == "manual"
                           ? pin.c
                           : control::StripCommentLines(ReadFile(kDir + "/" + pin.c));
  auto outcome = eval::Evaluate(request);
  if (!outcome.ok()) return "error: " + std::string(outcome.status().message());
  return Exact17g(outcome->score);
}

// engine_bench --method METHOD --budget BUDGET --steps STEPS: its digest (16 hex digits).
std::string EngineDigest(const Pin& pin) {
  auto made = engine::CreateEngineForJob(
      engine::testing::BenchJobSpec(pin.a, std::stoll(pin.b)));
  if (!made.ok()) return "error: " + std::string(made.status().message());
  std::unique_ptr<engine::Engine> e = *std::move(made);
  engine::testing::TaskDigest digest;
  const long steps = std::stol(pin.c);
  for (long step = 1; step <= steps && !e->Done(); ++step) {
    for (const engine::EvaluationTask& t : e->TakeReadyTasks()) {
      digest.Add(t);
      if (!e->AddResult(engine::testing::InstantResult(t)).ok()) return "error: AddResult";
    }
  }
  char hex[17];
  std::snprintf(hex, sizeof(hex), "%016llx", static_cast<unsigned long long>(digest.value()));
  return hex;
}

TEST(PinnedResultsTest, ScoresAndEngineDigestsAreTheRecordedOnes) {
  std::ifstream in(kFile);
  ASSERT_TRUE(in) << "cannot read " << kFile;
  const char* repin_env = std::getenv("SHEPHERD_REPIN");
  const bool repin = repin_env != nullptr && std::string(repin_env) == "1";
  std::vector<std::string> lines;
  int changed = 0, episodes = 0, engines = 0;
  std::string pinned_platform;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') {
      lines.push_back(line);
      continue;
    }
    if (line.starts_with("platform ")) {
      pinned_platform = line.substr(9);
      lines.push_back("platform " + sim::NumericPlatform());
      continue;
    }
    Pin pin;
    std::istringstream fields(line);
    fields >> pin.kind >> pin.a >> pin.b >> pin.c >> pin.value;
    ASSERT_TRUE(fields && (pin.kind == "episode" || pin.kind == "engine"))
        << kFile << ": not a pinned row: " << line;
    const std::string now = pin.kind == "episode" ? EpisodeScore(pin) : EngineDigest(pin);
    (pin.kind == "episode" ? episodes : engines) += 1;
    if (now != pin.value) {
      ++changed;
      if (!repin) {
        ADD_FAILURE() << pin.kind << " " << pin.a << " " << pin.b << " " << pin.c
                      << ": pinned " << pin.value << ", now " << now;
      }
    }
    lines.push_back(pin.kind + " " + pin.a + " " + pin.b + " " + pin.c + " " + now);
  }
  // What the file must cover: every scenario, and both engines.
  EXPECT_GE(episodes, 27);
  EXPECT_GE(engines, 2);
  if (repin) {
    std::ofstream out(kFile);
    for (const std::string& l : lines) out << l << "\n";
    ASSERT_TRUE(out.good()) << "cannot write " << kFile;
    std::printf("re-recorded %s (%d of %d rows changed)\n", kFile.c_str(), changed,
                episodes + engines);
    return;
  }
  EXPECT_EQ(changed, 0) << changed << " pinned results changed (listed above).\n"
                        << (pinned_platform == sim::NumericPlatform()
                                ? std::string(kHowToRecord)
                                : "They were pinned on the numeric platform '" + pinned_platform +
                                      "', this machine's is '" + sim::NumericPlatform() +
                                      "': scores differ between numeric platforms "
                                      "(docs/determinism.md); run this test on that platform.");
}

}  // namespace
}  // namespace shepherd
