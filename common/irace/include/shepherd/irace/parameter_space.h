// A conditional parameter space in irace's sense, and its irace parameters-file format.
//
// Used by Iterated F-race (master side) to sample and race configurations, and by the
// controllers (worker side) to map a configuration of Pistacchio's space to a state machine.
// One parser of the irace format lives here (common/irace/src/parameters_file.cc); nothing else
// parses it.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "absl/status/statusor.h"
#include "shepherd/irace/configuration.h"
#include "shepherd/irace/parameter.h"

namespace shepherd {

class ParameterSpace {
 public:
  // Parses an irace parameters file (name, switch, type c/o/i/r with optional ",log", domain,
  // optional "| condition"). Errors name the line and what is wrong. Parameters are reordered
  // so that each comes after every parameter its condition refers to.
  // Supported like irace 3.5: '#' comments, names [._A-Za-z0-9]+, double-quoted switches,
  // types c, o, i, r, i,log, r,log, domains (lo, hi) with numbers or expressions of numeric
  // parameters (+ - * / %% min max round floor ceiling trunc), (v1, v2, ...) quoted or not,
  // conditions: == != < <= > >= %in% c(...) & && | || ! ( ) + - * / numbers strings
  // TRUE FALSE NA, evaluated with R's three-valued logic (an inactive parameter is NA; a
  // condition that is NA is false). A c/o parameter with one value is fixed; i/r domains with
  // equal bounds are errors (as in irace). `digits`: decimal places of real parameters.
  static absl::StatusOr<ParameterSpace> ParseIrace(std::string_view text, int digits = 4);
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

  // Bounds of integer/real parameter i given the earlier values of `config` (the numbers
  // themselves unless the domain is dependent; NaN if a dependent bound cannot be computed,
  // e.g. it refers to an inactive parameter).
  double Lower(int i, const Configuration& config) const;
  double Upper(int i, const Configuration& config) const;

  // Rounds v as irace does for parameter i (reals to `digits` decimal places, integers to
  // whole numbers); categorical/ordinal indexes are returned unchanged.
  double Round(int i, double v) const;

  // Positions (in parameters()) in the order the file listed them.
  const std::vector<int>& file_order() const { return file_order_; }

  // Whether `config` is valid: every active parameter has an in-range value (integers whole,
  // indexes in range) and every inactive one is kInactive. Error names the parameter.
  absl::Status Validate(const Configuration& config) const;

  // The configuration as a target runner's command line: for each active parameter in file
  // order, switch_text immediately followed by the value (numbers as irace 3.5 prints them:
  // format(value, digits = 15, scientific = FALSE), i.e. the shortest exact decimal text;
  // categoricals by their value text), separated by single spaces, no leading space.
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
