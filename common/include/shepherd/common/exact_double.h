// Doubles as text that reads back bit for bit: the one exact-number formatter. Three spellings,
// each kept for the files already written with it (results stay byte-identical):
// - AppendExactDouble: the shortest decimal that strtod turns into the same double
//   (std::to_chars), e.g. 0.1 -> "0.1", 1/3 -> "0.3333333333333333", 1e-07 -> "1e-07".
//   Genome lines (the master writes one per individual, workers parse them): ~10x faster than
//   printf's "%.17g" and shorter on the wire.
// - ExactDecimal: the same shortest digits in fixed notation, never an exponent, e.g. 1e-07 ->
//   "0.0000001", 90 -> "90"; 0 and -0 -> "0", NaN -> "nan", +-inf -> "inf". FSM strings (irace
//   command lines) and their Graphviz labels.
// - Exact17g: printf's "%.17g" (17 significant digits, always round-trips), NaN -> "nan".
//   The experiment results folder's CSVs and the report's data attributes.
// Thread-safe (pure functions).
#pragma once

#include <charconv>
#include <cmath>
#include <cstdio>
#include <string>

namespace shepherd {

// Appends `value`'s shortest round-trip representation to `out`: std::to_chars's text, found
// about twice as fast for genome weights' magnitudes (exact_double.cc).
void AppendExactDouble(double value, std::string* out);
// The same text written at `out`, which has room for 32 characters; returns its end.
char* WriteExactDouble(double value, char* out);

inline std::string ExactDecimal(double value) {
  if (value == 0.0) return "0";
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return "inf";
  char buffer[400];  // fixed notation of the largest double: 309 digits
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value, std::chars_format::fixed);
  return std::string(buffer, result.ptr);
}

inline std::string Exact17g(double value) {
  if (std::isnan(value)) return "nan";
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.17g", value);
  return buffer;
}

}  // namespace shepherd
