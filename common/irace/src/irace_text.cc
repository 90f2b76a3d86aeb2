#include "irace_text.h"

#include <algorithm>
#include <charconv>
#include <string>
#include <string_view>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace shepherd::irace {

// std::to_chars with a precision is printf's %.*g / %.*e / %.*f in the C locale, and
// std::from_chars is strtod, both exact by the standard: the same text as the printf version
// this replaced, without printf's locale and stream set-up (the master formats every sampled
// configuration's command line with it; ParameterSpaceTest checks it against printf).
namespace {
std::string_view ToChars(char* first, char* last, double x, std::chars_format format,
                         int precision) {
  const std::to_chars_result r = std::to_chars(first, last, x, format, precision);
  return std::string_view(first, static_cast<size_t>(r.ptr - first));
}
double FromChars(std::string_view text) {
  double v = 0;
  std::from_chars(text.data(), text.data() + text.size(), v);
  return v;
}
}  // namespace

// The text below for the usual value, a double with a decimal text of at most 15 digits that is
// not a power of two; nullopt for the others. Its shortest exact text s has d <= 15 digits; the
// d-digit decimal nearest x is then s itself (two d-digit decimals cannot both read back as x
// when d <= 15, and the nearest one reads back when x's rounding interval is symmetric, that
// is, x is not a power of two), so the precision the search below finds is d, its %e exponent
// is s's, and the fixed text has s's digits.
namespace {
// Appends that text to *out and returns true, or returns false (appending nothing) for the
// other values. This needs no x == %.15g(x) check: a shortest text of
// at most 15 digits implies it.
bool FormatShortDecimal(double x, std::string* out) {
  if (std::fabs(x) < 1e15 && x == std::trunc(x)) {  // an integer: %.0f prints it exactly
    char buf[24];
    const std::to_chars_result r = std::to_chars(buf, buf + sizeof buf, static_cast<long long>(x));
    out->append(buf, r.ptr);
    return true;
  }
  // The most usual of all, a sampled real: x is the double nearest m / 10^p for an integer m of
  // at most 15 digits (the smallest such p). No other decimal of at most 15 digits lies within
  // half an ulp of x (two of them are at least 1e-14 |x| apart, the ulp at most 2.3e-16 |x|),
  // so m 10^-p is x's shortest text, the one the general way below prints.
  static constexpr double kPow10[] = {1, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8};
  for (int p = 1; p <= 8; ++p) {
    const double scaled = x * kPow10[p];
    if (!(std::fabs(scaled) < 1e15)) break;
    const double m = std::nearbyint(scaled);
    if (m / kPow10[p] != x) continue;
    char digits[24];
    const std::to_chars_result r =
        std::to_chars(digits, digits + sizeof digits, static_cast<long long>(std::fabs(m)));
    const int d = static_cast<int>(r.ptr - digits);
    if (x < 0) *out += '-';
    if (d <= p) {
      *out += "0.";
      out->append(static_cast<size_t>(p - d), '0');
      out->append(digits, static_cast<size_t>(d));
    } else {
      out->append(digits, static_cast<size_t>(d - p));
      *out += '.';
      out->append(digits + d - p, static_cast<size_t>(p));
    }
    return true;
  }
  int binary_exponent = 0;
  if (std::fabs(std::frexp(x, &binary_exponent)) == 0.5) return false;  // a power of two
  char buf[64];
  const std::to_chars_result r = std::to_chars(buf, buf + sizeof buf, x, std::chars_format::scientific);
  char digits[32];  // a shortest text has at most 17 digits
  int d = 0;
  const char* p = buf;
  for (; p < r.ptr && *p != 'e'; ++p) {
    if (*p >= '0' && *p <= '9' && d < static_cast<int>(sizeof digits)) digits[d++] = *p;
  }
  if (p == r.ptr) return false;
  ++p;  // the exponent: e[+-]dd
  const bool negative = p < r.ptr && *p == '-';
  if (p < r.ptr && (*p == '-' || *p == '+')) ++p;
  int exponent = 0;
  for (; p < r.ptr; ++p) exponent = exponent * 10 + (*p - '0');
  if (negative) exponent = -exponent;
  if (d > 15 || exponent > d - 1) return false;  // 16-17 digits, or a large integer
  if (x < 0) *out += '-';
  if (exponent >= 0) {
    out->append(digits, static_cast<size_t>(exponent + 1));
    if (exponent + 1 < d) {
      *out += '.';
      out->append(digits + exponent + 1, static_cast<size_t>(d - exponent - 1));
    }
  } else {
    *out += "0.";
    out->append(static_cast<size_t>(-exponent - 1), '0');
    out->append(digits, static_cast<size_t>(d));
  }
  return true;
}
}  // namespace

std::string FormatNumberR(double x) {
  std::string text;
  AppendNumberR(x, text);
  return text;
}

void AppendNumberR(double x, std::string& out) {
  if (std::isnan(x)) {
    out += "NA";
    return;
  }
  if (std::isinf(x)) {
    out += x > 0 ? "Inf" : "-Inf";
    return;
  }
  if (x == 0.0) {
    out += '0';
    return;
  }
  if (FormatShortDecimal(x, &out)) return;  // the usual value, without the search
  char buf[64];
  const double target = FromChars(ToChars(buf, buf + sizeof buf, x, std::chars_format::general, 15));
  int precision = 15;
  int first = 1;  // the first precision worth trying
  if (x == target) {
    // x has a decimal text of at most 15 digits (sampled values are rounded): no precision
    // below the digits of its shortest exact text gives x back, so the search starts there.
    const std::to_chars_result shortest =
        std::to_chars(buf, buf + sizeof buf, x, std::chars_format::scientific);
    const std::string_view text(buf, static_cast<size_t>(shortest.ptr - buf));
    int digits = 0;
    for (char c : text.substr(0, text.find('e'))) digits += (c >= '0' && c <= '9') ? 1 : 0;
    first = std::clamp(digits, 1, 15);
  }
  for (int p = first; p <= 15; ++p) {
    if (FromChars(ToChars(buf, buf + sizeof buf, x, std::chars_format::general, p)) == target) {
      precision = p;
      break;
    }
  }
  // Fixed notation with exactly the digits needed (format(..., scientific = FALSE)).
  const std::string_view sci =
      ToChars(buf, buf + sizeof buf, x, std::chars_format::scientific, precision - 1);
  const int exponent = std::atoi(std::string(sci.substr(sci.find('e') + 1)).c_str());
  const int decimals = std::max(0, precision - 1 - exponent);
  // Fixed notation of a double takes up to 309 digits before the point and about 325 after
  // (found by fuzz/parameter_space_fuzzer: a 64-byte buffer cut 1e63 and up short).
  char fixed[400];
  std::string s(ToChars(fixed, fixed + sizeof fixed, target, std::chars_format::fixed, decimals));
  if (s.find('.') != std::string::npos) {
    while (!s.empty() && s.back() == '0') s.pop_back();
    if (!s.empty() && s.back() == '.') s.pop_back();
  }
  if (s == "-0") s = "0";
  out += s;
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

double RoundDecimals(double v, int digits) {
  // 10^digits: the exact powers (what std::pow returns for them) from a table.
  static constexpr double kPowers[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                       1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                       1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
  const double scale = digits >= 0 && digits <= 22 ? kPowers[digits] : std::pow(10.0, digits);
  const double r = std::nearbyint(v * scale) / scale;
  return r == 0.0 ? 0.0 : r;  // no "-0"
}

std::string_view Trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

bool IsNameChar(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_';
}

}  // namespace shepherd::irace
