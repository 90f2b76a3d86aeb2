#include "shepherd/experiment/master_client.h"

#include <algorithm>
#include <chrono>
#include <ostream>
#include <thread>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "google/protobuf/util/message_differencer.h"

#include "shepherd/client/client.h"

namespace shepherd::experiment {

namespace {

// The job's evaluations, read from the master over the connection (any machine).
absl::Status FetchEvaluations(client::Client& client, std::uint64_t job_id,
                              const PlannedRun& run, std::vector<EvaluationRow>& rows) {
  auto fetched = client.Evaluations(job_id);
  if (!fetched.ok()) return fetched.status();
  rows.reserve(rows.size() + fetched->size());
  for (const proto::EvaluationRow& f : *fetched) {
    EvaluationRow r;
    r.method = std::string(MethodName(run.method));
    r.scenario = run.scenario.name;
    r.run = run.run;
    r.task = f.evaluation_id();
    r.candidate = f.candidate();
    r.instance = f.instance_index();
    r.seed = f.seed();
    r.cost = f.cost();
    r.score = f.score();
    rows.push_back(std::move(r));
  }
  return absl::OkStatus();
}

// The newest job on the master with `spec`'s name and exactly `spec`, not failed or cancelled
// (its results are the run's: the spec fixes every seed); 0 if there is none.
absl::StatusOr<std::uint64_t> SubmittedBefore(client::Client& client, const proto::JobSpec& spec) {
  auto jobs = client.Jobs();
  if (!jobs.ok()) return jobs.status();
  for (auto it = jobs->jobs().rbegin(); it != jobs->jobs().rend(); ++it) {
    if (it->name() != spec.name() || it->state() == proto::JOB_FAILED ||
        it->state() == proto::JOB_CANCELLED) {
      continue;
    }
    auto status = client.Status(it->job_id());  // the list leaves the specs out
    if (!status.ok()) return status.status();
    if (google::protobuf::util::MessageDifferencer::Equals(status->spec(), spec)) {
      return it->job_id();
    }
  }
  return 0;
}

}  // namespace

absl::Status DesignOnMaster(const std::string& endpoint, int timeout_ms,
                            const std::string& curve_master_key, const std::string& curve_key,
                            const Experiment& e, const PlannedRun& run,
                            const std::atomic<bool>* stop, std::ostream* progress,
                            MasterDesign& out, const std::atomic<bool>* abandon,
                            bool keep_jobs) {
  auto curve = shepherd::LoadCurveClientKeys(curve_master_key, curve_key);
  if (!curve.ok()) return curve.status();
  client::Client client(endpoint, timeout_ms, *curve);
  const proto::JobSpec spec = JobSpecFor(e, run);
  auto before = SubmittedBefore(client, spec);
  if (!before.ok()) return before.status();
  std::uint64_t job_id = *before;
  if (job_id != 0) {
    if (progress) {
      *progress << absl::StrFormat("  %s: following job %d, submitted before", spec.name(), job_id)
                << std::endl;
    }
  } else {
    auto submitted = client.Submit(spec);
    if (!submitted.ok()) return submitted.status();
    job_id = submitted->job_id();
  }
  auto last_line = std::chrono::steady_clock::now();
  while (true) {
    if ((stop != nullptr && stop->load()) || (abandon != nullptr && abandon->load())) {
      if (!keep_jobs) (void)client.Cancel(job_id);
      return absl::CancelledError("stopped");
    }
    auto status = client.Status(job_id);
    if (!status.ok()) return status.status();
    const proto::JobStatus& s = *status;
    if (s.state() == proto::JOB_DONE) {
      out.controller = s.best().controller();
      out.estimated_cost = s.best().estimated_cost();
      break;
    }
    if (s.state() == proto::JOB_FAILED || s.state() == proto::JOB_CANCELLED) {
      return absl::InternalError(absl::StrCat("job ", job_id, " on ", endpoint, " ended ",
                                              proto::JobState_Name(s.state()), ": ", s.error()));
    }
    const auto now = std::chrono::steady_clock::now();
    if (progress && std::chrono::duration<double>(now - last_line).count() >= 10.0) {
      last_line = now;
      *progress << absl::StrFormat("  job %d: %d/%d simulations, %d workers, %.0f sims/s", job_id,
                                   s.results(), s.budget(), s.workers(), s.evaluations_per_second())
                << std::endl;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
  }
  return FetchEvaluations(client, job_id, run, out.evaluations);
}

}  // namespace shepherd::experiment
