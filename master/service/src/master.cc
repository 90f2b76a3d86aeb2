#include "shepherd/service/master.h"

#include <algorithm>
#include <chrono>
#include <deque>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "absl/strings/escaping.h"
#include "absl/strings/str_cat.h"
#include "shepherd/engine/job_config.h"
#include "shepherd/service/job_store.h"
#include "shepherd/service/wire.h"
#include "spdlog/spdlog.h"
#include "src/fmt_absl.h"
#include "src/server_security.h"
#include "zmq.hpp"
#include "zmq_addon.hpp"

namespace shepherd::service {
namespace {

std::int64_t SteadyMs() {
  return std::chrono::duration_cast<std::chrono::milliseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

std::int64_t UnixMs() {
  return std::chrono::duration_cast<std::chrono::milliseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

bool Finished(proto::JobState s) {
  return s == proto::JOB_DONE || s == proto::JOB_FAILED || s == proto::JOB_CANCELLED;
}

void SetDesign(const engine::Design& d, proto::DesignInfo* out) {
  out->set_candidate(d.candidate);
  out->set_controller(d.controller);
  out->set_estimated_cost(d.estimated_cost);
  out->set_evaluations(d.evaluations);
}

constexpr std::int64_t kMaxCredit = 1 << 20;
// Evaluation rows in one JobEvaluations reply: about 1.5 MB, far under every message cap.
constexpr std::int64_t kEvaluationPageRows = 20000;
// Jobs in one ListJobsReply: at most 1 000, and no more once 4 MiB are reached (an EvoCMY job's
// best design alone is about 4 KB).
constexpr std::int64_t kJobPageRows = 1000;
constexpr std::size_t kJobPageBytes = 4u << 20;

// The rows of a page a client asked for: `requested`, 0 meaning the master's page, never more.
std::int64_t PageRows(std::uint32_t requested, std::int64_t page) {
  return requested == 0 ? page : std::min<std::int64_t>(requested, page);
}

// Queue bounds of the sockets, in messages per peer (ZeroMQ keeps one pipe per connection).
// Inbound: a peer that sends faster than the master reads is held back by TCP once its pipe
// holds kRouterRcvHwm messages, so a flood costs the master at most kRouterRcvHwm x
// kRouterMaxMessageBytes per connection (the peer's side keeps the rest). Workers buffer
// their own results (their send queue is large), clients wait for each reply.
// Outbound: the ROUTER is ROUTER_MANDATORY, so a send to a peer that does not read (pipe
// full) fails at once instead of queueing; replies to it are dropped and counted, and a
// batch that cannot go to a worker stays in its job's queue. The PUB socket drops events for
// a subscriber kPubSndHwm events behind (status events are advisory; docs/status-socket.md).
constexpr int kRouterRcvHwm = 100;
// Messages a little over the protocol's cap are read and answered with ERROR_TOO_LARGE;
// larger ones make libzmq drop the connection before it allocates them (wire.h).
constexpr std::int64_t kRouterMaxMessageBytes =
    static_cast<std::int64_t>(kMaxMessageBytes) + (1 << 20);
constexpr int kRouterSndHwm = 1000;
constexpr int kPubSndHwm = 10000;
constexpr int kPubRcvHwm = 1000;
// Subscriptions are short topics ("job.12."): a subscriber sending more is disconnected.
constexpr std::int64_t kPubMaxMessageBytes = 4096;
// One poll round handles at most this many messages and this much time before timers,
// heartbeats and dispatch run again. ROUTER fair-queues its peers, so within a round a
// flooding peer gets one turn per turn of every other peer with a message waiting.
constexpr int kMaxMessagesPerRound = 4096;
// The longest the master's poll sleeps: how soon it notices a stop request (signals wake it at
// once).
constexpr std::int64_t kMaxPollMs = 100;
constexpr std::int64_t kMaxRoundMs = 20;
constexpr std::int64_t kPeerLogsPerSecond = 20;

// The property `name` of a received message, or "" when it has none (inproc, no ZAP).
std::string MessageProperty(const zmq::message_t& frame, const char* name) {
  // zmq_msg_gets reads the message's metadata only (cppzmq's gets() is not const).
  const char* value = zmq_msg_gets(const_cast<zmq_msg_t*>(frame.handle()), name);
  return value ? std::string(value) : std::string();
}

// Who sent `frame` (a received payload frame: libzmq 4.3 attaches no metadata to the
// routing-identity frame of a message that zmq_poll prefetched), for per-client limits: the
// CURVE key name the ZAP handler set as User-Id; else the peer's IP address (a client cannot
// choose it, unlike its routing identity); over ipc the connecting user ("localhost:UID:GID",
// libzmq's address without the pid); over inproc `routing_id`, in hex.
std::string PeerName(const zmq::message_t& frame, const std::string& routing_id) {
  std::string user = MessageProperty(frame, "User-Id");
  if (!user.empty()) return user;
  std::string address = MessageProperty(frame, "Peer-Address");
  if (address.rfind("localhost:", 0) == 0 && std::count(address.begin(), address.end(), ':') == 3) {
    address.resize(address.rfind(':'));  // ipc: "localhost:uid:gid:pid"
  }
  if (!address.empty()) return address;
  return absl::StrCat("id:", absl::BytesToHexString(routing_id));
}

// The most evaluations one step of the job's engine can hand out at once, as far as its
// configuration tells (EvoCMY: a generation; F-race: the first race step at most), capped by
// the budget. The master also checks every step it takes (PullTasks).
std::int64_t EvaluationsPerStep(const proto::EngineConfig& config) {
  std::int64_t step = 0;
  if (config.method() == proto::METHOD_EVOCMY) {
    const auto& ev = config.evolution();
    step = std::int64_t{ev.population() > 0 ? ev.population() : 100} *
           (ev.seeds_per_generation() > 0 ? ev.seeds_per_generation() : 10);
  } else {
    const auto& f = config.frace();
    step = std::int64_t{f.max_configurations() > 0 ? f.max_configurations() : 1024} *
           (f.first_test() > 0 ? f.first_test() : 5);
  }
  return std::min<std::int64_t>(step, std::max<std::int64_t>(config.budget(), 0));
}

}  // namespace

class Master::Impl {
 public:
  explicit Impl(MasterOptions options)
      : options_(std::move(options)), router_(context_, zmq::socket_type::router),
        publisher_(context_, zmq::socket_type::pub) {}

  absl::Status Init();
  absl::Status Run(const std::atomic<bool>& stop);
  std::string listen_endpoint;
  std::string status_endpoint;

 private:
  // An evaluation handed out by an engine and not yet journaled.
  struct Outstanding {
    engine::EvaluationTask task;
    std::string worker;  // routing identity of the worker running it; empty while queued
  };

  struct Job {
    proto::JobStatus status;
    proto::JobSpec spec;
    std::unique_ptr<engine::Engine> engine;
    std::unordered_map<std::uint64_t, Outstanding> outstanding;
    std::deque<std::uint64_t> queue;  // ids waiting for a worker (may hold stale ids)
    std::int64_t in_flight = 0;
    // Results journaled before a restart that the restored engine has not seen yet.
    std::unordered_map<std::uint64_t, EvaluationRecord> stored;
    std::int64_t dispatched = 0;
    std::unordered_set<std::uint64_t> candidates_journaled;  // controller text already stored
    std::int64_t last_checkpoint_ms = 0;
    std::int64_t results_at_checkpoint = -1;
    std::int64_t last_progress_ms = 0;
    std::int64_t results_at_progress = -1;
    std::deque<std::pair<std::int64_t, std::int64_t>> rate_samples;  // (ms, results)
  };

  struct Worker {
    std::string identity;
    proto::WorkerInfo info;
    std::int64_t credit = 0;
    std::int64_t last_seen_ms = 0;
    std::int64_t last_sent_ms = 0;
    std::set<std::pair<std::uint64_t, std::uint64_t>> in_flight;  // (job, evaluation)
    proto::ResultAck pending_ack;  // journaled results not yet acknowledged to the worker
  };

  absl::Status RestoreJobs();
  void HandleFrame(std::vector<zmq::message_t>& parts);
  void HandleEnvelope(const std::string& identity, const std::string& peer, bool req_style,
                      proto::Envelope& e);
  // False if the message could not be queued (the peer is gone or does not read).
  bool Send(const std::string& identity, bool req_style, const proto::Envelope& e);
  bool SendToWorker(Worker& w, const proto::Envelope& e);

  void OnHello(const std::string& identity, const proto::Hello& hello);
  void OnResults(Worker& w, const proto::ResultBatch& batch);
  void RemoveWorker(const std::string& identity, const std::string& why);

  // A page of the job's finished evaluations (GetJobEvaluations).
  proto::Envelope OnJobEvaluations(const proto::GetJobEvaluations& m, std::uint64_t rid);
  // An ERROR_PERMISSION_DENIED reply when a CURVE peer's role (kRoleProperty: "worker" or
  // "client"; "" or "any" may do anything) does not allow the message.
  std::optional<proto::Envelope> RoleRefusal(const std::string& role, const std::string& peer,
                                             const proto::Envelope& e);
  // An ERROR_PERMISSION_DENIED reply when a client key (role "client") cancels a job that
  // another peer submitted.
  std::optional<proto::Envelope> CancelRefusal(const std::string& role, const std::string& peer,
                                               std::uint64_t job_id, std::uint64_t rid);
  proto::Envelope OnSubmit(const proto::SubmitJob& m, const std::string& owner,
                           std::uint64_t request_id);
  // An ERROR_RESOURCE_EXHAUSTED reply if a job of `owner` would break a job limit.
  std::optional<proto::Envelope> CheckJobLimits(const proto::JobSpec& spec,
                                                const std::string& owner,
                                                std::uint64_t request_id);
  proto::Envelope OnListJobs(const proto::ListJobs& m, std::uint64_t request_id);
  proto::Envelope OnJobStatus(std::uint64_t job_id, std::uint64_t request_id);
  proto::Envelope OnJobResult(std::uint64_t job_id, std::uint64_t request_id);
  proto::Envelope OnCancel(std::uint64_t job_id, std::uint64_t request_id);
  proto::Envelope OnListWorkers(std::uint64_t request_id);

  // Moves the engine's ready tasks into the queue, feeding back stored results first.
  void PullTasks(Job& job);
  absl::Status FeedResult(Job& job, const EvaluationRecord& r);
  void MaybeFinish(Job& job);
  void FailJob(Job& job, const std::string& why);
  // A finished job keeps only its status: the engine and the queues go.
  void ReleaseJob(Job& job);
  void Dispatch();
  // The first evaluation of the job's queue still waiting for a worker (stale ids dropped).
  Outstanding* NextQueued(Job& job);
  void FlushAcks();
  void Timers(std::int64_t now);
  // How long the poll may sleep before Timers has something to do.
  int MsUntilNextTimer(std::int64_t now) const;
  void Checkpoint(Job& job);
  void RefreshStatus(Job& job);
  void Publish(const std::string& topic, const proto::StatusEvent& event);
  void PublishJob(Job& job, const char* kind);
  proto::WorkerInfo WorkerInfoOf(const Worker& w) const;

  MasterOptions options_;
  zmq::context_t context_;
  // Declared before the sockets so that it outlives them: no handshake without the ZAP handler.
  std::unique_ptr<ServerSecurity> security_;
  zmq::socket_t router_;
  zmq::socket_t publisher_;
  std::unique_ptr<JobStore> store_;
  std::map<std::uint64_t, Job> jobs_;  // unfinished jobs (and finished ones of this session)
  std::map<std::string, Worker> workers_;  // by routing identity
  std::uint64_t next_batch_id_ = 1;
  std::int64_t last_beat_ms_ = 0;
  std::size_t dispatch_cursor_ = 0;
  std::int64_t dropped_frames_ = 0;
  std::int64_t dropped_replies_ = 0;   // since the last beat: peers not reading (or gone)
  std::int64_t refused_submits_ = 0;   // since the last beat: over a job limit
  // Log lines about bad messages: the first kPeerLogsPerSecond of every second, then a count.
  bool PeerLogAllowed() {
    if (++peer_logs_this_second_ <= kPeerLogsPerSecond) return true;
    ++peer_logs_suppressed_;
    return false;
  }
  std::int64_t peer_logs_this_second_ = 0;
  std::int64_t peer_logs_suppressed_ = 0;
  absl::Status fatal_;
};

absl::Status Master::Impl::Init() {
  std::error_code ec;
  std::filesystem::create_directories(options_.state_dir, ec);
  if (ec) {
    return absl::UnavailableError(
        absl::StrCat("cannot create state directory ", options_.state_dir, ": ", ec.message()));
  }
  std::filesystem::create_directories(std::filesystem::path(options_.state_dir) / "results", ec);
  auto store = JobStore::Open((std::filesystem::path(options_.state_dir) / "jobs.db").string());
  if (!store.ok()) return store.status();
  store_ = std::move(*store);
  auto security = ServerSecurity::Start(
      context_, options_.curve,
      {{&router_, options_.listen_endpoint},
       {&publisher_, options_.status_endpoint, /*status=*/true}});
  if (!security.ok()) return security.status();
  security_ = std::move(*security);
  try {
    router_.set(zmq::sockopt::linger, 0);
    router_.set(zmq::sockopt::maxmsgsize, kRouterMaxMessageBytes);
    router_.set(zmq::sockopt::sndhwm, kRouterSndHwm);
    router_.set(zmq::sockopt::rcvhwm, kRouterRcvHwm);
    router_.set(zmq::sockopt::router_mandatory, true);
    router_.bind(options_.listen_endpoint);
    listen_endpoint = router_.get(zmq::sockopt::last_endpoint);
  } catch (const zmq::error_t& e) {
    return absl::UnavailableError(
        absl::StrCat("cannot listen on ", options_.listen_endpoint, ": ", e.what()));
  }
  try {
    publisher_.set(zmq::sockopt::linger, 0);
    publisher_.set(zmq::sockopt::sndhwm, kPubSndHwm);
    publisher_.set(zmq::sockopt::rcvhwm, kPubRcvHwm);
    publisher_.set(zmq::sockopt::maxmsgsize, kPubMaxMessageBytes);
    publisher_.bind(options_.status_endpoint);
    status_endpoint = publisher_.get(zmq::sockopt::last_endpoint);
  } catch (const zmq::error_t& e) {
    return absl::UnavailableError(
        absl::StrCat("cannot bind status socket ", options_.status_endpoint, ": ", e.what()));
  }
  {
    // So that scripts and tests started with port * find the ports.
    std::ofstream out(std::filesystem::path(options_.state_dir) / "master.endpoints");
    out << listen_endpoint << '\n' << status_endpoint << '\n';
  }
  return RestoreJobs();
}

absl::Status Master::Impl::RestoreJobs() {
  auto rows = store_->ListJobs();
  if (!rows.ok()) return rows.status();
  for (proto::JobStatus& row : *rows) {
    if (Finished(row.state())) continue;
    Job job;
    job.spec = row.spec();
    job.status = row;
    auto checkpoint = store_->LoadCheckpoint(row.job_id());
    if (!checkpoint.ok()) return checkpoint.status();
    absl::StatusOr<std::unique_ptr<engine::Engine>> engine;
    if (checkpoint->has_value()) {
      proto::EngineState state;
      if (!state.ParseFromString(**checkpoint)) {
        engine = absl::DataLossError("checkpoint is not an EngineState");
      } else {
        engine = options_.engines.restore(state);
      }
    } else {
      engine = options_.engines.create(engine::EngineConfigForJob(job.spec));
    }
    auto records = store_->LoadEvaluations(row.job_id());
    if (!records.ok()) return records.status();
    job.status.set_results(static_cast<std::int64_t>(records->size()));
    auto [it, inserted] = jobs_.emplace(row.job_id(), std::move(job));
    Job& j = it->second;
    if (!engine.ok()) {
      FailJob(j, absl::StrCat("cannot restore the engine: ", engine.status().message()));
      continue;
    }
    j.engine = std::move(*engine);
    for (EvaluationRecord& r : *records) j.stored.emplace(r.evaluation_id, std::move(r));
    j.status.set_state(proto::JOB_RUNNING);
    spdlog::info("job {}: resumed with {} journaled evaluations{}", row.job_id(),
                 j.status.results(), checkpoint->has_value() ? " from its checkpoint" : "");
    PullTasks(j);
    MaybeFinish(j);
  }
  return absl::OkStatus();
}

absl::Status Master::Impl::Run(const std::atomic<bool>& stop) {
  spdlog::info("master: listening on {}, status on {}, state in {}", listen_endpoint,
               status_endpoint, options_.state_dir);
  std::vector<zmq::message_t> parts;
  while (!stop.load() && fatal_.ok()) {
    zmq::pollitem_t items[] = {{router_.handle(), 0, ZMQ_POLLIN, 0}};
    try {
      // Sleep until the next timer is due, not on a fixed tick: an idle master (or one between
      // result batches) wakes a few times a second instead of 20.
      zmq::poll(items, 1, std::chrono::milliseconds(MsUntilNextTimer(SteadyMs())));
    } catch (const zmq::error_t& e) {
      if (e.num() != EINTR) return absl::InternalError(absl::StrCat("poll: ", e.what()));
    }
    if (items[0].revents & ZMQ_POLLIN) {
      // Drain what has arrived (bounded, so timers still run under load).
      const std::int64_t round_start = SteadyMs();
      for (int n = 0; n < kMaxMessagesPerRound; ++n) {
        if (n > 0 && n % 64 == 0 && SteadyMs() - round_start >= kMaxRoundMs) break;
        parts.clear();
        zmq::recv_result_t got;
        try {
          got = zmq::recv_multipart(router_, std::back_inserter(parts),
                                    zmq::recv_flags::dontwait);
        } catch (const zmq::error_t& e) {
          if (e.num() == EINTR) break;
          spdlog::warn("master: receive failed: {}", e.what());
          break;
        }
        if (!got) break;
        HandleFrame(parts);
        if (!fatal_.ok()) break;
      }
      Dispatch();
      FlushAcks();
    }
    Timers(SteadyMs());
  }
  for (auto& [id, job] : jobs_) {
    if (job.status.state() == proto::JOB_RUNNING) Checkpoint(job);
  }
  spdlog::info("master: stopped{}", fatal_.ok() ? "" : absl::StrCat(": ", fatal_.message()));
  return fatal_;
}

bool Master::Impl::Send(const std::string& identity, bool req_style, const proto::Envelope& e) {
  std::string payload = Encode(e);
  try {
    // ROUTER_MANDATORY: the identity frame is refused (EAGAIN, or EHOSTUNREACH for a peer that
    // is gone) when the message cannot be queued; once it is accepted, the rest is too.
    if (!router_.send(zmq::buffer(identity),
                      zmq::send_flags::sndmore | zmq::send_flags::dontwait)) {
      ++dropped_replies_;
      spdlog::debug("master: a peer does not read its messages; one dropped");
      return false;
    }
    if (req_style) router_.send(zmq::message_t(), zmq::send_flags::sndmore);
    router_.send(zmq::buffer(payload), zmq::send_flags::dontwait);
  } catch (const zmq::error_t& err) {
    ++dropped_replies_;
    spdlog::debug("master: send failed: {}", err.what());
    return false;
  }
  return true;
}

bool Master::Impl::SendToWorker(Worker& w, const proto::Envelope& e) {
  if (!Send(w.identity, false, e)) return false;
  w.last_sent_ms = SteadyMs();
  return true;
}

void Master::Impl::HandleFrame(std::vector<zmq::message_t>& parts) {
  if (parts.empty()) return;
  std::string identity = parts[0].to_string();
  bool req_style = false;
  std::string_view payload;
  if (parts.size() == 2) {
    payload = parts[1].to_string_view();
  } else if (parts.size() == 3 && parts[1].size() == 0) {
    req_style = true;  // a REQ socket's envelope: [identity][empty][payload]
    payload = parts[2].to_string_view();
  } else {
    ++dropped_frames_;
    if (PeerLogAllowed()) {
      spdlog::warn("master: dropped a message of {} frames (expected one)", parts.size() - 1);
    }
    Send(identity, false, MakeError(proto::ERROR_MALFORMED, "expected one frame per message"));
    return;
  }
  proto::ErrorCode code;
  auto envelope = Decode(payload, &code);
  if (!envelope.ok()) {
    ++dropped_frames_;
    if (PeerLogAllowed()) spdlog::warn("master: dropped a frame: {}", envelope.status().message());
    Send(identity, req_style, MakeError(code, envelope.status().message()));
    return;
  }
  const std::string peer = PeerName(parts.back(), identity);
  const std::string role = MessageProperty(parts.back(), kRoleProperty);
  if (auto refusal = RoleRefusal(role, peer, *envelope)) {
    Send(identity, req_style, *refusal);
    return;
  }
  if (envelope->has_cancel_job()) {
    if (auto refusal = CancelRefusal(role, peer, envelope->cancel_job().job_id(),
                                     envelope->request_id())) {
      Send(identity, req_style, *refusal);
      return;
    }
  }
  HandleEnvelope(identity, peer, req_style, *envelope);
}

std::optional<proto::Envelope> Master::Impl::CancelRefusal(const std::string& role,
                                                           const std::string& peer,
                                                           std::uint64_t job_id,
                                                           std::uint64_t rid) {
  if (role != PeerRoleName(PeerRole::kClient)) return std::nullopt;
  auto row = store_->GetJob(job_id);
  if (!row.ok() || row->owner() == peer) return std::nullopt;  // unknown: OnCancel says so
  const std::string why =
      absl::StrCat("job ", job_id, " belongs to '", row->owner(), "'; '", peer,
                   "' is a client key (clients/", peer,
                   ".pub) and cancels only its own jobs (keys at the top of the allowed folder "
                   "cancel any)");
  if (PeerLogAllowed()) spdlog::warn("master: refused a cancel: {}", why);
  return MakeError(proto::ERROR_PERMISSION_DENIED, why, rid);
}

std::optional<proto::Envelope> Master::Impl::RoleRefusal(const std::string& role,
                                                         const std::string& peer,
                                                         const proto::Envelope& e) {
  // Messages only a worker sends, and those only a client sends; the rest anyone may.
  bool worker_message = false, client_message = false;
  switch (e.body_case()) {
    case proto::Envelope::kHello:
    case proto::Envelope::kWorkRequest:
    case proto::Envelope::kResultBatch:
    case proto::Envelope::kHeartbeat:
      worker_message = true;
      break;
    case proto::Envelope::kSubmitJob:
    case proto::Envelope::kListJobs:
    case proto::Envelope::kGetJobStatus:
    case proto::Envelope::kGetJobResult:
    case proto::Envelope::kGetJobEvaluations:
    case proto::Envelope::kCancelJob:
    case proto::Envelope::kListWorkers:
      client_message = true;
      break;
    default:
      break;
  }
  std::string why;
  if (role == PeerRoleName(PeerRole::kWorker) && client_message) {
    why = absl::StrCat("'", peer, "' is a worker key (workers/", peer,
                       ".pub): it may not act as a client; use a key in clients/ or at the top "
                       "of the allowed folder");
  } else if (role == PeerRoleName(PeerRole::kClient) && worker_message) {
    why = absl::StrCat("'", peer, "' is a client key (clients/", peer,
                       ".pub): it may not run as a worker; use a key in workers/ or at the top "
                       "of the allowed folder");
  } else {
    return std::nullopt;
  }
  ++dropped_frames_;
  if (PeerLogAllowed()) spdlog::warn("master: refused a request: {}", why);
  return MakeError(proto::ERROR_PERMISSION_DENIED, why, e.request_id());
}

void Master::Impl::HandleEnvelope(const std::string& identity, const std::string& peer,
                                  bool req_style, proto::Envelope& e) {
  const std::uint64_t rid = e.request_id();
  auto worker_it = workers_.find(identity);
  if (worker_it != workers_.end()) worker_it->second.last_seen_ms = SteadyMs();
  auto need_worker = [&]() -> Worker* {
    if (worker_it != workers_.end()) return &worker_it->second;
    Send(identity, req_style,
         MakeError(proto::ERROR_UNKNOWN_WORKER, "unknown worker: send Hello first", rid));
    return nullptr;
  };
  switch (e.body_case()) {
    case proto::Envelope::kHello:
      OnHello(identity, e.hello());
      return;
    case proto::Envelope::kWorkRequest:
      if (Worker* w = need_worker()) {
        w->credit = std::clamp<std::int64_t>(w->credit + e.work_request().slots(), 0, kMaxCredit);
      }
      return;
    case proto::Envelope::kResultBatch:
      if (Worker* w = need_worker()) OnResults(*w, e.result_batch());
      return;
    case proto::Envelope::kHeartbeat:
      need_worker();
      return;
    case proto::Envelope::kGoodbye:
      if (worker_it != workers_.end()) RemoveWorker(identity, "said goodbye");
      return;
    case proto::Envelope::kError:
      if (PeerLogAllowed()) {
        spdlog::warn("master: peer reports error {}: {}", proto::ErrorCode_Name(e.error().code()),
                     e.error().message());
      }
      return;
    case proto::Envelope::kSubmitJob:
      Send(identity, req_style, OnSubmit(e.submit_job(), peer, rid));
      return;
    case proto::Envelope::kListJobs:
      Send(identity, req_style, OnListJobs(e.list_jobs(), rid));
      return;
    case proto::Envelope::kGetJobStatus:
      Send(identity, req_style, OnJobStatus(e.get_job_status().job_id(), rid));
      return;
    case proto::Envelope::kGetJobResult:
      Send(identity, req_style, OnJobResult(e.get_job_result().job_id(), rid));
      return;
    case proto::Envelope::kGetJobEvaluations:
      Send(identity, req_style, OnJobEvaluations(e.get_job_evaluations(), rid));
      return;
    case proto::Envelope::kCancelJob:
      Send(identity, req_style, OnCancel(e.cancel_job().job_id(), rid));
      return;
    case proto::Envelope::kListWorkers:
      Send(identity, req_style, OnListWorkers(rid));
      return;
    case proto::Envelope::kGetMasterInfo: {
      proto::Envelope reply = NewEnvelope(rid);
      proto::MasterInfo* info = reply.mutable_master_info();
      info->set_protocol_version(kProtocolVersion);
      info->set_listen_endpoint(listen_endpoint);
      info->set_status_endpoint(status_endpoint);
      info->set_state_dir(options_.state_dir);
      Send(identity, req_style, reply);
      return;
    }
    default:
      ++dropped_frames_;
      if (PeerLogAllowed()) {
        spdlog::warn("master: dropped an unexpected message (field {})",
                     static_cast<int>(e.body_case()));
      }
      Send(identity, req_style,
           MakeError(proto::ERROR_MALFORMED, "message type not accepted by the master", rid));
      return;
  }
}

void Master::Impl::OnHello(const std::string& identity, const proto::Hello& hello) {
  if (hello.worker_id().empty() || hello.threads() <= 0 || hello.slots() < 0) {
    Send(identity, false,
         MakeError(proto::ERROR_INVALID_ARGUMENT,
                   "hello: worker_id must be set, threads > 0 and slots >= 0"));
    return;
  }
  // The same worker on a new connection (it reconnected): forget the old one.
  std::vector<std::string> stale;
  for (auto& [id, w] : workers_) {
    if (id == identity || w.info.worker_id() == hello.worker_id()) stale.push_back(id);
  }
  for (const std::string& id : stale) RemoveWorker(id, "reconnected");
  Worker w;
  w.identity = identity;
  w.info.set_worker_id(hello.worker_id());
  w.info.set_hostname(hello.hostname());
  w.info.set_threads(hello.threads());
  w.info.set_zero_cost(hello.zero_cost());
  w.info.set_connected_unix_ms(UnixMs());
  w.credit = std::min<std::int64_t>(hello.slots(), kMaxCredit);
  w.last_seen_ms = SteadyMs();
  auto [it, inserted] = workers_.emplace(identity, std::move(w));
  proto::Envelope welcome = NewEnvelope();
  welcome.mutable_welcome()->set_heartbeat_interval_ms(options_.heartbeat_interval_ms);
  welcome.mutable_welcome()->set_liveness(options_.liveness);
  SendToWorker(it->second, welcome);
  spdlog::info("master: worker {} ({} threads, {} slots) joined", hello.worker_id(),
               hello.threads(), hello.slots());
  proto::StatusEvent event;
  *event.mutable_worker_joined() = WorkerInfoOf(it->second);
  Publish("worker.joined", event);
}

void Master::Impl::RemoveWorker(const std::string& identity, const std::string& why) {
  auto it = workers_.find(identity);
  if (it == workers_.end()) return;
  Worker& w = it->second;
  std::int64_t requeued = 0;
  // Back to the front of their jobs' queues, in id order, to be dispatched first.
  for (auto rit = w.in_flight.rbegin(); rit != w.in_flight.rend(); ++rit) {
    auto job_it = jobs_.find(rit->first);
    if (job_it == jobs_.end()) continue;
    Job& job = job_it->second;
    auto o = job.outstanding.find(rit->second);
    if (o == job.outstanding.end() || o->second.worker != identity) continue;
    o->second.worker.clear();
    --job.in_flight;
    job.queue.push_front(rit->second);
    ++requeued;
  }
  spdlog::info("master: worker {} left ({}); {} evaluations re-dispatched", w.info.worker_id(),
               why, requeued);
  proto::StatusEvent event;
  *event.mutable_worker_left() = WorkerInfoOf(w);
  workers_.erase(it);
  Publish("worker.left", event);
}

void Master::Impl::OnResults(Worker& w, const proto::ResultBatch& batch) {
  std::vector<EvaluationRecord> records;
  records.reserve(batch.results_size());
  const std::int64_t now_unix = UnixMs();
  std::int64_t ignored = 0;
  std::set<std::pair<std::uint64_t, std::uint64_t>> seen;
  for (const proto::EvaluationResult& r : batch.results()) {
    auto job_it = jobs_.find(r.job_id());
    if (job_it == jobs_.end() || job_it->second.status.state() != proto::JOB_RUNNING) {
      ++ignored;
      continue;
    }
    Job& job = job_it->second;
    auto o = job.outstanding.find(r.evaluation_id());
    if (o == job.outstanding.end() || o->second.task.seed != r.seed() ||
        !seen.insert({r.job_id(), r.evaluation_id()}).second) {
      ++ignored;  // late (already journaled), duplicate, or not ours
      continue;
    }
    if (!r.error().empty()) {
      FailJob(job, absl::StrCat("evaluation ", r.evaluation_id(), " failed on worker ",
                                w.info.worker_id(), ": ", r.error()));
      continue;
    }
    const engine::EvaluationTask& t = o->second.task;
    EvaluationRecord rec;
    rec.job_id = r.job_id();
    rec.evaluation_id = t.id;
    rec.candidate = t.candidate;
    rec.instance_index = t.instance_index;
    rec.instance = t.instance;
    rec.seed = t.seed;
    // The controller is stored once per candidate (the store ignores repeats anyway).
    if (job.candidates_journaled.insert(t.candidate).second) rec.controller = t.controller;
    rec.cost = r.cost();
    rec.score = r.score();
    rec.worker = w.info.worker_id();
    rec.wall_seconds = r.wall_seconds();
    rec.finished_unix_ms = now_unix;
    records.push_back(std::move(rec));
  }
  if (ignored > 0) spdlog::debug("master: ignored {} late or duplicate results", ignored);
  // Journal first: only a committed result is acknowledged or shown to an engine.
  if (absl::Status st = store_->AppendEvaluations(records); !st.ok()) {
    spdlog::error("master: cannot journal results, stopping: {}", st.message());
    fatal_ = st;
    return;
  }
  std::set<std::uint64_t> touched;
  for (const EvaluationRecord& rec : records) {
    Job& job = jobs_.at(rec.job_id);
    if (job.status.state() != proto::JOB_RUNNING) continue;  // failed in this batch
    auto o = job.outstanding.find(rec.evaluation_id);
    if (!o->second.worker.empty()) {
      --job.in_flight;
      auto holder = workers_.find(o->second.worker);
      if (holder != workers_.end()) holder->second.in_flight.erase({rec.job_id, rec.evaluation_id});
    }
    job.outstanding.erase(o);
    job.status.set_results(job.status.results() + 1);
    if (absl::Status st = FeedResult(job, rec); !st.ok()) {
      FailJob(job, std::string(st.message()));
      continue;
    }
    touched.insert(rec.job_id);
  }
  w.info.set_completed(w.info.completed() + static_cast<std::int64_t>(records.size()));
  for (std::uint64_t id : touched) {
    Job& job = jobs_.at(id);
    if (job.status.state() != proto::JOB_RUNNING) continue;
    PullTasks(job);
    MaybeFinish(job);
  }
  // Acknowledged with the next batch sent to this worker, or alone after this round (FlushAcks).
  for (const proto::EvaluationResult& r : batch.results()) {
    w.pending_ack.add_job_ids(r.job_id());
    w.pending_ack.add_evaluation_ids(r.evaluation_id());
  }
  w.credit = std::clamp<std::int64_t>(w.credit + batch.slots(), 0, kMaxCredit);
}

absl::Status Master::Impl::FeedResult(Job& job, const EvaluationRecord& r) {
  engine::EvaluationResult result;
  result.task_id = r.evaluation_id;
  result.cost = r.cost;
  result.score = r.score;
  absl::Status st = job.engine->AddResult(result);
  if (absl::IsFailedPrecondition(st)) {
    spdlog::debug("job {}: engine dropped result {}: {}", job.status.job_id(), r.evaluation_id,
                  st.message());
    return absl::OkStatus();
  }
  if (!st.ok()) {
    return absl::InvalidArgumentError(
        absl::StrCat("engine refused the result of evaluation ", r.evaluation_id, ": ",
                     st.message()));
  }
  return absl::OkStatus();
}

void Master::Impl::PullTasks(Job& job) {
  for (;;) {
    std::vector<engine::EvaluationTask> tasks = job.engine->TakeReadyTasks();
    if (tasks.empty()) return;
    bool fed = false;
    for (engine::EvaluationTask& t : tasks) {
      auto stored = job.stored.find(t.id);
      if (stored != job.stored.end() && stored->second.seed == t.seed) {
        // Finished before a restart: give the journaled result back instead of re-running it.
        if (absl::Status st = FeedResult(job, stored->second); !st.ok()) {
          FailJob(job, std::string(st.message()));
          return;
        }
        job.stored.erase(stored);
        fed = true;
        continue;
      }
      const std::uint64_t id = t.id;
      job.outstanding[id] = Outstanding{std::move(t), {}};
      job.queue.push_back(id);
    }
    const std::int64_t held = static_cast<std::int64_t>(job.outstanding.size());
    if (options_.max_evaluations_per_job > 0 && held > options_.max_evaluations_per_job) {
      // The engine cannot take tasks back: failing the job is what frees them.
      FailJob(job, absl::StrCat("its engine handed out ", held,
                                " evaluations at once, more than a job may hold in the master "
                                "(--max-evaluations-per-job ",
                                options_.max_evaluations_per_job, ")"));
      return;
    }
    if (!fed) return;
  }
}

void Master::Impl::MaybeFinish(Job& job) {
  if (job.status.state() != proto::JOB_RUNNING || !job.engine->Done()) return;
  job.status.set_state(proto::JOB_DONE);
  job.status.set_finished_unix_ms(UnixMs());
  job.queue.clear();
  job.outstanding.clear();
  job.stored.clear();
  RefreshStatus(job);
  Checkpoint(job);
  spdlog::info("job {}: done, best cost {} ({} evaluations)", job.status.job_id(),
               job.status.best().estimated_cost(), job.status.results());
  PublishJob(job, "state");
  ReleaseJob(job);
}

void Master::Impl::ReleaseJob(Job& job) {
  // Assigning empty containers (not clear()) gives their memory back; the status stays for
  // replies and the store has everything else.
  job.engine.reset();
  job.spec = proto::JobSpec();
  job.outstanding = {};
  job.queue = {};
  job.stored = {};
  job.candidates_journaled = {};
  job.rate_samples = {};
}

void Master::Impl::FailJob(Job& job, const std::string& why) {
  spdlog::error("job {}: failed: {}", job.status.job_id(), why);
  job.status.set_state(proto::JOB_FAILED);
  job.status.set_error(why);
  job.status.set_finished_unix_ms(UnixMs());
  for (auto& [id, w] : workers_) {
    for (auto it = w.in_flight.begin(); it != w.in_flight.end();) {
      it = it->first == job.status.job_id() ? w.in_flight.erase(it) : std::next(it);
    }
  }
  job.queue.clear();
  job.outstanding.clear();
  job.in_flight = 0;
  if (absl::Status st = store_->UpdateJob(job.status); !st.ok()) {
    spdlog::error("job {}: cannot record the failure: {}", job.status.job_id(), st.message());
  }
  PublishJob(job, "state");
  ReleaseJob(job);
}

void Master::Impl::FlushAcks() {
  for (auto& [id, w] : workers_) {
    if (w.pending_ack.job_ids_size() == 0) continue;
    proto::Envelope ack = NewEnvelope();
    ack.mutable_result_ack()->Swap(&w.pending_ack);
    if (!SendToWorker(w, ack)) ack.mutable_result_ack()->Swap(&w.pending_ack);  // next time
  }
}

void Master::Impl::Dispatch() {
  if (workers_.empty()) return;
  // The running jobs with queued evaluations (stale ids at the front dropped).
  std::vector<Job*> ready;
  for (auto& [id, job] : jobs_) {
    if (job.status.state() != proto::JOB_RUNNING) continue;
    if (NextQueued(job) != nullptr) ready.push_back(&job);
  }
  if (ready.empty()) return;
  // Start from a rotating worker so that ties do not always favour the same one.
  std::vector<Worker*> order;
  for (auto& [id, w] : workers_) {
    if (w.credit > 0) order.push_back(&w);
  }
  if (order.empty()) return;
  std::rotate(order.begin(), order.begin() + (dispatch_cursor_++ % order.size()), order.end());
  // One evaluation at a time to the least loaded worker (evaluations held per thread), from the
  // job with the fewest in flight: a race step smaller than the workers' credit is spread over
  // every thread instead of filling the first worker's prefetch, and jobs share fairly.
  std::map<std::pair<Worker*, Job*>, proto::Envelope> batches;
  std::set<Worker*> blocked;  // a send failed: nothing more for it this round
  // Gives the batch's evaluations back: in their place at the front of the job's queue.
  auto take_back = [&](Worker& w, Job& job, proto::Envelope& e) {
    proto::EvaluationBatch* batch = e.mutable_evaluation_batch();
    for (int i = batch->evaluations_size() - 1; i >= 0; --i) {
      const std::uint64_t id = batch->evaluations(i).evaluation_id();
      job.outstanding[id].worker.clear();
      w.in_flight.erase({job.status.job_id(), id});
      job.queue.push_front(id);
    }
    const std::int64_t n = batch->evaluations_size();
    job.in_flight -= n;
    job.dispatched -= n;
    w.credit += n;
  };
  auto send = [&](Worker& w, Job& job, proto::Envelope& e) {
    if (blocked.count(&w)) {
      take_back(w, job, e);
      return;
    }
    proto::EvaluationBatch* batch = e.mutable_evaluation_batch();
    if (w.pending_ack.job_ids_size() > 0) batch->mutable_ack()->Swap(&w.pending_ack);
    if (!SendToWorker(w, e)) {
      // The worker's pipe is full (it does not read) or it is gone: the batch stays here and
      // the acks wait for the next message.
      batch->mutable_ack()->Swap(&w.pending_ack);
      take_back(w, job, e);
      blocked.insert(&w);
    }
  };
  const auto threads = [](const Worker* x) {
    return std::max<std::int64_t>(1, x->info.threads());
  };
  for (;;) {
    Worker* w = nullptr;
    for (Worker* c : order) {
      if (c->credit <= 0 || blocked.count(c)) continue;
      // c less loaded than w: in_flight/threads compared without division.
      if (w == nullptr || static_cast<std::int64_t>(c->in_flight.size()) * threads(w) <
                              static_cast<std::int64_t>(w->in_flight.size()) * threads(c)) {
        w = c;
      }
    }
    if (w == nullptr) break;
    Job* job = nullptr;
    Outstanding* next = nullptr;
    for (Job* j : ready) {
      if (job != nullptr && j->in_flight >= job->in_flight) continue;
      if (Outstanding* o = NextQueued(*j)) {
        job = j;
        next = o;
      }
    }
    if (job == nullptr) break;
    job->queue.pop_front();
    proto::Envelope& e = batches[{w, job}];
    proto::EvaluationBatch* batch = e.mutable_evaluation_batch();
    if (batch->evaluations_size() == 0) {
      e = NewEnvelope();
      batch = e.mutable_evaluation_batch();
      batch->set_job_id(job->status.job_id());
      batch->set_batch_id(next_batch_id_++);
      *batch->mutable_simulation() = job->spec.simulation();
    }
    next->worker = w->identity;
    const engine::EvaluationTask& t = next->task;
    proto::Evaluation* ev = batch->add_evaluations();
    ev->set_evaluation_id(t.id);
    ev->set_candidate(t.candidate);
    ev->set_controller(t.controller);
    ev->set_instance_index(t.instance_index);
    ev->set_instance(t.instance);
    ev->set_seed(t.seed);
    w->in_flight.insert({job->status.job_id(), t.id});
    ++job->in_flight;
    ++job->dispatched;
    --w->credit;
    if (batch->evaluations_size() >= options_.max_batch) {
      send(*w, *job, e);
      batches.erase({w, job});
    }
  }
  for (auto& [key, e] : batches) send(*key.first, *key.second, e);
}

Master::Impl::Outstanding* Master::Impl::NextQueued(Job& job) {
  while (!job.queue.empty()) {
    auto o = job.outstanding.find(job.queue.front());
    if (o != job.outstanding.end() && o->second.worker.empty()) return &o->second;
    job.queue.pop_front();  // stale: finished or already running elsewhere
  }
  return nullptr;
}

int Master::Impl::MsUntilNextTimer(std::int64_t now) const {
  // At most kMaxPollMs, so that a stop request is seen soon; at least 1.
  std::int64_t due = now + kMaxPollMs;
  const std::int64_t deadline = static_cast<std::int64_t>(options_.heartbeat_interval_ms) *
                                options_.liveness;
  for (const auto& [id, w] : workers_) {
    due = std::min({due, w.last_seen_ms + deadline + 1,
                    w.last_sent_ms + options_.heartbeat_interval_ms});
  }
  for (const auto& [id, job] : jobs_) {
    if (job.status.state() != proto::JOB_RUNNING) continue;
    if (job.status.results() != job.results_at_checkpoint) {
      due = std::min(due, job.last_checkpoint_ms + options_.checkpoint_interval_ms);
    }
    if (job.status.results() != job.results_at_progress) {
      due = std::min(due, job.last_progress_ms + options_.progress_interval_ms);
    }
  }
  due = std::min(due, last_beat_ms_ + 1000);
  return static_cast<int>(std::clamp<std::int64_t>(due - now, 1, kMaxPollMs));
}

void Master::Impl::Timers(std::int64_t now) {
  // Liveness: a worker silent for `liveness` intervals is dead; its work goes elsewhere.
  const std::int64_t deadline = static_cast<std::int64_t>(options_.heartbeat_interval_ms) *
                                options_.liveness;
  std::vector<std::string> dead;
  for (auto& [id, w] : workers_) {
    if (now - w.last_seen_ms > deadline) dead.push_back(id);
  }
  for (const std::string& id : dead) {
    RemoveWorker(id, absl::StrCat("silent for more than ", deadline, " ms"));
  }
  if (!dead.empty()) Dispatch();
  for (auto& [id, w] : workers_) {
    if (now - w.last_sent_ms >= options_.heartbeat_interval_ms) {
      proto::Envelope beat = NewEnvelope();
      beat.mutable_heartbeat();
      SendToWorker(w, beat);
    }
  }
  for (auto& [id, job] : jobs_) {
    if (job.status.state() != proto::JOB_RUNNING) continue;
    if (now - job.last_checkpoint_ms >= options_.checkpoint_interval_ms &&
        job.status.results() != job.results_at_checkpoint) {
      Checkpoint(job);
    }
    if (now - job.last_progress_ms >= options_.progress_interval_ms &&
        job.status.results() != job.results_at_progress) {
      job.last_progress_ms = now;
      job.results_at_progress = job.status.results();
      PublishJob(job, "progress");
    }
  }
  if (now - last_beat_ms_ >= 1000) {
    last_beat_ms_ = now;
    // Summaries, not a line per event: a flooding client must not flood the log too.
    if (refused_submits_ > 0) {
      spdlog::warn("master: refused {} submits over a job limit in the last second",
                   refused_submits_);
      refused_submits_ = 0;
    }
    if (peer_logs_suppressed_ > 0) {
      spdlog::warn("master: {} more bad messages in the last second (not logged one by one)",
                   peer_logs_suppressed_);
    }
    peer_logs_this_second_ = 0;
    peer_logs_suppressed_ = 0;
    if (dropped_replies_ > 0) {
      spdlog::warn("master: dropped {} messages to peers that do not read them or are gone",
                   dropped_replies_);
      dropped_replies_ = 0;
    }
    proto::StatusEvent event;
    int running = 0;
    for (auto& [id, job] : jobs_) running += job.status.state() == proto::JOB_RUNNING;
    event.mutable_master()->set_workers(static_cast<int>(workers_.size()));
    event.mutable_master()->set_running_jobs(running);
    event.mutable_master()->set_listen_endpoint(listen_endpoint);
    Publish("master", event);
  }
}

void Master::Impl::Checkpoint(Job& job) {
  job.last_checkpoint_ms = SteadyMs();
  job.results_at_checkpoint = job.status.results();
  RefreshStatus(job);
  std::string state = job.engine->SaveState().SerializeAsString();
  if (absl::Status st = store_->SaveCheckpoint(job.status, state); !st.ok()) {
    spdlog::error("job {}: checkpoint failed: {}", job.status.job_id(), st.message());
    fatal_ = st;
  }
}

void Master::Impl::RefreshStatus(Job& job) {
  if (job.engine) {
    engine::Progress p = job.engine->GetProgress();
    job.status.set_budget(p.budget);
    job.status.set_budget_used(p.budget_used);
    job.status.set_iteration(p.iteration);
    std::optional<engine::Design> best = job.engine->BestDesign();
    if (best) SetDesign(*best, job.status.mutable_best());
  }
  job.status.set_workers(static_cast<int>(workers_.size()));
  job.status.set_in_flight(job.in_flight);
  job.status.set_dispatched(job.dispatched);
  const std::int64_t now = SteadyMs();
  job.rate_samples.emplace_back(now, job.status.results());
  while (job.rate_samples.size() > 2 && now - job.rate_samples.front().first > 3000) {
    job.rate_samples.pop_front();
  }
  const auto& [t0, r0] = job.rate_samples.front();
  job.status.set_evaluations_per_second(
      now > t0 ? 1000.0 * static_cast<double>(job.status.results() - r0) /
                     static_cast<double>(now - t0)
               : 0.0);
}

void Master::Impl::Publish(const std::string& topic, const proto::StatusEvent& event) {
  proto::StatusEvent e = event;
  e.set_unix_ms(UnixMs());
  std::string payload = e.SerializeAsString();
  try {
    publisher_.send(zmq::buffer(topic), zmq::send_flags::sndmore | zmq::send_flags::dontwait);
    publisher_.send(zmq::buffer(payload), zmq::send_flags::dontwait);
  } catch (const zmq::error_t& err) {
    spdlog::debug("master: publish failed: {}", err.what());
  }
}

void Master::Impl::PublishJob(Job& job, const char* kind) {
  RefreshStatus(job);
  proto::StatusEvent event;
  *event.mutable_job() = job.status;
  event.mutable_job()->clear_spec();  // large and constant: ask for it with `status`
  Publish(absl::StrCat("job.", job.status.job_id(), ".", kind), event);
}

proto::WorkerInfo Master::Impl::WorkerInfoOf(const Worker& w) const {
  proto::WorkerInfo info = w.info;
  info.set_in_flight(static_cast<std::int64_t>(w.in_flight.size()));
  info.set_last_seen_ms_ago(SteadyMs() - w.last_seen_ms);
  return info;
}

std::optional<proto::Envelope> Master::Impl::CheckJobLimits(const proto::JobSpec& spec,
                                                            const std::string& owner,
                                                            std::uint64_t rid) {
  std::int64_t open = 0, open_of_owner = 0;
  for (const auto& [id, job] : jobs_) {
    if (Finished(job.status.state())) continue;
    ++open;
    open_of_owner += job.status.owner() == owner;
  }
  std::string why;
  if (options_.max_open_jobs_per_client > 0 && open_of_owner >= options_.max_open_jobs_per_client) {
    why = absl::StrCat("client ", owner, " has ", open_of_owner,
                       " open jobs, the limit per client (--max-open-jobs-per-client ",
                       options_.max_open_jobs_per_client,
                       "); cancel one or wait for one to finish");
  } else if (options_.max_open_jobs > 0 && open >= options_.max_open_jobs) {
    why = absl::StrCat("the master has ", open, " open jobs, its limit (--max-open-jobs ",
                       options_.max_open_jobs, "); try again when one has finished");
  } else if (options_.max_evaluations_per_job > 0) {
    const std::int64_t step = EvaluationsPerStep(engine::EngineConfigForJob(spec));
    if (step > options_.max_evaluations_per_job) {
      why = absl::StrCat("one step of this job's engine holds up to ", step,
                         " evaluations, more than a job may hold in the master "
                         "(--max-evaluations-per-job ",
                         options_.max_evaluations_per_job,
                         "); use a smaller population, seeds_per_generation, "
                         "max_configurations or first_test");
    }
  }
  if (why.empty()) return std::nullopt;
  ++refused_submits_;
  spdlog::debug("master: refused a job from {}: {}", owner, why);
  return MakeError(proto::ERROR_RESOURCE_EXHAUSTED, absl::StrCat("limit reached: ", why), rid);
}

proto::Envelope Master::Impl::OnSubmit(const proto::SubmitJob& m, const std::string& owner,
                                       std::uint64_t rid) {
  // The limits first: refusing is cheap, so a flood of submits over a limit costs little.
  if (auto refused = CheckJobLimits(m.spec(), owner, rid)) return *refused;
  // The one refusal path of a job (engine/job_config.h): its rules, then its engine's checks.
  auto engine = engine::CreateEngineForJob(m.spec(), options_.engines.create);
  if (!engine.ok()) return MakeError(proto::ERROR_INVALID_ARGUMENT, engine.status().message(), rid);
  auto id = store_->InsertJob(m.spec(), UnixMs(), owner);
  if (!id.ok()) return MakeError(proto::ERROR_INTERNAL, id.status().message(), rid);
  Job job;
  job.spec = m.spec();
  job.engine = std::move(*engine);
  job.status.set_job_id(*id);
  job.status.set_name(m.spec().name());
  job.status.set_owner(owner);
  job.status.set_state(proto::JOB_RUNNING);
  job.status.set_created_unix_ms(UnixMs());
  Job& j = jobs_.emplace(*id, std::move(job)).first->second;
  Checkpoint(j);  // the job row says "running" from now on
  spdlog::info("job {}: submitted by {} ({}, {}, budget {})", *id, owner,
               proto::Method_Name(m.spec().method()), m.spec().scenario(), j.status.budget());
  PullTasks(j);
  MaybeFinish(j);
  PublishJob(j, "state");
  Dispatch();
  proto::Envelope reply = NewEnvelope(rid);
  reply.mutable_submit_job_reply()->set_job_id(*id);
  return reply;
}

proto::Envelope Master::Impl::OnListJobs(const proto::ListJobs& m, std::uint64_t rid) {
  const std::int64_t limit = PageRows(m.limit(), kJobPageRows);
  // One row more than asked tells whether another page follows.
  auto rows = store_->ListJobs(m.from_job_id(), limit + 1);
  if (!rows.ok()) return MakeError(proto::ERROR_INTERNAL, rows.status().message(), rid);
  proto::Envelope reply = NewEnvelope(rid);
  proto::ListJobsReply* page = reply.mutable_list_jobs_reply();  // set even when empty
  std::size_t bytes = 0;
  for (proto::JobStatus& row : *rows) {
    if (page->jobs_size() == limit || (page->jobs_size() > 0 && bytes >= kJobPageBytes)) {
      page->set_more(true);
      break;
    }
    auto live = jobs_.find(row.job_id());
    if (live != jobs_.end()) {
      RefreshStatus(live->second);
      row = live->second.status;
    }
    row.clear_spec();
    bytes += row.ByteSizeLong();
    *page->add_jobs() = std::move(row);
  }
  return reply;
}

proto::Envelope Master::Impl::OnJobStatus(std::uint64_t job_id, std::uint64_t rid) {
  auto row = store_->GetJob(job_id);
  if (!row.ok()) return MakeError(proto::ERROR_NOT_FOUND, row.status().message(), rid);
  proto::Envelope reply = NewEnvelope(rid);
  auto live = jobs_.find(job_id);
  if (live != jobs_.end()) {
    RefreshStatus(live->second);
    proto::JobStatus s = live->second.status;
    *s.mutable_spec() = row->spec();
    s.set_created_unix_ms(row->created_unix_ms());
    *reply.mutable_job_status() = s;
  } else {
    *reply.mutable_job_status() = *row;
  }
  return reply;
}

proto::Envelope Master::Impl::OnJobResult(std::uint64_t job_id, std::uint64_t rid) {
  proto::Envelope status = OnJobStatus(job_id, rid);
  if (status.has_error()) return status;
  std::string csv = (std::filesystem::absolute(options_.state_dir) / "results" /
                     absl::StrCat("job-", job_id, "-evaluations.csv"))
                        .string();
  if (absl::Status st = store_->WriteEvaluationsCsv(job_id, csv); !st.ok()) {
    return MakeError(proto::ERROR_INTERNAL, st.message(), rid);
  }
  proto::Envelope reply = NewEnvelope(rid);
  proto::JobResult* result = reply.mutable_job_result();
  *result->mutable_status() = status.job_status();
  if (status.job_status().has_best()) *result->mutable_best() = status.job_status().best();
  result->set_evaluations_csv(csv);
  return reply;
}

proto::Envelope Master::Impl::OnJobEvaluations(const proto::GetJobEvaluations& m,
                                               std::uint64_t rid) {
  if (auto row = store_->GetJob(m.job_id()); !row.ok()) {
    return MakeError(proto::ERROR_NOT_FOUND, row.status().message(), rid);
  }
  const std::int64_t limit = PageRows(m.limit(), kEvaluationPageRows);
  // One row more than asked tells whether another page follows.
  auto records = store_->LoadEvaluationsFrom(m.job_id(), m.from_evaluation(), limit + 1);
  if (!records.ok()) return MakeError(proto::ERROR_INTERNAL, records.status().message(), rid);
  proto::Envelope reply = NewEnvelope(rid);
  proto::JobEvaluations* page = reply.mutable_job_evaluations();
  page->set_job_id(m.job_id());
  page->set_more(static_cast<std::int64_t>(records->size()) > limit);
  if (page->more()) records->pop_back();
  for (const EvaluationRecord& r : *records) {
    proto::EvaluationRow* row = page->add_rows();
    row->set_evaluation_id(r.evaluation_id);
    row->set_candidate(r.candidate);
    row->set_instance_index(r.instance_index);
    row->set_instance(r.instance);
    row->set_seed(r.seed);
    row->set_cost(r.cost);
    row->set_score(r.score);
    row->set_worker(r.worker);
    row->set_wall_seconds(r.wall_seconds);
  }
  return reply;
}

proto::Envelope Master::Impl::OnCancel(std::uint64_t job_id, std::uint64_t rid) {
  auto live = jobs_.find(job_id);
  if (live != jobs_.end() && live->second.status.state() == proto::JOB_RUNNING) {
    Job& job = live->second;
    Checkpoint(job);
    job.status.set_state(proto::JOB_CANCELLED);
    job.status.set_finished_unix_ms(UnixMs());
    for (auto& [id, w] : workers_) {
      for (auto it = w.in_flight.begin(); it != w.in_flight.end();) {
        it = it->first == job_id ? w.in_flight.erase(it) : std::next(it);
      }
    }
    job.queue.clear();
    job.outstanding.clear();
    job.in_flight = 0;
    if (absl::Status st = store_->UpdateJob(job.status); !st.ok()) {
      return MakeError(proto::ERROR_INTERNAL, st.message(), rid);
    }
    spdlog::info("job {}: cancelled", job_id);
    PublishJob(job, "state");
    ReleaseJob(job);
  }
  return OnJobStatus(job_id, rid);
}

proto::Envelope Master::Impl::OnListWorkers(std::uint64_t rid) {
  proto::Envelope reply = NewEnvelope(rid);
  reply.mutable_list_workers_reply();  // set even when there are no workers
  for (auto& [id, w] : workers_) {
    *reply.mutable_list_workers_reply()->add_workers() = WorkerInfoOf(w);
  }
  return reply;
}

absl::StatusOr<std::unique_ptr<Master>> Master::Create(MasterOptions options) {
  if (options.state_dir.empty()) return absl::InvalidArgumentError("state_dir: missing");
  if (options.heartbeat_interval_ms <= 0 || options.liveness <= 0 || options.max_batch <= 0) {
    return absl::InvalidArgumentError(
        "heartbeat_interval_ms, liveness and max_batch must be positive");
  }
  if (options.max_open_jobs < 0 || options.max_open_jobs_per_client < 0 ||
      options.max_evaluations_per_job < 0) {
    return absl::InvalidArgumentError(
        "max_open_jobs, max_open_jobs_per_client and max_evaluations_per_job must be >= 0 "
        "(0: no limit)");
  }
  auto impl = std::make_unique<Impl>(std::move(options));
  if (absl::Status st = impl->Init(); !st.ok()) return st;
  return std::unique_ptr<Master>(new Master(std::move(impl)));
}

Master::Master(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Master::~Master() = default;
absl::Status Master::Run(const std::atomic<bool>& stop) { return impl_->Run(stop); }
std::string Master::listen_endpoint() const { return impl_->listen_endpoint; }
std::string Master::status_endpoint() const { return impl_->status_endpoint; }

}  // namespace shepherd::service
