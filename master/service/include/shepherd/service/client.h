// A client of the master (the CLI's commands and tests): one request, one reply, with a
// timeout, over a DEALER socket.
// Not thread-safe: one thread uses a Client.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "shepherd/service/curve.h"
#include "shepherd/protocol.pb.h"

namespace shepherd::service {

class Client {
 public:
  // `curve` enabled: the connection is a CURVE client of the master (curve.h).
  Client(std::string master_endpoint, int timeout_ms, CurveClientKeys curve = {});
  ~Client();

  // Sends `request` (its version and request id are set here) and waits for the reply.
  // Errors: Unavailable "no reply from the master at ADDR within N ms" (with the reason when
  // the handshake failed, e.g. a CURVE key the master refused); the master's Error reply as
  // InvalidArgument / NotFound / FailedPrecondition / ResourceExhausted (a limit of the
  // master) / PermissionDenied (the CURVE key's role) / Internal with its message.
  absl::StatusOr<proto::Envelope> Call(proto::Envelope request);

  const std::string& endpoint() const { return endpoint_; }
  // The keys of this connection, for the other sockets to the same master (status).
  const CurveClientKeys& curve() const { return curve_; }

 private:
  struct Sockets;
  std::string endpoint_;
  int timeout_ms_;
  CurveClientKeys curve_;
  std::uint64_t next_request_id_ = 1;
  std::unique_ptr<Sockets> sockets_;
};

// The master's status endpoint as this client can reach it (asks GetMasterInfo).
absl::StatusOr<std::string> StatusEndpoint(Client& client);

// Every job of the master, in id order (ListJobs page by page; `page_jobs` 0: the master's
// page). Errors: those of Call.
absl::StatusOr<proto::ListJobsReply> FetchJobs(Client& client, std::uint32_t page_jobs = 0);

// Every finished evaluation of `job_id`, in evaluation order, read over the connection page by
// page (GetJobEvaluations; `page_rows` 0: the master's page size), so that it works from any
// machine. Errors: those of Call (NotFound for an unknown job).
absl::StatusOr<std::vector<proto::EvaluationRow>> FetchJobEvaluations(Client& client,
                                                                      std::uint64_t job_id,
                                                                      std::uint32_t page_rows = 0);

// `rows` as the master's evaluations CSV (JobStore::WriteEvaluationsCsv: job, evaluation,
// candidate, instance_index, instance, seed, cost, score, worker, wall_seconds).
std::string EvaluationsCsv(std::uint64_t job_id, const std::vector<proto::EvaluationRow>& rows);

}  // namespace shepherd::service
