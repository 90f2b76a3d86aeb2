// The log of `shepherd tune` (what irace keeps in its logFile, irace.Rdata): one CSV file that
// R reads in one call, `read.csv("irace.csv")` (docs/engines.md, "The tune log"). A header,
// then one row an event, the configuration's parameter values in its last columns:
//   event       run | experiment | eliminated | elite | test | test_elite
//   iteration   the race (experiment, eliminated, elite); NA in the test phase
//   step        the race's step (irace's current.task) of an experiment or an elimination
//   task        the engine's task id of an experiment (what recoveryFile matches)
//   configuration, instance_id (irace's: "3", or "2t" in the test phase), instance, seed
//   cost        an experiment's cost; an elite's mean cost (over `instances` instances)
//   time        the target runner's time, NA when it printed none
//   rank        an elite's place, 1 = best (the elites of each iteration, and of the test phase)
//   instances   an elite's instance count; on the run row, the training instances
//   then one column a parameter, in the parameters file's order: its value, NA when inactive.
// The run row (first) holds the tuning seed in `seed`. A parameter named like a fixed column
// gets the column "parameter.NAME". Each row is written whole, with one write(2), and flushed:
// a killed tune leaves whole rows only.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "shepherd/irace/parameter_space.h"

namespace shepherd::local {

struct LogExperiment {
  int iteration = 0;  // 0: the test phase (NA)
  int step = 0;
  std::uint64_t task = 0;  // 0: none (NA)
  std::uint64_t configuration = 0;
  std::string instance_id, instance;
  std::uint64_t seed = 0;
  double cost = 0.0;
  double time = -1.0;  // < 0: NA
  std::string switches;  // the configuration's command line (its parameter values)
};

class RaceLog {
 public:
  ~RaceLog();
  // Creates (or empties) `path` and writes the header for `space`'s parameters.
  static absl::StatusOr<std::unique_ptr<RaceLog>> Open(const std::string& path,
                                                       const ParameterSpace& space);

  void Run(std::uint64_t seed, int instances);
  void Experiment(const LogExperiment& e);  // event "experiment", or "test" when iteration is 0
  void Eliminated(int iteration, int step, std::uint64_t configuration);
  // iteration 0: the test phase's elite (event "test_elite").
  void Elite(int iteration, int rank, std::uint64_t configuration, double mean_cost, int instances,
             const std::string& switches);

  // OK, or the first write that failed.
  const absl::Status& status() const { return status_; }
  const std::string& path() const { return path_; }

 private:
  RaceLog(int fd, std::string path, const ParameterSpace& space);
  // The parameter columns of a configuration (cached by id).
  const std::string& Values(std::uint64_t configuration, const std::string& switches);
  void Write(const std::string& row);

  int fd_ = -1;
  std::string path_;
  const ParameterSpace& space_;
  std::map<std::uint64_t, std::string> values_;
  std::string na_values_;  // every parameter NA
  absl::Status status_;
};

}  // namespace shepherd::local
