// One automatic design run as a job on a running master (`shepherd experiment --master`):
// submit, follow, fetch the design and every evaluation.
#pragma once

#include <atomic>
#include <iosfwd>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "shepherd/report/results.h"
#include "shepherd/experiment/spec.h"
#include "shepherd/job.pb.h"

namespace shepherd::experiment {

struct MasterDesign {
  std::string controller;
  double estimated_cost = 0.0;
  std::vector<EvaluationRow> evaluations;  // in task order
};

// Follows the run's job on `endpoint` if the master already has it (a job of the same name and
// spec, not failed or cancelled, the newest of them: submitted by an earlier, killed client),
// else submits it. Then polls its status every 500 ms (a progress line to
// `progress`, if given, at most every 10 s) until it ends, then reads its best design and
// every evaluation over the same connection (pages of GetJobEvaluations: the master may be on
// any machine; no file of its is read). `stop` or `abandon` (either may be null) set: the job
// is cancelled (left running with `keep_jobs`, for a later call to follow) and Cancelled
// returned. Thread-safe: each call has its own connection. Both key files given: the connection
// uses CURVE (shepherd/curve/curve.h); both empty: it does not. Errors: those of client::Client::Call (Unavailable: no master or no reply; the
// master's refusal of the job, e.g. InvalidArgument), Internal naming the job's final state and
// error when it failed or was cancelled on the master, an unreadable key file.
absl::Status DesignOnMaster(const std::string& endpoint, int timeout_ms,
                            const std::string& curve_master_key, const std::string& curve_key,
                            const Experiment& e, const PlannedRun& run,
                            const std::atomic<bool>* stop, std::ostream* progress,
                            MasterDesign& out, const std::atomic<bool>* abandon = nullptr,
                            bool keep_jobs = false);

}  // namespace shepherd::experiment
