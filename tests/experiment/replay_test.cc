// The replay viewer: a recorded episode matches the simulator's result, the page and the still
// are well-formed and hold the arena, the robots and the controls.
#include "gtest/gtest.h"
#include "shepherd/control/sheep.h"
#include "shepherd/control/shepherd_factory.h"
#include "shepherd/replay/replay.h"
#include "shepherd/replay/trace.h"
#include "shepherd/sim/episode.h"
#include "xml_check.h"

namespace shepherd::experiment {
namespace {

using testing::ParseXml;

// Shepherds that stop and show magenta: easy to find on the page.
constexpr const char* kMagentaStop = "--nstates 1 --s0 1 --cle0 5";

EpisodeTrace Record(const char* scenario_name, const char* controller, int steps) {
  auto scenario = shepherd::ParseScenario(scenario_name);
  EXPECT_TRUE(scenario.ok());
  auto factory = control::MakeShepherdFactory(controller, *scenario);
  EXPECT_TRUE(factory.ok()) << factory.status();
  sim::SimulationSettings settings;
  settings.control_steps = steps;
  auto trace = RecordEpisode(*scenario, settings, 11, *factory, controller);
  EXPECT_TRUE(trace.ok()) << trace.status();
  return *trace;
}

TEST(Trace, RecordsEveryStepAndTheSameResultAsRunEpisode) {
  const EpisodeTrace trace = Record("herding-c1", "rwalk", 60);
  ASSERT_EQ(trace.steps.size(), 61u);
  ASSERT_EQ(trace.score.size(), 61u);
  EXPECT_EQ(trace.steps[0].size(), 15u);
  EXPECT_EQ(trace.score.back(), trace.result.score);
  // The observer changes nothing: RunEpisode without it gives the same result.
  auto scenario = shepherd::ParseScenario("herding-c1");
  auto factory = control::MakeShepherdFactory("rwalk", *scenario);
  sim::SimulationSettings settings;
  settings.control_steps = 60;
  auto plain = sim::RunEpisode(*scenario, settings, 11, *factory,
                               control::SheepFactory(scenario->sheep));
  ASSERT_TRUE(plain.ok());
  EXPECT_EQ(plain->score, trace.result.score);
  EXPECT_EQ(plain->cost, trace.result.cost);
}

TEST(Replay, HtmlPageIsWellFormedAndComplete) {
  const EpisodeTrace trace = Record("herding-c1", kMagentaStop, 40);
  const std::string html = RenderReplayHtml(trace);
  const auto doc = ParseXml(html);
  ASSERT_EQ(doc.error, "");
  EXPECT_NE(doc.FindById("arena-view"), nullptr);
  EXPECT_NE(doc.FindById("robots"), nullptr);
  EXPECT_NE(doc.FindById("trails"), nullptr);
  EXPECT_NE(doc.FindById("play"), nullptr);
  EXPECT_NE(doc.FindById("scrub"), nullptr);
  EXPECT_NE(doc.FindById("speed"), nullptr);
  EXPECT_NE(doc.FindById("score-chart"), nullptr);
  EXPECT_NE(doc.FindById("cursor"), nullptr);
  EXPECT_EQ(doc.CountWith("polygon", "class", "walls"), 1);
  EXPECT_EQ(doc.CountWith("circle", "class", "floor-disc"), 4);  // herding's white discs
  EXPECT_EQ(doc.FindById("scrub")->attributes.at("max"), "40");
  const auto* data = doc.FindById("trace");
  ASSERT_NE(data, nullptr);
  EXPECT_NE(data->text.find("\"shepherd\":true"), std::string::npos);
  EXPECT_EQ(html.find("http://", html.find("</svg>")), html.find("http://www.w3.org/2000/svg", html.find("</svg>")));
  EXPECT_EQ(html.find("https://"), std::string::npos);
  EXPECT_EQ(html.find("src="), std::string::npos);  // nothing loaded from elsewhere
}

TEST(Replay, SvgStillShowsEveryRobotAndTrail) {
  const EpisodeTrace trace = Record("aggregation-c2", kMagentaStop, 30);
  const auto doc = ParseXml(RenderReplaySvg(trace));
  ASSERT_EQ(doc.error, "");
  EXPECT_EQ(doc.CountWith("circle", "class", "shepherd"), 5);
  EXPECT_EQ(doc.CountWith("circle", "class", "sheep"), 10);
  EXPECT_EQ(doc.CountWith("polyline", "class", "trail"), 15);
  EXPECT_EQ(doc.CountWith("circle", "class", "floor-disc"), 0);  // aggregation: all gray
  EXPECT_EQ(doc.CountWith("circle", "fill", LedColor(sim::Led::kMagenta)), 5);
  EXPECT_EQ(doc.CountWith("circle", "fill", LedColor(sim::Led::kYellow)), 10);
}

}  // namespace
}  // namespace shepherd::experiment
