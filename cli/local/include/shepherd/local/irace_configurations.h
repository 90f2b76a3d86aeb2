// irace's configurationsFile (initial configurations) for `shepherd tune`: a table whose first
// line names parameters and whose other lines give one configuration each (numbers, values of
// categorical/ordinal parameters quoted or not, NA for an inactive parameter), `#` comments
// and blank lines skipped. Parameters the table leaves out are NA (inactive) unless fixed.
#pragma once

#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "shepherd/irace/parameter_space.h"

namespace shepherd::local {

// The configurations of `path` as target-runner command lines (what
// EngineConfig.initial_configurations holds), checked against `space`. Errors: InvalidArgument naming the
// file, line and parameter (an unknown name, a value out of its domain, an active parameter
// left NA, an inactive one given a value).
absl::StatusOr<std::vector<std::string>> ReadIraceConfigurations(const std::string& path,
                                                                 const ParameterSpace& space);

}  // namespace shepherd::local
