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
#include "shepherd/service/engine_factory.h"

namespace shepherd::service {

// CURVE for the master (docs/security.md): both set, every socket (workers and clients, status)
// is a CURVE server and only peers whose public key is in `allowed_keys_dir` get in; both empty,
// the sockets are open (a warning is logged for an endpoint that is not loopback).
struct CurveServerKeys {
  std::string secret_key_file;   // the master's key pair (NAME.key of `shepherd keygen`)
  std::string allowed_keys_dir;  // one NAME.pub per allowed worker or client; NAME is its
                                 // ZAP User-Id (message property "User-Id" on the ROUTER;
                                 // absent without CURVE)
  bool enabled() const { return !secret_key_file.empty() || !allowed_keys_dir.empty(); }
};

struct MasterOptions {
  std::string listen_endpoint = "tcp://127.0.0.1:5555";  // ROUTER: workers and clients
  std::string status_endpoint = "tcp://127.0.0.1:5556";  // PUB: status events
  std::string state_dir;                                 // job store, CSV exports
  // A state directory that held jobs and lost its store (or its write-ahead log after an
  // unclean stop) is refused unless this is set (docs/service.md "The state directory").
  bool accept_empty_state = false;
  int heartbeat_interval_ms = 1000;
  int liveness = 3;                 // silent intervals before a worker is declared dead
  int checkpoint_interval_ms = 5000;  // the journal, not the checkpoint, keeps results safe
  int progress_interval_ms = 250;   // status events per running job at most this often
  int max_batch = 256;              // evaluations per EvaluationBatch message
  // Limits, so that one client cannot exhaust the master (docs/service.md "Limits"); 0 turns a
  // limit off. A submit over a job limit is refused with ERROR_RESOURCE_EXHAUSTED naming it.
  int max_open_jobs = 256;            // queued + running jobs of all clients together
  int max_open_jobs_per_client = 16;  // queued + running jobs of one client (its CURVE key
                                      // name, else its IP address)
  // Evaluations one job may hold in the master (taken from its engine, not yet journaled). A
  // job whose engine steps are larger is refused at submit, or fails when a step exceeds it.
  int max_evaluations_per_job = 16384;
  EngineFactory engines = DefaultEngineFactory();
  CurveServerKeys curve;            // empty: no CURVE
};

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
