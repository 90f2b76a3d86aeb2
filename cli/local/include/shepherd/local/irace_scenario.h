// irace 3.5 scenario files (scenario.txt) for `shepherd tune --scenario`: every irace 3.5
// setting is known (irace_settings.h lists them with irace's defaults), read the way irace reads
// it, so that one scenario file runs under both tools.
//
// A scenario file is R code; this reads the subset scenario files use: one `name = value` (or
// `name <- value`) a line, strings in double or single quotes, numbers, TRUE/FALSE, `#`
// comments. Path settings given in the file are relative to the file's folder (irace's
// readScenario); the defaults of settings not given are relative to the current folder.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/statusor.h"

namespace shepherd::local {

// What the file sets; unset optionals keep irace's defaults (the engine's).
struct IraceScenario {
  std::string parameter_file = "./parameters.txt";
  std::string train_instances_file;  // empty: every file under train_instances_dir
  std::string train_instances_dir = "./Instances";
  std::string test_instances_file;   // empty (and no test_instances_dir): no test phase
  std::string test_instances_dir;
  std::string target_runner = "./target-runner";
  std::string exec_dir;  // empty: the current folder
  std::string log_file;  // empty: no race log (irace's default ./irace.Rdata is not written)
  std::string configurations_file;  // empty: none (irace_configurations.h)
  std::string forbidden_file;       // empty: none (irace_forbidden.h)
  std::optional<std::int64_t> max_experiments;
  std::optional<std::uint64_t> seed;
  std::optional<int> parallel;
  std::optional<int> digits, first_test, each_test, test_nb_elites, mu, min_survivors,
      nb_iterations, elitist_new_instances;
  std::optional<double> confidence;
};

// Reads `path`. Every irace 3.5 setting is accepted at its default value; the ones above are
// read; settings with no bearing on the algorithm (debugLevel, quiet, loadBalancing, ...) are
// accepted with any value; a non-default value of a setting that would change the algorithm
// away from irace 3.5's (capping, deterministic, maxTime, ...) is refused naming it and irace's
// default. Variables whose names begin with '.' are the user's own and skipped (as irace does).
// Errors: the file cannot be read; a line that is not an assignment, an unknown name, a value
// of the wrong type, or a refused setting (InvalidArgument "FILE:LINE: ...").
absl::StatusOr<IraceScenario> ReadIraceScenario(const std::string& path);

// The training instances as irace lists them: the lines of train_instances_file (comments and
// leading blanks removed, blank lines skipped), each prefixed with "train_instances_dir/" when
// that is set; without a file, every regular file under train_instances_dir, sorted.
// Errors: nothing to read, no instances, an unreadable file or folder (named).
absl::StatusOr<std::vector<std::string>> ReadIraceInstances(const IraceScenario& scenario);

// The test instances, the same way from test_instances_file / test_instances_dir; an empty
// list when the scenario sets neither (no test phase).
absl::StatusOr<std::vector<std::string>> ReadIraceTestInstances(const IraceScenario& scenario);

}  // namespace shepherd::local
