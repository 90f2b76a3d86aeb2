// The sheep's fixed control software (SPEC 3): C1 attraction, C2 repulsion, C3 both.
// Black boxes to every design method; they use Pistacchio's behaviours (behaviours.h).
#pragma once

#include <memory>

#include "shepherd/control_interface/robot_io.h"
#include "shepherd/common/scenario.h"

namespace shepherd::control {

// One sheep. Each step the first rule that applies decides: (1) white floor -> halt, LEDs off,
// for the rest of the run; (2) repelled and cyan seen -> elude cyan; (3) attracted and magenta
// seen -> follow magenta; (4) |P| >= 0.1 -> drive along -P at full speed; (5) stop.
// Otherwise it shows yellow. Deterministic: it draws no random numbers.
class Sheep final : public sim::Controller {
 public:
  explicit Sheep(shepherd::SheepKind kind);
  void Step(const sim::Readings& in, sim::Actuators& out) override;
  // Rules 2-4 read cyan if repelled, magenta if attracted, and P; a halted sheep reads only
  // the ground (rule 1). Never yellow.
  sim::SensorReads Reads() const override;
  bool halted() const { return halted_; }

 private:
  bool attracted_;
  bool repelled_;
  bool halted_ = false;
};

// Makes Sheep(kind) for every robot of the group (index and seed unused).
sim::ControllerFactory SheepFactory(shepherd::SheepKind kind);

}  // namespace shepherd::control
