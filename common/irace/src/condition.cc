#include "condition.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <utility>

#include "irace_text.h"

namespace shepherd {
namespace irace {

namespace {

std::string AsString(const Value& v) {
  switch (v.kind) {
    case Value::Kind::kString: return v.text;
    case Value::Kind::kNumber: return FormatNumberR(v.number);
    case Value::Kind::kLogical: return v.logical ? "TRUE" : "FALSE";
    default: return "NA";
  }
}

int CompareText(const std::string& x, const std::string& y) {
  const int c = x.compare(y);
  return c < 0 ? -1 : (c == 0 ? 0 : 1);
}

// R comparison of two scalars: -1/0/+1, or nullopt-like 2 for NA.
int Compare(const Value& a, const Value& b) {
  if (a.is_na() || b.is_na()) return 2;
  if (a.kind == Value::Kind::kString && b.kind == Value::Kind::kString) {
    return CompareText(a.text, b.text);  // the common case, without copies
  }
  if (a.kind == Value::Kind::kString || b.kind == Value::Kind::kString) {
    return CompareText(AsString(a), AsString(b));
  }
  const double x = AsNumber(a), y = AsNumber(b);
  return x < y ? -1 : (x == y ? 0 : 1);
}

// Compare(x, Value::String(text)) without building the value.
int CompareToText(const Value& x, const std::string& text) {
  if (x.is_na()) return 2;
  return CompareText(x.kind == Value::Kind::kString ? x.text : AsString(x), text);
}

// A leaf's value as a view (no copies): a variable or a literal. False for other nodes.
struct Scalar {
  Value::Kind kind = Value::Kind::kNa;
  double number = 0;
  const std::string* text = nullptr;
};
bool LeafScalar(const Condition& e, const std::vector<Parameter>& params,
                const Configuration& config, Scalar* out) {
  using Op = Condition::Op;
  if (e.op == Op::kString) {
    *out = {Value::Kind::kString, 0, &e.text};
    return true;
  }
  if (e.op == Op::kNumber) {
    *out = std::isnan(e.number) ? Scalar{} : Scalar{Value::Kind::kNumber, e.number, nullptr};
    return true;
  }
  if (e.op != Op::kVariable) return false;
  *out = Scalar{};
  if (e.variable < 0 || e.variable >= static_cast<int>(config.size())) return true;
  const double v = config[e.variable];
  if (IsInactive(v)) return true;
  const Parameter& p = params[e.variable];
  if (p.type == ParameterType::kCategorical || p.type == ParameterType::kOrdinal) {
    const int k = static_cast<int>(v);
    if (k >= 0 && k < static_cast<int>(p.values.size())) {
      *out = {Value::Kind::kString, 0, &p.values[k]};
    }
    return true;
  }
  if (!std::isnan(v)) *out = {Value::Kind::kNumber, v, nullptr};
  return true;
}

// Compare of two leaves (the usual `S0 == "6"`, `N2 > 3`) without building values; nullopt
// when a side is not a leaf or a string meets a number (then Compare decides).
std::optional<int> CompareLeaves(const Condition& a, const Condition& b,
                                 const std::vector<Parameter>& params,
                                 const Configuration& config) {
  Scalar x, y;
  if (!LeafScalar(a, params, config, &x) || !LeafScalar(b, params, config, &y)) {
    return std::nullopt;
  }
  if (x.kind == Value::Kind::kNa || y.kind == Value::Kind::kNa) return 2;
  if (x.kind == Value::Kind::kString && y.kind == Value::Kind::kString) {
    return CompareText(*x.text, *y.text);
  }
  if (x.kind == Value::Kind::kNumber && y.kind == Value::Kind::kNumber) {
    return x.number < y.number ? -1 : (x.number == y.number ? 0 : 1);
  }
  return std::nullopt;
}

// One item of `x %in% set`: NA matches NA, otherwise equal values match.
bool InMatches(const Value& x, const Value& item) {
  return (x.is_na() && item.is_na()) || Compare(x, item) == 0;
}

}  // namespace
}  // namespace irace

using irace::AsNumber;
using irace::Compare;
using irace::CompareLeaves;
using irace::CompareToText;
using irace::InMatches;
using irace::Truth;
using irace::Value;
using Op = Condition::Op;

Value Condition::Evaluate(const std::vector<Parameter>& params,
                          const Configuration& config) const {
  switch (op) {
    case Op::kNumber: return Value::Number(number);
    case Op::kString: return Value::String(text);
    case Op::kLogical: return Value::Logical(number != 0.0);
    case Op::kNa: return Value::Na();
    case Op::kVariable: {
      if (variable < 0 || variable >= static_cast<int>(config.size())) return Value::Na();
      const double v = config[variable];
      if (IsInactive(v)) return Value::Na();
      const Parameter& p = params[variable];
      if (p.type == ParameterType::kCategorical || p.type == ParameterType::kOrdinal) {
        const int k = static_cast<int>(v);
        if (k < 0 || k >= static_cast<int>(p.values.size())) return Value::Na();
        return Value::String(p.values[k]);
      }
      return Value::Number(v);
    }
    case Op::kCall: {
      std::vector<Value> a;
      for (const auto& arg : args) a.push_back(arg->Evaluate(params, config));
      if (text == "c") {
        Value v;
        v.kind = Value::Kind::kVector;
        for (auto& x : a) {
          if (x.kind == Value::Kind::kVector) {
            for (auto& y : x.items) v.items.push_back(y);
          } else {
            v.items.push_back(x);
          }
        }
        return v;
      }
      std::vector<double> xs;
      for (const auto& x : a) {
        const double d = AsNumber(x);
        if (std::isnan(d)) return Value::Na();
        xs.push_back(d);
      }
      if (text == "min") return Value::Number(*std::min_element(xs.begin(), xs.end()));
      if (text == "max") return Value::Number(*std::max_element(xs.begin(), xs.end()));
      if (text == "floor") return Value::Number(std::floor(xs[0]));
      if (text == "ceiling") return Value::Number(std::ceil(xs[0]));
      if (text == "trunc") return Value::Number(std::trunc(xs[0]));
      if (text == "round") {
        // R rounds half to even (IEC 60559).
        const double scale = xs.size() > 1 ? std::pow(10.0, xs[1]) : 1.0;
        return Value::Number(std::nearbyint(xs[0] * scale) / scale);
      }
      return Value::Na();
    }
    case Op::kNot: {
      const int t = Truth(args[0]->Evaluate(params, config));
      return t < 0 ? Value::Na() : Value::Logical(t == 0);
    }
    case Op::kNegate: {
      const double x = AsNumber(args[0]->Evaluate(params, config));
      return Value::Number(-x);
    }
    case Op::kAnd:
    case Op::kOr: {
      const int a = Truth(args[0]->Evaluate(params, config));
      const int b = Truth(args[1]->Evaluate(params, config));
      if (op == Op::kAnd) {
        if (a == 0 || b == 0) return Value::Logical(false);
        if (a < 0 || b < 0) return Value::Na();
        return Value::Logical(true);
      }
      if (a == 1 || b == 1) return Value::Logical(true);
      if (a < 0 || b < 0) return Value::Na();
      return Value::Logical(false);
    }
    case Op::kEq: case Op::kNe: case Op::kLt: case Op::kLe: case Op::kGt: case Op::kGe: {
      const std::optional<int> leaves = CompareLeaves(*args[0], *args[1], params, config);
      const int c = leaves ? *leaves
                           : Compare(args[0]->Evaluate(params, config),
                                     args[1]->Evaluate(params, config));
      if (c == 2) return Value::Na();
      switch (op) {
        case Op::kEq: return Value::Logical(c == 0);
        case Op::kNe: return Value::Logical(c != 0);
        case Op::kLt: return Value::Logical(c < 0);
        case Op::kLe: return Value::Logical(c <= 0);
        case Op::kGt: return Value::Logical(c > 0);
        default: return Value::Logical(c >= 0);
      }
    }
    case Op::kIn: {
      const Value x = args[0]->Evaluate(params, config);
      const Condition& set_expr = *args[1];
      if (set_expr.op == Op::kCall && set_expr.text == "c") {
        // The usual `x %in% c("a", "b")`: the items one by one, string literals compared in
        // place (the same answer as building c(...)'s vector: any item that matches).
        for (const auto& arg : set_expr.args) {
          if (arg->op == Op::kString) {
            if (CompareToText(x, arg->text) == 0) return Value::Logical(true);
            continue;
          }
          const Value item = arg->Evaluate(params, config);
          if (item.kind != Value::Kind::kVector) {
            if (InMatches(x, item)) return Value::Logical(true);
            continue;
          }
          for (const Value& y : item.items) {
            if (InMatches(x, y)) return Value::Logical(true);
          }
        }
        return Value::Logical(false);
      }
      const Value set = set_expr.Evaluate(params, config);
      if (set.kind != Value::Kind::kVector) return Value::Logical(InMatches(x, set));
      for (const Value& item : set.items) {
        if (InMatches(x, item)) return Value::Logical(true);
      }
      return Value::Logical(false);
    }
    case Op::kAdd: case Op::kSub: case Op::kMul: case Op::kDiv: case Op::kMod: {
      const double a = AsNumber(args[0]->Evaluate(params, config));
      const double b = AsNumber(args[1]->Evaluate(params, config));
      if (std::isnan(a) || std::isnan(b)) return Value::Na();
      switch (op) {
        case Op::kAdd: return Value::Number(a + b);
        case Op::kSub: return Value::Number(a - b);
        case Op::kMul: return Value::Number(a * b);
        case Op::kDiv: return Value::Number(a / b);
        default: return Value::Number(b == 0 ? std::numeric_limits<double>::quiet_NaN()
                                             : a - std::floor(a / b) * b);
      }
    }
  }
  return Value::Na();
}


void Condition::Compile(const std::vector<Parameter>& params) {
  std::vector<std::string> names;
  CollectVariables(names);
  if (names.size() != 1) return;
  int v = -1;
  const std::function<void(const Condition&)> find = [&](const Condition& e) {
    if (e.op == Op::kVariable) v = e.variable;
    for (const auto& a : e.args) find(*a);
  };
  find(*this);
  if (v < 0 || v >= static_cast<int>(params.size())) return;
  const Parameter& p = params[v];
  double base = 0, count = 0;
  if (p.type == ParameterType::kCategorical || p.type == ParameterType::kOrdinal) {
    count = static_cast<double>(p.values.size());
  } else if (p.type == ParameterType::kInteger && !p.lower_expr && !p.upper_expr &&
             std::isfinite(p.lower) && std::isfinite(p.upper)) {
    base = p.lower;
    count = p.upper - p.lower + 1;
  }
  if (!(count >= 1 && count <= kMaxTable)) return;
  Configuration config(params.size(), kInactive);
  std::vector<signed char> truth(static_cast<size_t>(count));
  for (size_t k = 0; k < truth.size(); ++k) {
    config[v] = base + static_cast<double>(k);
    truth[k] = static_cast<signed char>(EvaluateTruth(params, config));
  }
  std::vector<double> number(truth.size());
  for (size_t k = 0; k < number.size(); ++k) {
    config[v] = base + static_cast<double>(k);
    number[k] = AsNumber(Evaluate(params, config));
  }
  config[v] = kInactive;
  table_na = static_cast<signed char>(EvaluateTruth(params, config));
  number_na = AsNumber(Evaluate(params, config));
  table = std::move(truth);
  numbers = std::move(number);
  table_base = base;
  table_variable = v;
}

int Condition::EvaluateTruth(const std::vector<Parameter>& params,
                             const Configuration& config) const {
  if (const int t = TableTruth(config); t != kNoTableAnswer) return t;
  switch (op) {
    case Op::kLogical: return number != 0.0 ? 1 : 0;
    case Op::kNa: return -1;
    case Op::kNot: {
      const int t = args[0]->EvaluateTruth(params, config);
      return t < 0 ? -1 : (t == 0 ? 1 : 0);
    }
    case Op::kAnd: {  // both sides are pure: the answer is Evaluate's, in its order
      const int a = args[0]->EvaluateTruth(params, config);
      if (a == 0) return 0;
      const int b = args[1]->EvaluateTruth(params, config);
      if (b == 0) return 0;
      return a < 0 || b < 0 ? -1 : 1;
    }
    case Op::kOr: {
      const int a = args[0]->EvaluateTruth(params, config);
      if (a == 1) return 1;
      const int b = args[1]->EvaluateTruth(params, config);
      if (b == 1) return 1;
      return a < 0 || b < 0 ? -1 : 0;
    }
    case Op::kEq: case Op::kNe: case Op::kLt: case Op::kLe: case Op::kGt: case Op::kGe: {
      const std::optional<int> c = CompareLeaves(*args[0], *args[1], params, config);
      if (!c) break;
      if (*c == 2) return -1;
      switch (op) {
        case Op::kEq: return *c == 0 ? 1 : 0;
        case Op::kNe: return *c != 0 ? 1 : 0;
        case Op::kLt: return *c < 0 ? 1 : 0;
        case Op::kLe: return *c <= 0 ? 1 : 0;
        case Op::kGt: return *c > 0 ? 1 : 0;
        default: return *c >= 0 ? 1 : 0;
      }
    }
    case Op::kIn: {
      // A string (or NA) leaf in c("a", "b"): equal texts match, NA matches no string literal.
      const Condition& set_expr = *args[1];
      if (set_expr.op != Op::kCall || set_expr.text != "c") break;
      irace::Scalar x;
      if (!irace::LeafScalar(*args[0], params, config, &x) || x.kind == Value::Kind::kNumber) break;
      const bool literals = std::all_of(set_expr.args.begin(), set_expr.args.end(),
                                        [](const auto& a) { return a->op == Op::kString; });
      if (!literals) break;
      if (x.kind == Value::Kind::kNa) return 0;
      for (const auto& arg : set_expr.args) {
        if (*x.text == arg->text) return 1;
      }
      return 0;
    }
    default: break;
  }
  return Truth(Evaluate(params, config));
}

}  // namespace shepherd
