#include "shepherd/client/client.h"

#include <chrono>
#include <utility>

#include "absl/strings/str_cat.h"
#include "shepherd/common/evaluations_csv.h"
#include "shepherd/wire/wire.h"
#include "zmq.hpp"

namespace shepherd::client {
namespace {

absl::Status NoAnswer(const char* request) {
  return absl::InternalError(absl::StrCat("the master did not answer ", request));
}

}  // namespace

struct Client::Sockets {
  zmq::context_t context{1};
  zmq::socket_t socket{context, zmq::socket_type::dealer};
  std::unique_ptr<shepherd::HandshakeWatch> watch;  // destroyed before the socket and the context
};

Client::Client(std::string master_endpoint, int timeout_ms, shepherd::CurveClientKeys curve)
    : endpoint_(std::move(master_endpoint)), timeout_ms_(timeout_ms), curve_(std::move(curve)),
      sockets_(std::make_unique<Sockets>()) {}

Client::~Client() = default;

absl::StatusOr<proto::Envelope> Client::Call(proto::Envelope request) {
  request.set_version(wire::kProtocolVersion);
  request.set_request_id(next_request_id_++);
  // The master refuses (or, far over, never reads) a message over the cap: say so here.
  std::string payload = wire::Encode(request);
  if (payload.size() > wire::kMaxMessageBytes) {
    return absl::InvalidArgumentError(absl::StrCat(
        "the request is ", payload.size(), " bytes, over the cap of ",
        wire::kMaxMessageBytes >> 20, " MiB (", wire::kMaxMessageBytes,
        " bytes) on one message to the master"));
  }
  try {
    if (request.request_id() == 1) {
      sockets_->socket.set(zmq::sockopt::linger, 0);
      sockets_->socket.set(zmq::sockopt::maxmsgsize, wire::kHardMaxMessageBytes);
      if (absl::Status st = shepherd::ApplyCurveClient(sockets_->socket.handle(), curve_);
          !st.ok()) {
        return st;
      }
      sockets_->watch = std::make_unique<shepherd::HandshakeWatch>(
          sockets_->context.handle(), sockets_->socket.handle(), curve_.enabled());
      sockets_->socket.connect(endpoint_);
    }
    sockets_->socket.send(zmq::buffer(payload), zmq::send_flags::dontwait);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms_);
    for (;;) {
      auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
          deadline - std::chrono::steady_clock::now());
      if (left.count() <= 0) break;
      zmq::pollitem_t items[] = {{sockets_->socket.handle(), 0, ZMQ_POLLIN, 0}};
      zmq::poll(items, 1, left);
      if (!(items[0].revents & ZMQ_POLLIN)) continue;
      zmq::message_t reply;
      if (!sockets_->socket.recv(reply, zmq::recv_flags::dontwait)) continue;
      while (sockets_->socket.get(zmq::sockopt::rcvmore)) {
        zmq::message_t more;
        (void)sockets_->socket.recv(more);
      }
      proto::ErrorCode code;
      auto envelope = wire::Decode(reply.to_string_view(), &code);
      if (!envelope.ok()) {
        return absl::InternalError(
            absl::StrCat("bad reply from the master: ", envelope.status().message()));
      }
      if (envelope->request_id() != request.request_id() && !envelope->has_error()) {
        continue;  // a late reply to an earlier request
      }
      if (envelope->has_error()) {
        const std::string& msg = envelope->error().message();
        switch (envelope->error().code()) {
          case proto::ERROR_NOT_FOUND: return absl::NotFoundError(msg);
          case proto::ERROR_INVALID_ARGUMENT: return absl::InvalidArgumentError(msg);
          case proto::ERROR_RESOURCE_EXHAUSTED: return absl::ResourceExhaustedError(msg);
          case proto::ERROR_PERMISSION_DENIED: return absl::PermissionDeniedError(msg);
          case proto::ERROR_VERSION:
            return absl::FailedPreconditionError(absl::StrCat("protocol mismatch: ", msg));
          default: return absl::InternalError(absl::StrCat("master: ", msg));
        }
      }
      return *envelope;
    }
  } catch (const zmq::error_t& e) {
    return absl::UnavailableError(absl::StrCat("cannot reach the master at ", endpoint_, ": ",
                                               e.what()));
  }
  const std::string why = sockets_->watch ? sockets_->watch->LastFailure() : "";
  return absl::UnavailableError(absl::StrCat("no reply from the master at ", endpoint_,
                                             " within ", timeout_ms_, " ms (",
                                             why.empty() ? "is it running?" : why, ")"));
}

absl::StatusOr<proto::SubmitJobReply> Client::Submit(const proto::JobSpec& spec) {
  proto::Envelope req;
  *req.mutable_submit_job()->mutable_spec() = spec;
  auto reply = Call(std::move(req));
  if (!reply.ok()) return reply.status();
  if (!reply->has_submit_job_reply()) return NoAnswer("SubmitJob");
  return std::move(*reply->mutable_submit_job_reply());
}

absl::StatusOr<proto::JobStatus> Client::Status(std::uint64_t job_id) {
  proto::Envelope req;
  req.mutable_get_job_status()->set_job_id(job_id);
  auto reply = Call(std::move(req));
  if (!reply.ok()) return reply.status();
  if (!reply->has_job_status()) return NoAnswer("GetJobStatus");
  return std::move(*reply->mutable_job_status());
}

absl::StatusOr<proto::ListJobsReply> Client::JobsPage(std::uint64_t from_job_id,
                                                      std::uint32_t limit) {
  proto::Envelope req;
  req.mutable_list_jobs()->set_from_job_id(from_job_id);
  req.mutable_list_jobs()->set_limit(limit);
  auto reply = Call(std::move(req));
  if (!reply.ok()) return reply.status();
  if (!reply->has_list_jobs_reply()) return NoAnswer("ListJobs");
  return std::move(*reply->mutable_list_jobs_reply());
}

absl::StatusOr<proto::ListJobsReply> Client::Jobs(std::size_t last, std::uint32_t page_jobs) {
  proto::ListJobsReply all;
  std::uint64_t from = 0;
  for (;;) {
    auto page = JobsPage(from, page_jobs);
    if (!page.ok()) return page.status();
    for (proto::JobStatus& job : *page->mutable_jobs()) {
      if (job.job_id() < from) {
        return absl::InternalError("the master's job pages are out of order");
      }
      from = job.job_id() + 1;
      *all.add_jobs() = std::move(job);
    }
    if (!page->more()) break;
    if (page->jobs_size() == 0) return absl::InternalError("the master sent an empty page");
  }
  const auto size = static_cast<std::size_t>(all.jobs_size());
  if (last > 0 && size > last) {
    all.mutable_jobs()->DeleteSubrange(0, static_cast<int>(size - last));
  }
  return all;
}

absl::StatusOr<proto::JobStatus> Client::Cancel(std::uint64_t job_id) {
  proto::Envelope req;
  req.mutable_cancel_job()->set_job_id(job_id);
  auto reply = Call(std::move(req));
  if (!reply.ok()) return reply.status();
  if (!reply->has_job_status()) return NoAnswer("CancelJob");
  return std::move(*reply->mutable_job_status());
}

absl::StatusOr<proto::JobResult> Client::Result(std::uint64_t job_id) {
  proto::Envelope req;
  req.mutable_get_job_result()->set_job_id(job_id);
  auto reply = Call(std::move(req));
  if (!reply.ok()) return reply.status();
  if (!reply->has_job_result()) return NoAnswer("GetJobResult");
  return std::move(*reply->mutable_job_result());
}

absl::StatusOr<proto::JobEvaluations> Client::EvaluationsPage(std::uint64_t job_id,
                                                              std::uint64_t from_evaluation,
                                                              std::uint32_t limit) {
  proto::Envelope req;
  proto::GetJobEvaluations* get = req.mutable_get_job_evaluations();
  get->set_job_id(job_id);
  get->set_from_evaluation(from_evaluation);
  get->set_limit(limit);
  auto reply = Call(std::move(req));
  if (!reply.ok()) return reply.status();
  if (!reply->has_job_evaluations()) return NoAnswer("GetJobEvaluations");
  return std::move(*reply->mutable_job_evaluations());
}

absl::StatusOr<std::vector<proto::EvaluationRow>> Client::Evaluations(std::uint64_t job_id,
                                                                      std::uint32_t page_rows) {
  std::vector<proto::EvaluationRow> rows;
  std::uint64_t from = 0;
  for (;;) {
    auto page = EvaluationsPage(job_id, from, page_rows);
    if (!page.ok()) return page.status();
    for (proto::EvaluationRow& row : *page->mutable_rows()) {
      if (row.evaluation_id() < from) {
        return absl::InternalError("the master's evaluation pages are out of order");
      }
      from = row.evaluation_id() + 1;
      rows.push_back(std::move(row));
    }
    if (!page->more()) return rows;
    if (page->rows_size() == 0) return absl::InternalError("the master sent an empty page");
  }
}

absl::StatusOr<proto::ListWorkersReply> Client::Workers() {
  proto::Envelope req;
  req.mutable_list_workers();
  auto reply = Call(std::move(req));
  if (!reply.ok()) return reply.status();
  if (!reply->has_list_workers_reply()) return NoAnswer("ListWorkers");
  return std::move(*reply->mutable_list_workers_reply());
}

absl::StatusOr<proto::MasterInfo> Client::MasterInfo() {
  proto::Envelope req;
  req.mutable_get_master_info();
  auto reply = Call(std::move(req));
  if (!reply.ok()) return reply.status();
  if (!reply->has_master_info()) return NoAnswer("GetMasterInfo");
  return std::move(*reply->mutable_master_info());
}

absl::StatusOr<std::string> Client::StatusEndpoint() {
  auto info = MasterInfo();
  if (!info.ok()) return info.status();
  return wire::ResolveAdvertised(info->status_endpoint(), endpoint_);
}

std::string EvaluationsCsv(std::uint64_t job_id, const std::vector<proto::EvaluationRow>& rows) {
  std::string out(EvaluationsCsvHeader());
  for (const proto::EvaluationRow& r : rows) {
    AppendEvaluationsCsvRow({job_id, r.evaluation_id(), r.candidate(), r.instance_index(),
                             r.instance(), r.seed(), /*controller=*/"", r.cost(), r.score(),
                             r.worker(), r.wall_seconds(), /*finished_unix_ms=*/0},
                            out);
  }
  return out;
}

}  // namespace shepherd::client
