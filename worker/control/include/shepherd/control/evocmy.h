// EvoCMY (SPEC 5): a single-layer neural network from the e-puck's readings to its wheels
// and LEDs, and the one-line text format of its genome.
//
// Inputs (24): prox_1..8; three ground inputs (the filtered ground reading: black 0, gray
// 0.5, white 1, the same value on all three); for cyan, magenta, yellow in that order: V_c
// rescaled to length 2/(1+e^-|V_c|) - 1 and projected on the unit vectors at 45, 135, 225,
// 315 degrees, each max(0, projection); bias 1. Outputs (8): o_k = 1/(1+e^(-4.924273 s_k)),
// s_k = sum_i w[k*24+i] x_i; vL = 0.12 (o1 - o2), vR = 0.12 (o3 - o4); LEDs = argmax of
// o5..o8 over (off, cyan, magenta, yellow), the first on a tie.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "absl/status/statusor.h"
#include "shepherd/common/genome_text.h"
#include "shepherd/control_interface/robot_io.h"

namespace shepherd::control {

// The sizes, the weight bound and the genome text are common vocabulary (the engine writes
// genomes): shepherd/common/genome_text.h.
using shepherd::kEvoInputs;
using shepherd::kEvoOutputs;
using shepherd::kEvoWeightBound;
using shepherd::kEvoWeights;

// Index of the first input of each group.
inline constexpr int kEvoProximityInput = 0;
inline constexpr int kEvoGroundInput = 8;
inline constexpr int kEvoColorInput = 11;  // + 4 * colour (cyan, magenta, yellow)
inline constexpr int kEvoBiasInput = 23;

// The weights, w[k * 24 + i] for output k and input i.
using EvoCmyGenome = std::vector<double>;

using EvoCmyInputVector = std::array<double, kEvoInputs>;
using EvoCmyOutputVector = std::array<double, kEvoOutputs>;

EvoCmyInputVector EvoCmyInputs(const sim::Readings& in);
// The colour inputs' directions (cos, sin) of 45 + 90 q degrees, q = 0..3, as the maths
// library computes them at run time.
std::span<const sim::Vec2, 4> EvoCmyQuadrantDirections();

// Requires genome.size() == kEvoWeights.
EvoCmyOutputVector EvoCmyOutputs(const EvoCmyGenome& genome, const EvoCmyInputVector& x);
// Wheels and LEDs from the outputs.
void EvoCmyActuators(const EvoCmyOutputVector& o, sim::Actuators& out);

// ValidateGenome (192 finite weights in [-5, 5]), PrintGenome and ParseGenome: the one genome
// text format, common/genome_text.h.
using shepherd::ParseGenome;
using shepherd::PrintGenome;
using shepherd::ValidateGenome;

// The network as a controller (deterministic: it draws no random numbers). Thread-compatible.
class EvoCmyController final : public sim::Controller {
 public:
  explicit EvoCmyController(const EvoCmyGenome* genome) : genome_(genome) {}  // not owned
  void Step(const sim::Readings& in, sim::Actuators& out) override;

 private:
  const EvoCmyGenome* genome_;
};

// Requires a valid genome (ValidateGenome). The factory shares one copy between robots.
sim::ControllerFactory EvoCmyControllerFactory(EvoCmyGenome genome);

}  // namespace shepherd::control
