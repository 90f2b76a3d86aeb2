// Pistacchio's design space, configs/pistacchio/parameters.txt, compiled in once for every
// side (the F-race engine samples it, the controllers check FSM strings against it), so that
// no process depends on its working directory and the two sides cannot read different files.
#pragma once

#include <string_view>

namespace shepherd {

// The file's text, verbatim (irace parameters-file format). Static storage; thread-safe.
std::string_view PistacchioSpaceText();

}  // namespace shepherd
