// irace 3.5 scenario files (scenario.txt) and flags for `shepherd tune`: every irace 3.5 setting
// is known (irace_settings.h lists them with irace's defaults and flags), read the way irace
// reads it, so that one scenario file and one command line run under both tools.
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

// What the file and the flags set; unset optionals keep irace's defaults (the engine's).
struct IraceScenario {
  std::string parameter_file = "./parameters.txt";
  std::string train_instances_file;  // empty: every file under train_instances_dir
  std::string train_instances_dir = "./Instances";
  std::string test_instances_file;   // empty (and no test_instances_dir): no test phase
  std::string test_instances_dir;
  std::string target_runner = "./target-runner";
  std::string target_runner_launcher;  // empty: the target runner is run itself
  std::string target_runner_launcher_args = "{targetRunner} {targetRunnerArgs}";
  std::string exec_dir;  // empty: the current folder
  // Relative to exec_dir (irace's logFile); empty: no log. IraceLogPath gives the file written.
  std::string log_file = "./irace.Rdata";
  std::string recovery_file;        // empty: a fresh run; else the log of the run to resume
  std::string configurations_file;  // empty: none (irace_configurations.h)
  std::string forbidden_file;       // empty: none (irace_forbidden.h)
  std::optional<std::int64_t> max_experiments;
  std::optional<std::uint64_t> seed;
  std::optional<int> parallel;
  std::optional<int> digits, first_test, each_test, test_nb_elites, mu, min_survivors,
      nb_iterations, elitist_new_instances, elitist_limit, nb_configurations;
  std::optional<double> confidence, soft_restart_threshold;
  int target_runner_retries = 0;
  bool deterministic = false;
  bool soft_restart = true;
  bool sample_instances = true;
};

// Reads `path` over `*scenario`. Every irace 3.5 setting is accepted at its default value; the
// ones above are read; settings with no bearing on the algorithm (debugLevel, quiet,
// loadBalancing, ...) are accepted with any value; a non-default value of a setting that would
// change the algorithm away from irace 3.5's (capping, maxTime, ...) is refused naming it and
// irace's default. Variables whose names begin with '.' are the user's own and skipped (as
// irace does). Errors: the file cannot be read; a line that is not an assignment, an unknown
// name, a value of the wrong type, or a refused setting (InvalidArgument "FILE:LINE: ...").
absl::Status ReadIraceScenarioFile(const std::string& path, IraceScenario* scenario);
absl::StatusOr<IraceScenario> ReadIraceScenario(const std::string& path);

// A setting given on the command line (irace's flags: the value as typed, a relative path
// relative to the current folder), with the same checks as in a file. Error: InvalidArgument
// "FLAG: ...".
absl::Status SetIraceSetting(const std::string& name, const std::string& value,
                             IraceScenario* scenario);

// The log file written: log_file relative to exec_dir, its ".Rdata" ending (irace's R data)
// replaced by ".csv" (what Shepherd writes, race_log.h); empty when log_file is.
std::string IraceLogPath(const IraceScenario& scenario);

// The training instances as irace lists them: the lines of train_instances_file (comments and
// leading blanks removed, blank lines skipped), each prefixed with "train_instances_dir/" when
// that is set; without a file, every regular file under train_instances_dir, sorted.
// Errors: nothing to read, no instances, an unreadable file or folder (named).
absl::StatusOr<std::vector<std::string>> ReadIraceInstances(const IraceScenario& scenario);

// The test instances, the same way from test_instances_file / test_instances_dir; an empty
// list when the scenario sets neither (no test phase).
absl::StatusOr<std::vector<std::string>> ReadIraceTestInstances(const IraceScenario& scenario);

}  // namespace shepherd::local
