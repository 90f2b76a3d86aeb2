// irace's configurationsFile (initial configurations) for `shepherd tune`: a table whose first
// line names parameters and whose other lines give one configuration each (numbers, values of
// categorical/ordinal parameters quoted or not, NA for an inactive parameter), `#` comments
// and blank lines skipped. Parameters the table leaves out are NA (inactive) unless fixed.
#pragma once

#include <string>
#include <vector>

#include "absl/status/statusor.h"

namespace shepherd::local {

// The configurations of `path` as target-runner command lines (what
// EngineConfig.initial_configurations holds), checked against the space of `parameters_text`
// (an irace parameters file) with `digits` decimal places. Errors: InvalidArgument naming the
// file, line and parameter (an unknown name, a value out of its domain, an active parameter
// left NA, an inactive one given a value).
absl::StatusOr<std::vector<std::string>> ReadIraceConfigurations(const std::string& path,
                                                                 const std::string& parameters_text,
                                                                 int digits);

}  // namespace shepherd::local
