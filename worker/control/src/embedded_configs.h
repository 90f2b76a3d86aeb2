// Configuration files compiled into shepherd_control (generated at configure time from
// configs/manual/*.fsm, see CMakeLists.txt), so that workers need no files at run time.
// Pistacchio's space is compiled in once, in common (shepherd/common/pistacchio_space.h).
#pragma once

#include <string_view>
#include <utility>
#include <vector>

namespace shepherd::control {

// (scenario name, file text) for every configs/manual/<scenario>.fsm, sorted by name.
const std::vector<std::pair<std::string_view, std::string_view>>& EmbeddedManualDesigns();

}  // namespace shepherd::control
