// Pistacchio's design space (SPEC 4) as a conditional parameter space, and the mapping
// between its configurations and state machines.
//
// The space is configs/pistacchio/parameters.txt, compiled into the library. Its parameters
// are listed in the FSM string's canonical order and their switches are the FSM string's, so
// the irace command line of a configuration IS the machine's FSM string:
//   PrintFsm(FsmFromConfiguration(c)) == PistacchioSpace().ToCommandLine(c)
// (for reals of up to 15 significant digits, which irace's 4 decimal places are).
#pragma once

#include <string_view>

#include "absl/status/statusor.h"
#include "shepherd/irace/parameter_space.h"
#include "shepherd/control/fsm.h"

namespace shepherd::control {

// The text of configs/pistacchio/parameters.txt.
std::string_view PistacchioParametersText();

// The parsed space (parsed once, thread-safe).
const ParameterSpace& PistacchioSpace();

// Configuration -> machine. Error: the configuration is invalid for the space (names the
// parameter) or does not describe a machine (names the FSM field).
absl::StatusOr<Fsm> FsmFromConfiguration(const Configuration& config);

// Machine -> configuration. Error: the machine is invalid, or uses a value the space cannot
// hold.
absl::StatusOr<Configuration> ConfigurationFromFsm(const Fsm& fsm);

}  // namespace shepherd::control
