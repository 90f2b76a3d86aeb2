// irace 3.x scenario files (scenario.txt) for `shepherd tune --scenario`: the settings that say
// what to tune and how to run it, read the way irace reads them, so that one scenario file runs
// under both tools.
//
// A scenario file is R code; this reads the subset scenario files use: one `name = value` (or
// `name <- value`) a line, strings in double or single quotes, integers, TRUE/FALSE, `#`
// comments. Path settings given in the file are relative to the file's folder (irace's
// readScenario); the defaults of settings not given are relative to the current folder.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/statusor.h"

namespace shepherd::local {

struct IraceScenario {
  std::string parameter_file = "./parameters.txt";
  std::string train_instances_file;  // empty: every file under train_instances_dir
  std::string train_instances_dir = "./Instances";
  std::string target_runner = "./target-runner";
  std::string exec_dir;  // empty: the current folder
  std::optional<std::int64_t> max_experiments;
  std::optional<std::uint64_t> seed;
  std::optional<int> parallel;
};

// Reads `path`. Settings shepherd tune has no use for that do not change the algorithm
// (logFile, debugLevel, quiet) are accepted and ignored, as are variables whose names begin with
// '.' (irace's convention for the user's own); any other setting is an error naming it, since
// shepherd tune always runs irace 3.5's defaults.
// Errors: the file cannot be read; a line that is not an assignment of a supported value, or an
// unsupported setting (InvalidArgument "FILE:LINE: ...").
absl::StatusOr<IraceScenario> ReadIraceScenario(const std::string& path);

// The training instances as irace lists them: the lines of train_instances_file (comments and
// leading blanks removed, blank lines skipped), each prefixed with "train_instances_dir/" when
// that is set; without a file, every regular file under train_instances_dir, sorted.
// Errors: nothing to read, no instances, an unreadable file or folder (named).
absl::StatusOr<std::vector<std::string>> ReadIraceInstances(const IraceScenario& scenario);

}  // namespace shepherd::local
