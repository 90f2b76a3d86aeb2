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

}  // namespace shepherd::experiment
