#include "shepherd/job/scenario_spec.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "shepherd/job/job_spec.h"
#include "testing/temp_dir.h"

namespace shepherd {
namespace {

using ::testing::HasSubstr;

std::string SourceFile(const std::string& relative) {
  const char* dir = std::getenv("SHEPHERD_SOURCE_DIR");
  std::ifstream in(std::string(dir != nullptr ? dir : ".") + "/" + relative);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A valid scenario of neither the nine: a hexagon, two black patches, 20 sheep.
constexpr char kHexagon[] = R"(name: "two-pens"
arena { regular { sides: 6 apothem: 1.2 } }
floor {
  discs { x: 0.7 y: 0 radius: 0.25 color: BLACK }
  rectangles { x_min: -0.95 y_min: -0.2 x_max: -0.55 y_max: 0.2 color: BLACK }
}
designed { count: 5 start { radius: 0.3 } }
others { count: 20 start { radius: 0.3 } sheep { kind: C2 halt_on: BLACK } }
objective { term: OUTSIDE_PATCHES group: "sheep" patch_color: BLACK }
control_steps: 300
)";

absl::Status Resolve(const std::string& text) {
  return ResolveScenario(text, "s.txtpb").status();
}

TEST(ScenarioSpecTest, TheNineFilesAreBuiltInAndValid) {
  for (const Scenario& s : AllScenarios()) {
    const std::string name = ScenarioName(s);
    const std::string file = SourceFile("configs/scenarios/" + name + ".txtpb");
    ASSERT_FALSE(file.empty()) << name;
    EXPECT_EQ(std::string(PaperScenarioText(s)), file) << name;
    auto resolved = ResolveScenario(file, name);
    ASSERT_TRUE(resolved.ok()) << resolved.status();
    EXPECT_EQ(resolved->spec.name(), name);
    // Their settings are SPEC 1-2's defaults.
    const SimulationSettings defaults;
    EXPECT_EQ(resolved->settings.shepherds, defaults.shepherds);
    EXPECT_EQ(resolved->settings.sheep, defaults.sheep);
    EXPECT_EQ(resolved->settings.control_steps, defaults.control_steps);
    EXPECT_EQ(resolved->settings.control_period, defaults.control_period);
    EXPECT_EQ(resolved->settings.camera_range, defaults.camera_range);
  }
}

TEST(ScenarioSpecTest, AScenarioOfNeitherTheNineIsAccepted) {
  auto resolved = ResolveScenario(kHexagon, "hex.txtpb");
  ASSERT_TRUE(resolved.ok()) << resolved.status();
  EXPECT_EQ(resolved->settings.shepherds, 5);
  EXPECT_EQ(resolved->settings.sheep, 20);
  EXPECT_EQ(resolved->settings.control_steps, 300);
  EXPECT_EQ(GroupName(resolved->spec, 0), "shepherds");
  EXPECT_EQ(GroupName(resolved->spec, 1), "sheep");
}

TEST(ScenarioSpecTest, ASyntaxErrorNamesFileLineAndColumn) {
  auto r = ResolveScenario("name: \"x\"\narena { regular { sides: 6 apothme: 1 } }\n", "bad.txtpb");
  ASSERT_FALSE(r.ok());
  EXPECT_THAT(std::string(r.status().message()), HasSubstr("bad.txtpb:2:28:"));
  EXPECT_THAT(std::string(r.status().message()), HasSubstr("apothme"));
}

TEST(ScenarioSpecTest, ARuleErrorNamesTheFieldAndWhereItIs) {
  std::string text = kHexagon;
  text.replace(text.find("others { count: 20 start { radius: 0.3 }"), 40,
               "others { count: 20 start { radius: 1.3 }");
  auto r = ResolveScenario(text, "hex.txtpb");
  ASSERT_FALSE(r.ok());
  // Line 8, the `start` of the first other group.
  EXPECT_THAT(std::string(r.status().message()),
              HasSubstr("hex.txtpb:8:20: others[0].start: the start disc of radius 1.3 m"));
}

TEST(ScenarioSpecTest, WhatCannotBePlacedOrScoredIsRefused) {
  struct Case {
    std::string from, to, error;
  };
  const Case cases[] = {
      {"count: 20", "count: 200", "others[0].count: 205 robots do not fit the start disc"},
      {"count: 20 start { radius: 0.3 }", "count: 20 start { x: 0.2 radius: 0.3 }",
       "others[0].start: overlaps the start disc of designed"},
      {"patch_color: BLACK", "patch_color: WHITE", "objective.patch_color: the floor has no WHITE patch"},
      {"group: \"sheep\"", "group: \"goats\"", "objective.group: 'goats' names no group"},
      {"term: OUTSIDE_PATCHES", "term: TERM_UNSPECIFIED", "objective.term: missing"},
      {"sides: 6", "sides: 2", "arena.regular.sides: must be in [3, 64], got 2"},
      {"apothem: 1.2", "apothem: -1", "arena.regular.apothem: must be > 0"},
      {"apothem: 1.2", "apothem: nan", "arena.regular.apothem: must be > 0"},
      {"radius: 0.25", "radius: 0", "floor.discs[0].radius: must be in (0"},
      {"x_max: -0.55", "x_max: -1.55", "floor.rectangles[0]: needs x_min < x_max"},
      {"sheep { kind: C2 halt_on: BLACK }", "", "others[0]: missing its software"},
      {"sheep { kind: C2 halt_on: BLACK }", "evocmy: \"evocmy 1 2\"", "others[0].evocmy:"},
      {"sheep { kind: C2 halt_on: BLACK }", "fsm: \"rwalk\"", "others[0].fsm: must be an FSM string"},
      {"designed { count: 5", "designed { fsm: \"--nstates 1\" count: 5", "designed: has no software"},
      {"designed { count: 5 ", "designed { ", "designed.count: missing"},
      {"name: \"two-pens\"", "name: \"\"", "name: missing"},
      {"control_steps: 300", "control_steps: -1", "simulation.control_steps must be in"},
      {"control_steps: 300", "robot { proximity_noise: 2 }", "simulation.proximity_noise must be in [0, 1]"},
      {"control_steps: 300", "robot { proximity_range: 0.5 }", "simulation.proximity_range must be in (0, 0.06]"},
      {"control_steps: 300", "robot { max_wheel_speed: 0 }", "simulation.max_wheel_speed must be in (0, 1]"},
  };
  for (const Case& c : cases) {
    std::string text = kHexagon;
    const std::size_t at = text.find(c.from);
    ASSERT_NE(at, std::string::npos) << c.from;
    text.replace(at, c.from.size(), c.to);
    absl::Status s = Resolve(text);
    EXPECT_FALSE(s.ok()) << c.to;
    EXPECT_THAT(std::string(s.message()), HasSubstr(c.error)) << c.to;
  }
}

TEST(ScenarioSpecTest, ConvexArenasMustTurnLeftAroundTheCentre) {
  auto with = [](const std::string& vertices) {
    std::string text = kHexagon;
    text.replace(text.find("regular { sides: 6 apothem: 1.2 }"), 33, "convex { " + vertices + " }");
    return Resolve(text);
  };
  const std::string square =
      "vertices { x: -1.2 y: -1.2 } vertices { x: 1.2 y: -1.2 } vertices { x: 1.2 y: 1.2 } "
      "vertices { x: -1.2 y: 1.2 }";
  EXPECT_TRUE(with(square).ok()) << with(square);
  // Clockwise.
  EXPECT_THAT(std::string(with("vertices { x: -1.2 y: -1.2 } vertices { x: -1.2 y: 1.2 } "
                               "vertices { x: 1.2 y: 1.2 } vertices { x: 1.2 y: -1.2 }")
                              .message()),
              HasSubstr("counter-clockwise"));
  // Around a point other than (0, 0).
  EXPECT_THAT(std::string(with("vertices { x: 1 y: 1 } vertices { x: 3 y: 1 } vertices { x: 3 y: 3 } "
                               "vertices { x: 1 y: 3 }")
                              .message()),
              HasSubstr("(0, 0)"));
  EXPECT_THAT(std::string(with("vertices { x: 0 y: 0 } vertices { x: 1 y: 0 }").message()),
              HasSubstr("3 to 64 corners"));
}

TEST(ScenarioSpecTest, AJobsSimulationFieldsOverrideTheScenario) {
  proto::SimulationSettings sim;
  sim.set_sheep(12);
  sim.set_control_steps(50);
  sim.set_physics_substeps(3);
  auto r = ResolveScenario(kHexagon, "hex.txtpb", sim);
  ASSERT_TRUE(r.ok()) << r.status();
  EXPECT_EQ(r->spec.others(0).count(), 12);
  EXPECT_EQ(r->settings.sheep, 12);
  EXPECT_EQ(r->settings.control_steps, 50);
  EXPECT_EQ(r->settings.physics_substeps, 3);
  sim.set_sheep(500);
  EXPECT_THAT(std::string(ResolveScenario(kHexagon, "hex.txtpb", sim).status().message()),
              HasSubstr("others[0].count: 505 robots do not fit"));
}

TEST(ScenarioSpecTest, TooLongATextIsRefused) {
  std::string text = kHexagon;
  text.append(kMaxScenarioTextBytes, ' ');
  EXPECT_THAT(std::string(Resolve(text).message()), HasSubstr("at most 65536 bytes"));
  EXPECT_FALSE(Resolve(std::string("\0\xff\xfe binary", 10)).ok());
}

TEST(ScenarioSpecTest, AJobFileNamingAScenarioFileCarriesItsText) {
  const std::filesystem::path dir = test_support::UniqueTempDir("scenario-spec-test");
  const std::filesystem::path scenario = dir / "hex.txtpb";
  std::ofstream(scenario) << kHexagon;
  const std::filesystem::path job = dir / "job.txtpb";
  std::ofstream(job) << "name: \"j\" method: METHOD_PISTACCHIO scenario: \"hex.txtpb\" budget: 10 seed: 1\n";
  auto spec = LoadJobSpecFile(job.string());
  ASSERT_TRUE(spec.ok()) << spec.status();
  EXPECT_EQ(spec->scenario(), "two-pens");
  EXPECT_EQ(spec->scenario_text(), kHexagon);
  EXPECT_TRUE(ValidateJobSpec(*spec).ok());
  // The master refuses a spec whose name and text disagree, or a bare path.
  proto::JobSpec other = *spec;
  other.set_scenario("herding-c2");
  EXPECT_THAT(std::string(ValidateJobSpec(other).message()), HasSubstr("scenario: must be the scenario file's name"));
  other = *spec;
  other.clear_scenario_text();
  other.set_scenario("hex.txtpb");
  EXPECT_THAT(std::string(ValidateJobSpec(other).message()), HasSubstr("is a file"));
  other = *spec;
  other.mutable_engine()->add_instances("herding-c2");
  EXPECT_THAT(std::string(ValidateJobSpec(other).message()), HasSubstr("engine.instances"));
  // A bad scenario file is refused with its own name and position.
  std::ofstream(scenario) << "name: \"x\"\narena { regular { sides: 1 apothem: 1 } }\n";
  auto bad = LoadJobSpecFile(job.string());
  ASSERT_FALSE(bad.ok());
  EXPECT_THAT(std::string(bad.status().message()), HasSubstr("hex.txtpb:2:19: arena.regular.sides"));
  std::filesystem::remove(scenario);
  EXPECT_THAT(std::string(LoadJobSpecFile(job.string()).status().message()), HasSubstr("scenario"));
}

}  // namespace
}  // namespace shepherd
