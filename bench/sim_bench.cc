// Simulator benchmarks: full episodes (SPEC 9). See docs/performance.md.
//   build/bench/sim_bench --benchmark_repetitions=5
// Each iteration is one whole 120 s episode (placement, 1200 control steps with sensing,
// controllers and physics, scoring) with a fresh seed.
#include <sys/resource.h>

#include <cmath>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "benchmark/benchmark.h"
#include "shepherd/control/shepherd_factory.h"
#include "shepherd/control/sheep.h"
#include "shepherd/control/simple_shepherds.h"
#include "shepherd/sim/episode.h"
#include "shepherd/common/rng.h"
#include "shepherd/sim/testing/scenes.h"
#include "shepherd/sim/world.h"

namespace shepherd::sim {
namespace {

double PeakRssMegabytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;  // ru_maxrss is in kilobytes on Linux
}

void RunEpisodes(benchmark::State& state, const Scenario& scenario, const EpisodeLayout& layout,
                 const SimulationSettings& settings,
                 const ControllerFactory& shepherds = *control::BuiltinShepherdFactory("rwalk")) {
  const ControllerFactory sheep = control::SheepFactory(scenario.sheep);
  std::uint64_t seed = 1;
  double score = 0.0;
  for (auto _ : state) {
    auto result = RunEpisode(scenario, layout, settings, seed++, shepherds, sheep);
    if (!result.ok()) {
      state.SkipWithError(std::string(result.status().message()).c_str());
      return;
    }
    score += result->score;
    benchmark::DoNotOptimize(score);
  }
  state.counters["robots"] = settings.shepherds + settings.sheep;
  state.counters["peak_rss_MB"] = PeakRssMegabytes();
  state.counters["mean_score"] = score / static_cast<double>(state.iterations());
}

const Scenario kHerdingC2{Mission::kHerding, SheepKind::kRepulsion};

// The reference episode: 5 R-Walk shepherds, 10 C2 sheep, herding arena, k = 2.
void BM_HerdingEpisode(benchmark::State& state) {
  RunEpisodes(state, kHerdingC2, MissionLayout(Mission::kHerding), SimulationSettings{});
}
BENCHMARK(BM_HerdingEpisode)->Unit(benchmark::kMillisecond);

// The same with k = 1, 2, 3, 4 physics sub-steps per control step.
void BM_HerdingEpisodeSubsteps(benchmark::State& state) {
  SimulationSettings settings;
  settings.physics_substeps = static_cast<int>(state.range(0));
  RunEpisodes(state, kHerdingC2, MissionLayout(Mission::kHerding), settings);
}
BENCHMARK(BM_HerdingEpisodeSubsteps)->DenseRange(1, 4)->Unit(benchmark::kMillisecond);

// Sleeping off, to measure what sleeping standing sheep saves.
void BM_HerdingEpisodeNoSleep(benchmark::State& state) {
  SimulationSettings settings;
  settings.sleeping = false;
  RunEpisodes(state, kHerdingC2, MissionLayout(Mission::kHerding), settings);
}
BENCHMARK(BM_HerdingEpisodeNoSleep)->Unit(benchmark::kMillisecond);

// Larger swarms at the paper's density: 15, 30, 60, 120 robots (a third shepherds).
void BM_ScaledHerdingEpisode(benchmark::State& state) {
  const int robots = static_cast<int>(state.range(0));
  RunEpisodes(state, kHerdingC2, ScaledLayout(Mission::kHerding, robots), ScaledSettings(robots));
}
BENCHMARK(BM_ScaledHerdingEpisode)->Arg(15)->Arg(30)->Arg(60)->Arg(120)->Unit(benchmark::kMillisecond);

// The same for aggregation, whose start disc is the whole arena (robots spread out, unlike
// herding's crowded centre): the per-robot cost should stay flat.
void BM_ScaledAggregationEpisode(benchmark::State& state) {
  const int robots = static_cast<int>(state.range(0));
  RunEpisodes(state, {Mission::kAggregation, SheepKind::kRepulsion},
              ScaledLayout(Mission::kAggregation, robots), ScaledSettings(robots));
}
BENCHMARK(BM_ScaledAggregationEpisode)->Arg(15)->Arg(30)->Arg(60)->Arg(120)->Unit(benchmark::kMillisecond);

// Designed shepherds (what users' jobs run, not R-Walk): designs of the large experiment
// (docs/results/large/designs), k = 2, 5 shepherds and 10 sheep of the scenario.
void BM_DesignedEpisode(benchmark::State& state, const char* design, Scenario scenario) {
  std::ifstream in(std::string(SHEPHERD_DESIGNS_DIR) + "/" + design);
  std::stringstream text;
  text << in.rdbuf();
  auto shepherds = control::MakeShepherdFactory(text.str(), scenario);
  if (!in || !shepherds.ok()) {
    state.SkipWithError((std::string("cannot load ") + design).c_str());
    return;
  }
  RunEpisodes(state, scenario, MissionLayout(scenario.mission), SimulationSettings{}, *shepherds);
}
const Scenario kAggregationC2{Mission::kAggregation, SheepKind::kRepulsion};
BENCHMARK_CAPTURE(BM_DesignedEpisode, pistacchio_herding_c2, "pistacchio-herding-c2-1.fsm",
                  kHerdingC2)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_DesignedEpisode, evocmy_herding_c2, "evocmy-herding-c2-1.genome",
                  kHerdingC2)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_DesignedEpisode, pistacchio_aggregation_c2,
                  "pistacchio-aggregation-c2-1.fsm", kAggregationC2)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_DesignedEpisode, evocmy_aggregation_c2, "evocmy-aggregation-c2-1.genome",
                  kAggregationC2)->Unit(benchmark::kMillisecond);

// Sensing on a fixed scene: 15 robots in the herding start disc (radius 0.25 m, all within
// camera range of each other), 1000 Sense() calls an iteration, noise off; Arg 1: a third of
// them lit in each colour, Arg 0: all unlit. Lit minus unlit is the camera's cost; the same
// scene and calls before and after a model change compare it (docs/performance.md).
void BM_SenseLitCrowd(benchmark::State& state) {
  std::vector<ScenePlacement> robots;
  Rng rng(7);
  const Led leds[] = {Led::kCyan, Led::kMagenta, Led::kYellow};
  while (robots.size() < 15) {
    const Vec2 p = 0.25 * std::sqrt(rng.Uniform()) * Vec2::FromAngle(6.283185307179586 * rng.Uniform());
    bool free = true;
    for (const ScenePlacement& r : robots) free = free && (r.position - p).Length() > 0.075;
    const Led led = state.range(0) != 0 ? leds[robots.size() % 3] : Led::kOff;
    if (free) robots.push_back({Role::kSheep, p, 6.283185307179586 * rng.Uniform(), led});
  }
  auto world = MakeScene(MissionArena(Mission::kHerding), robots);
  double sum = 0.0;
  for (auto _ : state) {
    for (int i = 0; i < 1000; ++i) {
      world->Sense();
      sum += world->readings(0).camera[0].vector.x;
    }
    benchmark::DoNotOptimize(sum);
  }
}
BENCHMARK(BM_SenseLitCrowd)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace shepherd::sim

BENCHMARK_MAIN();
