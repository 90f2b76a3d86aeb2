#include "shepherd/eval/scenario_world.h"

#include <cmath>
#include <functional>
#include <numbers>
#include <utility>

#include "absl/strings/str_cat.h"
#include "shepherd/control/sheep.h"
#include "shepherd/control/shepherd_factory.h"

namespace shepherd::eval {
namespace {

sim::FloorColor FloorColorOf(proto::FloorSpec::Color c, sim::FloorColor fallback) {
  switch (c) {
    case proto::FloorSpec::GRAY: return sim::FloorColor::kGray;
    case proto::FloorSpec::WHITE: return sim::FloorColor::kWhite;
    case proto::FloorSpec::BLACK: return sim::FloorColor::kBlack;
    default: return fallback;
  }
}

sim::Led LedOf(proto::GroupSpec::Led led, sim::Led fallback) {
  switch (led) {
    case proto::GroupSpec::OFF: return sim::Led::kOff;
    case proto::GroupSpec::CYAN: return sim::Led::kCyan;
    case proto::GroupSpec::MAGENTA: return sim::Led::kMagenta;
    case proto::GroupSpec::YELLOW: return sim::Led::kYellow;
    default: return fallback;
  }
}

sim::CameraColor CameraColorOf(proto::GroupSpec::Led led, sim::CameraColor fallback) {
  switch (led) {
    case proto::GroupSpec::CYAN: return sim::CameraColor::kCyan;
    case proto::GroupSpec::MAGENTA: return sim::CameraColor::kMagenta;
    case proto::GroupSpec::YELLOW: return sim::CameraColor::kYellow;
    default: return fallback;
  }
}

sim::ArenaModel ArenaOf(const proto::ScenarioSpec& spec) {
  sim::ArenaModel arena;
  if (spec.arena().has_regular()) {
    arena.sides = spec.arena().regular().sides();
    arena.apothem = spec.arena().regular().apothem();
    arena.first_wall_angle = spec.arena().regular().rotation_deg() * std::numbers::pi / 180.0;
  } else {
    for (const proto::Point& p : spec.arena().convex().vertices()) arena.corners.push_back({p.x(), p.y()});
    arena.sides = static_cast<int>(arena.corners.size());
  }
  const proto::FloorSpec& floor = spec.floor();
  arena.base_floor = FloorColorOf(floor.base(), sim::FloorColor::kGray);
  for (const auto& d : floor.discs()) {
    arena.discs.push_back({{d.x(), d.y()}, d.radius(), FloorColorOf(d.color(), sim::FloorColor::kWhite)});
  }
  for (const auto& r : floor.rectangles()) {
    arena.rects.push_back({{r.x_min(), r.y_min()}, {r.x_max(), r.y_max()},
                           FloorColorOf(r.color(), sim::FloorColor::kWhite)});
  }
  return arena;
}

control::SheepRules SheepRulesOf(const proto::SheepRules& p) {
  using shepherd::SheepKind;
  const SheepKind kind = p.kind() == proto::SheepRules::C1   ? SheepKind::kAttraction
                         : p.kind() == proto::SheepRules::C2 ? SheepKind::kRepulsion
                                                             : SheepKind::kAttractionRepulsion;
  control::SheepRules rules = control::SheepRules::Of(kind);
  rules.repelled_by = CameraColorOf(p.repelled_by(), rules.repelled_by);
  rules.attracted_by = CameraColorOf(p.attracted_by(), rules.attracted_by);
  if (p.never_halt()) {
    rules.halt_on.reset();
  } else {
    rules.halt_on = FloorColorOf(p.halt_on(), sim::FloorColor::kWhite);
  }
  if (p.has_obstacle_threshold()) rules.obstacle_threshold = p.obstacle_threshold();
  rules.shows = LedOf(p.shows(), sim::Led::kYellow);
  return rules;
}

}  // namespace

absl::StatusOr<std::shared_ptr<const ScenarioWorld>> BuildScenarioWorld(const ResolvedScenario& resolved) {
  auto world = std::make_shared<ScenarioWorld>();
  world->spec = resolved.spec;
  world->settings = resolved.settings;
  const proto::ScenarioSpec& spec = world->spec;
  if (auto paper = shepherd::ParseScenario(spec.name()); paper.ok()) world->paper = *paper;
  sim::EpisodeSetup& setup = world->setup;
  setup.arena = ArenaOf(spec);
  for (int g = 0; g <= spec.others_size(); ++g) {
    const proto::GroupSpec& group = g == 0 ? spec.designed() : spec.others(g - 1);
    sim::RobotGroup out;
    out.name = GroupName(spec, g);
    out.role = g == 0 ? sim::Role::kShepherd : sim::Role::kSheep;
    out.count = group.count();
    out.start = {{group.start().x(), group.start().y()}, group.start().radius()};
    out.led = LedOf(group.led(), g == 0 ? sim::Led::kOff : sim::Led::kYellow);
    const std::string field = g == 0 ? "designed" : absl::StrCat("others[", g - 1, "]");
    switch (group.software_case()) {
      case proto::GroupSpec::kSheep: out.controllers = control::SheepFactory(SheepRulesOf(group.sheep())); break;
      case proto::GroupSpec::kFsm:
      case proto::GroupSpec::kEvocmy: {
        const bool fsm = group.software_case() == proto::GroupSpec::kFsm;
        auto factory = control::MakeShepherdFactory(fsm ? group.fsm() : group.evocmy(), shepherd::Scenario{});
        if (!factory.ok()) {
          return absl::InvalidArgumentError(
              absl::StrCat(field, fsm ? ".fsm: " : ".evocmy: ", factory.status().message()));
        }
        out.controllers = *std::move(factory);
        break;
      }
      case proto::GroupSpec::SOFTWARE_NOT_SET: break;  // the designed group (checked)
    }
    setup.groups.push_back(std::move(out));
  }
  const proto::ObjectiveSpec& o = spec.objective();
  setup.objective.term = o.term() == proto::ObjectiveSpec::OUTSIDE_PATCHES
                             ? sim::ObjectiveTerm::kOutsidePatches
                             : sim::ObjectiveTerm::kMeanDistanceToCentroid;
  for (int g = 0; g <= spec.others_size(); ++g) {
    if (GroupName(spec, g) == o.group()) setup.objective.group = g;
  }
  setup.objective.maximise = o.maximise();
  setup.objective.mean_over_time = o.when() == proto::ObjectiveSpec::MEAN_OVER_TIME;
  setup.objective.patch_color = FloorColorOf(o.patch_color(), sim::FloorColor::kWhite);
  return std::shared_ptr<const ScenarioWorld>(std::move(world));
}

absl::StatusOr<std::shared_ptr<const ScenarioWorld>> LoadScenarioWorld(
    std::string_view text, std::string_view source_name, const proto::SimulationSettings& simulation) {
  auto resolved = ResolveScenario(text, source_name, simulation);
  if (!resolved.ok()) return resolved.status();
  return BuildScenarioWorld(*resolved);
}

absl::StatusOr<std::shared_ptr<const ScenarioWorld>> ScenarioCache::Get(
    std::string_view instance, std::string_view text, const proto::SimulationSettings& simulation) {
  const bool named = text.empty();
  if (named) {
    auto scenario = shepherd::ParseScenario(instance);
    if (!scenario.ok()) return scenario.status();
    text = PaperScenarioText(*scenario);
  }
  const std::string settings = simulation.SerializeAsString();
  const std::size_t hash = std::hash<std::string_view>()(text) ^ (std::hash<std::string>()(settings) * 31);
  auto find = [&]() -> std::shared_ptr<const ScenarioWorld> {
    for (const Entry& e : worlds_) {
      if (e.hash == hash && e.simulation == settings && e.text == text) return e.world;
    }
    return nullptr;
  };
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (auto world = find()) return world;
  }
  // Built outside the lock: two threads may build the same world; both are the same.
  auto world = LoadScenarioWorld(text, named ? instance : std::string_view("scenario"), simulation);
  if (!world.ok()) return world.status();
  std::lock_guard<std::mutex> lock(mutex_);
  ++builds_;
  if (auto existing = find()) return existing;
  worlds_.push_back({hash, settings, std::string(text), *world});
  if (worlds_.size() > kMaxWorlds) worlds_.pop_front();
  return *world;
}

std::size_t ScenarioCache::builds() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return builds_;
}

}  // namespace shepherd::eval
