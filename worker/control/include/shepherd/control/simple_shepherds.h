// Built-in shepherd controllers that need no design: "still" (stand still, LEDs off; a
// baseline for tests) and "rwalk" (SPEC 7's R-Walk: exploration with tau = 100, LEDs off).
#pragma once

#include <cstdint>
#include <string_view>

#include "absl/status/statusor.h"
#include "shepherd/common/rng.h"
#include "shepherd/control/behaviours.h"
#include "shepherd/control_interface/robot_io.h"

namespace shepherd::control {

// Wheels 0, LEDs off, every step.
class StillController final : public sim::Controller {
 public:
  void Step(const sim::Readings& in, sim::Actuators& out) override;
  sim::SensorReads Reads() const override { return sim::SensorReads::None(); }
};

// Exploration(tau) with a fixed LED colour and its own generator seeded by `seed`.
class RandomWalkController final : public sim::Controller {
 public:
  RandomWalkController(int tau, sim::Led led, std::uint64_t seed);
  void Step(const sim::Readings& in, sim::Actuators& out) override;
  sim::SensorReads Reads() const override { return {0, true}; }  // P only, no camera

 private:
  Exploration exploration_;
  sim::Led led_;
  Rng rng_;
};

// "still" or "rwalk"; anything else: InvalidArgument naming the text and the valid names.
absl::StatusOr<sim::ControllerFactory> BuiltinShepherdFactory(std::string_view name);

}  // namespace shepherd::control
