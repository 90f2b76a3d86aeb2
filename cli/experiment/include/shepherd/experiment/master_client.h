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

// Submits the run's job to `endpoint`, polls it every second (progress lines to `progress`),
// and reads its result; the master's evaluations CSV must be readable from here (same machine
// or shared folder). `stop` set: the job is cancelled and Cancelled returned. Both key files
// given: the connection uses CURVE (service/curve.h); both empty: it does not.
// Errors: Unavailable (no master), the job's failure, an unreadable evaluations file or key
// file; Unimplemented in a build without the service.
absl::Status DesignOnMaster(const std::string& endpoint, int timeout_ms,
                            const std::string& curve_master_key, const std::string& curve_key,
                            const Experiment& e, const PlannedRun& run,
                            const std::atomic<bool>* stop, std::ostream* progress,
                            MasterDesign& out);

}  // namespace shepherd::experiment
