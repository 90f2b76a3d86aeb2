// FsmController::Reads: the simulator computes only what a machine's next step reads (the
// state's behaviour and, unless the state is being entered, its conditions), so a machine must
// name everything it reads. The same machines claiming everything must give the same episodes
// bit for bit (every pose of every step); a colour or P left out that a step reads would change
// them.
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "gtest/gtest.h"
#include "random_fsm.h"
#include "shepherd/common/rng.h"
#include "shepherd/control/fsm.h"
#include "shepherd/control/fsm_string.h"
#include "shepherd/control/sheep.h"
#include "shepherd/sim/episode.h"

namespace shepherd::control {
namespace {

using sim::CameraColor;
using sim::CameraColorBit;

TEST(FsmReadsTest, NamesWhatBehavioursAndConditionsRead) {
  // State 0 follows magenta (5), its condition is the floor; state 1 stops, its condition
  // detects cyan (6).
  auto fsm = ParseFsm(
      "--nstates 2 --s0 8 --clr0 5 --cle0 0 --n0 1 --n0x0 0 --c0x0 1 --p0x0 0.5 "
      "--s1 1 --cle1 4 --n1 1 --n1x0 0 --c1x0 7 --p1x0 0.5 --l1x0 6");
  ASSERT_TRUE(fsm.ok()) << fsm.status();
  const FsmState& follow = fsm->states[0];
  const FsmState& stop = fsm->states[1];
  EXPECT_EQ(FsmStateReads(follow, false).camera_colors, CameraColorBit(CameraColor::kMagenta));
  EXPECT_EQ(FsmStateReads(follow, true).camera_colors, CameraColorBit(CameraColor::kMagenta));
  EXPECT_TRUE(FsmStateReads(follow, true).proximity);
  EXPECT_EQ(FsmStateReads(stop, false).camera_colors, 0);  // entering: no condition tested
  EXPECT_EQ(FsmStateReads(stop, true).camera_colors, CameraColorBit(CameraColor::kCyan));
  EXPECT_FALSE(FsmStateReads(stop, true).proximity);
  // A new controller enters state 0.
  FsmController controller(std::make_shared<const Fsm>(*fsm), 1);
  EXPECT_EQ(controller.Reads().camera_colors, CameraColorBit(CameraColor::kMagenta));
}

class ClaimsEverything final : public sim::Controller {
 public:
  explicit ClaimsEverything(std::unique_ptr<sim::Controller> inner) : inner_(std::move(inner)) {}
  void Step(const sim::Readings& in, sim::Actuators& out) override { inner_->Step(in, out); }
  sim::SensorReads Reads() const override { return sim::SensorReads::All(); }

 private:
  std::unique_ptr<sim::Controller> inner_;
};

class TraceObserver final : public sim::EpisodeObserver {
 public:
  void OnStep(int, std::span<const sim::RobotSnapshot> robots) override {
    for (const sim::RobotSnapshot& r : robots) trace.insert(trace.end(), {r.x, r.y, r.heading});
  }
  std::vector<double> trace;
};

TEST(FsmReadsTest, SkippedReadingsChangeNoEpisode) {
  Rng rng(15);
  SimulationSettings settings;
  settings.control_steps = 400;
  int leaving_some_out = 0;
  for (int round = 0; round < 16; ++round) {
    const Fsm fsm = RandomFsm(rng, 4);
    ASSERT_TRUE(ValidateFsm(fsm).ok());
    for (const FsmState& s : fsm.states) {
      const sim::SensorReads r = FsmStateReads(s, true);
      leaving_some_out += r.camera_colors != sim::kAllCameraColors || !r.proximity;
    }
    const sim::ControllerFactory machine = FsmControllerFactory(fsm);
    const sim::ControllerFactory claiming = [machine](int i, std::uint64_t seed) {
      return std::unique_ptr<sim::Controller>(std::make_unique<ClaimsEverything>(machine(i, seed)));
    };
    const Scenario scenario{round % 2 == 0 ? Mission::kHerding : Mission::kAggregation,
                            static_cast<SheepKind>(round % 3)};
    const sim::ControllerFactory sheep = SheepFactory(scenario.sheep);
    TraceObserver skipped, full;
    auto a = sim::RunEpisode(scenario, settings, 100 + round, machine, sheep, &skipped);
    auto b = sim::RunEpisode(scenario, settings, 100 + round, claiming, sheep, &full);
    ASSERT_TRUE(a.ok() && b.ok());
    EXPECT_EQ(a->score, b->score) << "round " << round;
    EXPECT_EQ(skipped.trace, full.trace) << "round " << round;
  }
  EXPECT_GE(leaving_some_out, 8);  // the rounds do test states that leave something out
}

}  // namespace
}  // namespace shepherd::control
