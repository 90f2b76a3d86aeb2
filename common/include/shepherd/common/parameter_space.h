// A conditional parameter space in irace's sense, and its irace parameters-file format.
//
// Used by Iterated F-race (master side) to sample and race configurations, and by the
// controllers (worker side) to map a configuration of Pistacchio's space to a state machine.
// One parser of the irace format lives here; nothing else parses it.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "absl/status/statusor.h"

namespace shepherd {

enum class ParameterType { kCategorical, kOrdinal, kInteger, kReal };

// One value of a configuration: for categorical and ordinal parameters, the index of the
// value in Parameter::values; for integer and real ones, the number itself. A parameter that
// is inactive (its condition is false) holds kInactive (NaN).
using ParameterValue = double;
extern const double kInactive;
bool IsInactive(ParameterValue v);

// A configuration assigns a value (or kInactive) to every parameter, in the space's order.
using Configuration = std::vector<ParameterValue>;

class Condition;  // a parsed irace condition (R expression subset), see parameter_space.cc

struct Parameter {
  std::string name;         // e.g. "S0"
  std::string switch_text;  // e.g. "--s0 " (printed immediately before the value)
  ParameterType type = ParameterType::kReal;
  std::vector<std::string> values;  // categorical / ordinal
  double lower = 0.0, upper = 0.0;  // integer / real (inclusive)
  bool log_scale = false;
  int digits = 4;                      // significant digits of real values (irace's default 4)
  std::string condition_text;          // as written after '|', empty if unconditional
  std::shared_ptr<const Condition> condition;  // null if unconditional
  bool fixed = false;  // only one possible value (not counted in N_param)
};

class ParameterSpace {
 public:
  // Parses an irace parameters file (name, switch, type c/o/i/r with optional ",log", domain,
  // optional "| condition"). Errors name the line and what is wrong. Parameters are reordered
  // so that each comes after every parameter its condition refers to.
  static absl::StatusOr<ParameterSpace> ParseIrace(std::string_view text);
  // Writes the irace parameters-file text; ParseIrace(ToIrace()) gives an equal space.
  std::string ToIrace() const;

  const std::vector<Parameter>& parameters() const { return parameters_; }
  int size() const { return static_cast<int>(parameters_.size()); }
  // Index of the parameter called `name`, or -1.
  int IndexOf(std::string_view name) const;
  // Number of parameters that are not fixed (irace's N_param).
  int NumFreeParameters() const;

  // Whether parameter i is active given the values of the parameters before it in
  // `config` (conditions only refer to earlier parameters; see ParseIrace).
  bool IsActive(int i, const Configuration& config) const;

  // Whether `config` is valid: every active parameter has an in-range value (integers whole,
  // indexes in range) and every inactive one is kInactive. Error names the parameter.
  absl::Status Validate(const Configuration& config) const;

  // The configuration as a target runner's command line: for each active parameter in file
  // order, switch_text immediately followed by the value (reals with `digits` significant
  // digits, categoricals by their value text), separated by single spaces.
  std::string ToCommandLine(const Configuration& config) const;

  // Reads a command line made by ToCommandLine back into a configuration (used to turn a
  // Pistacchio FSM string into a configuration). Error names the offending switch.
  absl::StatusOr<Configuration> FromCommandLine(std::string_view command_line) const;

  // The text of the value of parameter i in `config` ("NA" when inactive).
  std::string ValueText(int i, const Configuration& config) const;

 private:
  std::vector<Parameter> parameters_;
  std::vector<int> file_order_;  // positions in parameters_ in the file's order
};

}  // namespace shepherd
