// One parameter of an irace parameter space: its name, switch, type, domain and condition as
// the parameters file gives them (parameter_space.h reads the file).
#pragma once

#include <memory>
#include <string>
#include <vector>

namespace shepherd {

enum class ParameterType { kCategorical, kOrdinal, kInteger, kReal };

// A parsed expression of irace's language (an R subset): a condition or a dependent bound.
// Private to shepherd_irace (common/irace/src/condition.h); other modules use the language
// through expression.h.
class Condition;

struct Parameter {
  std::string name;         // e.g. "S0"
  std::string switch_text;  // e.g. "--s0 " (printed immediately before the value)
  ParameterType type = ParameterType::kReal;
  std::vector<std::string> values;  // categorical / ordinal
  double lower = 0.0, upper = 0.0;  // integer / real (inclusive); NaN when dependent
  // Dependent domains (irace 3.5, e.g. `i (0, NumStates - 2)`): the bound's expression over
  // earlier numeric parameters; null when the bound is a number. Use ParameterSpace::Lower /
  // Upper to get a bound for a configuration.
  std::string lower_text, upper_text;  // the bound as written (numbers too)
  std::shared_ptr<const Condition> lower_expr, upper_expr;
  bool log_scale = false;
  // Decimal places of real values (irace's `digits`, default 4): irace rounds reals to this
  // many decimal places when it reads the domain and when it samples.
  int digits = 4;
  std::string condition_text;          // as written after '|', empty if unconditional
  std::shared_ptr<const Condition> condition;  // null if unconditional
  bool fixed = false;  // only one possible value (not counted in N_param)
  std::vector<int> depends;  // indexes (in the space's order) its condition and domain use
};

}  // namespace shepherd
