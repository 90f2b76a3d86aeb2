// The irace parameters file (irace 3.5's readParameters syntax): ParameterSpace::ParseIrace
// and ToIrace. A file is read in three steps: each line into a Parameter (ParseLine), the
// names its condition and domain use into dependencies (FindDependencies), then the
// parameters ordered by hierarchy level (HierarchyOrder) and their expressions resolved.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <set>
#include <utility>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "absl/strings/string_view.h"
#include "condition.h"
#include "condition_parser.h"
#include "irace_text.h"
#include "shepherd/irace/parameter_space.h"

namespace shepherd {
namespace {

using irace::FormatNumberR;
using irace::IsNameChar;
using irace::ParseNumber;
using irace::RoundDecimals;
using irace::Trim;

using NameIndex = std::map<std::string, int, std::less<>>;

// Errors of the steps below say what is wrong; ParseIrace adds the line.
absl::Status Invalid(std::string what) { return absl::InvalidArgumentError(std::move(what)); }

// Splits a domain's inside "a, 'b c', d" into its values (quoted or not), like irace.
std::vector<std::string> SplitValues(std::string_view s) {
  std::vector<std::string> out;
  s = Trim(s);
  while (!s.empty()) {
    if (s.front() == '"') {
      const size_t close = s.find('"', 1);
      if (close != std::string_view::npos) {
        out.emplace_back(s.substr(1, close - 1));
        s.remove_prefix(close + 1);
      } else {
        out.emplace_back(Trim(s));
        s = {};
      }
    } else {
      // A comma inside parentheses belongs to an expression (a dependent bound).
      size_t comma = std::string_view::npos;
      int depth = 0;
      for (size_t k = 0; k < s.size(); ++k) {
        if (s[k] == '(') ++depth;
        if (s[k] == ')') --depth;
        if (s[k] == ',' && depth == 0) {
          comma = k;
          break;
        }
      }
      out.emplace_back(Trim(s.substr(0, comma)));
      s = comma == std::string_view::npos ? std::string_view() : s.substr(comma);
    }
    s = Trim(s);
    if (!s.empty() && s.front() == ',') s.remove_prefix(1);
    s = Trim(s);
  }
  return out;
}

// ---- One line: name, switch, type, domain, condition; each step consumes its part of
// `line` ----

absl::Status ParseName(std::string_view& line, const NameIndex& index, Parameter& p) {
  size_t i = 0;
  while (i < line.size() && IsNameChar(line[i])) ++i;
  if (i == 0 || i == line.size() || !std::isspace(static_cast<unsigned char>(line[i]))) {
    return Invalid("parameter name must be alphanumeric ([._A-Za-z0-9]) and followed by a "
                   "switch");
  }
  p.name = std::string(line.substr(0, i));
  if (index.contains(p.name)) return Invalid("duplicated parameter name '" + p.name + "'");
  line = Trim(line.substr(i));
  return absl::OkStatus();
}

absl::Status ParseSwitch(std::string_view& line, Parameter& p) {
  if (line.empty() || line.front() != '"') {
    return Invalid("switch of '" + p.name + "' must be a double-quoted string");
  }
  const size_t close = line.find('"', 1);
  if (close == std::string_view::npos) {
    return Invalid("switch of '" + p.name + "' lacks its closing quote");
  }
  p.switch_text = std::string(line.substr(1, close - 1));
  line = line.substr(close + 1);
  if (line.empty() || !std::isspace(static_cast<unsigned char>(line.front()))) {
    return Invalid("switch of '" + p.name + "' must be followed by a space and a type");
  }
  line = Trim(line);
  return absl::OkStatus();
}

absl::Status ParseType(std::string_view& line, Parameter& p) {
  size_t i = 0;
  while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i])) &&
         line[i] != '(') {
    ++i;
  }
  const std::string_view type = line.substr(0, i);
  if (type == "c") {
    p.type = ParameterType::kCategorical;
  } else if (type == "o") {
    p.type = ParameterType::kOrdinal;
  } else if (type == "i" || type == "i,log") {
    p.type = ParameterType::kInteger;
    p.log_scale = type == "i,log";
  } else if (type == "r" || type == "r,log") {
    p.type = ParameterType::kReal;
    p.log_scale = type == "r,log";
  } else {
    return Invalid("type of '" + p.name + "' must be c, o, i, r, i,log or r,log (got '" +
                   std::string(type) + "')");
  }
  if (i == line.size() || !std::isspace(static_cast<unsigned char>(line[i]))) {
    return Invalid("type of '" + p.name + "' must be followed by a space and a domain");
  }
  line = Trim(line.substr(i));
  return absl::OkStatus();
}

// The values of a categorical or ordinal parameter.
absl::Status SetValues(const std::vector<std::string>& values, Parameter& p) {
  if (values.empty()) return Invalid("domain of '" + p.name + "' is empty");
  std::set<std::string> seen;
  for (const auto& v : values) {
    // A quote inside a value (`a"b"`, an unclosed `"a`) cannot be written back by ToIrace
    // (found by fuzz/parameter_space_fuzzer): refuse it rather than misread it.
    if (v.find('"') != std::string::npos) {
      return Invalid("value " + v + " of parameter '" + p.name + "' has a stray double quote");
    }
    if (!seen.insert(v).second) {
      return Invalid("duplicated value \"" + v + "\" for parameter '" + p.name + "'");
    }
  }
  p.values = values;
  p.fixed = values.size() == 1;
  return absl::OkStatus();
}

// The bounds of an integer or real parameter: numbers, or expressions (dependent domains).
absl::Status SetBounds(const std::vector<std::string>& values, int digits, Parameter& p) {
  if (values.size() != 2) {
    return Invalid("incorrect numeric range for parameter '" + p.name + "' (need two bounds)");
  }
  p.lower_text = values[0];
  p.upper_text = values[1];
  double bounds[2];
  std::shared_ptr<const Condition>* exprs[2] = {&p.lower_expr, &p.upper_expr};
  for (int b = 0; b < 2; ++b) {
    if (ParseNumber(values[b], &bounds[b])) {
      if (p.type == ParameterType::kReal) bounds[b] = RoundDecimals(bounds[b], digits);
      if (p.type == ParameterType::kInteger && bounds[b] != std::floor(bounds[b])) {
        return Invalid("bounds of integer parameter '" + p.name + "' must be integers");
      }
      continue;
    }
    auto expr = irace::ParseCondition(values[b]);
    if (!expr.ok()) {
      return Invalid("bad bound '" + values[b] + "' of '" + p.name +
                     "': " + std::string(expr.status().message()));
    }
    bounds[b] = std::numeric_limits<double>::quiet_NaN();
    *exprs[b] = std::shared_ptr<const Condition>(std::move(*expr));
  }
  p.lower = bounds[0];
  p.upper = bounds[1];
  if (!std::isnan(p.lower) && !std::isnan(p.upper)) {
    if (p.lower > p.upper) {
      return Invalid("lower bound must be smaller than upper bound for '" + p.name + "'");
    }
    if (p.lower == p.upper) {
      return Invalid("lower and upper bounds are the same for '" + p.name + "'");
    }
    if (p.log_scale && (p.lower <= 0 || p.upper <= 0)) {
      return Invalid("the domain of log-scale parameter '" + p.name + "' must be positive");
    }
  } else if (p.log_scale) {
    return Invalid("log scale is not supported with a dependent domain ('" + p.name + "')");
  }
  return absl::OkStatus();
}

// The domain: "(" ... ")" before any '|'.
absl::Status ParseDomain(std::string_view& line, int digits, Parameter& p) {
  const size_t bar = line.find('|');
  const std::string_view before_bar = line.substr(0, bar);
  const size_t rparen = before_bar.rfind(')');
  if (line.empty() || line.front() != '(' || rparen == std::string_view::npos) {
    return Invalid("domain of '" + p.name + "' must be a list within parentheses");
  }
  const std::vector<std::string> values = SplitValues(line.substr(1, rparen - 1));
  line = Trim(line.substr(rparen + 1));
  if (p.type == ParameterType::kCategorical || p.type == ParameterType::kOrdinal) {
    return SetValues(values, p);
  }
  return SetBounds(values, digits, p);
}

// The optional "| condition" that ends the line.
absl::Status ParseConditionPart(std::string_view rest, Parameter& p) {
  if (rest.empty()) return absl::OkStatus();
  if (rest.front() != '|') {
    return Invalid("expected '|' before the condition of '" + p.name + "'");
  }
  rest = Trim(rest.substr(1));
  if (rest.empty()) return Invalid("expected a condition after '|' for '" + p.name + "'");
  auto cond = irace::ParseCondition(rest);
  if (!cond.ok()) {
    return Invalid("invalid condition of '" + p.name +
                   "': " + std::string(cond.status().message()));
  }
  p.condition_text = std::string(rest);
  p.condition = std::shared_ptr<const Condition>(std::move(*cond));
  return absl::OkStatus();
}

// One non-empty line (comments removed, trimmed) as a parameter.
absl::StatusOr<Parameter> ParseLine(std::string_view line, const NameIndex& index, int digits) {
  Parameter p;
  p.digits = digits;
  if (absl::Status s = ParseName(line, index, p); !s.ok()) return s;
  if (absl::Status s = ParseSwitch(line, p); !s.ok()) return s;
  if (absl::Status s = ParseType(line, p); !s.ok()) return s;
  if (absl::Status s = ParseDomain(line, digits, p); !s.ok()) return s;
  if (absl::Status s = ParseConditionPart(line, p); !s.ok()) return s;
  return p;
}

absl::Status LineError(int line_number, absl::string_view what) {
  return absl::InvalidArgumentError(
      absl::StrCat("parameters file, line ", line_number, ": ", what));
}

// ---- The whole file ----

// Per parameter, the parameters its condition and domain use, in order of first use. Every
// name used must be a parameter; domains may use numeric ones only.
absl::StatusOr<std::vector<std::vector<int>>> FindDependencies(
    const std::vector<Parameter>& params, const std::vector<int>& lines, const NameIndex& index) {
  const int n = static_cast<int>(params.size());
  std::vector<std::vector<int>> deps(n);
  for (int k = 0; k < n; ++k) {
    const Condition* exprs[3] = {params[k].condition.get(), params[k].lower_expr.get(),
                                 params[k].upper_expr.get()};
    for (int e = 0; e < 3; ++e) {
      if (exprs[e] == nullptr) continue;
      std::vector<std::string> names;
      exprs[e]->CollectVariables(names);
      for (const auto& name : names) {
        auto it = index.find(name);
        if (it == index.end()) {
          return LineError(lines[k], "'" + params[k].name + "' refers to unknown parameter '" +
                                         name + "'");
        }
        if (it->second == k) return LineError(lines[k], "'" + name + "' refers to itself");
        if (e > 0 && params[it->second].type != ParameterType::kInteger &&
            params[it->second].type != ParameterType::kReal) {
          return LineError(lines[k], "domain of '" + params[k].name +
                                         "' depends on non-numerical parameter '" + name + "'");
        }
        if (std::find(deps[k].begin(), deps[k].end(), it->second) == deps[k].end()) {
          deps[k].push_back(it->second);
        }
      }
    }
  }
  return deps;
}

// The file's parameters in the space's order: by hierarchy level as irace computes it
// (1 + deepest dependency), a stable sort. order[position] = index in the file.
absl::StatusOr<std::vector<int>> HierarchyOrder(const std::vector<Parameter>& params,
                                                const std::vector<std::vector<int>>& deps) {
  const int n = static_cast<int>(params.size());
  std::vector<int> level(n, 0);
  std::vector<int> state(n, 0);  // 0 new, 1 visiting, 2 done
  std::string cycle;
  std::function<bool(int)> visit = [&](int k) -> bool {
    if (state[k] == 2) return true;
    if (state[k] == 1) {
      cycle = params[k].name;
      return false;
    }
    state[k] = 1;
    int deepest = 0;
    for (int d : deps[k]) {
      if (!visit(d)) return false;
      deepest = std::max(deepest, level[d]);
    }
    level[k] = deepest + 1;
    state[k] = 2;
    return true;
  };
  for (int k = 0; k < n; ++k) {
    if (!visit(k)) {
      return absl::InvalidArgumentError(
          "parameters file: a cycle in the conditions; one parameter of it is '" + cycle + "'");
    }
  }
  std::vector<int> order(n);
  for (int k = 0; k < n; ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return level[a] < level[b]; });
  return order;
}

bool NeedsQuotes(const std::string& v) {
  if (v.empty()) return true;
  for (char c : v) {
    if (!(IsNameChar(c) || c == '-' || c == '+')) return true;
  }
  return false;
}

std::string TypeText(const Parameter& p) {
  switch (p.type) {
    case ParameterType::kCategorical: return "c";
    case ParameterType::kOrdinal: return "o";
    case ParameterType::kInteger: return p.log_scale ? "i,log" : "i";
    case ParameterType::kReal: return p.log_scale ? "r,log" : "r";
  }
  return "?";
}

}  // namespace

absl::StatusOr<ParameterSpace> ParameterSpace::ParseIrace(std::string_view text, int digits) {
  if (digits < 1 || digits > 15) {
    return absl::InvalidArgumentError(absl::StrCat("digits must be in 1..15, got ", digits));
  }
  std::vector<Parameter> params;
  std::vector<int> lines;  // line number of each parameter
  NameIndex index;
  int line_number = 0;
  size_t start = 0;
  while (start <= text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(start, end - start);
    start = end + 1;
    ++line_number;
    // irace drops everything after '#', even inside quotes.
    if (const size_t hash = line.find('#'); hash != std::string_view::npos) {
      line = line.substr(0, hash);
    }
    line = Trim(line);
    if (line.empty()) {
      if (end == text.size()) break;
      continue;
    }
    absl::StatusOr<Parameter> p = ParseLine(line, index, digits);
    if (!p.ok()) return LineError(line_number, p.status().message());
    index[p->name] = static_cast<int>(params.size());
    params.push_back(std::move(*p));
    lines.push_back(line_number);
    if (end == text.size()) break;
  }
  if (params.empty()) return absl::InvalidArgumentError("parameters file defines no parameter");

  const auto deps = FindDependencies(params, lines, index);
  if (!deps.ok()) return deps.status();
  const auto order = HierarchyOrder(params, *deps);
  if (!order.ok()) return order.status();
  const int n = static_cast<int>(params.size());
  std::vector<int> new_position(n);
  for (int pos = 0; pos < n; ++pos) new_position[(*order)[pos]] = pos;

  ParameterSpace space;
  NameIndex new_index;
  for (int pos = 0; pos < n; ++pos) new_index[params[(*order)[pos]].name] = pos;
  for (int pos = 0; pos < n; ++pos) {
    Parameter p = std::move(params[(*order)[pos]]);
    for (int d : (*deps)[(*order)[pos]]) p.depends.push_back(new_position[d]);
    std::sort(p.depends.begin(), p.depends.end());
    // The trees are shared_ptr<const>: resolve on a fresh copy owned here.
    auto resolve = [&](std::shared_ptr<const Condition>& e) {
      if (!e) return;
      auto copy = std::const_pointer_cast<Condition>(e);
      copy->Resolve(new_index);
    };
    resolve(p.condition);
    resolve(p.lower_expr);
    resolve(p.upper_expr);
    space.parameters_.push_back(std::move(p));
  }
  for (int k = 0; k < n; ++k) space.file_order_.push_back(new_position[k]);
  for (const Parameter& p : space.parameters_) {
    for (const auto* e : {&p.condition, &p.lower_expr, &p.upper_expr}) {
      if (*e) std::const_pointer_cast<Condition>(*e)->Compile(space.parameters_);
    }
  }
  return space;
}

std::string ParameterSpace::ToIrace() const {
  std::string out;
  for (int k : file_order_) {
    const Parameter& p = parameters_[k];
    absl::StrAppend(&out, p.name, " \"", p.switch_text, "\" ", TypeText(p), " (");
    if (p.type == ParameterType::kCategorical || p.type == ParameterType::kOrdinal) {
      std::vector<std::string> shown;
      for (const auto& v : p.values) shown.push_back(NeedsQuotes(v) ? "\"" + v + "\"" : v);
      absl::StrAppend(&out, absl::StrJoin(shown, ", "));
    } else {
      absl::StrAppend(&out, p.lower_expr ? p.lower_text : FormatNumberR(p.lower), ", ",
                      p.upper_expr ? p.upper_text : FormatNumberR(p.upper));
    }
    absl::StrAppend(&out, ")");
    if (!p.condition_text.empty()) absl::StrAppend(&out, " | ", p.condition_text);
    absl::StrAppend(&out, "\n");
  }
  return out;
}

}  // namespace shepherd
