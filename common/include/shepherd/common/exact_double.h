// Doubles as text that reads back bit for bit: the shortest decimal that strtod turns into the
// same double (std::to_chars), e.g. 0.1 -> "0.1", 1/3 -> "0.3333333333333333". Used for genome
// lines, which the master writes for every individual and the workers parse: ~10x faster than
// printf's "%.17g" and shorter on the wire. Thread-safe (pure functions).
#pragma once

#include <charconv>
#include <string>

namespace shepherd {

// Appends `value`'s shortest round-trip representation to `out`.
inline void AppendExactDouble(double value, std::string* out) {
  char buffer[32];  // the longest shortest form of a double is 24 characters
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  out->append(buffer, result.ptr);
}

}  // namespace shepherd
