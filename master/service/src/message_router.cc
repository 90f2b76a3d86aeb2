#include "src/message_router.h"

#include "google/protobuf/arena.h"
#include "shepherd/wire/wire.h"
#include "spdlog/spdlog.h"
#include "src/fmt_absl.h"

namespace shepherd::service {

using E = proto::Envelope;

const MessageRouter::Route MessageRouter::kRoutes[] = {
    // From workers.
    {E::kHello, false,
     [](MessageRouter& r, const Call& c) { r.worker_handlers_.OnHello(c.identity, c.e.hello()); }},
    {E::kWorkRequest, true,
     [](MessageRouter& r, const Call& c) {
       r.worker_handlers_.OnWorkRequest(*c.worker, c.e.work_request());
     }},
    {E::kResultBatch, true,
     [](MessageRouter& r, const Call& c) {
       r.worker_handlers_.OnResults(*c.worker, c.e.result_batch());
     }},
    {E::kHeartbeat, true, [](MessageRouter&, const Call&) {}},  // hearing from it is all
    // From anyone.
    {E::kGoodbye, false,
     [](MessageRouter& r, const Call& c) {
       if (c.worker != nullptr) r.worker_handlers_.Remove(c.identity, "said goodbye");
     }},
    {E::kError, false,
     [](MessageRouter& r, const Call& c) {
       if (r.log_.Allowed()) {
         spdlog::warn("master: peer reports error {}: {}",
                      proto::ErrorCode_Name(c.e.error().code()), c.e.error().message());
       }
     }},
    {E::kGetMasterInfo, false,
     [](MessageRouter& r, const Call& c) {
       r.Reply(c, r.requests_.OnMasterInfo(c.e.request_id()));
     }},
    // From clients.
    {E::kSubmitJob, false,
     [](MessageRouter& r, const Call& c) {
       r.Reply(c, r.requests_.OnSubmit(c.e.submit_job(), c.peer, c.e.request_id()));
     }},
    {E::kListJobs, false,
     [](MessageRouter& r, const Call& c) {
       r.Reply(c, r.requests_.OnListJobs(c.e.list_jobs(), c.e.request_id()));
     }},
    {E::kGetJobStatus, false,
     [](MessageRouter& r, const Call& c) {
       r.Reply(c, r.requests_.OnJobStatus(c.e.get_job_status().job_id(), c.e.request_id()));
     }},
    {E::kGetJobResult, false,
     [](MessageRouter& r, const Call& c) {
       r.Reply(c, r.requests_.OnJobResult(c.e.get_job_result().job_id(), c.e.request_id()));
     }},
    {E::kGetJobEvaluations, false,
     [](MessageRouter& r, const Call& c) {
       r.Reply(c, r.requests_.OnJobEvaluations(c.e.get_job_evaluations(), c.e.request_id()));
     }},
    {E::kCancelJob, false,
     [](MessageRouter& r, const Call& c) {
       const std::uint64_t job_id = c.e.cancel_job().job_id();
       if (auto refusal = r.access_.CancelRefusal(c.role, c.peer, job_id, c.e.request_id())) {
         r.Reply(c, *refusal);
       } else {
         r.Reply(c, r.requests_.OnCancel(job_id, c.e.request_id()));
       }
     }},
    {E::kListWorkers, false,
     [](MessageRouter& r, const Call& c) {
       r.Reply(c, r.requests_.OnListWorkers(c.e.request_id()));
     }},
};

bool MessageRouter::Routes(proto::Envelope::BodyCase body) {
  for (const Route& route : kRoutes) {
    if (route.body == body) return true;
  }
  return false;
}

void MessageRouter::Handle(const std::vector<zmq::message_t>& parts) {
  if (parts.empty()) return;
  const Inbound in = Unframe(parts);
  if (!in.well_framed) {
    if (log_.Allowed()) {
      spdlog::warn("master: dropped a message of {} frames (expected one)", parts.size() - 1);
    }
    transport_.Send(in.identity, false,
                    wire::MakeError(proto::ERROR_MALFORMED, "expected one frame per message"));
    return;
  }
  proto::ErrorCode code;
  // Parsed on an arena: a result message's many small messages are freed at once.
  google::protobuf::Arena arena;
  proto::Envelope* envelope = google::protobuf::Arena::CreateMessage<proto::Envelope>(&arena);
  if (absl::Status st = wire::DecodeInto(in.payload, envelope, &code); !st.ok()) {
    if (log_.Allowed()) spdlog::warn("master: dropped a frame: {}", st.message());
    transport_.Send(in.identity, in.req_style, wire::MakeError(code, st.message()));
    return;
  }
  const std::string peer = PeerName(parts.back(), in.identity);
  const std::string role = PeerRoleOf(parts.back());
  if (auto refusal = access_.RoleRefusal(role, peer, *envelope)) {
    transport_.Send(in.identity, in.req_style, *refusal);
    return;
  }
  Worker* worker = workers_.Find(in.identity);
  if (worker != nullptr) worker->last_seen_ms = clock_.NowMillis();
  const Call call{in.identity, peer, role, in.req_style, *envelope, worker};
  for (const Route& route : kRoutes) {
    if (route.body != envelope->body_case()) continue;
    if (route.needs_worker && worker == nullptr) {
      Reply(call, wire::MakeError(proto::ERROR_UNKNOWN_WORKER, "unknown worker: send Hello first",
                            envelope->request_id()));
      return;
    }
    route.handle(*this, call);
    return;
  }
  if (log_.Allowed()) {
    spdlog::warn("master: dropped an unexpected message (field {})",
                 static_cast<int>(envelope->body_case()));
  }
  Reply(call, wire::MakeError(proto::ERROR_MALFORMED, "message type not accepted by the master",
                        envelope->request_id()));
}

}  // namespace shepherd::service
