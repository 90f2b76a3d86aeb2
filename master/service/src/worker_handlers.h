// What the master does with its workers' messages and for its workers: Hello (join, replacing
// an old connection of the same worker), work requests (credit), result batches (journaled by
// the job lifecycle, acknowledged), goodbyes and silence (the worker's evaluations go back to
// the front of their queues), heartbeats, and sending the scheduler's batches.
#pragma once

#include <cstdint>
#include <string>

#include "shepherd/common/clock.h"
#include "shepherd/protocol.pb.h"
#include "shepherd/service/master_options.h"
#include "src/job_lifecycle.h"
#include "src/scheduler.h"
#include "src/status_publisher.h"
#include "src/numeric_platform_pin.h"
#include "src/transport.h"
#include "src/worker_registry.h"

namespace shepherd::service {

inline constexpr std::size_t kMaxNumericPlatformBytes = 256;

class WorkerHandlers final : private BatchSink {
 public:
  // Every reference must outlive the object.
  WorkerHandlers(const MasterOptions& options, const Clock& clock, Transport& transport,
                 WorkerRegistry& workers, JobLifecycle& jobs, Scheduler& scheduler,
                 StatusPublisher& publisher, NumericPlatformPin& pin)
      : options_(options), clock_(clock), transport_(transport), workers_(workers), jobs_(jobs),
        scheduler_(scheduler), publisher_(publisher), pin_(pin) {}

  void OnHello(const std::string& identity, const proto::Hello& hello);
  void OnWorkRequest(Worker& w, const proto::WorkRequest& request);
  // Holds the batch's results for this round's one transaction (JobLifecycle::StageResults)
  // and queues their acknowledgements, which leave only after it committed.
  void OnResults(Worker& w, const proto::ResultBatch& batch);
  // Removes the worker (logged, published); what it held goes back to its jobs' queues.
  void Remove(const std::string& identity, const std::string& why);

  // Removes the workers silent past the deadline at `now`; true if there were any.
  bool RemoveSilent(std::int64_t now);
  // Sends a heartbeat to every worker sent nothing for an interval at `now`.
  void SendHeartbeats(std::int64_t now);
  // Journals the held results, then sends the acknowledgements no batch carried this round.
  void FlushAcks();
  // Tells the workers `holders` (identities) to stop and drop their evaluations of `job_id`
  // (the job failed or was cancelled); a holder that is gone is skipped.
  void CancelEvaluations(std::uint64_t job_id, const std::vector<std::string>& holders);
  // Journals the held results (and feeds them to the engines), then runs the scheduler over
  // the running jobs and the workers.
  void Dispatch();

 private:
  // Sends to the worker and notes when (heartbeats are due an interval after the last send).
  bool SendToWorker(Worker& w, const proto::Envelope& e);
  // BatchSink: the batch carries the worker's pending acknowledgements.
  bool SendBatch(Worker& w, proto::Envelope& batch) override;

  const MasterOptions& options_;
  const Clock& clock_;
  Transport& transport_;
  WorkerRegistry& workers_;
  JobLifecycle& jobs_;
  Scheduler& scheduler_;
  StatusPublisher& publisher_;
  NumericPlatformPin& pin_;  // which workers may join (Hello.numeric_platform)
};

}  // namespace shepherd::service
