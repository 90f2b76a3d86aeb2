#include "shepherd/replay/trace.h"

#include <memory>
#include <utility>

#include "shepherd/control/fsm.h"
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

// Passes every call to the robot's own controller and writes down what it was given (and its
// FSM state after the step) in trace->sensed; changes nothing of what the controller does.
class SensingController final : public sim::Controller {
 public:
  SensingController(std::unique_ptr<sim::Controller> inner, int robot, int robots,
                    EpisodeTrace* trace)
      : inner_(std::move(inner)), robot_(robot), robots_(robots), trace_(trace) {}
  void Step(const sim::Readings& in, sim::Actuators& out) override {
    inner_->Step(in, out);
    ++step_;
    if (trace_->sensed.size() <= static_cast<std::size_t>(step_)) {
      trace_->sensed.resize(step_ + 1, std::vector<RobotSensed>(robots_));
    }
    RobotSensed& sensed = trace_->sensed[step_][robot_];
    sensed.in = in;
    if (auto* fsm = dynamic_cast<const control::FsmController*>(inner_.get())) {
      sensed.fsm_state = fsm->current_state();
    }
  }

 private:
  std::unique_ptr<sim::Controller> inner_;
  int robot_, robots_;
  int step_ = 0;
  EpisodeTrace* trace_;
};

sim::ControllerFactory Sensing(sim::ControllerFactory factory, int first_robot, int robots,
                               EpisodeTrace* trace) {
  return [factory = std::move(factory), first_robot, robots, trace](
             int index, std::uint64_t seed) -> std::unique_ptr<sim::Controller> {
    auto inner = factory(index, seed);
    if (inner == nullptr) return inner;
    return std::make_unique<SensingController>(std::move(inner), first_robot + index, robots,
                                               trace);
  };
}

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
  const int robots = settings.shepherds + settings.sheep;
  trace.sensed.assign(1, std::vector<RobotSensed>(robots));
  auto result = sim::RunEpisode(scenario, layout, settings, seed,
                                Sensing(shepherds, 0, robots, &trace),
                                Sensing(control::SheepFactory(scenario.sheep), settings.shepherds,
                                        robots, &trace),
                                &recorder);
  if (!result.ok()) return result.status();
  trace.result = *result;
  return trace;
}

}  // namespace shepherd::experiment
