#include "shepherd/engine/frace.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <set>

#include "engine_driver.h"
#include "shepherd/irace/parameter_space.h"
#include "shepherd/common/seeds.h"
#include "shepherd/engine/engine.h"

namespace shepherd::engine {
namespace {

using testing::Drive;

constexpr char kSpaceA[] = R"(
x "--x " r (0, 10)
y "--y " r (0, 10)
c "--c " c (a, b, c, d)
)";

ParameterSpace Parse(const char* text) {
  auto s = ParameterSpace::ParseIrace(text);
  EXPECT_TRUE(s.ok()) << s.status();
  return *s;
}

double Noise(const EvaluationTask& t, double sd) {
  Rng rng(t.seed ^ std::hash<std::string>{}(t.controller));
  return rng.Normal(0.0, sd);
}

// Known optimum x = 3, y = 7, c = b (cost 0 + noise).
double CostA(const EvaluationTask& t) {
  static const ParameterSpace space = Parse(kSpaceA);
  auto c = space.FromCommandLine(t.controller);
  EXPECT_TRUE(c.ok()) << c.status() << " " << t.controller;
  const double x = (*c)[space.IndexOf("x")], y = (*c)[space.IndexOf("y")];
  const double cat = (*c)[space.IndexOf("c")];
  return (x - 3) * (x - 3) + (y - 7) * (y - 7) + (cat == 1 ? 0 : 5) + Noise(t, 1.0);
}

proto::EngineConfig ConfigA(std::int64_t budget, std::uint64_t seed) {
  proto::EngineConfig c;
  c.set_method(proto::METHOD_IRACE);
  c.set_budget(budget);
  c.set_seed(seed);
  c.set_parameter_space(kSpaceA);
  for (int i = 0; i < 20; ++i) c.add_instances("inst" + std::to_string(i));
  return c;
}

TEST(FRaceTest, RejectsBadConfigurations) {
  proto::EngineConfig c = ConfigA(100, 1);  // minimum for 3 parameters is (3+1)*3*(5+1+2) = 96
  EXPECT_TRUE(CreateEngine(c).ok());
  c.set_budget(95);
  auto e = CreateEngine(c);
  EXPECT_EQ(e.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(e.status().message().find("budget"), std::string::npos);
  c = ConfigA(600, 1);
  c.clear_parameter_space();
  EXPECT_EQ(CreateEngine(c).status().code(), absl::StatusCode::kInvalidArgument);
  c = ConfigA(600, 1);
  c.set_parameter_space("x \"--x \" q (1, 2)\n");
  e = CreateEngine(c);
  EXPECT_EQ(e.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(e.status().message().find("parameter_space"), std::string::npos);
  c = ConfigA(600, 1);
  c.clear_instances();
  EXPECT_EQ(CreateEngine(c).status().code(), absl::StatusCode::kInvalidArgument);
}

TEST(FRaceTest, FirstRaceFollowsTheBudgetSplit) {
  // N_param = 3: floor(2 + log2 3) = 3 iterations and 3 survivors; the first iteration gets
  // floor(600 / 3) = 200 and races floor(200 / (5 + 1)) = 33 configurations.
  auto engine = std::move(*CreateEngine(ConfigA(600, 2)));
  const auto tasks = engine->TakeReadyTasks();
  EXPECT_EQ(tasks.size(), 33u);
  std::set<std::uint64_t> seeds, instances;
  for (const auto& t : tasks) {
    seeds.insert(t.seed);
    instances.insert(t.instance_index);
  }
  EXPECT_EQ(seeds.size(), 1u);  // one (instance, seed) row shared by every configuration
  EXPECT_EQ(instances.size(), 1u);
  const auto snap = InspectRace(*engine);
  ASSERT_TRUE(snap.has_value());
  EXPECT_EQ(snap->planned_iterations, 3);
  EXPECT_EQ(snap->min_survivors, 3);
  EXPECT_EQ(snap->iteration, 1);
}

// irace hands a target runner the instance's position in the instances list as its id, not
// the race's row (race.wrapper: .irace$instancesList[instance.idx, "instance"]); rows repeat
// the instances in shuffled blocks, so the two differ after the first block.
TEST(FRaceTest, TasksNameTheirInstanceByItsPositionInTheList) {
  proto::EngineConfig config = ConfigA(600, 4);
  config.clear_instances();
  for (const char* name : {"first", "second", "third"}) config.add_instances(name);
  bool row_beyond_list = false;
  std::set<int> positions;
  const auto cost = [&](const EvaluationTask& t) {
    EXPECT_GE(t.instance_position, 0);
    EXPECT_LT(t.instance_position, config.instances_size());
    if (t.instance_position >= 0 && t.instance_position < config.instances_size()) {
      EXPECT_EQ(config.instances(t.instance_position), t.instance);
    }
    positions.insert(t.instance_position);
    if (t.instance_index >= config.instances_size()) row_beyond_list = true;
    return CostA(t);
  };
  Drive(std::move(*CreateEngine(config)), cost, 1, 0, config.budget());
  EXPECT_TRUE(row_beyond_list);
  EXPECT_EQ(positions.size(), 3u);
}

// A categorical of 20 values whose cost is its index (plus a little noise).
TEST(FRaceTest, FirstTestEliminatesTheClearlyWorseAndKeepsTheBest) {
  std::string values;
  for (int i = 0; i < 20; ++i) values += (i ? ", v" : "v") + std::to_string(i);
  const std::string text = "level \"--level \" c (" + values + ")\n";
  const ParameterSpace space = Parse(text.c_str());
  proto::EngineConfig c = ConfigA(300, 3);
  c.set_parameter_space(text);
  auto engine = std::move(*CreateEngine(c));
  auto cost = [&](const EvaluationTask& t) {
    auto conf = space.FromCommandLine(t.controller);
    return (*conf)[0] + Noise(t, 0.01);
  };
  std::map<std::uint64_t, double> value;  // candidate -> level index
  for (int step = 1; step <= 5; ++step) {
    const auto tasks = engine->TakeReadyTasks();
    ASSERT_EQ(tasks.size(), 25u) << "step " << step;  // floor(floor(300 / 2) / 6)
    for (const auto& t : tasks) {
      value[t.candidate] = (*space.FromCommandLine(t.controller))[0];
      ASSERT_TRUE(engine->AddResult({t.id, cost(t), 0}).ok());
    }
  }
  double best = 1e9, worst = -1;
  for (auto [id, v] : value) {
    best = std::min(best, v);
    worst = std::max(worst, v);
  }
  // The consistent ranking leaves a zero critical difference: the first test keeps only the
  // best (and its duplicates), at most the 2 survivors of a 1-parameter space, so the race
  // ends there and its survivors become the second iteration's elites.
  const auto snap = *InspectRace(*engine);
  EXPECT_EQ(snap.iteration, 2);
  EXPECT_EQ(engine->GetProgress().budget_used, 125 + static_cast<std::int64_t>(engine->TakeReadyTasks().size()));
  ASSERT_FALSE(snap.elites.empty());
  EXPECT_LE(snap.elites.size(), 2u);
  EXPECT_EQ(value[snap.elites[0]], best);
  for (auto e : snap.elites) EXPECT_LT(value[e], worst);
}

// Noisier: cost = index + N(0, 2). The first test (after 5 instances) must drop the clearly
// worse levels and keep the best one; with one minimum survivor the race goes on, so the
// snapshot shows the first test's outcome.
TEST(FRaceTest, FirstTestDropsClearlyWorseUnderNoise) {
  std::string values;
  for (int i = 0; i < 20; ++i) values += (i ? ", v" : "v") + std::to_string(i);
  const std::string text = "level \"--level \" c (" + values + ")\n";
  const ParameterSpace space = Parse(text.c_str());
  for (std::uint64_t seed : {31, 32, 33}) {
    proto::EngineConfig c = ConfigA(300, seed);
    c.set_parameter_space(text);
    c.mutable_frace()->set_min_survivors(1);
    auto engine = std::move(*CreateEngine(c));
    std::map<std::uint64_t, double> value;
    for (int step = 1; step <= 5; ++step) {
      const auto tasks = engine->TakeReadyTasks();
      ASSERT_EQ(tasks.size(), 25u);
      for (const auto& t : tasks) {
        value[t.candidate] = (*space.FromCommandLine(t.controller))[0];
        ASSERT_TRUE(engine->AddResult({t.id, value[t.candidate] + Noise(t, 2.0), 0}).ok());
      }
    }
    const auto snap = *InspectRace(*engine);
    ASSERT_EQ(snap.iteration, 1);
    ASSERT_EQ(snap.step, 6);
    double best = 1e9;
    for (auto [id, v] : value) best = std::min(best, v);
    int alive = 0;
    for (size_t m = 0; m < snap.members.size(); ++m) {
      const double v = value[snap.members[m]];
      if (v == best) {
        EXPECT_TRUE(snap.alive[m]) << "best level " << v << " dropped, seed " << seed;
      }
      if (v >= best + 10) {
        EXPECT_FALSE(snap.alive[m]) << "level " << v << " kept, seed " << seed;
      }
      alive += snap.alive[m];
    }
    EXPECT_LT(alive, 25);
  }
}

TEST(FRaceTest, ElitesAreNotEliminatedBeforeTheyAreSafe) {
  // Configurations of the first race cost about 10, every later one about 0: in the second
  // race the elites are the worst on every row, yet must survive until the race has passed
  // every instance they had already seen.
  const proto::EngineConfig c = ConfigA(1000, 4);
  auto engine = std::move(*CreateEngine(c));
  std::uint64_t first_race_last_id = 0;
  bool protected_during_elimination = false;
  std::set<std::uint64_t> first_elites;
  while (!engine->Done()) {
    const auto snap = *InspectRace(*engine);
    if (snap.iteration == 1) {
      for (auto id : snap.members) first_race_last_id = std::max(first_race_last_id, id);
    }
    if (snap.iteration == 2) {
      if (first_elites.empty()) first_elites = {snap.elites.begin(), snap.elites.end()};
      int protected_alive = 0, dead = 0;
      for (size_t m = 0; m < snap.members.size(); ++m) {
        if (snap.protected_steps[m] > 0) {
          EXPECT_TRUE(snap.alive[m]) << "elite " << snap.members[m] << " dropped at step " << snap.step;
          ++protected_alive;
        }
        dead += !snap.alive[m];
      }
      if (protected_alive > 0 && dead > 0) protected_during_elimination = true;
    }
    const auto tasks = engine->TakeReadyTasks();
    ASSERT_FALSE(tasks.empty());
    for (const auto& t : tasks) {
      const double cost = (t.candidate <= first_race_last_id ? 10.0 : 0.0) + Noise(t, 1.0);
      ASSERT_TRUE(engine->AddResult({t.id, cost, 0}).ok());
    }
    if (InspectRace(*engine)->iteration >= 3) break;
  }
  EXPECT_TRUE(protected_during_elimination);
  const auto snap = *InspectRace(*engine);
  ASSERT_FALSE(snap.elites.empty());
  for (auto e : snap.elites) EXPECT_FALSE(first_elites.count(e)) << "first-race elite " << e << " kept";
}

TEST(FRaceTest, FindsTheOptimumAndRespectsTheBudget) {
  for (std::uint64_t seed : {5, 6, 7}) {
    const proto::EngineConfig c = ConfigA(1000, seed);
    const auto record = Drive(std::move(*CreateEngine(c)), CostA, seed, 0, c.budget());
    ASSERT_TRUE(record.design.has_value());
    EXPECT_LE(record.max_tasks_created, 1000);
    EXPECT_GE(record.max_tasks_created, 900);  // most of the budget is used
    const ParameterSpace space = Parse(kSpaceA);
    const auto conf = *space.FromCommandLine(record.design->controller);
    EXPECT_EQ(conf[space.IndexOf("c")], 1) << record.design->controller;
    EXPECT_NEAR(conf[space.IndexOf("x")], 3, 1.5) << record.design->controller;
    EXPECT_NEAR(conf[space.IndexOf("y")], 7, 1.5) << record.design->controller;
  }
}

TEST(FRaceTest, ResumeAtManyPointsGivesTheSameRun) {
  const proto::EngineConfig c = ConfigA(700, 8);
  const auto reference = Drive(std::move(*CreateEngine(c)), CostA, 1, 0, c.budget());
  for (int every : {1, 17, 33, 101, 350}) {
    const auto resumed = Drive(std::move(*CreateEngine(c)), CostA, 100 + every, every, c.budget());
    EXPECT_GT(resumed.restores, 0);
    EXPECT_EQ(resumed.tasks, reference.tasks) << "checkpoint every " << every;
    EXPECT_EQ(resumed.order, reference.order);
    ASSERT_TRUE(resumed.design && reference.design);
    EXPECT_EQ(resumed.design->controller, reference.design->controller);
    EXPECT_EQ(resumed.design->estimated_cost, reference.design->estimated_cost);
  }
}

TEST(FRaceTest, CorruptStateIsRejected) {
  const proto::EngineConfig c = ConfigA(700, 8);
  auto engine = std::move(*CreateEngine(c));
  const auto tasks = engine->TakeReadyTasks();
  ASSERT_TRUE(engine->AddResult({tasks[0].id, 1.0, 0}).ok());
  proto::EngineState s = engine->SaveState();
  proto::FRaceState f;
  ASSERT_TRUE(f.ParseFromString(s.engine_data()));
  f.mutable_results(0)->set_task_id(123456);
  s.set_engine_data(f.SerializeAsString());
  EXPECT_EQ(RestoreEngine(s).status().code(), absl::StatusCode::kDataLoss);
  f.mutable_results(0)->set_task_id(tasks[0].id);
  f.set_tasks_created(1);
  s.set_engine_data(f.SerializeAsString());
  EXPECT_EQ(RestoreEngine(s).status().code(), absl::StatusCode::kDataLoss);
}

TEST(FRaceTest, PistacchioSpaceDesigns) {
  // Compiled in by master/engine/CMakeLists.txt: empty would be a broken build, not a reason to skip.
  ASSERT_FALSE(PistacchioSpaceText().empty()) << "configs/pistacchio/parameters.txt not compiled in";
  auto space = ParameterSpace::ParseIrace(PistacchioSpaceText());
  ASSERT_TRUE(space.ok()) << space.status();
  proto::EngineConfig c;
  c.set_method(proto::METHOD_PISTACCHIO);
  c.set_budget(3000);
  c.set_seed(9);
  c.add_instances("aggregation-c1");
  auto engine = CreateEngine(c);
  ASSERT_TRUE(engine.ok()) << engine.status();
  // Prefer few states and high probabilities: a cost the controller text alone determines.
  auto cost = [&](const EvaluationTask& t) {
    auto conf = space->FromCommandLine(t.controller);
    EXPECT_TRUE(conf.ok()) << conf.status() << ": " << t.controller;
    EXPECT_EQ(t.instance, "aggregation-c1");
    return static_cast<double>(t.controller.size()) / 10.0 + Noise(t, 1.0);
  };
  const auto record = Drive(std::move(*engine), cost, 3, 0, c.budget());
  ASSERT_TRUE(record.design.has_value());
  EXPECT_TRUE(space->FromCommandLine(record.design->controller).ok());
  EXPECT_LT(record.design->controller.size(), 60u) << record.design->controller;
}

}  // namespace
}  // namespace shepherd::engine

namespace shepherd::engine {
namespace {

// irace's initial configurations: the first race starts with them (ids 1, 2, ...), then
// uniform samples; the optimum given as one is found and kept; a bad one is refused by name;
// without them the run is the one it always was (the other tests' expectations).
TEST(FRaceTest, InitialConfigurationsOpenTheFirstRace) {
  proto::EngineConfig c = ConfigA(600, 5);
  c.add_initial_configurations("--x 3 --y 7 --c b");
  c.add_initial_configurations("--x 9.5 --y 0.25 --c d");
  auto engine = CreateEngine(c);
  ASSERT_TRUE(engine.ok()) << engine.status();
  const std::vector<EvaluationTask> first = (*engine)->TakeReadyTasks();
  ASSERT_GE(first.size(), 3u);
  EXPECT_EQ(first[0].candidate, 1u);
  EXPECT_EQ(first[0].controller, "--x 3 --y 7 --c b");
  EXPECT_EQ(first[1].controller, "--x 9.5 --y 0.25 --c d");
  auto plain = CreateEngine(ConfigA(600, 5));
  ASSERT_TRUE(plain.ok());
  EXPECT_NE((*plain)->TakeReadyTasks()[0].controller, first[0].controller);

  proto::EngineConfig bad = ConfigA(600, 5);
  bad.add_initial_configurations("--x 11 --y 7 --c b");
  auto refused = CreateEngine(bad);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(std::string(refused.status().message()).find("initial_configurations[0]: "), std::string::npos)
      << refused.status();
}

}  // namespace
}  // namespace shepherd::engine

namespace shepherd::engine {
namespace {

// irace's forbidden configurations: the optimum's neighbourhood (c = b with x < 5) is forbidden,
// so the race never evaluates such a configuration (every task of the run is checked) and ends
// on an allowed one; a restored engine replays the same run; a forbidden initial configuration,
// an unknown name and a space left empty are refused by name.
TEST(FRaceTest, ForbiddenConfigurationsAreNeverEvaluated) {
  proto::EngineConfig c = ConfigA(1000, 5);
  c.add_forbidden("c == \"b\" & x < 5");
  c.add_forbidden("y > 9.5");
  const ParameterSpace space = Parse(kSpaceA);
  auto forbidden = [&](const std::string& controller) {
    const Configuration conf = *space.FromCommandLine(controller);
    return (conf[space.IndexOf("c")] == 1 && conf[space.IndexOf("x")] < 5) || conf[space.IndexOf("y")] > 9.5;
  };
  const auto record = Drive(std::move(*CreateEngine(c)), CostA, 5, 0, c.budget());
  ASSERT_TRUE(record.design.has_value());
  EXPECT_GE(record.max_tasks_created, 900);
  auto controller_of = [](const std::string& description) {  // Describe(): candidate|controller|...
    const std::size_t a = description.find('|') + 1;
    return description.substr(a, description.find('|', a) - a);
  };
  for (const auto& [id, description] : record.tasks) {
    EXPECT_FALSE(forbidden(controller_of(description))) << "task " << id << ": " << description;
  }
  EXPECT_FALSE(forbidden(record.design->controller));
  // The same rules without the engine's filter would have run such configurations.
  const auto plain = Drive(std::move(*CreateEngine(ConfigA(1000, 5))), CostA, 5, 0, 1000);
  int plain_forbidden = 0;
  for (const auto& [id, description] : plain.tasks) plain_forbidden += forbidden(controller_of(description)) ? 1 : 0;
  EXPECT_GT(plain_forbidden, 100);
  const auto resumed = Drive(std::move(*CreateEngine(c)), CostA, 77, 33, c.budget());
  EXPECT_EQ(resumed.tasks, record.tasks);

  proto::EngineConfig initial = c;
  initial.add_initial_configurations("--x 9 --y 1 --c a");
  initial.add_initial_configurations("--x 3 --y 7 --c b");
  auto refused = CreateEngine(initial);
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.status().message(), "initial_configurations[1]: forbidden by 'c == \"b\" & x < 5'");
  proto::EngineConfig unknown = ConfigA(1000, 5);
  unknown.add_forbidden("z > 1");
  EXPECT_EQ(CreateEngine(unknown).status().message(),
            "forbidden: forbidden expression 1 ('z > 1'): unknown parameter 'z'");
  proto::EngineConfig everything = ConfigA(1000, 5);
  everything.add_forbidden("x >= 0");
  EXPECT_NE(std::string(CreateEngine(everything).status().message()).find("100 configurations sampled in a row were all forbidden"),
            std::string::npos);
}

}  // namespace
}  // namespace shepherd::engine
