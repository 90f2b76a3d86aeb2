// Expression (expression.h) over the one parser and evaluator of irace's language
// (condition_parser.h, condition.h).
#include "shepherd/irace/expression.h"

#include <map>
#include <utility>

#include "absl/status/status.h"
#include "condition.h"
#include "condition_parser.h"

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

}  // namespace shepherd
