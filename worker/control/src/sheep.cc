#include "shepherd/control/sheep.h"

#include "shepherd/control/behaviours.h"

namespace shepherd::control {

Sheep::Sheep(shepherd::SheepKind kind)
    : attracted_(kind == shepherd::SheepKind::kAttraction ||
                 kind == shepherd::SheepKind::kAttractionRepulsion),
      repelled_(kind == shepherd::SheepKind::kRepulsion ||
                kind == shepherd::SheepKind::kAttractionRepulsion) {}

sim::SensorReads Sheep::Reads() const {
  if (halted_) return sim::SensorReads::None();
  std::uint8_t colors = 0;
  if (repelled_) colors |= sim::CameraColorBit(sim::CameraColor::kCyan);
  if (attracted_) colors |= sim::CameraColorBit(sim::CameraColor::kMagenta);
  return {colors, true};
}

void Sheep::Step(const sim::Readings& in, sim::Actuators& out) {
  if (halted_ || in.ground == sim::FloorColor::kWhite) {
    halted_ = true;
    out = sim::Actuators{0.0, 0.0, sim::Led::kOff};
    return;
  }
  out.led = sim::Led::kYellow;
  if (repelled_ && in.color(sim::CameraColor::kCyan).seen) {
    SteerTowards(ElusionDirection(in, sim::CameraColor::kCyan), out);
  } else if (attracted_ && in.color(sim::CameraColor::kMagenta).seen) {
    SteerTowards(FollowingDirection(in, sim::CameraColor::kMagenta), out);
  } else if (in.proximity_vector.Length() >= 0.1) {
    SteerTowards(-in.proximity_vector, out);
  } else {
    out.left_speed = 0.0;
    out.right_speed = 0.0;
  }
}

sim::ControllerFactory SheepFactory(shepherd::SheepKind kind) {
  return [kind](int /*index*/, std::uint64_t /*seed*/) -> std::unique_ptr<sim::Controller> {
    return std::make_unique<Sheep>(kind);
  };
}

}  // namespace shepherd::control
