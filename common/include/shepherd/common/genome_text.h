// EvoCMY genome text, the one format the engine writes (master/engine evolution) and the
// controllers read (worker/control evocmy): one line "evocmy w0 w1 ... w191", single spaces,
// each weight the shortest decimal that reads back bit for bit (exact_double.h). Pure
// functions: thread-safe.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"

namespace shepherd {

inline constexpr int kEvoInputs = 24;
inline constexpr int kEvoOutputs = 8;
inline constexpr int kEvoWeights = kEvoInputs * kEvoOutputs;  // 192
inline constexpr double kEvoWeightBound = 5.0;                // each weight in [-5, 5]

// kEvoWeights finite weights in [-kEvoWeightBound, kEvoWeightBound]; InvalidArgument naming
// the count or the first bad weight's index.
absl::Status ValidateGenome(std::span<const double> weights);

// The genome line (no newline). Does not validate.
std::string PrintGenome(std::span<const double> weights);

// Accepts any whitespace between words and a trailing newline; rejects a missing "evocmy"
// tag, a wrong count, a non-number, or a weight ValidateGenome refuses, with InvalidArgument
// naming it.
absl::StatusOr<std::vector<double>> ParseGenome(std::string_view text);

}  // namespace shepherd
