#include "shepherd/control/design_space.h"

#include <fstream>
#include <sstream>
#include <string>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "shepherd/control/fsm_string.h"
#include "shepherd/control/manual_designs.h"
#include "shepherd/control/shepherd_factory.h"

namespace shepherd::control {
namespace {

using ::testing::HasSubstr;

std::string ReadSourceFile(const std::string& relative) {
  const char* root = std::getenv("SHEPHERD_SOURCE_DIR");
  std::ifstream in(std::string(root ? root : ".") + "/" + relative);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(DesignSpaceTest, ShippedFileIsTheCompiledOne) {
  EXPECT_EQ(ReadSourceFile("configs/pistacchio/parameters.txt"), PistacchioParametersText());
}

TEST(DesignSpaceTest, SpaceHasSpecsShape) {
  const ParameterSpace& space = PistacchioSpace();
  // NumStates + 4 states x (S, RWM, ANG, CLR, CLE, N + 4 x (N, C, P, L)).
  EXPECT_EQ(space.size(), 1 + 4 * (6 + 4 * 4));
  EXPECT_EQ(space.NumFreeParameters(), space.size());
  const Parameter& s2 = space.parameters()[space.IndexOf("S2")];
  EXPECT_EQ(s2.type, ParameterType::kCategorical);
  EXPECT_THAT(s2.values, ::testing::ElementsAre("0", "1", "6", "8", "9"));
  const Parameter& ang = space.parameters()[space.IndexOf("ANG1")];
  EXPECT_EQ(ang.type, ParameterType::kReal);
  EXPECT_EQ(ang.lower, -90);
  EXPECT_EQ(ang.upper, 90);
  // N_ixj's domain depends on NumStates.
  Configuration c(space.size(), kInactive);
  c[space.IndexOf("NumStates")] = 3;
  EXPECT_EQ(space.Upper(space.IndexOf("N2x1"), c), 1);
}

TEST(DesignSpaceTest, ConditionsFollowSpec) {
  const ParameterSpace& space = PistacchioSpace();
  auto config = ConfigurationFromFsm(*ParseFsm(
      "--nstates 2 --s0 0 --rwm0 50 --cle0 5 --n0 1 --n0x0 0 --c0x0 7 --p0x0 0.5 --l0x0 4 "
      "--s1 8 --clr1 4 --cle1 6 --n1 1 --n1x0 0 --c1x0 5 --p1x0 0.1"));
  ASSERT_TRUE(config.ok()) << config.status();
  auto active = [&](const char* name) { return space.IsActive(space.IndexOf(name), *config); };
  EXPECT_TRUE(active("RWM0"));
  EXPECT_FALSE(active("ANG0"));
  EXPECT_FALSE(active("CLR0"));
  EXPECT_TRUE(active("CLR1"));
  EXPECT_FALSE(active("S2"));
  EXPECT_FALSE(active("CLE2"));
  EXPECT_TRUE(active("N0x0"));
  EXPECT_FALSE(active("N0x1"));
  EXPECT_TRUE(active("L0x0"));
  EXPECT_FALSE(active("L1x0"));
  EXPECT_FALSE(active("RWM2"));
  EXPECT_FALSE(active("N2"));
}

TEST(DesignSpaceTest, InvalidConfigurationNamesTheParameter) {
  const ParameterSpace& space = PistacchioSpace();
  auto config = ConfigurationFromFsm(*ParseFsm("--nstates 1 --s0 1 --cle0 0"));
  ASSERT_TRUE(config.ok());
  Configuration bad = *config;
  bad[space.IndexOf("CLE0")] = 7;
  EXPECT_THAT(FsmFromConfiguration(bad).status().message(), HasSubstr("CLE0"));
  bad = *config;
  bad[space.IndexOf("RWM0")] = 5;
  EXPECT_THAT(FsmFromConfiguration(bad).status().message(), HasSubstr("RWM0"));
}

TEST(ManualDesignsTest, OneValidDesignWithAnIdeaPerScenario) {
  const auto designs = AllManualDesigns();
  ASSERT_EQ(designs.size(), 9u);
  for (const auto& scenario : shepherd::AllScenarios()) {
    auto d = ManualDesignFor(scenario);
    ASSERT_TRUE(d.ok()) << d.status();
    EXPECT_EQ(d->scenario, shepherd::ScenarioName(scenario));
    EXPECT_FALSE(d->idea.empty());
    auto fsm = ParseFsm(d->fsm_string);
    ASSERT_TRUE(fsm.ok()) << fsm.status();
    EXPECT_LE(fsm->states.size(), 4u);
    // The shipped file is the compiled one.
    auto file = ParseManualDesignText(
        d->scenario, ReadSourceFile("configs/manual/" + d->scenario + ".fsm"));
    ASSERT_TRUE(file.ok()) << file.status();
    EXPECT_EQ(file->fsm_string, d->fsm_string);
  }
}

TEST(ManualDesignsTest, CommentsAreStripped) {
  auto d = ParseManualDesignText("x", "# idea one\n--nstates 1 --s0 1\n# more\n--cle0 4\n");
  ASSERT_TRUE(d.ok()) << d.status();
  EXPECT_EQ(d->idea, "idea one more");
  EXPECT_EQ(d->fsm_string, "--nstates 1 --s0 1 --cle0 4");
  EXPECT_THAT(ParseManualDesignText("x", "# idea\n--nstates 1").status().message(),
              HasSubstr("manual design x: FSM string: --s0: missing"));
}

TEST(ShepherdFactoryTest, AcceptsEveryKindOfController) {
  const shepherd::Scenario scenario{shepherd::Mission::kHerding, shepherd::SheepKind::kRepulsion};
  std::string genome = "evocmy";
  for (int i = 0; i < 192; ++i) genome += " 0.5";
  for (const std::string& text :
       {std::string("--nstates 1 --s0 1 --cle0 4"), genome, std::string("rwalk"),
        std::string("still"), std::string("manual"), std::string("  rwalk\n"),
        std::string("# comment\n--nstates 1 --s0 1 --cle0 4\n")}) {
    auto f = MakeShepherdFactory(text, scenario);
    ASSERT_TRUE(f.ok()) << text.substr(0, 20) << ": " << f.status();
    auto c = (*f)(0, 42);
    ASSERT_NE(c, nullptr);
    sim::Readings in;
    sim::Actuators out;
    c->Step(in, out);
  }
  auto still = (*MakeShepherdFactory("still", scenario))(0, 1);
  sim::Actuators out;
  out.left_speed = 1;
  still->Step(sim::Readings{}, out);
  EXPECT_EQ(out.left_speed, 0.0);
  EXPECT_EQ(out.led, sim::Led::kOff);
  auto rwalk = (*MakeShepherdFactory("rwalk", scenario))(0, 1);
  rwalk->Step(sim::Readings{}, out);
  EXPECT_EQ(out.left_speed, sim::kMaxWheelSpeed);
  EXPECT_EQ(out.led, sim::Led::kOff);
}

TEST(ShepherdFactoryTest, ErrorsComeFromTheParsers) {
  const shepherd::Scenario scenario;
  EXPECT_THAT(MakeShepherdFactory("--nstates 1 --s0 1", scenario).status().message(),
              HasSubstr("--cle0: missing"));
  EXPECT_THAT(MakeShepherdFactory("evocmy 1 2", scenario).status().message(),
              HasSubstr("2 weights, need 192"));
  EXPECT_THAT(MakeShepherdFactory("walk", scenario).status().message(),
              HasSubstr("'walk' is none of"));
  EXPECT_EQ(kRWalkFsmString, PrintFsm(*ParseFsm(kRWalkFsmString)));
}

}  // namespace
}  // namespace shepherd::control
