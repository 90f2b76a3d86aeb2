// A client of the master: one typed call per request of the protocol (proto/shepherd/
// protocol.proto), each one request and one reply over a DEALER socket, with a timeout.
//
// Ownership: the Client owns its ZeroMQ context and socket (connected at the first call);
// results are values the caller owns. Not thread-safe: one thread uses a Client (several
// threads: one Client each).
//
// Failure, for every call: Unavailable "no reply from the master at ADDR within N ms (...)"
// (the reason when the CURVE handshake failed, e.g. a key the master refused) or "cannot reach
// the master at ADDR: ..."; the master's Error reply as InvalidArgument / NotFound (e.g. an
// unknown job) / FailedPrecondition (protocol mismatch) / ResourceExhausted (a limit of the
// master) / PermissionDenied (the CURVE key's role) / Internal with its message; Internal when
// the reply is not the one the request asks for or its pages are inconsistent.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "shepherd/protocol.pb.h"
#include "shepherd/curve/curve.h"

namespace shepherd::client {

class Client {
 public:
  // `curve` enabled: the connection is a CURVE client of the master (shepherd/curve/curve.h).
  Client(std::string master_endpoint, int timeout_ms, shepherd::CurveClientKeys curve = {});
  ~Client();
  Client(const Client&) = delete;
  Client& operator=(const Client&) = delete;

  // SubmitJob: the new job's id (the master checks the spec: InvalidArgument names the field).
  absl::StatusOr<proto::SubmitJobReply> Submit(const proto::JobSpec& spec);
  // GetJobStatus.
  absl::StatusOr<proto::JobStatus> Status(std::uint64_t job_id);
  // Every job, in id order, read page by page (ListJobs); `last` > 0: only the `last` most
  // recent. `page_jobs` 0: the master's page size. The reply's `more` is false.
  absl::StatusOr<proto::ListJobsReply> Jobs(std::size_t last = 0, std::uint32_t page_jobs = 0);
  // One ListJobs page: the jobs with id >= `from_job_id`, at most `limit` (0: the master's).
  absl::StatusOr<proto::ListJobsReply> JobsPage(std::uint64_t from_job_id, std::uint32_t limit);
  // CancelJob: the job's status after it (a finished job stays as it was).
  absl::StatusOr<proto::JobStatus> Cancel(std::uint64_t job_id);
  // GetJobResult: status, best design, and the path of the evaluations CSV the master wrote
  // (on the master's machine).
  absl::StatusOr<proto::JobResult> Result(std::uint64_t job_id);
  // One GetJobEvaluations page: the job's finished evaluations with id >= `from_evaluation`,
  // at most `limit` (0: the master's page size), `more` set when others follow.
  absl::StatusOr<proto::JobEvaluations> EvaluationsPage(std::uint64_t job_id,
                                                        std::uint64_t from_evaluation,
                                                        std::uint32_t limit);
  // Every finished evaluation of the job in evaluation order, page by page, so that it works
  // from any machine.
  absl::StatusOr<std::vector<proto::EvaluationRow>> Evaluations(std::uint64_t job_id,
                                                                std::uint32_t page_rows = 0);
  // ListWorkers: the master's live workers.
  absl::StatusOr<proto::ListWorkersReply> Workers();
  // GetMasterInfo.
  absl::StatusOr<proto::MasterInfo> MasterInfo();
  // The master's status endpoint as this client reaches it (wildcard hosts replaced by the
  // master's host).
  absl::StatusOr<std::string> StatusEndpoint();

  // Any request (its version and request id are set here); the reply's body is not checked.
  // The typed calls above are built on it; tests use it for requests of their own.
  absl::StatusOr<proto::Envelope> Call(proto::Envelope request);

  const std::string& endpoint() const { return endpoint_; }
  // The keys of this connection, for the other sockets to the same master (status_watch.h).
  const shepherd::CurveClientKeys& curve() const { return curve_; }

 private:
  struct Sockets;
  std::string endpoint_;
  int timeout_ms_;
  shepherd::CurveClientKeys curve_;
  std::uint64_t next_request_id_ = 1;
  std::unique_ptr<Sockets> sockets_;
};

// `rows` of job `job_id` as the master's evaluations CSV (shepherd/common/evaluations_csv.h):
// the same bytes as the file GetJobResult names, when `rows` are all of the job's evaluations.
std::string EvaluationsCsv(std::uint64_t job_id, const std::vector<proto::EvaluationRow>& rows);

}  // namespace shepherd::client
