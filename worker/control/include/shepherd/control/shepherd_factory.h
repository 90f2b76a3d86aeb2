// The one entry point that turns a shepherd controller's text into a controller factory.
#pragma once

#include <string_view>

#include "absl/status/statusor.h"
#include "shepherd/control_interface/robot_io.h"
#include "shepherd/common/scenario.h"

namespace shepherd::control {

// R-Walk (SPEC 7) as an FSM string.
inline constexpr std::string_view kRWalkFsmString = "--nstates 1 --s0 0 --rwm0 100 --cle0 0";

// `controller` is one of (after removing '#' comment lines and surrounding blanks):
//   an FSM string (starts with "--"), an EvoCMY genome line (starts with "evocmy"),
//   "rwalk" (kRWalkFsmString), "still" (stand still, LEDs off), "manual" (the design of
//   `scenario`, configs/manual/).
// Every robot's controller draws from its own seed (the factory's seed argument).
// Errors: InvalidArgument with the parser's message naming the field, or naming the text.
absl::StatusOr<sim::ControllerFactory> MakeShepherdFactory(std::string_view controller,
                                                           const shepherd::Scenario& scenario);

}  // namespace shepherd::control
