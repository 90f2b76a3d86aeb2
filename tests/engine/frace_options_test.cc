// Iterated F-race with irace's options beyond its defaults (IteratedFRaceOptions fields 10-15):
// deterministic, nbConfigurations, softRestart, sampleInstances, elitistLimit; each checked
// against what it must change, next to the same run without it.
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <map>
#include <memory>
#include <set>

#include "shepherd/common/rng.h"
#include "shepherd/engine/engine.h"
#include "shepherd/engine/frace.h"
#include "shepherd/irace/parameter_space.h"

namespace shepherd::engine {
namespace {

constexpr char kSpace[] = R"(
x "--x " r (0, 10)
y "--y " r (0, 10)
c "--c " c (a, b, c, d)
)";

proto::EngineConfig Config(std::int64_t budget, std::uint64_t seed, int instances = 20) {
  proto::EngineConfig c;
  c.set_method(proto::METHOD_IRACE);
  c.set_budget(budget);
  c.set_seed(seed);
  c.set_parameter_space(kSpace);
  for (int i = 0; i < instances; ++i) c.add_instances("inst" + std::to_string(i));
  return c;
}

// A noisy cost of the configuration's text and the task's seed.
double Cost(const EvaluationTask& t) {
  Rng rng(t.seed ^ std::hash<std::string>{}(t.controller));
  return static_cast<double>(std::hash<std::string>{}(t.controller) % 1000) / 100.0 + rng.Normal(0, 1);
}

struct Observed {
  std::vector<EvaluationTask> tasks;
  std::map<int, std::size_t> members;  // iteration -> configurations in its race
  int soft_restarts = 0;
};

// Runs the engine to its end, one step at a time, watching its races.
Observed RunToTheEnd(const proto::EngineConfig& config) {
  auto engine = CreateEngine(config);
  EXPECT_TRUE(engine.ok()) << engine.status();
  Observed o;
  if (!engine.ok()) return o;
  while (!(*engine)->Done()) {
    const std::vector<EvaluationTask> tasks = (*engine)->TakeReadyTasks();
    if (tasks.empty()) {
      ADD_FAILURE() << "not done and no task";
      break;
    }
    const auto snap = InspectRace(**engine);
    o.members[snap->iteration] = snap->members.size();
    o.soft_restarts = snap->soft_restarts;
    for (const EvaluationTask& t : tasks) {
      o.tasks.push_back(t);
      EXPECT_TRUE((*engine)->AddResult({t.id, Cost(t), 0.0}).ok());
    }
  }
  return o;
}

TEST(FRaceOptionsTest, DeterministicRunsEachInstanceOnceWithOneSeed) {
  proto::EngineConfig config = Config(1500, 3, 6);
  const Observed plain = RunToTheEnd(config);
  std::map<int, std::set<std::uint64_t>> plain_seeds;
  for (const EvaluationTask& t : plain.tasks) plain_seeds[t.instance_position].insert(t.seed);
  std::size_t most = 0;
  for (const auto& [instance, s] : plain_seeds) most = std::max(most, s.size());
  EXPECT_GT(most, 1u) << "without it, instances repeat with new seeds";

  config.mutable_frace()->set_deterministic(true);
  const Observed det = RunToTheEnd(config);
  std::map<int, std::set<std::uint64_t>> seeds;
  for (const EvaluationTask& t : det.tasks) {
    EXPECT_LT(t.instance_index, config.instances_size());
    seeds[t.instance_position].insert(t.seed);
  }
  for (const auto& [instance, s] : seeds) EXPECT_EQ(s.size(), 1u) << "instance " << instance;
  // As irace: fewer instances than firstTest is refused.
  proto::EngineConfig few = Config(600, 3, 4);
  few.mutable_frace()->set_deterministic(true);
  const auto refused = CreateEngine(few);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.status().message().find("deterministic"), std::string::npos) << refused.status();
}

TEST(FRaceOptionsTest, NbConfigurationsSetsTheSizeOfEveryRace) {
  proto::EngineConfig config = Config(1500, 5);
  const Observed plain = RunToTheEnd(config);
  ASSERT_GT(plain.members.size(), 1u);
  EXPECT_NE(plain.members.at(1), 8u);
  config.mutable_frace()->set_nb_configurations(8);
  const Observed fixed = RunToTheEnd(config);
  ASSERT_GT(fixed.members.size(), 1u);
  for (const auto& [iteration, members] : fixed.members) EXPECT_EQ(members, 8u) << "iteration " << iteration;
  // More than any iteration's budget can race: irace stops at once (no race at all here).
  config.mutable_frace()->set_nb_configurations(1000);
  EXPECT_TRUE(RunToTheEnd(config).tasks.empty());
}

TEST(FRaceOptionsTest, SoftRestartCanBeTurnedOff) {
  // Two categoricals: sampled configurations duplicate the elites often.
  proto::EngineConfig config = Config(1500, 7);
  config.set_parameter_space("a \"--a \" c (p, q)\nb \"--b \" c (p, q, r)\n");
  const Observed plain = RunToTheEnd(config);
  EXPECT_GT(plain.soft_restarts, 0) << "the case must restart by default";
  config.mutable_frace()->set_soft_restart(false);
  EXPECT_EQ(RunToTheEnd(config).soft_restarts, 0);
}

TEST(FRaceOptionsTest, WithoutSampleInstancesTheRowsFollowTheList) {
  proto::EngineConfig config = Config(1500, 9, 6);
  bool shuffled = false;
  for (const EvaluationTask& t : RunToTheEnd(config).tasks) shuffled |= t.instance_position != t.instance_index % 6;
  EXPECT_TRUE(shuffled) << "by default the blocks are permutations";
  config.mutable_frace()->set_sample_instances(false);
  for (const EvaluationTask& t : RunToTheEnd(config).tasks) EXPECT_EQ(t.instance_position, t.instance_index % 6);
}

TEST(FRaceOptionsTest, OutOfRangeOptionsAreRefused) {
  proto::EngineConfig config = Config(1500, 1);
  config.mutable_frace()->set_elitist_limit(-1);
  EXPECT_FALSE(CreateEngine(config).ok());
  config = Config(1500, 1);
  config.mutable_frace()->set_soft_restart_threshold(2);
  EXPECT_FALSE(CreateEngine(config).ok());
  config = Config(1500, 1);
  config.mutable_frace()->set_nb_configurations(-3);
  EXPECT_FALSE(CreateEngine(config).ok());
  // An elitist limit of 0 (none) is a valid run.
  config = Config(1500, 1);
  config.mutable_frace()->set_elitist_limit(0);
  EXPECT_FALSE(RunToTheEnd(config).tasks.empty());
}

}  // namespace
}  // namespace shepherd::engine
