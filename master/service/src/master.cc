// The master's poll loop and the wiring of its parts (docs/service.md "Inside the master"):
// transport (sockets), access policy, worker registry, scheduler, job lifecycle, worker and
// request handlers, message router, status publisher. The loop receives a bounded round of
// messages, dispatches, and runs the timers; everything else is in the parts.
#include "shepherd/service/master.h"

#include <malloc.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <vector>

#include "absl/strings/str_cat.h"
#include "shepherd/common/clock.h"
#include "shepherd/service/job_store.h"
#include "spdlog/spdlog.h"
#include "src/access_policy.h"
#include "src/job_lifecycle.h"
#include "src/message_router.h"
#include "src/numeric_platform_pin.h"
#include "src/peer_log.h"
#include "src/request_handlers.h"
#include "src/scheduler.h"
#include "src/state_dir.h"
#include "src/status_publisher.h"
#include "src/transport.h"
#include "src/worker_handlers.h"
#include "src/worker_registry.h"

namespace shepherd::service {
namespace {

// One poll round handles at most this many messages and this much time before timers,
// heartbeats and dispatch run again. ROUTER fair-queues its peers, so within a round a
// flooding peer gets one turn per turn of every other peer with a message waiting.
constexpr int kMaxMessagesPerRound = 4096;
constexpr std::int64_t kMaxRoundMs = 20;
// The longest the master's poll sleeps: how soon it notices a stop request (signals wake it at
// once).
constexpr std::int64_t kMaxPollMs = 100;
// The master's summary (log lines, the "master" event) comes once a second.
constexpr std::int64_t kBeatMs = 1000;
// How often at most an idle master gives freed heap memory back (malloc_trim walks the heap).
constexpr std::int64_t kTrimMs = 1000;
constexpr std::int64_t kTrimAfterTrafficMs = 10000;

}  // namespace

class Master::Impl {
 public:
  ~Impl();
  explicit Impl(MasterOptions options)
      : options_(std::move(options)),
        publisher_([this](const std::string& topic,
                          const std::string& payload) { transport_.Publish(topic, payload); },
                   clock_),
        workers_(options_.heartbeat_interval_ms, options_.liveness),
        scheduler_(options_.max_batch) {}

  absl::Status Init();
  absl::Status Run(const std::atomic<bool>& stop);
  const std::string& listen_endpoint() const { return transport_.listen_endpoint(); }
  const std::string& status_endpoint() const { return transport_.status_endpoint(); }

 private:
  // Liveness, heartbeats, checkpoints, progress events and the once-a-second summary.
  void Timers(std::int64_t now);
  // How long the poll may sleep before Timers has something to do.
  int MsUntilNextTimer(std::int64_t now) const;
  void Beat();
  // On an idle poll up to kTrimAfterTrafficMs after traffic (a connection storm, a finished
  // job), gives the heap's free pages back to the system (malloc_trim), at most every kTrimMs.
  void GiveMemoryBack(std::int64_t now);

  MasterOptions options_;
  const Clock& clock_ = SystemClock();
  Transport transport_;
  PeerLog peer_log_;
  StatusPublisher publisher_;
  WorkerRegistry workers_;
  Scheduler scheduler_;
  // Built by Init: the directory's lock first, then the store.
  std::unique_ptr<StateDir> state_dir_;
  std::unique_ptr<JobStore> store_;
  std::optional<AccessPolicy> access_;
  std::optional<JobLifecycle> jobs_;
  std::optional<NumericPlatformPin> pin_;
  std::optional<WorkerHandlers> worker_handlers_;
  std::optional<RequestHandlers> requests_;
  std::optional<MessageRouter> router_;
  std::int64_t last_beat_ms_ = 0;
  std::int64_t messages_since_trim_ = 0;
  std::int64_t last_trim_ms_ = 0;
  std::int64_t last_traffic_ms_ = 0;
};

Master::Impl::~Impl() {
  // The parts that hold the store go first; a closed store has merged its write-ahead log, so
  // the directory is marked as cleanly stopped only then (an unclean stop leaves the mark).
  router_.reset();
  requests_.reset();
  worker_handlers_.reset();
  pin_.reset();
  jobs_.reset();
  access_.reset();
  const bool opened = store_ != nullptr;
  store_.reset();
  if (opened && state_dir_) state_dir_->MarkCleanStop();
}

absl::Status Master::Impl::Init() {
  // The lock first: a second master on the directory must not touch the store.
  auto state_dir = StateDir::Claim(options_.state_dir, options_.accept_empty_state);
  if (!state_dir.ok()) return state_dir.status();
  state_dir_ = std::move(*state_dir);
  auto store = JobStore::Open(state_dir_->db_path());
  if (!store.ok()) return store.status();
  store_ = std::move(*store);
  if (absl::Status st = state_dir_->StoreOpened(*store_); !st.ok()) return st;
  if (absl::Status st = transport_.Open(options_.listen_endpoint, options_.status_endpoint,
                                        options_.curve, clock_);
      !st.ok()) {
    return st;
  }
  {
    // So that scripts and tests started with port * find the ports.
    std::ofstream out(std::filesystem::path(options_.state_dir) / "master.endpoints");
    out << listen_endpoint() << '\n' << status_endpoint() << '\n';
  }
  access_.emplace(options_, *store_, peer_log_);
  jobs_.emplace(options_, *store_, clock_, publisher_, workers_,
                [this] { state_dir_->JobStored(); });
  pin_.emplace(*store_);
  worker_handlers_.emplace(options_, clock_, transport_, workers_, *jobs_, scheduler_,
                           publisher_, *pin_);
  jobs_->OnJobStopped([this](std::uint64_t job_id, const std::vector<std::string>& holders) {
    worker_handlers_->CancelEvaluations(job_id, holders);
  });
  requests_.emplace(options_, clock_, *store_, *jobs_, workers_, *worker_handlers_, *access_,
                    transport_);
  router_.emplace(clock_, transport_, peer_log_, *access_, workers_, *worker_handlers_,
                  *requests_);
  if (absl::Status st = jobs_->Restore(); !st.ok()) return st;
  return pin_->Restore(jobs_->OpenJobs("").first);
}

absl::Status Master::Impl::Run(const std::atomic<bool>& stop) {
  spdlog::info("master: listening on {}, status on {}, state in {}", listen_endpoint(),
               status_endpoint(), options_.state_dir);
  std::vector<zmq::message_t> parts;
  while (!stop.load() && jobs_->fatal().ok()) {
    // Sleep until the next timer is due, not on a fixed tick: an idle master (or one between
    // result batches) wakes a few times a second instead of 20.
    absl::StatusOr<bool> readable = transport_.Wait(MsUntilNextTimer(clock_.NowMillis()));
    if (!readable.ok()) return readable.status();
    if (*readable) {
      // Drain what has arrived (bounded, so timers still run under load).
      const std::int64_t round_start = clock_.NowMillis();
      for (int n = 0; n < kMaxMessagesPerRound; ++n) {
        if (n > 0 && n % 64 == 0 && clock_.NowMillis() - round_start >= kMaxRoundMs) break;
        if (!transport_.Receive(parts)) break;
        ++messages_since_trim_;
        router_->Handle(parts);
        if (!jobs_->fatal().ok()) break;
      }
      worker_handlers_->Dispatch();
      worker_handlers_->FlushAcks();
    } else {
      GiveMemoryBack(clock_.NowMillis());
    }
    Timers(clock_.NowMillis());
  }
  jobs_->CheckpointRunning();
  const absl::Status& fatal = jobs_->fatal();
  spdlog::info("master: stopped{}", fatal.ok() ? "" : absl::StrCat(": ", fatal.message()));
  return fatal;
}

void Master::Impl::GiveMemoryBack(std::int64_t now) {
  // libzmq's I/O threads free a closed connection's buffers some time after its last message,
  // so the trims go on for a while after the traffic.
  if (messages_since_trim_ > 0) last_traffic_ms_ = now;
  messages_since_trim_ = 0;
  if (now - last_traffic_ms_ > kTrimAfterTrafficMs || now - last_trim_ms_ < kTrimMs) return;
  last_trim_ms_ = now;
  malloc_trim(0);
}

int Master::Impl::MsUntilNextTimer(std::int64_t now) const {
  // At most kMaxPollMs, so that a stop request is seen soon; at least 1.
  std::int64_t due = workers_.NextDue(now + kMaxPollMs);
  due = jobs_->NextDue(due);
  due = std::min(due, last_beat_ms_ + kBeatMs);
  return static_cast<int>(std::clamp<std::int64_t>(due - now, 1, kMaxPollMs));
}

void Master::Impl::Timers(std::int64_t now) {
  if (worker_handlers_->RemoveSilent(now)) worker_handlers_->Dispatch();
  worker_handlers_->SendHeartbeats(now);
  jobs_->Timers(now);
  if (now - last_beat_ms_ >= kBeatMs) {
    last_beat_ms_ = now;
    Beat();
  }
}

void Master::Impl::Beat() {
  // Summaries, not a line per event: a flooding client must not flood the log too.
  if (const std::int64_t refused = access_->TakeRefusedSubmits(); refused > 0) {
    spdlog::warn("master: refused {} submits over a job limit in the last second", refused);
  }
  if (const std::int64_t suppressed = peer_log_.EndSecond(); suppressed > 0) {
    spdlog::warn("master: {} more bad messages in the last second (not logged one by one)",
                 suppressed);
  }
  if (const std::int64_t dropped = transport_.TakeDroppedReplies(); dropped > 0) {
    spdlog::warn("master: dropped {} messages to peers that do not read them or are gone",
                 dropped);
  }
  publisher_.Master(static_cast<int>(workers_.size()), jobs_->RunningJobs(), listen_endpoint());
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
std::string Master::listen_endpoint() const { return impl_->listen_endpoint(); }
std::string Master::status_endpoint() const { return impl_->status_endpoint(); }

}  // namespace shepherd::service
