// FsmController::CameraColorsRead: the simulator computes only the colours a machine reads, so
// a machine must name every colour it reads. The same machines claiming every colour must give
// the same episodes bit for bit (every pose of every step); a colour left out that a state or a
// condition reads would change them.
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

TEST(FsmCameraColorsTest, NamesTheColoursOfStatesAndConditions) {
  // State 0 follows magenta (5), state 1 explores; state 1's condition detects cyan (6).
  auto fsm = ParseFsm(
      "--nstates 2 --s0 8 --clr0 5 --cle0 0 --n0 1 --n0x0 0 --c0x0 5 --p0x0 0.5 "
      "--s1 0 --rwm1 10 --cle1 4 --n1 1 --n1x0 0 --c1x0 7 --p1x0 0.5 --l1x0 6");
  ASSERT_TRUE(fsm.ok()) << fsm.status();
  EXPECT_EQ(FsmCameraColors(*fsm),
            CameraColorBit(CameraColor::kMagenta) | CameraColorBit(CameraColor::kCyan));
  auto explorer = ParseFsm("--nstates 1 --s0 0 --rwm0 50 --cle0 4");  // shows yellow, reads none
  ASSERT_TRUE(explorer.ok()) << explorer.status();
  EXPECT_EQ(FsmCameraColors(*explorer), 0);
  EXPECT_EQ(FsmController(std::make_shared<const Fsm>(*explorer), 1).CameraColorsRead(), 0);
}

class ClaimsEveryColour final : public sim::Controller {
 public:
  explicit ClaimsEveryColour(std::unique_ptr<sim::Controller> inner) : inner_(std::move(inner)) {}
  void Step(const sim::Readings& in, sim::Actuators& out) override { inner_->Step(in, out); }
  std::uint8_t CameraColorsRead() const override { return sim::kAllCameraColors; }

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

TEST(FsmCameraColorsTest, SkippedColoursChangeNoEpisode) {
  Rng rng(15);
  SimulationSettings settings;
  settings.control_steps = 400;
  int reading_some = 0;
  for (int round = 0; round < 16; ++round) {
    const Fsm fsm = RandomFsm(rng, 4);
    ASSERT_TRUE(ValidateFsm(fsm).ok());
    if (FsmCameraColors(fsm) != 0 && FsmCameraColors(fsm) != sim::kAllCameraColors) {
      ++reading_some;
    }
    const sim::ControllerFactory machine = FsmControllerFactory(fsm);
    const sim::ControllerFactory claiming = [machine](int i, std::uint64_t seed) {
      return std::unique_ptr<sim::Controller>(
          std::make_unique<ClaimsEveryColour>(machine(i, seed)));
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
  EXPECT_GE(reading_some, 4);  // the rounds do test machines that leave colours out
}

}  // namespace
}  // namespace shepherd::control
