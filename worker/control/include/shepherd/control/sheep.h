// The sheep's fixed control software (SPEC 3): C1 attraction, C2 repulsion, C3 both, with
// their constants (a scenario file's SheepRules, proto/shepherd/scenario.proto).
// Black boxes to every design method; they use Pistacchio's behaviours (behaviours.h).
#pragma once

#include <memory>
#include <optional>

#include "shepherd/control_interface/robot_io.h"
#include "shepherd/common/scenario.h"

namespace shepherd::control {

// A sheep's rules and constants; the defaults are SPEC 3's.
struct SheepRules {
  bool attracted = true;
  bool repelled = false;
  sim::CameraColor repelled_by = sim::CameraColor::kCyan;
  sim::CameraColor attracted_by = sim::CameraColor::kMagenta;
  std::optional<sim::FloorColor> halt_on = sim::FloorColor::kWhite;  // none: never halts
  double obstacle_threshold = 0.1;  // |P| from which it drives away from an obstacle
  sim::Led shows = sim::Led::kYellow;

  // SPEC 3's rules of a kind: C1 attracted, C2 repelled, C3 both.
  static SheepRules Of(shepherd::SheepKind kind);
};

// One sheep. Each step the first rule that applies decides: (1) the floor reads `halt_on` ->
// halt, LEDs off, for the rest of the run; (2) repelled and `repelled_by` seen -> elude it;
// (3) attracted and `attracted_by` seen -> follow it; (4) |P| >= obstacle_threshold -> drive
// along -P at full speed; (5) stop. Otherwise it shows `shows`. Deterministic: it draws no
// random numbers.
class Sheep final : public sim::Controller {
 public:
  explicit Sheep(shepherd::SheepKind kind);
  explicit Sheep(const SheepRules& rules);
  void Step(const sim::Readings& in, sim::Actuators& out) override;
  // Rules 2-4 read the repelling colour if repelled, the attracting one if attracted, and P; a
  // halted sheep reads only the ground (rule 1).
  sim::SensorReads Reads() const override;
  bool halted() const { return halted_; }

 private:
  SheepRules rules_;
  bool halted_ = false;
};

// Makes Sheep(kind) for every robot of the group (index and seed unused).
sim::ControllerFactory SheepFactory(shepherd::SheepKind kind);
sim::ControllerFactory SheepFactory(const SheepRules& rules);

}  // namespace shepherd::control
