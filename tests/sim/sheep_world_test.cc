// The sheep controllers (SPEC 3) driving bodies in the simulated world.
#include <memory>
#include <vector>

#include "gtest/gtest.h"
#include "shepherd/control/sheep.h"
#include "shepherd/control/simple_shepherds.h"
#include "shepherd/sim/episode.h"
#include "shepherd/sim/testing/scenes.h"
#include "shepherd/sim/world.h"

namespace shepherd::sim {
namespace {

using control::Sheep;

// Runs `steps` control steps; robot 0 is a sheep of `kind`, the others hold still with their
// LEDs, or drive straight at full speed if `pushers`.
void RunSheep(World& world, Sheep& sheep, int steps, bool pushers = false) {
  for (int t = 0; t < steps; ++t) {
    world.Sense();
    Actuators act;
    sheep.Step(world.readings(0), act);
    world.SetActuators(0, act);
    for (int i = 1; i < world.num_robots(); ++i) {
      const double v = pushers ? kMaxWheelSpeed : 0.0;
      world.SetActuators(i, Actuators{v, v, world.led(i)});
    }
    world.Advance();
  }
}

double DistanceAfter(SheepKind kind, Led shepherd_led, int steps) {
  const Vec2 shepherd{0.3, 0.1};
  auto world = MakeScene(ArenaModel{}, std::vector<ScenePlacement>{
                                           {Role::kSheep, {0.0, 0.0}, 2.0, Led::kYellow},
                                           {Role::kShepherd, shepherd, 0.0, shepherd_led}});
  Sheep sheep(kind);
  RunSheep(*world, sheep, steps);
  return (world->position(0) - shepherd).Length();
}

const double kStart = Vec2{0.3, 0.1}.Length();

TEST(SheepWorldTest, C1FollowsMagentaAndIgnoresCyan) {
  EXPECT_LT(DistanceAfter(SheepKind::kAttraction, Led::kMagenta, 30), kStart - 0.1);
  EXPECT_NEAR(DistanceAfter(SheepKind::kAttraction, Led::kCyan, 30), kStart, 1e-6);
}

TEST(SheepWorldTest, C2FleesCyanAndIgnoresMagenta) {
  // It flees until the shepherd is out of camera range (0.40 m), then stops.
  EXPECT_GT(DistanceAfter(SheepKind::kRepulsion, Led::kCyan, 30), 0.39);
  EXPECT_NEAR(DistanceAfter(SheepKind::kRepulsion, Led::kMagenta, 30), kStart, 1e-6);
}

TEST(SheepWorldTest, C3DoesBoth) {
  EXPECT_LT(DistanceAfter(SheepKind::kAttractionRepulsion, Led::kMagenta, 30), kStart - 0.1);
  EXPECT_GT(DistanceAfter(SheepKind::kAttractionRepulsion, Led::kCyan, 30), 0.39);
}

TEST(SheepWorldTest, SheepReachingWhiteHaltsAndTurnsOffForGood) {
  // A C1 sheep lured by a magenta shepherd across the edge of a white disc.
  ArenaModel arena;
  arena.discs.push_back({{0.3, 0.0}, 0.15, FloorColor::kWhite});
  auto world = MakeScene(arena, std::vector<ScenePlacement>{
                                    {Role::kSheep, {0.0, 0.0}, 0.0, Led::kYellow},
                                    {Role::kShepherd, {0.38, 0.0}, 0.0, Led::kMagenta}});
  Sheep sheep(SheepKind::kAttraction);
  RunSheep(*world, sheep, 40);
  EXPECT_TRUE(sheep.halted());
  EXPECT_EQ(world->led(0), Led::kOff);
  const Vec2 stopped = world->position(0);
  EXPECT_LE((stopped - Vec2{0.3, 0.0}).Length(), 0.15 + kRobotRadius);
  RunSheep(*world, sheep, 30);
  EXPECT_NEAR((world->position(0) - stopped).Length(), 0.0, 1e-6);
  EXPECT_EQ(world->led(0), Led::kOff);
}

TEST(SheepWorldTest, StandingSheepSleepsAndATouchWakesItAndItMovesAway) {
  // A shepherd (unlit) drives straight into the back of the sheep from 0.4 m away.
  auto world = MakeScene(ArenaModel{}, std::vector<ScenePlacement>{
                                           {Role::kSheep, {0.0, 0.0}, 0.0, Led::kYellow},
                                           {Role::kShepherd, {-0.4, 0.0}, 0.0, Led::kOff}});
  Sheep sheep(SheepKind::kRepulsion);
  RunSheep(*world, sheep, 10);  // shepherd still: nothing moves for 1 s
  EXPECT_TRUE(world->IsAsleep(0));
  EXPECT_EQ(world->position(0), (Vec2{0.0, 0.0}));
  RunSheep(*world, sheep, 60, /*pushers=*/true);
  // The shepherd went on to x = 0.317 (0.32 less its first tick's ramp); the sheep, woken,
  // got out of its way (sideways: its rear rays see the shepherd off its axis) and never
  // let it through.
  EXPECT_NEAR(world->position(1).x, 0.3174, 1e-3);
  EXPECT_GT((world->position(0) - world->position(1)).Length(), 2 * kRobotRadius - 0.003);
  EXPECT_GT(world->position(0).Length(), 0.1);
  EXPECT_LT(world->MaxOverlap(), 0.003);
}

TEST(SheepWorldTest, SleepingSheepWakesWhenItsControllerDrivesIt) {
  // An unlit shepherd stands 0.3 m away; after 1 s the C1 sheep sleeps. Then the shepherd
  // lights up magenta and the sheep, woken by its own wheels, walks to it.
  auto world = MakeScene(ArenaModel{}, std::vector<ScenePlacement>{
                                           {Role::kSheep, {0.0, 0.0}, 0.0, Led::kYellow},
                                           {Role::kShepherd, {0.3, 0.0}, 0.0, Led::kOff}});
  Sheep sheep(SheepKind::kAttraction);
  RunSheep(*world, sheep, 10);
  ASSERT_TRUE(world->IsAsleep(0));
  world->SetActuators(1, Actuators{0.0, 0.0, Led::kMagenta});
  RunSheep(*world, sheep, 15);
  EXPECT_FALSE(world->IsAsleep(0));
  EXPECT_GT(world->position(0).x, 0.1);
}

// Controller::Reads lets the simulator skip what a controller does not read in a step (sheep
// read no yellow and nothing once halted, R-Walk no camera). The same controllers claiming
// everything must give the same episode bit for bit.
class ClaimsEverything final : public Controller {
 public:
  explicit ClaimsEverything(std::unique_ptr<Controller> inner) : inner_(std::move(inner)) {}
  void Step(const Readings& in, Actuators& out) override { inner_->Step(in, out); }
  SensorReads Reads() const override { return SensorReads::All(); }

 private:
  std::unique_ptr<Controller> inner_;
};

class TraceObserver final : public EpisodeObserver {
 public:
  void OnStep(int, std::span<const RobotSnapshot> robots) override {
    for (const RobotSnapshot& r : robots) trace.insert(trace.end(), {r.x, r.y, r.heading});
  }
  std::vector<double> trace;
};

TEST(SheepWorldTest, SkippedReadingsChangeNothing) {
  const ControllerFactory rwalk = *control::BuiltinShepherdFactory("rwalk");
  // Walkers showing cyan and magenta, so that every kind of sheep has something to see.
  const ControllerFactory lit = [](int index, std::uint64_t seed) -> std::unique_ptr<Controller> {
    return std::make_unique<control::RandomWalkController>(
        100, index % 2 == 0 ? Led::kCyan : Led::kMagenta, seed);
  };
  auto claiming = [](ControllerFactory f) -> ControllerFactory {
    return [f](int index, std::uint64_t seed) -> std::unique_ptr<Controller> {
      return std::make_unique<ClaimsEverything>(f(index, seed));
    };
  };
  EXPECT_EQ(rwalk(0, 1)->Reads().camera_colors, 0);
  for (SheepKind kind : {SheepKind::kRepulsion, SheepKind::kAttraction,
                         SheepKind::kAttractionRepulsion}) {
    const ControllerFactory sheep = control::SheepFactory(kind);
    EXPECT_NE(sheep(0, 1)->Reads().camera_colors, kAllCameraColors);
    const Scenario scenario{Mission::kHerding, kind};
    for (const ControllerFactory& shepherds : {rwalk, lit}) {
      for (std::uint64_t seed : {3u, 4u}) {
        TraceObserver skipped, full;
        auto a = RunEpisode(scenario, SimulationSettings{}, seed, shepherds, sheep, &skipped);
        auto b = RunEpisode(scenario, SimulationSettings{}, seed, claiming(shepherds),
                            claiming(sheep), &full);
        ASSERT_TRUE(a.ok() && b.ok());
        EXPECT_EQ(a->score, b->score);
        EXPECT_EQ(skipped.trace, full.trace);  // every pose of every step, exactly
      }
    }
  }
}

}  // namespace
}  // namespace shepherd::sim
