#include "src/worker_handlers.h"

#include <vector>

#include "absl/strings/str_cat.h"
#include "shepherd/wire/wire.h"
#include "spdlog/spdlog.h"

namespace shepherd::service {

void WorkerHandlers::OnHello(const std::string& identity, const proto::Hello& hello) {
  if (hello.worker_id().empty() || hello.threads() <= 0 || hello.slots() < 0) {
    transport_.Send(identity, false,
                    wire::MakeError(proto::ERROR_INVALID_ARGUMENT,
                              "hello: worker_id must be set, threads > 0 and slots >= 0"));
    return;
  }
  if (hello.numeric_platform().size() > kMaxNumericPlatformBytes) {
    transport_.Send(identity, false,
                    wire::MakeError(proto::ERROR_INVALID_ARGUMENT,
                                    absl::StrCat("hello: numeric_platform over ",
                                                 kMaxNumericPlatformBytes, " bytes")));
    return;
  }
  // Scores are bit-identical only between workers whose maths functions round alike.
  if (std::optional<std::string> refusal = pin_.Refusal(hello.numeric_platform())) {
    // Not logged here (a peer could repeat it); the refused worker exits with this line.
    transport_.Send(identity, false, wire::MakeError(proto::ERROR_INCOMPATIBLE, *refusal));
    return;
  }
  // The same worker on a new connection (it reconnected): forget the old one.
  for (const std::string& id : workers_.Replaced(identity, hello.worker_id())) {
    Remove(id, "reconnected");
  }
  Worker& w = workers_.Add(identity, hello, clock_.NowMillis(), clock_.UnixMillis());
  proto::Envelope welcome = wire::NewEnvelope();
  welcome.mutable_welcome()->set_heartbeat_interval_ms(options_.heartbeat_interval_ms);
  welcome.mutable_welcome()->set_liveness(options_.liveness);
  SendToWorker(w, welcome);
  spdlog::info("master: worker {} ({} threads, {} slots) joined", hello.worker_id(),
               hello.threads(), hello.slots());
  publisher_.WorkerJoined(WorkerRegistry::InfoOf(w, clock_.NowMillis()));
}

void WorkerHandlers::OnWorkRequest(Worker& w, const proto::WorkRequest& request) {
  WorkerRegistry::AddCredit(w, request.slots());
}

void WorkerHandlers::OnResults(Worker& w, const proto::ResultBatch& batch) {
  // Journaled with the other messages' results of this round (group commit) before anything
  // is sent to a worker: Dispatch and FlushAcks journal first.
  const std::int64_t staged = jobs_.StageResults(w.info.worker_id(), batch);
  w.info.set_completed(w.info.completed() + staged);
  // Acknowledged with the next batch sent to this worker, or alone after this round (FlushAcks).
  for (const proto::EvaluationResult& r : batch.results()) {
    w.pending_ack.add_job_ids(r.job_id());
    w.pending_ack.add_evaluation_ids(r.evaluation_id());
  }
  WorkerRegistry::AddCredit(w, batch.slots());
}

void WorkerHandlers::Remove(const std::string& identity, const std::string& why) {
  Worker* w = workers_.Find(identity);
  if (w == nullptr) return;
  std::int64_t requeued = 0;
  // Back to the front of their jobs' queues, in id order, to be dispatched first.
  for (auto rit = w->in_flight.rbegin(); rit != w->in_flight.rend(); ++rit) {
    Job* job = jobs_.Find(rit->first);
    if (job != nullptr && job->work.Unassign(rit->second, identity)) ++requeued;
  }
  spdlog::info("master: worker {} left ({}); {} evaluations re-dispatched", w->info.worker_id(),
               why, requeued);
  const proto::WorkerInfo info = WorkerRegistry::InfoOf(*w, clock_.NowMillis());
  workers_.Erase(identity);
  publisher_.WorkerLeft(info);
}

bool WorkerHandlers::RemoveSilent(std::int64_t now) {
  // Liveness: a worker silent for `liveness` intervals is dead; its work goes elsewhere.
  const std::vector<std::string> dead = workers_.Silent(now);
  for (const std::string& id : dead) {
    Remove(id, absl::StrCat("silent for more than ", workers_.deadline_ms(), " ms"));
  }
  return !dead.empty();
}

void WorkerHandlers::SendHeartbeats(std::int64_t now) {
  for (Worker* w : workers_.HeartbeatDue(now)) {
    proto::Envelope beat = wire::NewEnvelope();
    beat.mutable_heartbeat();
    SendToWorker(*w, beat);
  }
}

void WorkerHandlers::FlushAcks() {
  if (!jobs_.JournalStaged()) return;  // the store failed: nothing is acknowledged
  for (Worker* w : workers_.All()) {
    if (w->pending_ack.job_ids_size() == 0) continue;
    proto::Envelope ack = wire::NewEnvelope();
    ack.mutable_result_ack()->Swap(&w->pending_ack);
    if (!SendToWorker(*w, ack)) ack.mutable_result_ack()->Swap(&w->pending_ack);  // next time
  }
}

void WorkerHandlers::Dispatch() {
  // The held results first: acks ride on batches, and the engines' next tasks come from them.
  if (!jobs_.JournalStaged() || workers_.empty()) return;
  scheduler_.Dispatch(jobs_.RunningQueues(), workers_.All(), *this);
  jobs_.AnnounceTaken();
}

void WorkerHandlers::CancelEvaluations(std::uint64_t job_id, const std::vector<std::string>& holders) {
  proto::Envelope cancel = wire::NewEnvelope();
  cancel.mutable_cancel_evaluations()->set_job_id(job_id);
  for (const std::string& identity : holders) {
    if (Worker* w = workers_.Find(identity)) SendToWorker(*w, cancel);
  }
}

bool WorkerHandlers::SendToWorker(Worker& w, const proto::Envelope& e) {
  if (!transport_.Send(w.identity, false, e)) return false;
  w.last_sent_ms = clock_.NowMillis();
  return true;
}

bool WorkerHandlers::SendBatch(Worker& w, proto::Envelope& e) {
  proto::EvaluationBatch* batch = e.mutable_evaluation_batch();
  if (w.pending_ack.job_ids_size() > 0) batch->mutable_ack()->Swap(&w.pending_ack);
  if (SendToWorker(w, e)) return true;
  // The worker's pipe is full (it does not read) or it is gone: the batch stays here and the
  // acks wait for the next message.
  batch->mutable_ack()->Swap(&w.pending_ack);
  return false;
}

}  // namespace shepherd::service
