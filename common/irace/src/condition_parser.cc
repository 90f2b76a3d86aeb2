// The expression parser: recursive descent, one method per precedence level (condition.h).
#include <cctype>
#include <memory>
#include <set>
#include <string>
#include <utility>

#include "absl/status/status.h"
#include "condition_parser.h"
#include "irace_text.h"

namespace shepherd::irace {
namespace {

using Op = Condition::Op;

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

}  // namespace

absl::StatusOr<std::unique_ptr<Condition>> ParseCondition(std::string_view text) {
  return ExpressionParser(text).Parse();
}

}  // namespace shepherd::irace
