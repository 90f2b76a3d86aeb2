// Expression and ForbiddenConfigurations (expression.h, forbidden.h) over the one parser and
// evaluator of irace's language (condition.h).
#include "shepherd/common/expression.h"

#include <map>
#include <utility>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "condition.h"
#include "irace_text.h"
#include "shepherd/common/forbidden.h"

namespace shepherd {

absl::StatusOr<Expression> Expression::Parse(std::string_view text, const ParameterSpace& space) {
  auto tree = irace::ParseCondition(text);
  if (!tree.ok()) return tree.status();
  std::vector<std::string> names;
  (*tree)->CollectVariables(names);
  std::map<std::string, int, std::less<>> index;
  for (const std::string& name : names) {
    const int i = space.IndexOf(name);
    if (i < 0) return absl::InvalidArgumentError("unknown parameter '" + name + "'");
    index[name] = i;
  }
  (*tree)->Resolve(index);
  Expression e;
  e.text_ = std::string(text);
  e.tree_ = std::shared_ptr<const Condition>(std::move(*tree));
  return e;
}

int Expression::Truth(const ParameterSpace& space, const Configuration& config) const {
  return irace::Truth(tree_->Evaluate(space.parameters(), config));
}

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

std::string_view WithoutRComment(std::string_view line) {
  char quote = 0;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quote != 0) {
      if (c == '\\') {
        ++i;
      } else if (c == quote) {
        quote = 0;
      }
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '#') {
      return line.substr(0, i);
    }
  }
  return line;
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
