// What a master is started with (MasterOptions) and its CURVE server keys: the master's parts
// read them (the transport, access policy, job lifecycle, handlers, server security), so they
// live apart from the Master facade (master.h), which only master.cc and the process's main use.
#pragma once

#include <string>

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

}  // namespace shepherd::service
