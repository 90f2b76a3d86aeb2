// irace's forbidden configurations (forbidden.h): a list of expressions (expression.h).
#include "shepherd/irace/forbidden.h"

#include <utility>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "irace_text.h"

namespace shepherd {

absl::StatusOr<ForbiddenConfigurations> ForbiddenConfigurations::Parse(
    const std::vector<std::string>& expressions, const ParameterSpace& space) {
  ForbiddenConfigurations out;
  for (std::size_t k = 0; k < expressions.size(); ++k) {
    auto e = Expression::Parse(expressions[k], space);
    if (!e.ok()) {
      return absl::InvalidArgumentError(absl::StrCat("forbidden expression ", k + 1, " ('",
                                                     expressions[k], "'): ", e.status().message()));
    }
    out.expressions_.push_back(*std::move(e));
  }
  return out;
}

absl::StatusOr<std::vector<std::string>> ForbiddenConfigurations::ReadFile(
    std::string_view text, const ParameterSpace& space) {
  std::vector<std::string> out;
  int number = 0;
  while (!text.empty()) {
    const std::size_t end = text.find('\n');
    std::string_view line = text.substr(0, end);
    text = end == std::string_view::npos ? std::string_view() : text.substr(end + 1);
    ++number;
    line = irace::Trim(WithoutRComment(line));
    if (line.empty()) continue;
    auto e = Expression::Parse(line, space);
    if (!e.ok()) {
      return absl::InvalidArgumentError(absl::StrCat("line ", number, ": ", e.status().message(),
                                                     " in '", std::string(line), "'"));
    }
    out.emplace_back(std::string(line));
  }
  return out;
}

const Expression* ForbiddenConfigurations::Forbidding(const ParameterSpace& space,
                                                      const Configuration& config) const {
  for (const Expression& e : expressions_) {
    if (e.Truth(space, config) == 1) return &e;
  }
  return nullptr;
}

}  // namespace shepherd
