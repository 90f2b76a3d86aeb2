// irace parameters files (irace 3.5's readParameters syntax) and configurations of them.
//
// Conditions and dependent domains are a small subset of R, parsed into an expression tree
// (class Condition) and evaluated with R's semantics where they matter here: comparisons
// between a string and a number compare as strings (categorical values are strings in
// irace), NA propagates, `&` and `|` are three-valued, `x %in% c(...)` is never NA.
#include "shepherd/common/parameter_space.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <limits>
#include <map>
#include <set>
#include <utility>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"

namespace shepherd {

const double kInactive = std::numeric_limits<double>::quiet_NaN();
bool IsInactive(ParameterValue v) { return std::isnan(v); }

namespace {

// A value of the expression language: NA, a number, a string, a logical, or (only as the
// result of c(...)) a vector of scalars.
struct Value {
  enum class Kind { kNa, kNumber, kString, kLogical, kVector } kind = Kind::kNa;
  double number = 0.0;
  std::string text;
  bool logical = false;
  std::vector<Value> items;

  static Value Na() { return {}; }
  static Value Number(double x) {
    Value v;
    if (std::isnan(x)) return v;
    v.kind = Kind::kNumber;
    v.number = x;
    return v;
  }
  static Value String(std::string s) {
    Value v;
    v.kind = Kind::kString;
    v.text = std::move(s);
    return v;
  }
  static Value Logical(bool b) {
    Value v;
    v.kind = Kind::kLogical;
    v.logical = b;
    return v;
  }
  bool is_na() const { return kind == Kind::kNa; }
};

// R's as.character for a number: up to 15 significant digits, no exponent for ordinary
// magnitudes. Used when a number meets a string in a comparison, and to print values.
std::string FormatNumberR(double x) {
  if (std::isnan(x)) return "NA";
  if (std::isinf(x)) return x > 0 ? "Inf" : "-Inf";
  if (x == 0.0) return "0";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.15g", x);
  const double target = std::strtod(buf, nullptr);
  int precision = 15;
  for (int p = 1; p <= 15; ++p) {
    std::snprintf(buf, sizeof buf, "%.*g", p, x);
    if (std::strtod(buf, nullptr) == target) {
      precision = p;
      break;
    }
  }
  // Fixed notation with exactly the digits needed (format(..., scientific = FALSE)).
  std::snprintf(buf, sizeof buf, "%.*e", precision - 1, x);
  const int exponent = std::atoi(std::strchr(buf, 'e') + 1);
  const int decimals = std::max(0, precision - 1 - exponent);
  // Fixed notation of a double takes up to 309 digits before the point and about 325 after
  // (found by fuzz/parameter_space_fuzzer: a 64-byte buffer cut 1e63 and up short).
  char fixed[400];
  std::snprintf(fixed, sizeof fixed, "%.*f", decimals, target);
  std::string s = fixed;
  if (s.find('.') != std::string::npos) {
    while (!s.empty() && s.back() == '0') s.pop_back();
    if (!s.empty() && s.back() == '.') s.pop_back();
  }
  if (s == "-0") s = "0";
  return s;
}

bool ParseNumber(std::string_view text, double* out) {
  if (text.empty()) return false;
  std::string s(text);
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size() || !std::isfinite(v)) return false;
  // Reject hexadecimal and other strtod extensions that R would not read as a number here.
  for (char c : s) {
    if (!(std::isdigit(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '+' ||
          c == 'e' || c == 'E')) {
      return false;
    }
  }
  *out = v;
  return true;
}

}  // namespace

// An expression node. Public name from the header: conditions are its main use.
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

  Value Evaluate(const std::vector<Parameter>& params, const Configuration& config) const;
};

namespace {

using Op = Condition::Op;

// Truth value of v for & | !: numbers are true when non-zero; strings are not logical (NA).
// Returns -1 for NA, 0 false, 1 true.
int Truth(const Value& v) {
  switch (v.kind) {
    case Value::Kind::kLogical: return v.logical ? 1 : 0;
    case Value::Kind::kNumber: return v.number != 0.0 ? 1 : 0;
    default: return -1;
  }
}

// Numeric view of a scalar (logicals are 0/1); NaN when not numeric.
double AsNumber(const Value& v) {
  if (v.kind == Value::Kind::kNumber) return v.number;
  if (v.kind == Value::Kind::kLogical) return v.logical ? 1.0 : 0.0;
  return std::numeric_limits<double>::quiet_NaN();
}

std::string AsString(const Value& v) {
  switch (v.kind) {
    case Value::Kind::kString: return v.text;
    case Value::Kind::kNumber: return FormatNumberR(v.number);
    case Value::Kind::kLogical: return v.logical ? "TRUE" : "FALSE";
    default: return "NA";
  }
}

// R comparison of two scalars: -1/0/+1, or nullopt-like 2 for NA.
int Compare(const Value& a, const Value& b) {
  if (a.is_na() || b.is_na()) return 2;
  if (a.kind == Value::Kind::kString || b.kind == Value::Kind::kString) {
    const std::string x = AsString(a), y = AsString(b);
    return x < y ? -1 : (x == y ? 0 : 1);
  }
  const double x = AsNumber(a), y = AsNumber(b);
  return x < y ? -1 : (x == y ? 0 : 1);
}

}  // namespace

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
      const int c = Compare(args[0]->Evaluate(params, config), args[1]->Evaluate(params, config));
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
      const Value set = args[1]->Evaluate(params, config);
      std::vector<Value> items = set.kind == Value::Kind::kVector ? set.items
                                                                   : std::vector<Value>{set};
      for (const auto& item : items) {
        if (x.is_na() && item.is_na()) return Value::Logical(true);
        if (Compare(x, item) == 0) return Value::Logical(true);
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

namespace {

// ---------------------------------------------------------------------------------------
// Expression parser (recursive descent, R's precedence from loosest to tightest:
// | ||, & &&, !, comparisons, + -, * /, %in% %%, unary minus, calls and atoms).

struct Token {
  enum class Kind { kEnd, kNumber, kString, kName, kOp } kind = Kind::kEnd;
  std::string text;
  double number = 0.0;
};

class ExpressionParser {
 public:
  explicit ExpressionParser(std::string_view text) : text_(text) {}

  absl::StatusOr<std::unique_ptr<Condition>> Parse() {
    if (auto s = Advance(); !s.ok()) return s;
    auto e = ParseOr();
    if (!e.ok()) return e;
    if (token_.kind != Token::Kind::kEnd) return Error("unexpected '" + token_.text + "'");
    return e;
  }

 private:
  absl::Status Error(const std::string& what) const {
    return absl::InvalidArgumentError(what);
  }

  absl::Status Advance() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
    token_ = Token{};
    if (pos_ >= text_.size()) return absl::OkStatus();
    const char c = text_[pos_];
    if (std::isdigit(static_cast<unsigned char>(c)) ||
        (c == '.' && pos_ + 1 < text_.size() &&
         std::isdigit(static_cast<unsigned char>(text_[pos_ + 1])))) {
      size_t end = pos_;
      while (end < text_.size() &&
             (std::isdigit(static_cast<unsigned char>(text_[end])) || text_[end] == '.')) {
        ++end;
      }
      if (end < text_.size() && (text_[end] == 'e' || text_[end] == 'E')) {
        size_t e = end + 1;
        if (e < text_.size() && (text_[e] == '+' || text_[e] == '-')) ++e;
        if (e < text_.size() && std::isdigit(static_cast<unsigned char>(text_[e]))) {
          while (e < text_.size() && std::isdigit(static_cast<unsigned char>(text_[e]))) ++e;
          end = e;
        }
      }
      // R's integer suffix (1L).
      std::string_view num = text_.substr(pos_, end - pos_);
      if (end < text_.size() && text_[end] == 'L') ++end;
      token_.kind = Token::Kind::kNumber;
      token_.text = std::string(num);
      if (!ParseNumber(num, &token_.number)) return Error("bad number '" + token_.text + "'");
      pos_ = end;
      return absl::OkStatus();
    }
    if (c == '"' || c == '\'') {
      const size_t close = text_.find(c, pos_ + 1);
      if (close == std::string_view::npos) return Error("unterminated string");
      token_.kind = Token::Kind::kString;
      token_.text = std::string(text_.substr(pos_ + 1, close - pos_ - 1));
      pos_ = close + 1;
      return absl::OkStatus();
    }
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '.' || c == '_') {
      size_t end = pos_;
      while (end < text_.size() && (std::isalnum(static_cast<unsigned char>(text_[end])) ||
                                    text_[end] == '.' || text_[end] == '_')) {
        ++end;
      }
      token_.kind = Token::Kind::kName;
      token_.text = std::string(text_.substr(pos_, end - pos_));
      pos_ = end;
      return absl::OkStatus();
    }
    if (c == '%') {
      const size_t close = text_.find('%', pos_ + 1);
      if (close == std::string_view::npos) return Error("unterminated %operator%");
      token_.kind = Token::Kind::kOp;
      token_.text = std::string(text_.substr(pos_, close - pos_ + 1));
      if (token_.text != "%in%" && token_.text != "%%") {
        return Error("unsupported operator '" + token_.text + "'");
      }
      pos_ = close + 1;
      return absl::OkStatus();
    }
    static const char* const kTwo[] = {"==", "!=", "<=", ">=", "&&", "||"};
    for (const char* op : kTwo) {
      if (text_.substr(pos_, 2) == op) {
        token_.kind = Token::Kind::kOp;
        token_.text = op;
        pos_ += 2;
        return absl::OkStatus();
      }
    }
    if (std::string_view("<>!&|()+-*/,").find(c) != std::string_view::npos) {
      token_.kind = Token::Kind::kOp;
      token_.text = std::string(1, c);
      ++pos_;
      return absl::OkStatus();
    }
    return Error(std::string("unexpected character '") + c + "'");
  }

  bool IsOp(std::string_view op) const {
    return token_.kind == Token::Kind::kOp && token_.text == op;
  }

  static std::unique_ptr<Condition> Binary(Op op, std::unique_ptr<Condition> a,
                                           std::unique_ptr<Condition> b) {
    auto n = std::make_unique<Condition>();
    n->op = op;
    n->args.push_back(std::move(a));
    n->args.push_back(std::move(b));
    return n;
  }

  using Result = absl::StatusOr<std::unique_ptr<Condition>>;

  // Parentheses, calls and unary operators recurse: without a limit, "((((..." or "!!!!..."
  // overflows the stack (found by fuzz/parameter_space_fuzzer). Far beyond any real file.
  static constexpr int kMaxNesting = 200;
  class Nesting {
   public:
    explicit Nesting(ExpressionParser* parser) : parser_(parser) { ++parser_->depth_; }
    ~Nesting() { --parser_->depth_; }
    Nesting(const Nesting&) = delete;
    Nesting& operator=(const Nesting&) = delete;

   private:
    ExpressionParser* parser_;
  };

  Result ParseOr() {
    Nesting nesting(this);
    if (depth_ > kMaxNesting) return Error("expression nested too deeply");
    auto left = ParseAnd();
    if (!left.ok()) return left;
    while (IsOp("|") || IsOp("||")) {
      if (auto s = Advance(); !s.ok()) return s;
      auto right = ParseAnd();
      if (!right.ok()) return right;
      left = Binary(Op::kOr, std::move(*left), std::move(*right));
    }
    return left;
  }

  Result ParseAnd() {
    auto left = ParseNot();
    if (!left.ok()) return left;
    while (IsOp("&") || IsOp("&&")) {
      if (auto s = Advance(); !s.ok()) return s;
      auto right = ParseNot();
      if (!right.ok()) return right;
      left = Binary(Op::kAnd, std::move(*left), std::move(*right));
    }
    return left;
  }

  Result ParseNot() {
    if (IsOp("!")) {
      Nesting nesting(this);
      if (depth_ > kMaxNesting) return Error("expression nested too deeply");
      if (auto s = Advance(); !s.ok()) return s;
      auto operand = ParseNot();
      if (!operand.ok()) return operand;
      auto n = std::make_unique<Condition>();
      n->op = Op::kNot;
      n->args.push_back(std::move(*operand));
      return n;
    }
    return ParseComparison();
  }

  Result ParseComparison() {
    auto left = ParseSum();
    if (!left.ok()) return left;
    static const std::pair<const char*, Op> kOps[] = {{"==", Op::kEq}, {"!=", Op::kNe},
                                                      {"<=", Op::kLe}, {">=", Op::kGe},
                                                      {"<", Op::kLt},  {">", Op::kGt}};
    for (const auto& [text, op] : kOps) {
      if (IsOp(text)) {
        if (auto s = Advance(); !s.ok()) return s;
        auto right = ParseSum();
        if (!right.ok()) return right;
        for (const auto& [t2, op2] : kOps) {
          (void)op2;
          if (IsOp(t2)) return Error("comparisons cannot be chained");
        }
        return Binary(op, std::move(*left), std::move(*right));
      }
    }
    return left;
  }

  Result ParseSum() {
    auto left = ParseProduct();
    if (!left.ok()) return left;
    while (IsOp("+") || IsOp("-")) {
      const Op op = IsOp("+") ? Op::kAdd : Op::kSub;
      if (auto s = Advance(); !s.ok()) return s;
      auto right = ParseProduct();
      if (!right.ok()) return right;
      left = Binary(op, std::move(*left), std::move(*right));
    }
    return left;
  }

  Result ParseProduct() {
    auto left = ParseSpecial();
    if (!left.ok()) return left;
    while (IsOp("*") || IsOp("/")) {
      const Op op = IsOp("*") ? Op::kMul : Op::kDiv;
      if (auto s = Advance(); !s.ok()) return s;
      auto right = ParseSpecial();
      if (!right.ok()) return right;
      left = Binary(op, std::move(*left), std::move(*right));
    }
    return left;
  }

  Result ParseSpecial() {
    auto left = ParseUnary();
    if (!left.ok()) return left;
    while (IsOp("%in%") || IsOp("%%")) {
      const Op op = IsOp("%in%") ? Op::kIn : Op::kMod;
      if (auto s = Advance(); !s.ok()) return s;
      auto right = ParseUnary();
      if (!right.ok()) return right;
      left = Binary(op, std::move(*left), std::move(*right));
    }
    return left;
  }

  Result ParseUnary() {
    if (IsOp("-") || IsOp("+")) {
      const bool negate = IsOp("-");
      Nesting nesting(this);
      if (depth_ > kMaxNesting) return Error("expression nested too deeply");
      if (auto s = Advance(); !s.ok()) return s;
      auto operand = ParseUnary();
      if (!operand.ok() || !negate) return operand;
      auto n = std::make_unique<Condition>();
      n->op = Op::kNegate;
      n->args.push_back(std::move(*operand));
      return n;
    }
    return ParsePrimary();
  }

  Result ParsePrimary() {
    auto n = std::make_unique<Condition>();
    switch (token_.kind) {
      case Token::Kind::kEnd:
        return Error("expression ends too early");
      case Token::Kind::kNumber:
        n->op = Op::kNumber;
        n->number = token_.number;
        break;
      case Token::Kind::kString:
        n->op = Op::kString;
        n->text = token_.text;
        break;
      case Token::Kind::kName: {
        const std::string name = token_.text;
        if (name == "TRUE" || name == "FALSE") {
          n->op = Op::kLogical;
          n->number = name == "TRUE" ? 1.0 : 0.0;
          break;
        }
        if (name == "NA") {
          n->op = Op::kNa;
          break;
        }
        if (auto s = Advance(); !s.ok()) return s;
        if (!IsOp("(")) {
          n->op = Op::kVariable;
          n->text = name;
          return n;
        }
        static const std::set<std::string, std::less<>> kFunctions = {
            "c", "min", "max", "round", "floor", "ceiling", "trunc"};
        if (!kFunctions.contains(name)) return Error("unsupported function '" + name + "'");
        n->op = Op::kCall;
        n->text = name;
        if (auto s = Advance(); !s.ok()) return s;
        while (!IsOp(")")) {
          auto arg = ParseOr();
          if (!arg.ok()) return arg;
          n->args.push_back(std::move(*arg));
          if (IsOp(",")) {
            if (auto s = Advance(); !s.ok()) return s;
          } else if (!IsOp(")")) {
            return Error("expected ',' or ')' in call of " + name);
          }
        }
        const size_t want_min = name == "c" ? 0 : 1;
        const size_t want_max = (name == "c" || name == "min" || name == "max") ? 1000
                                : name == "round"                             ? 2
                                                                              : 1;
        if (n->args.size() < want_min || n->args.size() > want_max) {
          return Error("wrong number of arguments to " + name);
        }
        break;
      }
      case Token::Kind::kOp:
        if (IsOp("(")) {
          if (auto s = Advance(); !s.ok()) return s;
          auto inner = ParseOr();
          if (!inner.ok()) return inner;
          if (!IsOp(")")) return Error("missing ')'");
          if (auto s = Advance(); !s.ok()) return s;
          return inner;
        }
        return Error("unexpected '" + token_.text + "'");
    }
    if (auto s = Advance(); !s.ok()) return s;
    return n;
  }

  std::string_view text_;
  size_t pos_ = 0;
  Token token_;
  int depth_ = 0;
};

// ---------------------------------------------------------------------------------------
// The parameters file.

std::string_view Trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

bool IsNameChar(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_';
}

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

double RoundDecimals(double v, int digits) {
  const double scale = std::pow(10.0, digits);
  const double r = std::nearbyint(v * scale) / scale;
  return r == 0.0 ? 0.0 : r;  // no "-0"
}

}  // namespace

absl::StatusOr<ParameterSpace> ParameterSpace::ParseIrace(std::string_view text, int digits) {
  if (digits < 1 || digits > 15) {
    return absl::InvalidArgumentError(absl::StrCat("digits must be in 1..15, got ", digits));
  }
  std::vector<Parameter> params;
  std::vector<int> lines;  // line number of each parameter
  std::map<std::string, int, std::less<>> index;
  int line_number = 0;
  size_t start = 0;
  while (start <= text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(start, end - start);
    start = end + 1;
    ++line_number;
    auto error = [&](const std::string& what) {
      return absl::InvalidArgumentError(
          absl::StrCat("parameters file, line ", line_number, ": ", what));
    };
    // irace drops everything after '#', even inside quotes.
    if (const size_t hash = line.find('#'); hash != std::string_view::npos) {
      line = line.substr(0, hash);
    }
    line = Trim(line);
    if (line.empty()) {
      if (end == text.size()) break;
      continue;
    }
    Parameter p;
    p.digits = digits;
    // 1. Name.
    size_t i = 0;
    while (i < line.size() && IsNameChar(line[i])) ++i;
    if (i == 0 || i == line.size() || !std::isspace(static_cast<unsigned char>(line[i]))) {
      return error("parameter name must be alphanumeric ([._A-Za-z0-9]) and followed by a "
                   "switch");
    }
    p.name = std::string(line.substr(0, i));
    if (index.contains(p.name)) return error("duplicated parameter name '" + p.name + "'");
    line = Trim(line.substr(i));
    // 2. Switch.
    if (line.empty() || line.front() != '"') {
      return error("switch of '" + p.name + "' must be a double-quoted string");
    }
    const size_t close = line.find('"', 1);
    if (close == std::string_view::npos) {
      return error("switch of '" + p.name + "' lacks its closing quote");
    }
    p.switch_text = std::string(line.substr(1, close - 1));
    line = line.substr(close + 1);
    if (line.empty() || !std::isspace(static_cast<unsigned char>(line.front()))) {
      return error("switch of '" + p.name + "' must be followed by a space and a type");
    }
    line = Trim(line);
    // 3. Type.
    i = 0;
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
      return error("type of '" + p.name + "' must be c, o, i, r, i,log or r,log (got '" +
                   std::string(type) + "')");
    }
    if (i == line.size() || !std::isspace(static_cast<unsigned char>(line[i]))) {
      return error("type of '" + p.name + "' must be followed by a space and a domain");
    }
    line = Trim(line.substr(i));
    // 4. Domain: "(" ... ")" before any '|'.
    const size_t bar = line.find('|');
    const std::string_view before_bar = line.substr(0, bar);
    const size_t rparen = before_bar.rfind(')');
    if (line.empty() || line.front() != '(' || rparen == std::string_view::npos) {
      return error("domain of '" + p.name + "' must be a list within parentheses");
    }
    const std::vector<std::string> values =
        SplitValues(line.substr(1, rparen - 1));
    std::string_view rest = Trim(line.substr(rparen + 1));
    if (p.type == ParameterType::kCategorical || p.type == ParameterType::kOrdinal) {
      if (values.empty()) return error("domain of '" + p.name + "' is empty");
      std::set<std::string> seen;
      for (const auto& v : values) {
        // A quote inside a value (`a"b"`, an unclosed `"a`) cannot be written back by ToIrace
        // (found by fuzz/parameter_space_fuzzer): refuse it rather than misread it.
        if (v.find('"') != std::string::npos) {
          return error("value " + v + " of parameter '" + p.name + "' has a stray double quote");
        }
        if (!seen.insert(v).second) {
          return error("duplicated value \"" + v + "\" for parameter '" + p.name + "'");
        }
      }
      p.values = values;
      p.fixed = values.size() == 1;
    } else {
      if (values.size() != 2) {
        return error("incorrect numeric range for parameter '" + p.name +
                     "' (need two bounds)");
      }
      p.lower_text = values[0];
      p.upper_text = values[1];
      double bounds[2];
      std::shared_ptr<const Condition>* exprs[2] = {&p.lower_expr, &p.upper_expr};
      for (int b = 0; b < 2; ++b) {
        if (ParseNumber(values[b], &bounds[b])) {
          if (p.type == ParameterType::kReal) bounds[b] = RoundDecimals(bounds[b], digits);
          if (p.type == ParameterType::kInteger && bounds[b] != std::floor(bounds[b])) {
            return error("bounds of integer parameter '" + p.name + "' must be integers");
          }
          continue;
        }
        auto expr = ExpressionParser(values[b]).Parse();
        if (!expr.ok()) {
          return error("bad bound '" + values[b] + "' of '" + p.name +
                       "': " + std::string(expr.status().message()));
        }
        bounds[b] = std::numeric_limits<double>::quiet_NaN();
        *exprs[b] = std::shared_ptr<const Condition>(std::move(*expr));
      }
      p.lower = bounds[0];
      p.upper = bounds[1];
      if (!std::isnan(p.lower) && !std::isnan(p.upper)) {
        if (p.lower > p.upper) {
          return error("lower bound must be smaller than upper bound for '" + p.name + "'");
        }
        if (p.lower == p.upper) {
          return error("lower and upper bounds are the same for '" + p.name + "'");
        }
        if (p.log_scale && (p.lower <= 0 || p.upper <= 0)) {
          return error("the domain of log-scale parameter '" + p.name +
                       "' must be positive");
        }
      } else if (p.log_scale) {
        return error("log scale is not supported with a dependent domain ('" + p.name + "')");
      }
    }
    // 5. Condition.
    if (!rest.empty()) {
      if (rest.front() != '|') {
        return error("expected '|' before the condition of '" + p.name + "'");
      }
      rest = Trim(rest.substr(1));
      if (rest.empty()) return error("expected a condition after '|' for '" + p.name + "'");
      auto cond = ExpressionParser(rest).Parse();
      if (!cond.ok()) {
        return error("invalid condition of '" + p.name +
                     "': " + std::string(cond.status().message()));
      }
      p.condition_text = std::string(rest);
      p.condition = std::shared_ptr<const Condition>(std::move(*cond));
    }
    index[p.name] = static_cast<int>(params.size());
    params.push_back(std::move(p));
    lines.push_back(line_number);
    if (end == text.size()) break;
  }
  if (params.empty()) return absl::InvalidArgumentError("parameters file defines no parameter");

  // Dependencies: every name used must be a parameter; domains may use numeric ones only.
  const int n = static_cast<int>(params.size());
  std::vector<std::vector<int>> deps(n);
  for (int k = 0; k < n; ++k) {
    auto error = [&](const std::string& what) {
      return absl::InvalidArgumentError(
          absl::StrCat("parameters file, line ", lines[k], ": ", what));
    };
    const Condition* exprs[3] = {params[k].condition.get(), params[k].lower_expr.get(),
                                 params[k].upper_expr.get()};
    for (int e = 0; e < 3; ++e) {
      if (exprs[e] == nullptr) continue;
      std::vector<std::string> names;
      exprs[e]->CollectVariables(names);
      for (const auto& name : names) {
        auto it = index.find(name);
        if (it == index.end()) {
          return error("'" + params[k].name + "' refers to unknown parameter '" + name + "'");
        }
        if (it->second == k) return error("'" + name + "' refers to itself");
        if (e > 0 && params[it->second].type != ParameterType::kInteger &&
            params[it->second].type != ParameterType::kReal) {
          return error("domain of '" + params[k].name + "' depends on non-numerical parameter '" +
                       name + "'");
        }
        if (std::find(deps[k].begin(), deps[k].end(), it->second) == deps[k].end()) {
          deps[k].push_back(it->second);
        }
      }
    }
  }
  // Hierarchy level as irace computes it (1 + deepest dependency), then a stable sort.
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
  std::vector<int> new_position(n);
  for (int pos = 0; pos < n; ++pos) new_position[order[pos]] = pos;

  ParameterSpace space;
  std::map<std::string, int, std::less<>> new_index;
  for (int pos = 0; pos < n; ++pos) new_index[params[order[pos]].name] = pos;
  for (int pos = 0; pos < n; ++pos) {
    Parameter p = std::move(params[order[pos]]);
    for (int d : deps[order[pos]]) p.depends.push_back(new_position[d]);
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

int ParameterSpace::IndexOf(std::string_view name) const {
  for (int k = 0; k < size(); ++k) {
    if (parameters_[k].name == name) return k;
  }
  return -1;
}

int ParameterSpace::NumFreeParameters() const {
  int n = 0;
  for (const auto& p : parameters_) n += p.fixed ? 0 : 1;
  return n;
}

bool ParameterSpace::IsActive(int i, const Configuration& config) const {
  const Parameter& p = parameters_[i];
  if (!p.condition) return true;
  const Value v = p.condition->Evaluate(parameters_, config);
  return Truth(v) == 1;
}

double ParameterSpace::Lower(int i, const Configuration& config) const {
  const Parameter& p = parameters_[i];
  if (!p.lower_expr) return p.lower;
  const double v = AsNumber(p.lower_expr->Evaluate(parameters_, config));
  return p.type == ParameterType::kInteger ? std::ceil(v) : v;
}

double ParameterSpace::Upper(int i, const Configuration& config) const {
  const Parameter& p = parameters_[i];
  if (!p.upper_expr) return p.upper;
  const double v = AsNumber(p.upper_expr->Evaluate(parameters_, config));
  return p.type == ParameterType::kInteger ? std::floor(v) : v;
}

double ParameterSpace::Round(int i, double v) const {
  const Parameter& p = parameters_[i];
  if (IsInactive(v)) return v;
  if (p.type == ParameterType::kReal) return RoundDecimals(v, p.digits);
  if (p.type == ParameterType::kInteger) return std::nearbyint(v);
  return v;
}

absl::Status ParameterSpace::Validate(const Configuration& config) const {
  if (static_cast<int>(config.size()) != size()) {
    return absl::InvalidArgumentError(absl::StrCat("configuration has ", config.size(),
                                                   " values, the space ", size(), " parameters"));
  }
  for (int k = 0; k < size(); ++k) {
    const Parameter& p = parameters_[k];
    const double v = config[k];
    const bool active = IsActive(k, config);
    if (!active) {
      if (!IsInactive(v)) {
        return absl::InvalidArgumentError("parameter " + p.name +
                                          " is inactive but has a value");
      }
      continue;
    }
    if (IsInactive(v)) {
      return absl::InvalidArgumentError("parameter " + p.name + " is active but has no value");
    }
    if (p.type == ParameterType::kCategorical || p.type == ParameterType::kOrdinal) {
      if (v != std::floor(v) || v < 0 || v >= static_cast<double>(p.values.size())) {
        return absl::InvalidArgumentError(absl::StrCat("parameter ", p.name,
                                                       ": value index ", v, " out of range"));
      }
      continue;
    }
    const double lo = Lower(k, config), hi = Upper(k, config);
    if (std::isnan(lo) || std::isnan(hi)) {
      return absl::InvalidArgumentError("parameter " + p.name +
                                        ": its dependent domain cannot be computed");
    }
    if (p.type == ParameterType::kInteger && v != std::floor(v)) {
      return absl::InvalidArgumentError(absl::StrCat("parameter ", p.name, ": ",
                                                     FormatNumberR(v), " is not an integer"));
    }
    if (v < lo || v > hi) {
      return absl::InvalidArgumentError(absl::StrCat("parameter ", p.name, ": ", FormatNumberR(v),
                                                     " is out of [", FormatNumberR(lo), ", ",
                                                     FormatNumberR(hi), "]"));
    }
  }
  return absl::OkStatus();
}

std::string ParameterSpace::ValueText(int i, const Configuration& config) const {
  const Parameter& p = parameters_[i];
  const double v = config[i];
  if (IsInactive(v)) return "NA";
  if (p.type == ParameterType::kCategorical || p.type == ParameterType::kOrdinal) {
    const int k = static_cast<int>(v);
    if (k < 0 || k >= static_cast<int>(p.values.size())) return "NA";
    return p.values[k];
  }
  return FormatNumberR(v);
}

std::string ParameterSpace::ToCommandLine(const Configuration& config) const {
  std::string out;
  for (int k : file_order_) {
    if (k >= static_cast<int>(config.size()) || IsInactive(config[k])) continue;
    if (!out.empty()) out += ' ';
    out += parameters_[k].switch_text;
    out += ValueText(k, config);
  }
  return out;
}

absl::StatusOr<Configuration> ParameterSpace::FromCommandLine(
    std::string_view command_line) const {
  // Find each switch at the current position (longest match wins); a switch ending in a
  // space is followed by the value as the next word, otherwise the value is glued to it.
  std::vector<std::string> given(size());
  std::vector<bool> seen(size(), false);
  size_t pos = 0;
  const auto skip_space = [&] {
    while (pos < command_line.size() &&
           std::isspace(static_cast<unsigned char>(command_line[pos]))) {
      ++pos;
    }
  };
  skip_space();
  while (pos < command_line.size()) {
    int best = -1;
    size_t best_len = 0;
    for (int k = 0; k < size(); ++k) {
      std::string_view sw = Trim(parameters_[k].switch_text);
      if (sw.empty() || sw.size() <= best_len) continue;
      if (command_line.substr(pos, sw.size()) != sw) continue;
      const bool spaced = parameters_[k].switch_text.size() > 0 &&
                          std::isspace(static_cast<unsigned char>(parameters_[k].switch_text.back()));
      const size_t after = pos + sw.size();
      if (spaced && after < command_line.size() &&
          !std::isspace(static_cast<unsigned char>(command_line[after]))) {
        continue;  // "--s1" must not match the start of "--s10"
      }
      best = k;
      best_len = sw.size();
    }
    size_t word_end = pos;
    while (word_end < command_line.size() &&
           !std::isspace(static_cast<unsigned char>(command_line[word_end]))) {
      ++word_end;
    }
    if (best < 0) {
      return absl::InvalidArgumentError("unknown switch '" +
                                        std::string(command_line.substr(pos, word_end - pos)) +
                                        "'");
    }
    const std::string sw(Trim(parameters_[best].switch_text));
    if (seen[best]) return absl::InvalidArgumentError("switch '" + sw + "' given twice");
    seen[best] = true;
    pos += best_len;
    const bool spaced = std::isspace(static_cast<unsigned char>(parameters_[best].switch_text.back()));
    if (spaced) skip_space();
    size_t value_end = pos;
    while (value_end < command_line.size() &&
           !std::isspace(static_cast<unsigned char>(command_line[value_end]))) {
      ++value_end;
    }
    if (value_end == pos) return absl::InvalidArgumentError("switch '" + sw + "' has no value");
    given[best] = std::string(command_line.substr(pos, value_end - pos));
    pos = value_end;
    skip_space();
  }
  Configuration config(size(), kInactive);
  for (int k = 0; k < size(); ++k) {
    const Parameter& p = parameters_[k];
    const std::string sw(Trim(p.switch_text));
    const bool active = IsActive(k, config);
    if (!active) {
      if (seen[k]) {
        return absl::InvalidArgumentError("switch '" + sw + "' given but " + p.name +
                                          " is not active (its condition: " +
                                          p.condition_text + ")");
      }
      continue;
    }
    if (!seen[k]) {
      return absl::InvalidArgumentError("switch '" + sw + "' (" + p.name + ") is missing");
    }
    const std::string& text = given[k];
    if (p.type == ParameterType::kCategorical || p.type == ParameterType::kOrdinal) {
      auto it = std::find(p.values.begin(), p.values.end(), text);
      if (it == p.values.end()) {
        return absl::InvalidArgumentError("switch '" + sw + "': '" + text + "' is not one of " +
                                          absl::StrJoin(p.values, ", "));
      }
      config[k] = static_cast<double>(it - p.values.begin());
      continue;
    }
    double v;
    if (!ParseNumber(text, &v)) {
      return absl::InvalidArgumentError("switch '" + sw + "': '" + text + "' is not a number");
    }
    if (p.type == ParameterType::kInteger && v != std::floor(v)) {
      return absl::InvalidArgumentError("switch '" + sw + "': '" + text +
                                        "' is not an integer");
    }
    const double lo = Lower(k, config), hi = Upper(k, config);
    if (!(v >= lo && v <= hi)) {
      return absl::InvalidArgumentError("switch '" + sw + "': " + text + " is out of [" +
                                        FormatNumberR(lo) + ", " + FormatNumberR(hi) + "]");
    }
    config[k] = v;
  }
  return config;
}

}  // namespace shepherd
