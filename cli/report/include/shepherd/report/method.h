// The methods an experiment compares (SPEC 8) and their names in files and figures.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "absl/status/statusor.h"

namespace shepherd::experiment {

// The four methods of the paper; in the paper's order of presentation in its figures.
enum class Method { kRWalk, kManual, kEvoCmy, kPistacchio };

std::string MethodName(Method m);        // "rwalk", "manual", "evocmy", "pistacchio"
std::string MethodLabel(Method m);       // "R-Walk", "Manual", "EvoCMY", "Pistacchio"
absl::StatusOr<Method> ParseMethod(std::string_view name);
// Pistacchio and EvoCMY design; manual and rwalk have one fixed design per scenario.
bool IsAutomatic(Method m);
// Every method in display order.
std::vector<Method> AllMethods();

// What the Manual baseline is, said wherever it is set beside the paper's C-Human.
inline constexpr std::string_view kManualBaselineNote =
    "Manual is not the paper's C-Human. The manual designs here (configs/manual/) were made by "
    "people who had read the sheep's rules (SPEC 3); the paper's C-Human designers never saw the "
    "sheep's software and had to discover its dynamics by simulation, as the automatic methods "
    "did. They are different baselines.";

}  // namespace shepherd::experiment
