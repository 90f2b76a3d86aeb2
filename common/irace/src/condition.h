// The expression language of irace parameters files: conditions and dependent domains, a
// small subset of R parsed into an expression tree (class Condition) and evaluated with R's
// semantics where they matter here: comparisons between a string and a number compare as
// strings (categorical values are strings in irace), NA propagates, `&` and `|` are
// three-valued, `x %in% c(...)` is never NA.
//
// Private to shepherd_irace (parameter_space.cc, parameters_file.cc, expression.cc); other
// modules use it through shepherd/irace/expression.h. Its parser is condition_parser.h.
#pragma once

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "shepherd/irace/configuration.h"
#include "shepherd/irace/parameter.h"
#include "value.h"

namespace shepherd {

// An expression node of the language. Named Condition in parameter.h (Parameter holds its
// conditions and dependent bounds as trees of it): conditions are its main use.
class Condition {
 public:
  enum class Op {
    kNumber, kString, kLogical, kNa, kVariable, kCall,
    kNot, kNegate,
    kAnd, kOr, kEq, kNe, kLt, kLe, kGt, kGe, kIn, kAdd, kSub, kMul, kDiv, kMod,
  };
  Op op = Op::kNa;
  double number = 0.0;
  std::string text;  // string literal, variable or function name
  int variable = -1;  // index into the space's parameters once resolved
  std::vector<std::unique_ptr<Condition>> args;

  // Names of the variables used, in order of first appearance.
  void CollectVariables(std::vector<std::string>& out) const {
    if (op == Op::kVariable && std::find(out.begin(), out.end(), text) == out.end()) {
      out.push_back(text);
    }
    for (const auto& a : args) a->CollectVariables(out);
  }

  // Resolves variable names to parameter indexes (names must exist).
  void Resolve(const std::map<std::string, int, std::less<>>& index) {
    if (op == Op::kVariable) variable = index.at(text);
    for (auto& a : args) a->Resolve(index);
  }

  // The value of the expression for `config`, variables read through `params` (an inactive
  // parameter is NA; a categorical or ordinal value is its text). Needs Resolve() first.
  irace::Value Evaluate(const std::vector<Parameter>& params, const Configuration& config) const;

  // irace::Truth(Evaluate(params, config)) (-1 NA, 0 false, 1 true), without building values
  // for the usual nodes of conditions (! & | comparisons of leaves, %in% c("...")): the
  // parameter space asks it of every parameter of every sampled configuration. With a truth
  // table (Compile), a lookup.
  int EvaluateTruth(const std::vector<Parameter>& params, const Configuration& config) const;

  // After Resolve, for a tree whose only variable is one categorical/ordinal parameter or one
  // integer parameter of a fixed domain of at most kMaxTable values: tabulates EvaluateTruth
  // and AsNumber(Evaluate) for each of its values and for NA, so that TableTruth and
  // TableNumber answer for such values by a lookup (anything else still evaluates the tree).
  // Otherwise leaves the tree as it is.
  void Compile(const std::vector<Parameter>& params);
  static constexpr int kMaxTable = 256;
  // The table's truth for `config` (-1, 0, 1), or kNoTableAnswer (no table, or a value that
  // is not one of the tabulated ones). Inline: IsActive's usual path.
  static constexpr int kNoTableAnswer = -2;
  int TableTruth(const Configuration& config) const {
    const long k = TableIndex(config);
    return k == kNoTableIndex ? kNoTableAnswer : (k < 0 ? table_na : table[static_cast<size_t>(k)]);
  }
  // AsNumber(Evaluate(...)) from the table into *out (NaN for NA); false: no table answer.
  bool TableNumber(const Configuration& config, double* out) const {
    const long k = TableIndex(config);
    if (k == kNoTableIndex) return false;
    *out = k < 0 ? number_na : numbers[static_cast<size_t>(k)];
    return true;
  }
  int table_variable = -1;       // the tabulated parameter, -1: no table
  double table_base = 0.0;       // the value of table[0]
  signed char table_na = -1;     // the truth when the parameter is inactive
  std::vector<signed char> table;
  double number_na = 0.0;        // the number when the parameter is inactive
  std::vector<double> numbers;

 private:
  static constexpr long kNoTableIndex = -2;
  // The table row of config's value, -1 when it is inactive, kNoTableIndex when none.
  long TableIndex(const Configuration& config) const {
    if (table_variable < 0 || table_variable >= static_cast<int>(config.size())) {
      return kNoTableIndex;
    }
    const double x = config[static_cast<size_t>(table_variable)];
    if (std::isnan(x)) return -1;  // inactive
    const double k = x - table_base;
    if (!(k >= 0 && k < static_cast<double>(table.size()))) return kNoTableIndex;
    const auto j = static_cast<long>(k);
    return static_cast<double>(j) == k ? j : kNoTableIndex;
  }
};

}  // namespace shepherd
