// The master's answers to clients: submit (limits, validation, engine, start), the job list,
// a job's status, result (with its evaluations CSV) and evaluation pages, cancel, the worker
// list and the master's own description. Each returns the reply to send (an Error envelope
// when refused), with the request's id.
#pragma once

#include <cstdint>
#include <string>

#include "shepherd/common/clock.h"
#include "shepherd/protocol.pb.h"
#include "shepherd/service/job_store.h"
#include "shepherd/service/master_options.h"
#include "src/access_policy.h"
#include "src/job_lifecycle.h"
#include "src/transport.h"
#include "src/worker_handlers.h"
#include "src/worker_registry.h"

namespace shepherd::service {

class RequestHandlers {
 public:
  // Every reference must outlive the object.
  RequestHandlers(const MasterOptions& options, const Clock& clock, JobStore& store,
                  JobLifecycle& jobs, WorkerRegistry& workers, WorkerHandlers& worker_handlers,
                  AccessPolicy& access, const Transport& transport)
      : options_(options), clock_(clock), store_(store), jobs_(jobs), workers_(workers),
        worker_handlers_(worker_handlers), access_(access), transport_(transport) {}

  // `owner`: the submitting peer's name (PeerName), which the job's limits count against.
  proto::Envelope OnSubmit(const proto::SubmitJob& m, const std::string& owner,
                           std::uint64_t rid);
  proto::Envelope OnListJobs(const proto::ListJobs& m, std::uint64_t rid);
  proto::Envelope OnJobStatus(std::uint64_t job_id, std::uint64_t rid);
  proto::Envelope OnJobResult(std::uint64_t job_id, std::uint64_t rid);
  // A page of the job's finished evaluations.
  proto::Envelope OnJobEvaluations(const proto::GetJobEvaluations& m, std::uint64_t rid);
  proto::Envelope OnCancel(std::uint64_t job_id, std::uint64_t rid);
  proto::Envelope OnListWorkers(std::uint64_t rid);
  proto::Envelope OnMasterInfo(std::uint64_t rid);

 private:
  const MasterOptions& options_;
  const Clock& clock_;
  JobStore& store_;
  JobLifecycle& jobs_;
  WorkerRegistry& workers_;
  WorkerHandlers& worker_handlers_;
  AccessPolicy& access_;
  const Transport& transport_;
};

}  // namespace shepherd::service
