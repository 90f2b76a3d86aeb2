// irace's forbiddenFile for `shepherd tune`: R logical expressions over parameter names, one a
// line, `#` comments (the rule itself: shepherd/irace/forbidden.h). The engine gets them as
// EngineConfig.forbidden and never samples a configuration that one of them forbids.
#pragma once

#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "shepherd/irace/parameter_space.h"

namespace shepherd::local {

// The expressions of the file at `path`, each checked against `space`. Errors: InvalidArgument "PATH:LINE:
// what" (a syntax error, a name that is not a parameter), or the file cannot be read.
absl::StatusOr<std::vector<std::string>> ReadIraceForbidden(const std::string& path,
                                                            const ParameterSpace& space);

// Drops from `configurations` (target-runner command lines of that space, as
// ReadIraceConfigurations gives them) those that `forbidden` forbids, as irace 3.5 discards
// forbidden initial configurations; returns how many it dropped. Error: an expression or a
// configuration that does not fit the space.
absl::StatusOr<int> DropForbiddenConfigurations(std::vector<std::string>& configurations,
                                                const std::vector<std::string>& forbidden,
                                                const ParameterSpace& space);

}  // namespace shepherd::local
