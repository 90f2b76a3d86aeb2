#include "shepherd/control/design_space.h"

#include <cstdlib>

#include "shepherd/common/pistacchio_space.h"
#include "shepherd/control/fsm_string.h"

namespace shepherd::control {

std::string_view PistacchioParametersText() { return shepherd::PistacchioSpaceText(); }

const ParameterSpace& PistacchioSpace() {
  static const ParameterSpace* const space = [] {
    auto parsed = ParameterSpace::ParseIrace(PistacchioParametersText());
    // The file is part of the build and covered by tests; failing here is a build defect.
    if (!parsed.ok()) std::abort();
    return new ParameterSpace(*std::move(parsed));
  }();
  return *space;
}

absl::StatusOr<Fsm> FsmFromConfiguration(const Configuration& config) {
  const ParameterSpace& space = PistacchioSpace();
  if (auto s = space.Validate(config); !s.ok()) return s;
  return ParseFsm(space.ToCommandLine(config));
}

absl::StatusOr<Configuration> ConfigurationFromFsm(const Fsm& fsm) {
  if (auto s = ValidateFsm(fsm); !s.ok()) return s;
  return PistacchioSpace().FromCommandLine(PrintFsm(fsm));
}

}  // namespace shepherd::control
