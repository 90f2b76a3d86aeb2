// The master of the design service: owns every job's engine and dispatches evaluations to the
// workers that ask for work, over one ZeroMQ ROUTER socket shared by workers and clients, and
// publishes progress on a PUB socket. See docs/service.md for the protocol and failure handling.
//
// Guarantees: every finished evaluation is committed to the job store before it is
// acknowledged or given to the engine; engines are checkpointed, so a master started again on
// the same state directory resumes every unfinished job and ends it with the same design;
// malformed input is logged and dropped (an error reply where one is possible).
// Threading: Run() is a single-threaded poll loop; Create() and Run() may be on different
// threads but not concurrently. Stop it by setting the flag passed to Run().
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>

#include "absl/status/statusor.h"
#include "shepherd/service/master_options.h"

namespace shepherd::service {

class Master {
 public:
  // Locks state_dir (created if missing), opens the store in it, binds both sockets and
  // restores every unfinished job. Errors: another master holds state_dir (FailedPrecondition
  // naming it); the directory lost its store (DataLoss, see accept_empty_state); the state
  // directory or the endpoints cannot be used (named); with
  // curve, a key file or the allowed folder is unusable, or libzmq has no CURVE.
  static absl::StatusOr<std::unique_ptr<Master>> Create(MasterOptions options);
  ~Master();

  // Serves until `stop` is true (checked at least every 100 ms); checkpoints every running job
  // before returning. Error: the job store failed (the master cannot keep its promises).
  absl::Status Run(const std::atomic<bool>& stop);

  // The endpoints actually bound (a port given as 0 or * resolved).
  std::string listen_endpoint() const;
  std::string status_endpoint() const;

  class Impl;

 private:
  explicit Master(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace shepherd::service
