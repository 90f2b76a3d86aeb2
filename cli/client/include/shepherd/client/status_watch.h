// A subscription to the master's status socket (PUB/SUB, docs/service.md): the progress of one
// job, or of every job, as the master publishes it.
//
// Ownership: the StatusWatch owns its context and SUB socket; it borrows nothing from the
// Client it was opened with (it copies its keys). Not thread-safe: one thread uses it.
// Publications are best effort: events published before the subscription took effect, or
// while the master is gone, are not seen; ask Client::Status for the current state.
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>

#include "absl/status/statusor.h"
#include "shepherd/client/client.h"
#include "shepherd/status.pb.h"

namespace shepherd::client {

class StatusWatch {
 public:
  // Subscribes to job `job_id` (0: every job) on the status endpoint the master of `client`
  // advertises, with the client's CURVE keys. Errors: those of Client::StatusEndpoint;
  // Unavailable when the socket cannot be set up.
  static absl::StatusOr<std::unique_ptr<StatusWatch>> Open(Client& client, std::uint64_t job_id);
  ~StatusWatch();
  StatusWatch(const StatusWatch&) = delete;
  StatusWatch& operator=(const StatusWatch&) = delete;

  // The next job status published within `timeout`; nullopt when none came in that time
  // (messages that are not a job's status are skipped). Error: Unavailable when the socket
  // fails.
  absl::StatusOr<std::optional<proto::JobStatus>> Next(std::chrono::milliseconds timeout);

 private:
  struct Socket;
  explicit StatusWatch(std::unique_ptr<Socket> socket);
  std::unique_ptr<Socket> socket_;
};

}  // namespace shepherd::client
