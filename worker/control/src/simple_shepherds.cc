#include "shepherd/control/simple_shepherds.h"

#include <memory>
#include <string>

namespace shepherd::control {

void StillController::Step(const sim::Readings& /*in*/, sim::Actuators& out) {
  out = sim::Actuators{0.0, 0.0, sim::Led::kOff};
}

RandomWalkController::RandomWalkController(int tau, sim::Led led, std::uint64_t seed)
    : exploration_(tau), led_(led), rng_(seed) {}

void RandomWalkController::Step(const sim::Readings& in, sim::Actuators& out) {
  exploration_.Step(in, rng_, out);
  out.led = led_;
}

absl::StatusOr<sim::ControllerFactory> BuiltinShepherdFactory(std::string_view name) {
  if (name == "still") {
    return sim::ControllerFactory(
        [](int, std::uint64_t) -> std::unique_ptr<sim::Controller> {
          return std::make_unique<StillController>();
        });
  }
  if (name == "rwalk") {
    return sim::ControllerFactory(
        [](int, std::uint64_t seed) -> std::unique_ptr<sim::Controller> {
          return std::make_unique<RandomWalkController>(100, sim::Led::kOff, seed);
        });
  }
  return absl::InvalidArgumentError("unknown shepherd controller '" + std::string(name) +
                                    "' (still, rwalk)");
}

}  // namespace shepherd::control
