#include "irace_text.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace shepherd::irace {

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

double RoundDecimals(double v, int digits) {
  const double scale = std::pow(10.0, digits);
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
