// Scenario worlds: the paper's nine built from their files give the scores of the simulator's
// own layout of each mission bit for bit; other scenarios' arenas, floors, groups and
// objectives do what their files say.
#include "shepherd/eval/scenario_world.h"

#include <string>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "shepherd/eval/evaluate.h"
#include "shepherd/sim/missions.h"

namespace shepherd::eval {
namespace {

using ::testing::HasSubstr;

TEST(ScenarioWorldTest, TheNineFilesScoreAsTheMissionsDoBitForBit) {
  ScenarioCache cache;
  for (const Scenario& s : AllScenarios()) {
    auto world = cache.Get(ScenarioName(s), "", {});
    ASSERT_TRUE(world.ok()) << world.status();
    ASSERT_TRUE((*world)->paper.has_value());
    EXPECT_EQ(*(*world)->paper, s);
    for (const char* controller : {"rwalk", "manual"}) {
      for (std::uint64_t seed : {1u, 7u}) {
        EvaluationRequest by_name;
        by_name.controller = controller;
        by_name.scenario = s;
        by_name.seed = seed;
        EvaluationRequest by_file = by_name;
        by_file.world = *world;
        auto a = Evaluate(by_name);
        auto b = Evaluate(by_file);
        ASSERT_TRUE(a.ok() && b.ok()) << a.status() << b.status();
        EXPECT_EQ(a->score, b->score) << ScenarioName(s) << " " << controller << " " << seed;
        EXPECT_EQ(a->cost, b->cost) << ScenarioName(s) << " " << controller << " " << seed;
      }
    }
  }
  EXPECT_EQ(cache.builds(), 9u);
  ASSERT_TRUE(cache.Get("herding-c2", "", {}).ok());
  EXPECT_EQ(cache.builds(), 9u);  // built once
}

TEST(ScenarioWorldTest, TheJobsSettingsReachTheWorld) {
  proto::SimulationSettings sim;
  sim.set_sheep(4);
  sim.set_control_steps(20);
  ScenarioCache cache;
  auto world = cache.Get("aggregation-c1", "", sim);
  ASSERT_TRUE(world.ok()) << world.status();
  EXPECT_EQ((*world)->setup.groups[1].count, 4);
  EXPECT_EQ((*world)->settings.control_steps, 20);
  // The same job settings in the C++ form give the same episode.
  EvaluationRequest by_name;
  by_name.controller = "rwalk";
  by_name.scenario = *(*world)->paper;
  by_name.settings.sheep = 4;
  by_name.settings.control_steps = 20;
  by_name.seed = 3;
  EvaluationRequest by_file = by_name;
  by_file.world = *world;
  EXPECT_EQ(Evaluate(by_name)->cost, Evaluate(by_file)->cost);
}

// Sheep that never move (C1 with nothing magenta and nothing near) and still shepherds: the
// objective is the same at every step.
constexpr char kStill[] = R"(name: "still"
arena { convex { vertices { x: -1 y: -1 } vertices { x: 1.5 y: -1 } vertices { x: 1.5 y: 1 } vertices { x: -1 y: 1 } } }
floor { base: GRAY rectangles { x_min: -1 y_min: -1 x_max: 0 y_max: 1 color: BLACK } }
designed { count: 0 start { x: 1 radius: 0.2 } }
others { name: "flock" count: 3 start { radius: 0.15 } sheep { kind: C1 never_halt: true } }
objective { term: OUTSIDE_PATCHES group: "flock" patch_color: BLACK when: MEAN_OVER_TIME }
control_steps: 30
robot { noise: false }
)";

TEST(ScenarioWorldTest, AConvexArenaWithARectangleScoresItsGroup) {
  auto world = LoadScenarioWorld(kStill, "still.txtpb", {});
  ASSERT_TRUE(world.ok()) << world.status();
  const sim::ArenaModel& arena = (*world)->setup.arena;
  ASSERT_EQ(arena.corners.size(), 4u);
  EXPECT_EQ(arena.FloorAt({-0.5, 0.0}), sim::FloorColor::kBlack);
  EXPECT_EQ(arena.FloorAt({0.5, 0.0}), sim::FloorColor::kGray);
  EXPECT_DOUBLE_EQ(arena.InRadius(), 1.0);
  EXPECT_DOUBLE_EQ(arena.Area(), 2.5 * 2.0);
  EvaluationRequest request;
  request.controller = "still";
  request.world = *world;
  request.seed = 11;
  auto outcome = Evaluate(request);
  ASSERT_TRUE(outcome.ok()) << outcome.status();
  // The robots stand where they were placed: the mean over time is the count at the start,
  // a whole number of robots off the black rectangle.
  EXPECT_EQ(outcome->score, std::floor(outcome->score));
  EXPECT_GE(outcome->score, 0.0);
  EXPECT_LE(outcome->score, 3.0);
  EXPECT_EQ(outcome->cost, outcome->score);
}

TEST(ScenarioWorldTest, OtherGroupsRunTheirOwnSoftware) {
  std::string text = kStill;
  text.replace(text.find("sheep { kind: C1 never_halt: true }"), 35,
               "fsm: \"--nstates 1 --s0 0 --rwm0 5 --cle0 0\"");
  text.replace(text.find("when: MEAN_OVER_TIME"), 20, "maximise: true");
  text.replace(text.find("OUTSIDE_PATCHES"), 15, "MEAN_DISTANCE_TO_CENTROID");
  auto world = LoadScenarioWorld(text, "walkers.txtpb", {});
  ASSERT_TRUE(world.ok()) << world.status();
  EvaluationRequest request;
  request.controller = "still";
  request.world = *world;
  request.seed = 2;
  auto walked = Evaluate(request);
  ASSERT_TRUE(walked.ok()) << walked.status();
  EXPECT_GT(walked->score, 0.0);
  EXPECT_EQ(walked->cost, -walked->score);
  // A state machine that does not parse is refused when the world is built.
  text.replace(text.find("--rwm0 5"), 8, "--rwm0 X");
  EXPECT_THAT(std::string(LoadScenarioWorld(text, "bad.txtpb", {}).status().message()),
              HasSubstr("others[0].fsm:"));
}

TEST(ScenarioWorldTest, ManualIsThePapersOnly) {
  auto world = LoadScenarioWorld(kStill, "still.txtpb", {});
  ASSERT_TRUE(world.ok());
  EvaluationRequest request;
  request.controller = "manual";
  request.world = *world;
  EXPECT_THAT(std::string(Evaluate(request).status().message()), HasSubstr("paper's nine"));
}

}  // namespace
}  // namespace shepherd::eval
