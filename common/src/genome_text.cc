#include "shepherd/common/genome_text.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>

#include "absl/strings/str_cat.h"
#include "shepherd/common/exact_double.h"

namespace shepherd {

absl::Status ValidateGenome(std::span<const double> genome) {
  if (static_cast<int>(genome.size()) != kEvoWeights) {
    return absl::InvalidArgumentError(
        absl::StrCat("genome: ", genome.size(), " weights, need ", kEvoWeights));
  }
  for (int i = 0; i < kEvoWeights; ++i) {
    if (!(genome[i] >= -kEvoWeightBound && genome[i] <= kEvoWeightBound)) {
      return absl::InvalidArgumentError(
          absl::StrCat("genome: weight ", i, " = ", genome[i], " is out of [-5, 5]"));
    }
  }
  return absl::OkStatus();
}

std::string PrintGenome(std::span<const double> genome) {
  // Written in place: room for "evocmy" and, a weight, a blank and 32 characters
  // (WriteExactDouble's bound), then cut to the length written.
  constexpr std::string_view kWord = "evocmy";
  std::string out(kWord.size() + 33 * genome.size(), '\0');
  char* end = std::copy(kWord.begin(), kWord.end(), out.data());
  for (double w : genome) {
    *end++ = ' ';
    end = WriteExactDouble(w, end);
  }
  out.resize(static_cast<std::size_t>(end - out.data()));
  return out;
}

absl::StatusOr<std::vector<double>> ParseGenome(std::string_view text) {
  if (!text.empty() && text.back() == '\n') text.remove_suffix(1);
  if (!text.empty() && text.back() == '\r') text.remove_suffix(1);
  if (text.find('\n') != std::string_view::npos) {
    return absl::InvalidArgumentError("genome: must be one line");
  }
  std::vector<std::string> words;
  size_t pos = 0;
  while (pos < text.size()) {
    while (pos < text.size() && std::isspace(static_cast<unsigned char>(text[pos]))) ++pos;
    const size_t start = pos;
    while (pos < text.size() && !std::isspace(static_cast<unsigned char>(text[pos]))) ++pos;
    if (pos > start) words.emplace_back(text.substr(start, pos - start));
  }
  if (words.empty() || words[0] != "evocmy") {
    return absl::InvalidArgumentError("genome: must start with the word 'evocmy'");
  }
  if (static_cast<int>(words.size()) - 1 != kEvoWeights) {
    return absl::InvalidArgumentError(absl::StrCat("genome: ", words.size() - 1,
                                                   " weights, need ", kEvoWeights));
  }
  std::vector<double> genome(kEvoWeights);
  for (int i = 0; i < kEvoWeights; ++i) {
    const std::string& w = words[i + 1];
    bool plain = true;
    for (char c : w) {
      plain = plain && (std::isdigit(static_cast<unsigned char>(c)) || c == '.' || c == '-' ||
                        c == '+' || c == 'e' || c == 'E');
    }
    char* end = nullptr;
    const double v = std::strtod(w.c_str(), &end);
    if (!plain || end != w.c_str() + w.size()) {
      return absl::InvalidArgumentError(
          absl::StrCat("genome: weight ", i, " '", w, "' is not a number"));
    }
    genome[i] = v;
  }
  if (auto s = ValidateGenome(genome); !s.ok()) return s;
  return genome;
}

}  // namespace shepherd
