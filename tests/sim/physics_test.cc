// Physics over many random episodes: nobody leaves the arena or sinks into another robot,
// and episodes are reproducible (SPEC 1-2).
#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "gtest/gtest.h"
#include "shepherd/control/sheep.h"
#include "shepherd/control/simple_shepherds.h"
#include "shepherd/sim/episode.h"
#include "shepherd/sim/missions.h"
#include "shepherd/sim/testing/scenes.h"
#include "shepherd/sim/world.h"

namespace shepherd::sim {
namespace {

// Worst overlap between robots and worst protrusion through a wall over an episode.
class OverlapObserver : public EpisodeObserver {
 public:
  explicit OverlapObserver(const ArenaModel& arena) : walls_(arena.Walls()) {}
  void OnStep(int, std::span<const RobotSnapshot> robots) override {
    for (std::size_t i = 0; i < robots.size(); ++i) {
      const Vec2 p{robots[i].x, robots[i].y};
      for (const Wall& w : walls_) {
        worst_wall_ = std::max(worst_wall_, Dot(w.normal, p) + kRobotRadius - w.offset);
        if (Dot(w.normal, p) > w.offset) ++outside_;
      }
      for (std::size_t j = i + 1; j < robots.size(); ++j) {
        const Vec2 q{robots[j].x, robots[j].y};
        worst_pair_ = std::max(worst_pair_, 2 * kRobotRadius - (q - p).Length());
      }
    }
  }
  double worst_pair_ = 0.0, worst_wall_ = 0.0;
  int outside_ = 0;

 private:
  std::vector<Wall> walls_;
};

// Every step of every robot, for bit-for-bit comparisons.
class TraceObserver : public EpisodeObserver {
 public:
  void OnStep(int, std::span<const RobotSnapshot> robots) override {
    for (const RobotSnapshot& r : robots) {
      values.push_back(r.x);
      values.push_back(r.y);
      values.push_back(r.heading);
      values.push_back(static_cast<double>(r.led));
    }
  }
  std::vector<double> values;
};

ControllerFactory Rwalk() { return *control::BuiltinShepherdFactory("rwalk"); }

TEST(PhysicsTest, NoPassThroughAndSmallOverlapsOverManyEpisodes) {
  const SimulationSettings settings;  // k = 2 sub-steps, noise on
  double worst_pair = 0.0, worst_wall = 0.0;
  for (const Scenario& scenario : AllScenarios()) {
    for (std::uint64_t seed = 0; seed < 6; ++seed) {
      const ArenaModel arena = MissionArena(scenario.mission);
      OverlapObserver observer(arena);
      auto result = RunEpisode(scenario, settings, seed, Rwalk(),
                               control::SheepFactory(scenario.sheep), &observer);
      ASSERT_TRUE(result.ok()) << result.status();
      EXPECT_EQ(observer.outside_, 0) << ScenarioName(scenario) << " seed " << seed;
      worst_pair = std::max(worst_pair, observer.worst_pair_);
      worst_wall = std::max(worst_wall, observer.worst_wall_);
    }
  }
  // Box2D sees a contact only once the discs overlap, so a robot that meets another during a
  // sub-step sinks in for that control step by up to its closing speed x the sub-step: over
  // 360 episodes (these with 40 seeds each) the worst was 3.19 mm (3.68 mm with the previous
  // wheel model); 4 mm is the bound.
  EXPECT_LT(worst_pair, 0.004);
  EXPECT_LT(worst_wall, 0.003);
  RecordProperty("worst_pair_overlap_mm", std::to_string(worst_pair * 1000));
  RecordProperty("worst_wall_overlap_mm", std::to_string(worst_wall * 1000));
}

TEST(PhysicsTest, CrowdedScaledArenaStaysSound) {
  const SimulationSettings settings = ScaledSettings(60);
  const EpisodeLayout layout = ScaledLayout(Mission::kAggregation, 60);
  OverlapObserver observer(layout.arena);
  auto result = RunEpisode({Mission::kAggregation, SheepKind::kAttraction}, layout, settings, 3,
                           Rwalk(), control::SheepFactory(SheepKind::kAttraction), &observer);
  ASSERT_TRUE(result.ok()) << result.status();
  EXPECT_EQ(observer.outside_, 0);
  EXPECT_LT(observer.worst_pair_, 0.003);
  EXPECT_LT(observer.worst_wall_, 0.003);
}

TEST(DeterminismTest, SameSeedSameScoreAndTraceBitForBit) {
  const Scenario scenario{Mission::kHerding, SheepKind::kAttractionRepulsion};
  TraceObserver a, b;
  auto ra = RunEpisode(scenario, SimulationSettings{}, 42, Rwalk(),
                       control::SheepFactory(scenario.sheep), &a);
  auto rb = RunEpisode(scenario, SimulationSettings{}, 42, Rwalk(),
                       control::SheepFactory(scenario.sheep), &b);
  ASSERT_TRUE(ra.ok() && rb.ok());
  EXPECT_EQ(ra->score, rb->score);
  EXPECT_EQ(ra->cost, rb->cost);
  ASSERT_EQ(a.values.size(), b.values.size());
  EXPECT_TRUE(a.values == b.values);
  EXPECT_EQ(a.values.size(), 1201u * 15 * 4);
}

TEST(DeterminismTest, DifferentSeedsGiveDifferentEpisodes) {
  const Scenario scenario{Mission::kDispersion, SheepKind::kRepulsion};
  std::vector<double> scores;
  std::vector<std::vector<double>> traces;
  for (std::uint64_t seed : {1, 2, 3}) {
    TraceObserver t;
    auto r = RunEpisode(scenario, SimulationSettings{}, seed, Rwalk(),
                        control::SheepFactory(scenario.sheep), &t);
    ASSERT_TRUE(r.ok());
    scores.push_back(r->score);
    traces.push_back(t.values);
  }
  EXPECT_NE(traces[0], traces[1]);
  EXPECT_NE(traces[1], traces[2]);
  EXPECT_NE(scores[0], scores[1]);
  EXPECT_NE(scores[1], scores[2]);
}

TEST(EpisodeTest, StillShepherdsLeaveSheepWhereTheyStartOnDispersion) {
  // With no shepherd lit the sheep only react to touch: neighbours placed within proximity
  // range push apart a little, nothing else moves.
  const Scenario scenario{Mission::kDispersion, SheepKind::kAttraction};
  auto still = control::BuiltinShepherdFactory("still");
  ASSERT_TRUE(still.ok());
  auto zero = RunEpisode(scenario, [] {
    SimulationSettings s;
    s.control_steps = 0;
    return s;
  }(), 5, *still, control::SheepFactory(scenario.sheep));
  auto full = RunEpisode(scenario, SimulationSettings{}, 5, *still,
                         control::SheepFactory(scenario.sheep));
  ASSERT_TRUE(zero.ok() && full.ok());
  EXPECT_GE(full->score, zero->score);
  EXPECT_LT(full->score, zero->score + 0.1);
  EXPECT_LT(zero->score, 0.25);
  EXPECT_EQ(full->cost, -full->score);
}

TEST(EpisodeTest, RepelledSheepDisperseFromCyanShepherds) {
  // Cyan random walkers push C2 sheep apart: dispersion's F1 grows well beyond its start.
  const Scenario scenario{Mission::kDispersion, SheepKind::kRepulsion};
  ControllerFactory cyan_walk = [](int, std::uint64_t seed) -> std::unique_ptr<Controller> {
    return std::make_unique<control::RandomWalkController>(100, Led::kCyan, seed);
  };
  double total = 0.0;
  for (std::uint64_t seed = 0; seed < 4; ++seed) {
    auto r = RunEpisode(scenario, SimulationSettings{}, seed, cyan_walk,
                        control::SheepFactory(scenario.sheep));
    ASSERT_TRUE(r.ok());
    total += r->score;
  }
  EXPECT_GT(total / 4, 0.3);
}

TEST(PhysicsTest, Box2dProfilingTimerIsSwitchedOff) {
  // world.cc replaces Box2D's gettimeofday-based step timer (docs/simulator.md).
  EXPECT_TRUE(Box2dTimerDisabled());
}

// Two robots drive head-on at full speed, from start gaps that sample every phase of the
// first contact. Returns the worst overlap after any control step, and after 1.5 s of
// pushing against each other.
struct HeadOn {
  double worst = 0.0, pushing = 0.0;
};
HeadOn WorstHeadOn(int substeps) {
  SimulationSettings s = NoiselessSettings();
  s.physics_substeps = substeps;
  HeadOn result;
  for (int k = 0; k < 20; ++k) {
    const double gap = 0.1 + 0.0012 * k;
    World world(ArenaModel{}, s);
    world.AddRobot(Role::kShepherd, {-kRobotRadius - gap / 2, 0.0}, 0.0, 1);
    world.AddRobot(Role::kShepherd, {kRobotRadius + gap / 2, 0.0}, 3.14159265358979, 2);
    for (int t = 0; t < 15; ++t) {
      world.SetActuators(0, Actuators{kMaxWheelSpeed, kMaxWheelSpeed, Led::kOff});
      world.SetActuators(1, Actuators{kMaxWheelSpeed, kMaxWheelSpeed, Led::kOff});
      world.Advance();
      result.worst = std::max(result.worst, world.MaxOverlap());
    }
    result.pushing = std::max(result.pushing, world.MaxOverlap());
    // They never pass through each other.
    EXPECT_LT(world.position(0).x, world.position(1).x);
  }
  return result;
}

TEST(PhysicsTest, HeadOnOverlapIsBoundedBySubstepAndResolved) {
  // Box2D 2.4 has no speculative contacts: a contact exists only once discs overlap, so the
  // first sub-step of a contact can sink them by up to relative speed x sub-step (24 mm at
  // k = 1, 12 mm at k = 2), corrected over the next sub-steps (docs/simulator.md).
  const double closing = 2 * kMaxWheelSpeed;
  for (int k : {1, 2}) {
    const HeadOn h = WorstHeadOn(k);
    EXPECT_LE(h.worst, closing * 0.1 / k + 0.0005) << k;
    EXPECT_LT(h.pushing, 0.003) << k;
  }
  EXPECT_GT(WorstHeadOn(1).worst, WorstHeadOn(2).worst);
}

// Adaptive sub-steps (settings.substep_only_near_contact): a period in which nothing can touch
// takes one Box2D step; the motion is the same up to float rounding.
TEST(PhysicsTest, ContactFreePeriodsTakeOneStepAndMoveAsSubsteps) {
  auto drive = [](bool adaptive) {
    SimulationSettings s = NoiselessSettings();
    s.substep_only_near_contact = adaptive;
    auto world = std::make_unique<World>(ArenaModel{}, s);
    world->AddRobot(Role::kShepherd, {-0.3, 0.0}, 0.5, 1);
    world->AddRobot(Role::kShepherd, {0.3, 0.1}, 2.0, 2);
    for (int t = 0; t < 20; ++t) {
      world->Sense();
      world->SetActuators(0, Actuators{0.10, 0.12, Led::kOff});
      world->SetActuators(1, Actuators{0.12, 0.05, Led::kOff});
      world->Advance();
    }
    return world;
  };
  const std::unique_ptr<World> adaptive_world = drive(true), substeps_world = drive(false);
  const World& adaptive = *adaptive_world;
  const World& substeps = *substeps_world;
  EXPECT_EQ(adaptive.single_step_periods(), 20);
  EXPECT_EQ(substeps.single_step_periods(), 0);
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR(adaptive.position(i).x, substeps.position(i).x, 1e-6) << i;
    EXPECT_NEAR(adaptive.position(i).y, substeps.position(i).y, 1e-6) << i;
    EXPECT_NEAR(adaptive.heading(i), substeps.heading(i), 1e-6) << i;
    EXPECT_GT((adaptive.position(i) - Vec2{i == 0 ? -0.3 : 0.3, i == 0 ? 0.0 : 0.1}).Length(), 0.1);
  }
}

TEST(PhysicsTest, PeriodsThatMayTouchKeepTheirSubsteps) {
  // Head-on at full speed, sensing every step: every period from a gap the two can close in one
  // period takes the k = 2 sub-steps, so the worst overlap is k = 2's bound; far apart, one step.
  SimulationSettings s = NoiselessSettings();
  double worst = 0.0;
  std::int64_t single = 0;
  for (int k = 0; k < 20; ++k) {
    const double gap = 0.1 + 0.0012 * k;
    World world(ArenaModel{}, s);
    world.AddRobot(Role::kShepherd, {-kRobotRadius - gap / 2, 0.0}, 0.0, 1);
    world.AddRobot(Role::kShepherd, {kRobotRadius + gap / 2, 0.0}, 3.14159265358979, 2);
    for (int t = 0; t < 15; ++t) {
      world.Sense();
      world.SetActuators(0, Actuators{kMaxWheelSpeed, kMaxWheelSpeed, Led::kOff});
      world.SetActuators(1, Actuators{kMaxWheelSpeed, kMaxWheelSpeed, Led::kOff});
      world.Advance();
      worst = std::max(worst, world.MaxOverlap());
    }
    single += world.single_step_periods();
    EXPECT_LT(world.position(0).x, world.position(1).x);
  }
  EXPECT_LE(worst, 2 * kMaxWheelSpeed * 0.1 / 2 + 0.0005);
  EXPECT_GT(single, 0);        // the first periods, 10 cm apart and more
  EXPECT_LT(single, 20 * 15);  // not the ones near contact
}

TEST(EpisodeTest, BadSettingsNameTheField) {
  SimulationSettings s;
  s.physics_substeps = 0;
  auto r = RunEpisode({}, s, 1, Rwalk(), control::SheepFactory(SheepKind::kAttraction));
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), absl::StatusCode::kInvalidArgument);
  // The simulator runs the one validator (its bounds: tests/common/simulation_settings_test.cc).
  EXPECT_EQ(r.status().message(), ValidateSimulationSettings(s).message());
}

}  // namespace
}  // namespace shepherd::sim
