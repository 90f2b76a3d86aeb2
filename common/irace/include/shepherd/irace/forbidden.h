// irace 3.5's forbidden configurations (its forbiddenFile): R logical expressions over the
// parameters of a space; a configuration for which any of them is TRUE is forbidden. As in
// irace (checkForbidden keeps the configurations where `is.na(x) | !(x)`), an expression that
// is NA or FALSE forbids nothing: one reading an inactive parameter is NA unless the rest
// decides it.
//
// Used by Iterated F-race (sampling draws again until a configuration is allowed) and by
// `shepherd tune` (the file, the initial configurations). Immutable; thread-safe.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "absl/status/statusor.h"
#include "shepherd/irace/expression.h"
#include "shepherd/irace/parameter_space.h"

namespace shepherd {

class ForbiddenConfigurations {
 public:
  ForbiddenConfigurations() = default;  // forbids nothing

  // The expressions, each parsed against `space`. Error: "forbidden expression K ('TEXT'):
  // what is wrong" (K 1-based).
  static absl::StatusOr<ForbiddenConfigurations> Parse(const std::vector<std::string>& expressions,
                                                       const ParameterSpace& space);

  // The expressions of a forbiddenFile's text: one a line, blank lines skipped, '#' outside a
  // quoted string starts a comment to the end of the line; each checked against `space`.
  // Error: "line N: what is wrong".
  static absl::StatusOr<std::vector<std::string>> ReadFile(std::string_view text,
                                                           const ParameterSpace& space);

  // The first expression that forbids `config` (a configuration of the space they were parsed
  // against), or nullptr when it is allowed.
  const Expression* Forbidding(const ParameterSpace& space, const Configuration& config) const;
  bool Forbids(const ParameterSpace& space, const Configuration& config) const {
    return Forbidding(space, config) != nullptr;
  }
  bool empty() const { return expressions_.empty(); }

 private:
  std::vector<Expression> expressions_;
};

}  // namespace shepherd
