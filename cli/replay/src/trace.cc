#include "shepherd/replay/trace.h"

#include <utility>

#include "shepherd/control/sheep.h"
#include "shepherd/sim/missions.h"

namespace shepherd::experiment {
namespace {

class Recorder final : public sim::EpisodeObserver {
 public:
  explicit Recorder(EpisodeTrace* trace) : trace_(trace) {}
  void OnStep(int step, std::span<const sim::RobotSnapshot> robots) override {
    if (static_cast<int>(trace_->steps.size()) != step) return;  // steps arrive in order
    trace_->steps.emplace_back(robots.begin(), robots.end());
    std::vector<sim::Vec2> sheep;
    for (const auto& r : robots) {
      if (r.role == sim::Role::kSheep) sheep.push_back({r.x, r.y});
    }
    trace_->score.push_back(
        sim::ScoreMission(trace_->scenario.mission, trace_->arena, sheep).score);
  }

 private:
  EpisodeTrace* trace_;
};

}  // namespace

absl::StatusOr<EpisodeTrace> RecordEpisode(const shepherd::Scenario& scenario,
                                           const sim::SimulationSettings& settings,
                                           std::uint64_t seed,
                                           const sim::ControllerFactory& shepherds,
                                           std::string controller_label) {
  EpisodeTrace trace;
  trace.scenario = scenario;
  const sim::EpisodeLayout layout = sim::MissionLayout(scenario.mission);
  trace.arena = layout.arena;
  trace.controller = std::move(controller_label);
  trace.seed = seed;
  trace.shepherds = settings.shepherds;
  trace.sheep = settings.sheep;
  trace.control_period = settings.control_period;
  trace.steps.reserve(settings.control_steps + 1);
  trace.score.reserve(settings.control_steps + 1);
  Recorder recorder(&trace);
  auto result = sim::RunEpisode(scenario, layout, settings, seed, shepherds,
                                control::SheepFactory(scenario.sheep), &recorder);
  if (!result.ok()) return result.status();
  trace.result = *result;
  return trace;
}

}  // namespace shepherd::experiment
