#include "shepherd/replay/trace.h"

#include <memory>
#include <string>
#include <utility>

#include "absl/strings/str_cat.h"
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
    std::vector<sim::Vec2> scored;
    for (int i = 0; i < trace_->scored_count; ++i) {
      const sim::RobotSnapshot& r = robots[trace_->scored_first + i];
      scored.push_back({r.x, r.y});
    }
    trace_->score.push_back(sim::ObjectiveValue(trace_->objective, trace_->arena, scored));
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

std::string ObjectiveLabel(const sim::EpisodeSetup& setup) {
  const sim::Objective& o = setup.objective;
  const std::string group = setup.groups[o.group].name;
  const char* better = o.maximise ? "higher is better" : "lower is better";
  std::string label;
  if (o.term == sim::ObjectiveTerm::kMeanDistanceToCentroid) {
    label = absl::StrCat("F1: mean distance to the ", group, "'s centre (m), ", better);
  } else {
    const char* colour = o.patch_color == sim::FloorColor::kWhite   ? "white"
                         : o.patch_color == sim::FloorColor::kBlack ? "black"
                                                                    : "gray";
    label = absl::StrCat("F2: ", group, " outside the ", colour,
                         setup.arena.rects.empty() ? " discs, " : " patches, ", better);
  }
  if (o.mean_over_time) label += " (mean over time)";
  return label;
}

absl::StatusOr<EpisodeTrace> RecordEpisode(const sim::EpisodeSetup& setup,
                                           const sim::SimulationSettings& settings,
                                           std::uint64_t seed, std::string name,
                                           std::string controller_label) {
  if (setup.objective.group < 0 || setup.objective.group >= static_cast<int>(setup.groups.size())) {
    return absl::InvalidArgumentError("the objective's group is not a group of the episode");
  }
  EpisodeTrace trace;
  trace.name = std::move(name);
  trace.objective = setup.objective;
  trace.score_label = ObjectiveLabel(setup);
  trace.arena = setup.arena;
  trace.controller = std::move(controller_label);
  trace.seed = seed;
  trace.control_period = settings.control_period;
  int robots = 0;
  for (int g = 0; g < static_cast<int>(setup.groups.size()); ++g) {
    const sim::RobotGroup& group = setup.groups[g];
    if (group.count < 0 || group.count > shepherd::kMaxRobots - robots) {
      return absl::InvalidArgumentError("too many robots");
    }
    if (g == setup.objective.group) trace.scored_first = robots, trace.scored_count = group.count;
    (group.role == sim::Role::kShepherd ? trace.shepherds : trace.sheep) += group.count;
    robots += group.count;
  }
  trace.steps.reserve(settings.control_steps + 1);
  trace.score.reserve(settings.control_steps + 1);
  trace.sensed.assign(1, std::vector<RobotSensed>(robots));
  // Every robot's controller wrapped to write down what it sensed.
  sim::EpisodeSetup recorded = setup;
  for (int g = 0, first = 0; g < static_cast<int>(recorded.groups.size()); ++g) {
    sim::RobotGroup& group = recorded.groups[g];
    if (group.controllers) group.controllers = Sensing(group.controllers, first, robots, &trace);
    first += group.count;
  }
  Recorder recorder(&trace);
  auto result = sim::RunEpisode(recorded, settings, seed, &recorder);
  if (!result.ok()) return result.status();
  trace.result = *result;
  return trace;
}

absl::StatusOr<EpisodeTrace> RecordEpisode(const shepherd::Scenario& scenario,
                                           const sim::SimulationSettings& settings,
                                           std::uint64_t seed,
                                           const sim::ControllerFactory& shepherds,
                                           std::string controller_label) {
  if (absl::Status s = shepherd::ValidateSimulationSettings(settings); !s.ok()) return s;
  const sim::EpisodeLayout layout = sim::MissionLayout(scenario.mission);
  sim::EpisodeSetup setup;
  setup.arena = layout.arena;
  const sim::StartRegion start{{}, layout.start_radius};
  setup.groups.push_back({"shepherds", sim::Role::kShepherd, settings.shepherds, start, sim::Led::kOff, shepherds});
  setup.groups.push_back({"sheep", sim::Role::kSheep, settings.sheep, start, sim::Led::kYellow,
                          control::SheepFactory(scenario.sheep)});
  setup.objective = sim::MissionObjective(scenario.mission);
  return RecordEpisode(setup, settings, seed, shepherd::ScenarioName(scenario), std::move(controller_label));
}

}  // namespace shepherd::experiment
