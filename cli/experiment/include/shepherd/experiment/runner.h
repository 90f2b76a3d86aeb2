// Runs an experiment into a results folder (results.h), resumably: a design run is written
// (its evaluations, then its design, then its assessment) only once it is complete, and a
// restarted experiment skips every run the folder already holds. A run interrupted midway is
// started again from its beginning (its seeds are fixed, so it is the same run).
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <string>

#include "absl/status/statusor.h"
#include "shepherd/experiment/spec.h"

namespace shepherd::experiment {

struct RunOptions {
  int threads = 2;                 // simulations at a time (--local)
  std::string master;              // non-empty: submit design runs to this master (tcp://...)
  int master_timeout_ms = 5000;    // per request to the master
  std::string master_curve_key;    // the master's .pub file: talk to it with CURVE
  std::string curve_key;           // with master_curve_key: this client's key pair file
  // With a master: design runs under way at once (each a job; the results are written in plan
  // order either way). The master's --max-open-jobs-per-client (16) bounds it.
  int jobs_at_once = 8;
  // With a master: a stop or an error leaves the design runs under way running on the master
  // (not cancelled); the next run of the experiment follows them (DesignOnMaster).
  bool keep_jobs = false;
  std::ostream* progress = nullptr;  // live progress lines (none if null)
  double progress_interval_s = 10.0;  // between progress lines within a design run
  // Polled between simulations: true stops the experiment (the current run is dropped).
  const std::atomic<bool>* stop = nullptr;
  // Tests: stop by itself after completing this many new runs (< 0: never).
  int stop_after_runs = -1;
};

struct RunSummary {
  int planned = 0;        // runs in the plan (design runs + fixed-design assessments)
  int already_done = 0;   // found complete in the folder and skipped
  int done_now = 0;       // completed by this call
  std::int64_t simulations = 0;  // simulated by this call (design + assessment)
  bool stopped = false;   // ended by `stop` or stop_after_runs before the plan was complete
};

// Errors: the folder holds a different experiment (FailedPrecondition naming the file), an
// unwritable folder, an engine or simulation error, or the master's error.
absl::StatusOr<RunSummary> RunExperiment(const Experiment& experiment, const std::string& dir,
                                         const RunOptions& options);

}  // namespace shepherd::experiment
