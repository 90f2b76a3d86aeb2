#include "shepherd/control/design_space.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <fstream>
#include <functional>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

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

// SPEC 4's grammar of Pistacchio machines, written here independently of parameters.txt: the
// parameters in FSM-string order, their types, domains and when each is active.
struct ExpectedParameter {
  std::string name;
  ParameterType type;
  std::vector<std::string> values;  // categorical
  double lower = 0, upper = 0;      // integer / real; upper < lower: NumStates - 2
  // Whether the parameter is active, given the (active) values so far by name; a categorical
  // value is its text, a number its value.
  std::function<bool(const std::map<std::string, std::string>&)> active;
};

std::vector<ExpectedParameter> Spec4Grammar() {
  using Values = std::map<std::string, std::string>;
  auto num = [](const Values& v, const std::string& name) {
    auto it = v.find(name);
    return it == v.end() ? -1.0 : std::stod(it->second);
  };
  auto is = [](const Values& v, const std::string& name, std::initializer_list<const char*> any) {
    auto it = v.find(name);
    if (it == v.end()) return false;
    for (const char* a : any) {
      if (it->second == a) return true;
    }
    return false;
  };
  const std::vector<std::string> behaviours = {"0", "1", "6", "8", "9"};  // SPEC 4 behaviours
  const std::vector<std::string> conditions = {"0", "1", "2", "5", "7"};  // SPEC 4 conditions
  const std::vector<std::string> colours = {"4", "5", "6"};
  const std::vector<std::string> emitted = {"0", "4", "5", "6"};
  std::vector<ExpectedParameter> g;
  g.push_back({"NumStates", ParameterType::kInteger, {}, 1, 4, [](const Values&) { return true; }});
  for (int i = 0; i < 4; ++i) {
    const std::string s = std::to_string(i);
    const std::string state = "S" + s, out = "N" + s;
    // State i exists when the machine has more than i states; only machines of 2 or more states
    // have transitions.
    auto exists = [=](const Values& v) { return num(v, "NumStates") > i; };
    auto has_transitions = [=](const Values& v) { return num(v, "NumStates") > std::max(1, i); };
    g.push_back({state, ParameterType::kCategorical, behaviours, 0, 0, exists});
    g.push_back({"RWM" + s, ParameterType::kInteger, {}, 1, 100,
                 [=](const Values& v) { return is(v, state, {"0"}); }});
    g.push_back({"ANG" + s, ParameterType::kReal, {}, -90, 90,
                 [=](const Values& v) { return is(v, state, {"6"}); }});
    g.push_back({"CLR" + s, ParameterType::kCategorical, colours, 0, 0,
                 [=](const Values& v) { return is(v, state, {"8", "9"}); }});
    g.push_back({"CLE" + s, ParameterType::kCategorical, emitted, 0, 0, exists});
    g.push_back({out, ParameterType::kInteger, {}, 1, 4, has_transitions});
    for (int j = 0; j < 4; ++j) {
      const std::string x = s + "x" + std::to_string(j);
      auto used = [=](const Values& v) { return num(v, out) > j; };
      g.push_back({"N" + x, ParameterType::kInteger, {}, 0, -1, used});
      g.push_back({"C" + x, ParameterType::kCategorical, conditions, 0, 0, used});
      g.push_back({"P" + x, ParameterType::kReal, {}, 0, 1, used});
      g.push_back({"L" + x, ParameterType::kCategorical, colours, 0, 0,
                   [=](const Values& v) { return is(v, "C" + x, {"7"}); }});
    }
  }
  return g;
}

std::string Lowercase(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// `space` has exactly Spec4Grammar(): names and switches in order, types, domains, and the
// activity of every parameter over random machines drawn from the grammar itself.
void ExpectSpec4Grammar(const ParameterSpace& space) {
  const std::vector<ExpectedParameter> grammar = Spec4Grammar();
  ASSERT_EQ(space.size(), static_cast<int>(grammar.size()));
  for (std::size_t k = 0; k < grammar.size(); ++k) {
    const ExpectedParameter& e = grammar[k];
    const Parameter& p = space.parameters()[space.file_order()[k]];
    SCOPED_TRACE(e.name);
    EXPECT_EQ(p.name, e.name);
    // The FSM string's switches: --nstates, then the lowercase names (--s0, --n0x1, ...).
    EXPECT_EQ(p.switch_text, e.name == "NumStates" ? "--nstates " : "--" + Lowercase(e.name) + " ");
    EXPECT_EQ(p.type, e.type);
    EXPECT_FALSE(p.fixed);
    EXPECT_FALSE(p.log_scale);
    if (e.type == ParameterType::kCategorical) {
      EXPECT_EQ(p.values, e.values);
    } else if (e.upper < e.lower) {
      EXPECT_EQ(p.lower_text, "0");
      EXPECT_NE(p.upper_expr, nullptr);  // NumStates - 2, checked per machine below
    } else {
      EXPECT_EQ(p.lower, e.lower);
      EXPECT_EQ(p.upper, e.upper);
    }
  }
  std::mt19937_64 rng(20240517);
  for (int round = 0; round < 3000; ++round) {
    std::map<std::string, std::string> values;
    Configuration config(space.size(), kInactive);
    for (const ExpectedParameter& e : grammar) {
      const int i = space.IndexOf(e.name);
      ASSERT_GE(i, 0) << e.name;
      const bool active = e.active(values);
      ASSERT_EQ(space.IsActive(i, config), active) << e.name << " in " << space.ToCommandLine(config);
      if (!active) continue;
      if (e.type == ParameterType::kCategorical) {
        const std::size_t v = rng() % e.values.size();
        config[i] = static_cast<double>(v);
        values[e.name] = e.values[v];
        continue;
      }
      const double lower = e.upper < e.lower ? 0 : e.lower;
      const double upper = e.upper < e.lower ? std::stod(values.at("NumStates")) - 2 : e.upper;
      EXPECT_EQ(space.Lower(i, config), lower) << e.name;
      EXPECT_EQ(space.Upper(i, config), upper) << e.name;
      // Integers anywhere in the domain; reals on a grid of quarters that includes both ends.
      const double step = e.type == ParameterType::kInteger ? 1.0 : 0.25;
      const auto steps = static_cast<std::uint64_t>((upper - lower) / step);
      config[i] = lower + step * static_cast<double>(rng() % (steps + 1));
      values[e.name] = std::to_string(config[i]);
    }
    ASSERT_TRUE(space.Validate(config).ok()) << space.Validate(config);
  }
}

TEST(DesignSpaceTest, ShippedFileHasSpec4Grammar) {
  const char* root = std::getenv("SHEPHERD_SOURCE_DIR");
  ASSERT_NE(root, nullptr) << "run through ctest (SHEPHERD_SOURCE_DIR)";
  auto parsed = ParameterSpace::ParseIrace(ReadSourceFile("configs/pistacchio/parameters.txt"));
  ASSERT_TRUE(parsed.ok()) << parsed.status();
  ExpectSpec4Grammar(*parsed);
}

TEST(DesignSpaceTest, CompiledSpaceHasSpec4Grammar) { ExpectSpec4Grammar(PistacchioSpace()); }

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
