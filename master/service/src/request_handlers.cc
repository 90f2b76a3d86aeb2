#include "src/request_handlers.h"

#include <algorithm>
#include <filesystem>

#include "absl/strings/str_cat.h"
#include "shepherd/engine/job_config.h"
#include "shepherd/wire/wire.h"

namespace shepherd::service {
namespace {

// Evaluation rows in one JobEvaluations reply: about 1.5 MB, far under every message cap.
constexpr std::int64_t kEvaluationPageRows = 20000;
// Jobs in one ListJobsReply: at most 1 000, and no more once 4 MiB are reached (an EvoCMY job's
// best design alone is about 4 KB).
constexpr std::int64_t kJobPageRows = 1000;
constexpr std::size_t kJobPageBytes = 4u << 20;

// The rows of a page a client asked for: `requested`, 0 meaning the master's page, never more.
std::int64_t PageRows(std::uint32_t requested, std::int64_t page) {
  return requested == 0 ? page : std::min<std::int64_t>(requested, page);
}

}  // namespace

proto::Envelope RequestHandlers::OnSubmit(const proto::SubmitJob& m, const std::string& owner,
                                          std::uint64_t rid) {
  // The limits first: refusing is cheap, so a flood of submits over a limit costs little.
  const auto [open, open_of_owner] = jobs_.OpenJobs(owner);
  if (auto refused = access_.JobLimitRefusal(m.spec(), owner, open, open_of_owner, rid)) {
    return *refused;
  }
  // The one refusal path of a job (engine/job_config.h): its rules, then its engine's checks.
  auto engine = jobs_.CreateEngine(m.spec());
  if (!engine.ok()) {
    return wire::MakeError(proto::ERROR_INVALID_ARGUMENT, engine.status().message(), rid);
  }
  auto id = jobs_.Start(m.spec(), std::move(*engine), owner);
  if (!id.ok()) return wire::MakeError(proto::ERROR_INTERNAL, id.status().message(), rid);
  worker_handlers_.Dispatch();
  proto::Envelope reply = wire::NewEnvelope(rid);
  reply.mutable_submit_job_reply()->set_job_id(*id);
  return reply;
}

proto::Envelope RequestHandlers::OnListJobs(const proto::ListJobs& m, std::uint64_t rid) {
  const std::int64_t limit = PageRows(m.limit(), kJobPageRows);
  // One row more than asked tells whether another page follows.
  auto rows = store_.ListJobs(m.from_job_id(), limit + 1);
  if (!rows.ok()) return wire::MakeError(proto::ERROR_INTERNAL, rows.status().message(), rid);
  proto::Envelope reply = wire::NewEnvelope(rid);
  proto::ListJobsReply* page = reply.mutable_list_jobs_reply();  // set even when empty
  std::size_t bytes = 0;
  for (proto::JobStatus& row : *rows) {
    if (page->jobs_size() == limit || (page->jobs_size() > 0 && bytes >= kJobPageBytes)) {
      page->set_more(true);
      break;
    }
    if (Job* live = jobs_.Find(row.job_id())) {
      row = jobs_.Reported(*live);
    }
    row.clear_spec();
    bytes += row.ByteSizeLong();
    *page->add_jobs() = std::move(row);
  }
  return reply;
}

proto::Envelope RequestHandlers::OnJobStatus(std::uint64_t job_id, std::uint64_t rid) {
  auto row = store_.GetJob(job_id);
  if (!row.ok()) return wire::MakeError(proto::ERROR_NOT_FOUND, row.status().message(), rid);
  proto::Envelope reply = wire::NewEnvelope(rid);
  if (Job* live = jobs_.Find(job_id)) {
    proto::JobStatus s = jobs_.Reported(*live);
    *s.mutable_spec() = row->spec();
    s.set_created_unix_ms(row->created_unix_ms());
    *reply.mutable_job_status() = s;
  } else {
    *reply.mutable_job_status() = *row;
  }
  return reply;
}

proto::Envelope RequestHandlers::OnJobResult(std::uint64_t job_id, std::uint64_t rid) {
  proto::Envelope status = OnJobStatus(job_id, rid);
  if (status.has_error()) return status;
  std::string csv = (std::filesystem::absolute(options_.state_dir) / "results" /
                     absl::StrCat("job-", job_id, "-evaluations.csv"))
                        .string();
  if (absl::Status st = store_.WriteEvaluationsCsv(job_id, csv); !st.ok()) {
    return wire::MakeError(proto::ERROR_INTERNAL, st.message(), rid);
  }
  proto::Envelope reply = wire::NewEnvelope(rid);
  proto::JobResult* result = reply.mutable_job_result();
  *result->mutable_status() = status.job_status();
  if (status.job_status().has_best()) *result->mutable_best() = status.job_status().best();
  result->set_evaluations_csv(csv);
  return reply;
}

proto::Envelope RequestHandlers::OnJobEvaluations(const proto::GetJobEvaluations& m,
                                                  std::uint64_t rid) {
  if (auto row = store_.GetJob(m.job_id()); !row.ok()) {
    return wire::MakeError(proto::ERROR_NOT_FOUND, row.status().message(), rid);
  }
  const std::int64_t limit = PageRows(m.limit(), kEvaluationPageRows);
  // One row more than asked tells whether another page follows.
  auto records = store_.LoadEvaluationsFrom(m.job_id(), m.from_evaluation(), limit + 1);
  if (!records.ok()) return wire::MakeError(proto::ERROR_INTERNAL, records.status().message(), rid);
  proto::Envelope reply = wire::NewEnvelope(rid);
  proto::JobEvaluations* page = reply.mutable_job_evaluations();
  page->set_job_id(m.job_id());
  page->set_more(static_cast<std::int64_t>(records->size()) > limit);
  if (page->more()) records->pop_back();
  for (const EvaluationRecord& r : *records) {
    proto::EvaluationRow* row = page->add_rows();
    row->set_evaluation_id(r.evaluation_id);
    row->set_candidate(r.candidate);
    row->set_instance_index(r.instance_index);
    row->set_instance(r.instance);
    row->set_seed(r.seed);
    row->set_cost(r.cost);
    row->set_score(r.score);
    row->set_worker(r.worker);
    row->set_wall_seconds(r.wall_seconds);
  }
  return reply;
}

proto::Envelope RequestHandlers::OnCancel(std::uint64_t job_id, std::uint64_t rid) {
  Job* live = jobs_.Find(job_id);
  if (live != nullptr && live->status.state() == proto::JOB_RUNNING) {
    // Cancel tells the workers holding its evaluations to stop them (JobLifecycle::OnJobStopped).
    if (absl::Status st = jobs_.Cancel(*live); !st.ok()) {
      return wire::MakeError(proto::ERROR_INTERNAL, st.message(), rid);
    }
  }
  return OnJobStatus(job_id, rid);
}

proto::Envelope RequestHandlers::OnListWorkers(std::uint64_t rid) {
  proto::Envelope reply = wire::NewEnvelope(rid);
  reply.mutable_list_workers_reply();  // set even when there are no workers
  for (Worker* w : workers_.All()) {
    *reply.mutable_list_workers_reply()->add_workers() =
        WorkerRegistry::InfoOf(*w, clock_.NowMillis());
  }
  return reply;
}

proto::Envelope RequestHandlers::OnMasterInfo(std::uint64_t rid) {
  proto::Envelope reply = wire::NewEnvelope(rid);
  proto::MasterInfo* info = reply.mutable_master_info();
  info->set_protocol_version(wire::kProtocolVersion);
  info->set_listen_endpoint(transport_.listen_endpoint());
  info->set_status_endpoint(transport_.status_endpoint());
  info->set_state_dir(options_.state_dir);
  return reply;
}

}  // namespace shepherd::service
