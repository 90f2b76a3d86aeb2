// An expression of irace's language (the R subset of conditions and dependent domains, see
// ParameterSpace::ParseIrace) over the parameters of a space, for uses outside the parameters
// file: irace's forbidden configurations (forbidden.h). One parser and one evaluator of the
// language exist (common/irace/src/condition*.cc); this is their public face.
//
// Immutable once parsed; copies share the tree; thread-safe to evaluate.
#pragma once

#include <memory>
#include <string>
#include <string_view>

#include "absl/status/statusor.h"
#include "shepherd/irace/parameter_space.h"

namespace shepherd {

class Expression {
 public:
  // Parses `text` and binds its names to the parameters of `space`. Error (one line, no
  // position): a syntax error, or "unknown parameter 'NAME'".
  static absl::StatusOr<Expression> Parse(std::string_view text, const ParameterSpace& space);

  // R's truth of the expression for `config`, a configuration of the space it was parsed
  // against (an inactive parameter is NA, a categorical or ordinal value its text): 1 TRUE,
  // 0 FALSE, -1 NA or not a logical value.
  int Truth(const ParameterSpace& space, const Configuration& config) const;

  const std::string& text() const { return text_; }

 private:
  std::string text_;
  std::shared_ptr<const Condition> tree_;
};

// `line` up to its comment: the first '#' outside a quoted string, as R's lexer reads it
// (used by every irace file this project reads: scenario, forbidden expressions).
std::string_view WithoutRComment(std::string_view line);

}  // namespace shepherd
