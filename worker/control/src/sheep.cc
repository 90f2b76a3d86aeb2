#include "shepherd/control/sheep.h"

#include "shepherd/control/behaviours.h"

namespace shepherd::control {

SheepRules SheepRules::Of(shepherd::SheepKind kind) {
  SheepRules rules;
  rules.attracted = kind == shepherd::SheepKind::kAttraction ||
                    kind == shepherd::SheepKind::kAttractionRepulsion;
  rules.repelled = kind == shepherd::SheepKind::kRepulsion ||
                   kind == shepherd::SheepKind::kAttractionRepulsion;
  return rules;
}

Sheep::Sheep(shepherd::SheepKind kind) : rules_(SheepRules::Of(kind)) {}

Sheep::Sheep(const SheepRules& rules) : rules_(rules) {}

sim::SensorReads Sheep::Reads() const {
  if (halted_) return sim::SensorReads::None();
  std::uint8_t colors = 0;
  if (rules_.repelled) colors |= sim::CameraColorBit(rules_.repelled_by);
  if (rules_.attracted) colors |= sim::CameraColorBit(rules_.attracted_by);
  return {colors, true};
}

void Sheep::Step(const sim::Readings& in, sim::Actuators& out) {
  if (halted_ || (rules_.halt_on && in.ground == *rules_.halt_on)) {
    halted_ = true;
    out = sim::Actuators{0.0, 0.0, sim::Led::kOff};
    return;
  }
  out.led = rules_.shows;
  if (rules_.repelled && in.color(rules_.repelled_by).seen) {
    SteerTowards(ElusionDirection(in, rules_.repelled_by), out);
  } else if (rules_.attracted && in.color(rules_.attracted_by).seen) {
    SteerTowards(FollowingDirection(in, rules_.attracted_by), out);
  } else if (in.proximity_vector.Length() >= rules_.obstacle_threshold) {
    SteerTowards(-in.proximity_vector, out);
  } else {
    out.left_speed = 0.0;
    out.right_speed = 0.0;
  }
}

sim::ControllerFactory SheepFactory(shepherd::SheepKind kind) {
  return SheepFactory(SheepRules::Of(kind));
}

sim::ControllerFactory SheepFactory(const SheepRules& rules) {
  return [rules](int /*index*/, std::uint64_t /*seed*/) -> std::unique_ptr<sim::Controller> {
    return std::make_unique<Sheep>(rules);
  };
}

}  // namespace shepherd::control
