// A conditional parameter space and its configurations (parameter_space.h). The
// expression language of conditions and dependent domains is condition.h; the parameters
// file is parameters_file.cc.
#include "shepherd/irace/parameter_space.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <utility>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "condition.h"
#include "irace_text.h"

namespace shepherd {

using irace::AppendNumberR;
using irace::AsNumber;
using irace::FormatNumberR;
using irace::ParseNumber;
using irace::RoundDecimals;
using irace::Trim;
using irace::Truth;
using irace::Value;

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
  const int t = p.condition->TableTruth(config);
  return (t != Condition::kNoTableAnswer ? t : p.condition->EvaluateTruth(parameters_, config)) == 1;
}

double ParameterSpace::Lower(int i, const Configuration& config) const {
  const Parameter& p = parameters_[i];
  if (!p.lower_expr) return p.lower;
  double v;
  if (!p.lower_expr->TableNumber(config, &v)) v = AsNumber(p.lower_expr->Evaluate(parameters_, config));
  return p.type == ParameterType::kInteger ? std::ceil(v) : v;
}

double ParameterSpace::Upper(int i, const Configuration& config) const {
  const Parameter& p = parameters_[i];
  if (!p.upper_expr) return p.upper;
  double v;
  if (!p.upper_expr->TableNumber(config, &v)) v = AsNumber(p.upper_expr->Evaluate(parameters_, config));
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

namespace {
// ValueText's rule, appending to `out` (ToCommandLine builds one string, no temporaries).
void AppendValueText(const Parameter& p, double v, std::string& out) {
  if (IsInactive(v)) {
    out += "NA";
  } else if (p.type == ParameterType::kCategorical || p.type == ParameterType::kOrdinal) {
    const int k = static_cast<int>(v);
    out += k < 0 || k >= static_cast<int>(p.values.size()) ? std::string_view("NA")
                                                              : std::string_view(p.values[k]);
  } else {
    AppendNumberR(v, out);
  }
}
}  // namespace

std::string ParameterSpace::ValueText(int i, const Configuration& config) const {
  std::string out;
  AppendValueText(parameters_[i], config[i], out);
  return out;
}

std::string ParameterSpace::ToCommandLine(const Configuration& config) const {
  std::string out;
  for (int k : file_order_) {
    if (k >= static_cast<int>(config.size()) || IsInactive(config[k])) continue;
    if (!out.empty()) out += ' ';
    out += parameters_[k].switch_text;
    AppendValueText(parameters_[k], config[k], out);
  }
  return out;
}

namespace {

struct SwitchValues {
  std::vector<std::string> given;  // per parameter, the value text after its switch
  std::vector<bool> seen;          // per parameter, whether its switch was given
};

// The first step of FromCommandLine: which switch is followed by which value text.
absl::StatusOr<SwitchValues> ReadSwitches(const std::vector<Parameter>& params,
                                          std::string_view command_line) {
  // Find each switch at the current position (longest match wins); a switch ending in a
  // space is followed by the value as the next word, otherwise the value is glued to it.
  SwitchValues out;
  out.given.resize(params.size());
  out.seen.assign(params.size(), false);
  std::vector<std::string>& given = out.given;
  std::vector<bool>& seen = out.seen;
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
    for (int k = 0; k < static_cast<int>(params.size()); ++k) {
      std::string_view sw = Trim(params[k].switch_text);
      if (sw.empty() || sw.size() <= best_len) continue;
      if (command_line.substr(pos, sw.size()) != sw) continue;
      const bool spaced = params[k].switch_text.size() > 0 &&
                          std::isspace(static_cast<unsigned char>(params[k].switch_text.back()));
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
    const std::string sw(Trim(params[best].switch_text));
    if (seen[best]) return absl::InvalidArgumentError("switch '" + sw + "' given twice");
    seen[best] = true;
    pos += best_len;
    const bool spaced = std::isspace(static_cast<unsigned char>(params[best].switch_text.back()));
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
  return out;
}

}  // namespace

absl::StatusOr<Configuration> ParameterSpace::FromCommandLine(
    std::string_view command_line) const {
  absl::StatusOr<SwitchValues> switches = ReadSwitches(parameters_, command_line);
  if (!switches.ok()) return switches.status();
  const std::vector<std::string>& given = switches->given;
  const std::vector<bool>& seen = switches->seen;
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
