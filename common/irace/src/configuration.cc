#include "shepherd/irace/configuration.h"

#include <cmath>
#include <limits>

namespace shepherd {

const double kInactive = std::numeric_limits<double>::quiet_NaN();
bool IsInactive(ParameterValue v) { return std::isnan(v); }

}  // namespace shepherd
