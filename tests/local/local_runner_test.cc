#include "shepherd/local/local_runner.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "shepherd/common/rng.h"
#include "shepherd/engine/engine.h"
#include "testing/temp_dir.h"

namespace shepherd::local {
namespace {

constexpr char kSpace[] = "x \"--x \" r (0, 10)\ny \"--y \" i (0, 10)\nc \"--c \" c (a, b)\n";

proto::EngineConfig Config() {
  proto::EngineConfig c;
  c.set_method(proto::METHOD_IRACE);
  c.set_budget(400);
  c.set_seed(17);
  c.set_parameter_space(kSpace);
  for (int i = 0; i < 5; ++i) c.add_instances("i" + std::to_string(i));
  return c;
}

// A cost from the switches and the seed alone: "--x V --y W --c L".
absl::StatusOr<engine::EvaluationResult> Evaluate(const engine::EvaluationTask& t) {
  double x = 0, y = 0;
  char c = 'a';
  std::sscanf(t.controller.c_str(), "--x %lf --y %lf --c %c", &x, &y, &c);
  Rng noise(t.seed + t.candidate);
  engine::EvaluationResult r;
  r.cost = (x - 4) * (x - 4) + (y - 2) * (y - 2) + (c == 'b' ? 0 : 3) + noise.Normal();
  r.score = -r.cost;
  return r;
}

TEST(LocalRunnerTest, ThreadsDoNotChangeTheDesign) {
  auto one = engine::CreateEngine(Config());
  auto four = engine::CreateEngine(Config());
  ASSERT_TRUE(one.ok() && four.ok());
  int calls = 0;
  auto d1 = RunEngine(**one, Evaluate, 1, [&](const engine::Progress&) { ++calls; });
  auto d4 = RunEngine(**four, Evaluate, 4);
  ASSERT_TRUE(d1.ok()) << d1.status();
  ASSERT_TRUE(d4.ok()) << d4.status();
  EXPECT_EQ(d1->controller, d4->controller);
  EXPECT_EQ(d1->estimated_cost, d4->estimated_cost);
  EXPECT_EQ(calls, (*one)->GetProgress().results);
  EXPECT_LE((*one)->GetProgress().budget_used, 400);
}

TEST(LocalRunnerTest, EvaluatorErrorsStopTheRun) {
  auto e = engine::CreateEngine(Config());
  ASSERT_TRUE(e.ok());
  auto failing = [](const engine::EvaluationTask&) -> absl::StatusOr<engine::EvaluationResult> {
    return absl::InternalError("boom");
  };
  auto d = RunEngine(**e, failing, 3);
  EXPECT_EQ(d.status().code(), absl::StatusCode::kInternal);
  EXPECT_EQ(RunEngine(**e, Evaluate, 0).status().code(), absl::StatusCode::kInvalidArgument);
}

class TargetRunnerTest : public ::testing::Test {
 protected:
  std::string Script(const std::string& name, const std::string& body) {
    static const std::filesystem::path dir = test_support::UniqueTempDir("local-test");
    const auto path = dir / name;
    std::ofstream(path) << "#!/bin/sh\n" << body;
    std::filesystem::permissions(path, std::filesystem::perms::owner_all);
    return path.string();
  }
  engine::EvaluationTask Task() {
    engine::EvaluationTask t;
    t.id = 7;
    t.candidate = 3;
    t.instance_index = 14;   // the race's row: not what irace passes
    t.instance_position = 4;  // the instance's place in the list: INSTANCE_ID = 5
    t.instance = "inst-a";
    t.seed = 12345;
    t.controller = "--x 1.5 --c b";
    return t;
  }
};

TEST_F(TargetRunnerTest, IraceCallingConventionAndLastLine) {
  // Prints its arguments, then the cost: seed + instance id / 10 + number of switches.
  const std::string runner = Script("ok.sh",
                                    "echo \"args: $*\"\n"
                                    "echo \"$3 $2 $# $1 $4 $5 $6 $7 $8\" >&2\n"
                                    "echo\n"
                                    "echo \"$(( $3 + $2 )).25 extra words\"\n");
  auto r = TargetRunnerEvaluator(runner)(Task());
  ASSERT_TRUE(r.ok()) << r.status();
  EXPECT_EQ(r->task_id, 7u);
  EXPECT_DOUBLE_EQ(r->cost, 12345 + 5 + 0.25);  // INSTANCE_ID: 1-based position in the list
  EXPECT_DOUBLE_EQ(r->score, -r->cost);
}

TEST_F(TargetRunnerTest, ArgumentsAreSplitAsIraceDoes) {
  const std::string runner = Script("args.sh", "[ \"$1 $2 $3 $4 $5 $6 $7 $8\" = \"3 5 12345 inst-a --x 1.5 --c b\" ] && echo 1 || echo 0\n");
  auto r = TargetRunnerEvaluator(runner)(Task());
  ASSERT_TRUE(r.ok()) << r.status();
  EXPECT_EQ(r->cost, 1.0);
}

TEST_F(TargetRunnerTest, FailuresAreErrors) {
  auto bad_exit = TargetRunnerEvaluator(Script("exit.sh", "echo 3\nexit 2\n"))(Task());
  EXPECT_FALSE(bad_exit.ok());
  EXPECT_NE(bad_exit.status().message().find("status 2"), std::string::npos);
  auto not_number = TargetRunnerEvaluator(Script("text.sh", "echo 3\necho oops\n"))(Task());
  EXPECT_FALSE(not_number.ok());
  EXPECT_NE(not_number.status().message().find("oops"), std::string::npos);
  auto silent = TargetRunnerEvaluator(Script("silent.sh", "true\n"))(Task());
  EXPECT_FALSE(silent.ok());
  auto missing = TargetRunnerEvaluator("/nonexistent/runner")(Task());
  EXPECT_FALSE(missing.ok());
}

TargetRunner Runner(const std::string& command, int retries) {
  TargetRunner r;
  r.command = command;
  r.retries = retries;
  return r;
}

TEST_F(TargetRunnerTest, TimeRetriesAndTestInstanceIds) {
  // "cost time": the second number is the time; none: no time.
  auto timed = TargetRunnerEvaluator(Script("timed.sh", "echo 2.5 0.125\n"))(Task());
  ASSERT_TRUE(timed.ok()) << timed.status();
  EXPECT_EQ(timed->cost, 2.5);
  EXPECT_EQ(timed->time, 0.125);
  auto untimed = TargetRunnerEvaluator(Script("untimed.sh", "echo 2.5\n"))(Task());
  ASSERT_TRUE(untimed.ok());
  EXPECT_LT(untimed->time, 0);
  // Fails on its first call only (a file marks the first call).
  const std::string flaky = Script("flaky.sh", "if [ -e \"$0.ran\" ]; then echo 4; else touch \"$0.ran\"; exit 1; fi\n");
  EXPECT_FALSE(TargetRunnerEvaluator(Runner(flaky, 0))(Task()).ok());
  std::filesystem::remove(flaky + ".ran");
  auto retried = TargetRunnerEvaluator(Runner(flaky, 1))(Task());
  ASSERT_TRUE(retried.ok()) << retried.status();
  EXPECT_EQ(retried->cost, 4.0);
  // The test phase's ids: "5t"; --check's: any text.
  const std::string echo_id = Script("id.sh", "[ \"$2\" = 5t ] && echo 1 || echo 0\n");
  auto test = TargetRunnerEvaluator(Runner(echo_id, 0), "t")(Task());
  ASSERT_TRUE(test.ok());
  EXPECT_EQ(test->cost, 1.0);
  const std::string config_id = Script("config.sh", "[ \"$1\" = testConfig1 ] && echo 1 || echo 0\n");
  auto check = CallTargetRunner(Runner(config_id, 0),
                                TargetRunnerCall{"testConfig1", "1", 1234567, "inst-a", "--x 1"});
  ASSERT_TRUE(check.ok());
  EXPECT_EQ(check->cost, 1.0);
  // irace's targetRunnerLauncher: the launcher runs, with the runner and its arguments.
  const std::string launcher = Script("launcher.sh", "[ \"$1 $2 $4 $5\" = \"-x runner 5 12345\" ] && echo 7 || echo \"0 $*\"\n");
  TargetRunner launched{"runner", "", 0, launcher, "-x {targetRunner} {targetRunnerArgs}"};
  auto through = TargetRunnerEvaluator(launched)(Task());
  ASSERT_TRUE(through.ok()) << through.status();
  EXPECT_EQ(through->cost, 7.0);
}

}  // namespace
}  // namespace shepherd::local
