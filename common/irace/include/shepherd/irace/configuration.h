// A configuration of a parameter space: one value per parameter, in the space's order.
#pragma once

#include <vector>

namespace shepherd {

// One value of a configuration: for categorical and ordinal parameters, the index of the
// value in Parameter::values; for integer and real ones, the number itself. A parameter that
// is inactive (its condition is false) holds kInactive (NaN).
using ParameterValue = double;
extern const double kInactive;
bool IsInactive(ParameterValue v);

// A configuration assigns a value (or kInactive) to every parameter, in the space's order.
using Configuration = std::vector<ParameterValue>;

}  // namespace shepherd
