// A value of irace's expression language (condition.h) and R's views of it: its truth for
// & | ! and its number. Private to shepherd_irace.
#pragma once

#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace shepherd::irace {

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

// Truth value of v for & | !: numbers are true when non-zero; strings are not logical (NA).
// Returns -1 for NA, 0 false, 1 true.
inline int Truth(const Value& v) {
  switch (v.kind) {
    case Value::Kind::kLogical: return v.logical ? 1 : 0;
    case Value::Kind::kNumber: return v.number != 0.0 ? 1 : 0;
    default: return -1;
  }
}
// Numeric view of a scalar (logicals are 0/1); NaN when not numeric.
inline double AsNumber(const Value& v) {
  if (v.kind == Value::Kind::kNumber) return v.number;
  if (v.kind == Value::Kind::kLogical) return v.logical ? 1.0 : 0.0;
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace shepherd::irace
