#include "shepherd/worker/testing/emulator.h"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <vector>

#include "absl/strings/str_cat.h"
#include "shepherd/wire/wire.h"
#include "shepherd/worker/result_hold.h"
#include "shepherd/worker/synthetic.h"
#include "shepherd/worker/worker.h"
#include "spdlog/spdlog.h"
#include "zmq.hpp"

namespace shepherd::worker::testing {
namespace {

std::int64_t NowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

// An evaluation a node holds, its zero-cost outcome computed when it arrived.
struct Queued {
  std::uint64_t job_id = 0, evaluation_id = 0, seed = 0;
  eval::EvaluationOutcome outcome;
  std::int64_t arrival_ns = 0;
  std::uint64_t session = 0;
};

// An evaluation on an emulated core, until end_ns.
struct Running {
  std::int64_t end_ns = 0, start_ns = 0;
  int node = 0;
  Queued item;
};
// A min-heap on end_ns (std::push_heap keeps the largest first: compare the other way).
bool EndsLater(const Running& a, const Running& b) { return a.end_ns > b.end_ns; }

struct Node {
  std::string id;
  std::unique_ptr<zmq::socket_t> socket;
  std::deque<Queued> queue;   // arrived, not started
  int idle = 0;               // cores without an evaluation
  std::vector<proto::EvaluationResult> done;
  int done_this_session = 0;  // of `done`: results that free a slot of the current session
  std::int64_t first_done_ms = 0;
  int freed_slots = 0;        // by cancelled evaluations, to ask for again
  std::set<std::uint64_t> cancelled_jobs;
  std::uint64_t session = 0;  // one a hello
  std::int64_t last_sent_ns = 0, last_recv_ns = 0, last_hello_ns = 0;
  std::vector<std::int64_t> unanswered_sends;  // result messages since the last batch
};

double Percentile(std::vector<double>& v, double q) {
  if (v.empty()) return 0;
  const std::size_t k =
      std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size())));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

}  // namespace

class Emulator::Impl {
 public:
  Impl(Emulator* owner, const EmulatorOptions& o)
      : owner_(owner), o_(o), evaluation_ns_(std::llround(o.evaluation_ms * 1e6)),
        capacity_(o.threads * o.prefetch),
        linger_ms_(EffectiveLingerMs(o.result_linger_ms, o.threads, o.evaluation_ms)),
        interval_ms_(o.heartbeat_interval_ms),
        liveness_(o.liveness) {}

  absl::Status Run(const std::atomic<bool>& stop);
  EmulatorStats Stats() const {
    std::lock_guard<std::mutex> lock(stats_mu_);
    return stats_;
  }

 private:
  absl::Status Connect();
  void SendHello(Node& n, std::int64_t now);
  void Send(Node& n, const proto::Envelope& e, std::int64_t now);
  absl::Status Handle(int index, std::string_view frame, std::int64_t now);
  void QueueBatch(int index, const proto::EvaluationBatch& batch, std::int64_t now);
  void Start(int index, std::int64_t at);
  // The zero-cost cost of `controller` on `instance` (cached by job and candidate).
  const SyntheticCost& CostOf(std::uint64_t job, std::uint64_t candidate,
                              const std::string& controller, const std::string& instance);
  void FinishDue(std::int64_t now);
  // Sends what the node must send now; returns the ms its held results may still wait (-1:
  // none held).
  std::int64_t Flush(Node& n, std::int64_t now, bool force);
  void StartWindow(std::int64_t now);
  void EndWindow(std::int64_t now);

  Emulator* owner_;
  EmulatorOptions o_;
  const std::int64_t evaluation_ns_;
  const int capacity_;
  const int linger_ms_;  // the worker's, for evaluations of evaluation_ms
  int interval_ms_;
  int liveness_;
  zmq::context_t context_{1};
  std::vector<Node> nodes_;
  std::vector<Running> running_;  // a heap: EndsLater
  struct CachedCost {
    std::string controller, instance;
    std::optional<SyntheticCost> cost;
  };
  static constexpr std::size_t kMaxCachedCosts = 16384;  // at most ~64 MB of EvoCMY genomes
  std::map<std::pair<std::uint64_t, std::uint64_t>, CachedCost> costs_;  // by (job, candidate)
  absl::Status fatal_;

  // The measurement window.
  bool in_window_ = false;
  std::int64_t window_start_ns_ = 0;
  std::int64_t evaluations_ = 0, messages_in_ = 0, messages_out_ = 0;
  double busy_ns_ = 0;
  std::vector<double> gaps_ms_, late_ms_;
  mutable std::mutex stats_mu_;
  EmulatorStats stats_;
};

void Emulator::Impl::Send(Node& n, const proto::Envelope& e, std::int64_t now) {
  const std::string payload = wire::Encode(e);
  try {
    n.socket->send(zmq::buffer(payload), zmq::send_flags::dontwait);
  } catch (const zmq::error_t& err) {
    spdlog::debug("emulator {}: send failed: {}", n.id, err.what());
  }
  n.last_sent_ns = now;
  if (in_window_) ++messages_out_;
}

void Emulator::Impl::SendHello(Node& n, std::int64_t now) {
  // A new session: the master dispatches what was queued again; running evaluations finish
  // and are reported, but free no slot of the new session.
  n.queue.clear();
  n.freed_slots = 0;
  n.done_this_session = 0;
  ++n.session;
  proto::Envelope hello = wire::NewEnvelope();
  proto::Hello* h = hello.mutable_hello();
  h->set_worker_id(n.id);
  h->set_threads(o_.threads);
  h->set_slots(capacity_);
  char host[256] = {0};
  gethostname(host, sizeof(host) - 1);
  h->set_hostname(host);
  h->set_zero_cost(true);
  h->set_numeric_platform(o_.numeric_platform);
  h->set_repeated_controllers(true);
  Send(n, hello, now);
  n.last_hello_ns = now;
}

absl::Status Emulator::Impl::Connect() {
  const std::string prefix =
      o_.id_prefix.empty() ? absl::StrCat("emulator:", getpid()) : o_.id_prefix;
  context_.set(zmq::ctxopt::max_sockets, o_.nodes + 64);
  nodes_.resize(static_cast<std::size_t>(o_.nodes));
  const std::int64_t now = NowNs();
  try {
    for (int i = 0; i < o_.nodes; ++i) {
      Node& n = nodes_[static_cast<std::size_t>(i)];
      n.id = absl::StrCat(prefix, "-", i);
      n.idle = o_.threads;
      n.socket = std::make_unique<zmq::socket_t>(context_, zmq::socket_type::dealer);
      n.socket->set(zmq::sockopt::linger, 0);
      n.socket->set(zmq::sockopt::maxmsgsize, wire::kHardMaxMessageBytes);
      n.socket->set(zmq::sockopt::sndhwm, 100000);
      n.socket->set(zmq::sockopt::rcvhwm, 100000);
      n.socket->connect(o_.master_endpoint);
      n.last_recv_ns = now;
      SendHello(n, now);
    }
  } catch (const zmq::error_t& e) {
    if (e.num() == EMFILE) {
      return absl::ResourceExhaustedError(absl::StrCat(
          "cannot open ", o_.nodes, " node connections: ", e.what(),
          " (lower --nodes or raise the open-files limit, ulimit -n)"));
    }
    return absl::InvalidArgumentError(absl::StrCat("cannot connect to ", o_.master_endpoint,
                                                   ": ", e.what()));
  }
  return absl::OkStatus();
}

void Emulator::Impl::Start(int index, std::int64_t at) {
  Node& n = nodes_[static_cast<std::size_t>(index)];
  Running r;
  r.item = n.queue.front();
  n.queue.pop_front();
  --n.idle;
  r.start_ns = at;
  r.end_ns = at + evaluation_ns_;
  r.node = index;
  running_.push_back(r);
  std::push_heap(running_.begin(), running_.end(), EndsLater);
}

const SyntheticCost& Emulator::Impl::CostOf(std::uint64_t job, std::uint64_t candidate,
                                            const std::string& controller,
                                            const std::string& instance) {
  // A candidate's evaluations are spread over batches and nodes; its text is hashed once and
  // compared (not hashed) after that: the cost is reused only for the very same text.
  if (costs_.size() > kMaxCachedCosts) costs_.clear();
  auto [it, added] = costs_.try_emplace({job, candidate});
  CachedCost& c = it->second;
  if (added || c.controller != controller || c.instance != instance) {
    c.controller = controller;
    c.instance = instance;
    c.cost.emplace(controller, instance);
  }
  return *c.cost;
}

void Emulator::Impl::QueueBatch(int index, const proto::EvaluationBatch& batch,
                                std::int64_t now) {
  Node& n = nodes_[static_cast<std::size_t>(index)];
  if (n.cancelled_jobs.count(batch.job_id())) return;
  // The zero-cost worker's outcome of each evaluation, on the controller the worker sees after
  // wire::RestoreControllers: a left-out one is the previous evaluation's (a batch whose first
  // evaluation leaves it out is refused by RestoreControllers and evaluated as sent). The text
  // is read once for a run of evaluations of one controller on one instance (a candidate's
  // seeds), without copying it into each.
  const bool restore =
      batch.evaluations_size() == 0 || !batch.evaluations(0).same_controller();
  const std::string* controller = nullptr;
  for (const proto::Evaluation& ev : batch.evaluations()) {
    if (!(restore && ev.same_controller()) || controller == nullptr) controller = &ev.controller();
    const SyntheticCost& cost = CostOf(batch.job_id(), ev.candidate(), *controller, ev.instance());
    n.queue.push_back(
        {batch.job_id(), ev.evaluation_id(), ev.seed(), cost.At(ev.seed()), now, n.session});
  }
  while (n.idle > 0 && !n.queue.empty()) Start(index, now);
}

absl::Status Emulator::Impl::Handle(int index, std::string_view frame, std::int64_t now) {
  Node& n = nodes_[static_cast<std::size_t>(index)];
  n.last_recv_ns = now;
  if (in_window_) ++messages_in_;
  proto::ErrorCode code;
  absl::StatusOr<proto::Envelope> e = wire::Decode(frame, &code);
  if (!e.ok()) {
    spdlog::warn("emulator {}: dropped a frame from the master: {}", n.id, std::string(e.status().message()));
    return absl::OkStatus();
  }
  switch (e->body_case()) {
    case proto::Envelope::kWelcome:
      if (e->welcome().heartbeat_interval_ms() > 0) {
        interval_ms_ = e->welcome().heartbeat_interval_ms();
      }
      if (e->welcome().liveness() > 0) liveness_ = e->welcome().liveness();
      return absl::OkStatus();
    case proto::Envelope::kEvaluationBatch: {
      if (in_window_) {
        for (std::int64_t t : n.unanswered_sends) {
          gaps_ms_.push_back(static_cast<double>(now - t) / 1e6);
        }
      }
      n.unanswered_sends.clear();
      QueueBatch(index, e->evaluation_batch(), now);
      return absl::OkStatus();
    }
    case proto::Envelope::kCancelEvaluations: {
      const std::uint64_t job = e->cancel_evaluations().job_id();
      n.cancelled_jobs.insert(job);
      const auto before = n.queue.size();
      n.queue.erase(std::remove_if(n.queue.begin(), n.queue.end(),
                                   [&](const Queued& q) { return q.job_id == job; }),
                    n.queue.end());
      n.freed_slots += static_cast<int>(before - n.queue.size());
      return absl::OkStatus();
    }
    case proto::Envelope::kError:
      if (e->error().code() == proto::ERROR_UNKNOWN_WORKER) {
        if (now - n.last_hello_ns > 200'000'000) SendHello(n, now);
        return absl::OkStatus();
      }
      if (e->error().code() == proto::ERROR_PERMISSION_DENIED ||
          e->error().code() == proto::ERROR_INCOMPATIBLE) {
        return absl::FailedPreconditionError(absl::StrCat(
            "the master at ", o_.master_endpoint, " refuses ", n.id, ": ", e->error().message()));
      }
      spdlog::warn("emulator {}: master reports {}: {}", n.id,
                   proto::ErrorCode_Name(e->error().code()), e->error().message());
      return absl::OkStatus();
    default:  // heartbeats, acknowledgements (no result is ever sent again)
      return absl::OkStatus();
  }
}

void Emulator::Impl::FinishDue(std::int64_t now) {
  while (!running_.empty() && running_.front().end_ns <= now) {
    std::pop_heap(running_.begin(), running_.end(), EndsLater);
    const Running r = running_.back();
    running_.pop_back();
    Node& n = nodes_[static_cast<std::size_t>(r.node)];
    if (in_window_) {
      late_ms_.push_back(static_cast<double>(now - r.end_ns) / 1e6);
      ++evaluations_;
      busy_ns_ += static_cast<double>(r.end_ns - std::max(r.start_ns, window_start_ns_));
    }
    if (n.cancelled_jobs.count(r.item.job_id)) {
      if (r.item.session == n.session) ++n.freed_slots;
    } else {
      if (n.done.empty()) n.first_done_ms = r.end_ns / 1'000'000;
      n.done.push_back(ResultOf(r.item.job_id, r.item.evaluation_id, r.item.seed, r.item.outcome,
                                static_cast<double>(evaluation_ns_) / 1e9));
      if (r.item.session == n.session) ++n.done_this_session;
    }
    ++n.idle;
    if (!n.queue.empty()) Start(r.node, std::max(r.end_ns, n.queue.front().arrival_ns));
  }
}

std::int64_t Emulator::Impl::Flush(Node& n, std::int64_t now, bool force) {
  const std::int64_t wait =
      ResultsMayWaitMs(force, n.done.size(), n.queue.size(), o_.threads, capacity_,
                       n.first_done_ms, linger_ms_, now / 1'000'000);
  if (wait == 0) {
    proto::Envelope e = wire::NewEnvelope();
    proto::ResultBatch* b = e.mutable_result_batch();
    for (proto::EvaluationResult& r : n.done) *b->add_results() = std::move(r);
    b->set_slots(n.done_this_session);
    owner_->evaluations_sent_.fetch_add(static_cast<std::int64_t>(n.done.size()));
    n.done.clear();
    n.done_this_session = 0;
    Send(n, e, now);
    if (b->slots() > 0) n.unanswered_sends.push_back(now);
  }
  if (n.freed_slots > 0) {
    proto::Envelope e = wire::NewEnvelope();
    e.mutable_work_request()->set_slots(n.freed_slots);
    n.freed_slots = 0;
    Send(n, e, now);
  }
  if (now - n.last_sent_ns >= static_cast<std::int64_t>(interval_ms_) * 1'000'000) {
    proto::Envelope beat = wire::NewEnvelope();
    beat.mutable_heartbeat();
    Send(n, beat, now);
  }
  return wait > 0 ? wait : -1;
}

void Emulator::Impl::StartWindow(std::int64_t now) {
  in_window_ = true;
  window_start_ns_ = now;
  evaluations_ = messages_in_ = messages_out_ = 0;
  busy_ns_ = 0;
  gaps_ms_.clear();
  late_ms_.clear();
  for (Node& n : nodes_) n.unanswered_sends.clear();
}

void Emulator::Impl::EndWindow(std::int64_t now) {
  if (!in_window_) return;
  in_window_ = false;
  EmulatorStats s;
  s.window_seconds = static_cast<double>(now - window_start_ns_) / 1e9;
  s.cores = static_cast<std::int64_t>(o_.nodes) * o_.threads;
  s.evaluations = evaluations_;
  double busy = busy_ns_;
  for (const Running& r : running_) {  // the part of running evaluations within the window
    const std::int64_t from = std::max(r.start_ns, window_start_ns_);
    if (from < now) busy += static_cast<double>(now - from);
  }
  s.busy_core_seconds = busy / 1e9;
  s.messages_in = messages_in_;
  s.messages_out = messages_out_;
  s.gaps = static_cast<std::int64_t>(gaps_ms_.size());
  s.gap_median_ms = Percentile(gaps_ms_, 0.5);
  s.gap_p99_ms = Percentile(gaps_ms_, 0.99);
  s.late_median_ms = Percentile(late_ms_, 0.5);
  s.late_p99_ms = Percentile(late_ms_, 0.99);
  {
    std::lock_guard<std::mutex> lock(stats_mu_);
    stats_ = s;
  }
  if (o_.stats_file.empty()) return;
  const std::string tmp = o_.stats_file + ".tmp";
  {
    std::ofstream out(tmp);
    out << "window_seconds " << s.window_seconds << "\ncores " << s.cores << "\nevaluations "
        << s.evaluations << "\nbusy_core_seconds " << s.busy_core_seconds << "\nmessages_in "
        << s.messages_in << "\nmessages_out " << s.messages_out << "\ngaps " << s.gaps
        << "\ngap_median_ms " << s.gap_median_ms << "\ngap_p99_ms " << s.gap_p99_ms
        << "\nlate_median_ms " << s.late_median_ms << "\nlate_p99_ms " << s.late_p99_ms << "\n";
  }
  std::error_code ec;
  std::filesystem::rename(tmp, o_.stats_file, ec);
  if (ec) spdlog::warn("emulator: cannot write {}: {}", o_.stats_file, ec.message());
}

absl::Status Emulator::Impl::Run(const std::atomic<bool>& stop) {
  if (absl::Status st = Connect(); !st.ok()) return st;
  std::vector<zmq::pollitem_t> items(nodes_.size());
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    items[i] = {nodes_[i].socket->handle(), 0, ZMQ_POLLIN, 0};
  }
  std::int64_t linger_wait_ms = -1;  // the soonest held results must go
  while (!stop.load() && fatal_.ok()) {
    // Sleep until the next evaluation ends (rounded up to the poll's milliseconds: a result
    // is sent up to 1 ms late, the cores' clock is not) or held results must go.
    std::int64_t timeout_ms = 50;
    const std::int64_t before = NowNs();
    if (!running_.empty()) {
      timeout_ms = std::min<std::int64_t>(
          timeout_ms, std::max<std::int64_t>(0, (running_.front().end_ns - before + 999'999) /
                                                    1'000'000));
    }
    if (linger_wait_ms >= 0) timeout_ms = std::min(timeout_ms, linger_wait_ms);
    try {
      zmq::poll(items.data(), items.size(), std::chrono::milliseconds(timeout_ms));
    } catch (const zmq::error_t& e) {
      if (e.num() != EINTR) return absl::InternalError(absl::StrCat("poll: ", e.what()));
    }
    std::int64_t now = NowNs();
    if (owner_->start_window_.exchange(false)) StartWindow(now);
    for (std::size_t i = 0; i < nodes_.size() && fatal_.ok(); ++i) {
      if (!(items[i].revents & ZMQ_POLLIN)) continue;
      for (int m = 0; m < 256 && fatal_.ok(); ++m) {
        zmq::message_t frame;
        zmq::recv_result_t got;
        try {
          got = nodes_[i].socket->recv(frame, zmq::recv_flags::dontwait);
        } catch (const zmq::error_t&) {
          break;
        }
        if (!got) break;
        fatal_ = Handle(static_cast<int>(i), frame.to_string_view(), now);
      }
    }
    now = NowNs();
    FinishDue(now);
    linger_wait_ms = -1;
    for (Node& n : nodes_) {
      const std::int64_t wait = Flush(n, now, false);
      if (wait >= 0 && (linger_wait_ms < 0 || wait < linger_wait_ms)) linger_wait_ms = wait;
      const std::int64_t silent_ms = (now - n.last_recv_ns) / 1'000'000;
      if (silent_ms > static_cast<std::int64_t>(interval_ms_) * liveness_) {
        fatal_ = absl::UnavailableError(absl::StrCat("no word from the master at ",
                                                     o_.master_endpoint, " for ", silent_ms,
                                                     " ms (", n.id, ")"));
      }
    }
    if (owner_->end_window_.exchange(false)) EndWindow(now);
  }
  const std::int64_t now = NowNs();
  for (Node& n : nodes_) {
    Flush(n, now, /*force=*/true);  // finished work is not thrown away
    proto::Envelope bye = wire::NewEnvelope();
    bye.mutable_goodbye();
    Send(n, bye, now);
    n.socket->set(zmq::sockopt::linger, 200);
    n.socket.reset();
  }
  return fatal_;
}

Emulator::Emulator(EmulatorOptions options)
    : options_(std::move(options)), impl_(std::make_unique<Impl>(this, options_)) {}
Emulator::~Emulator() = default;

absl::Status Emulator::Run(const std::atomic<bool>& stop) {
  const EmulatorOptions& o = options_;
  if (o.nodes < 1 || o.nodes > 65536 || o.threads < 1 || o.threads > kMaxThreads ||
      o.prefetch < 1 || o.prefetch > kMaxPrefetch) {
    return absl::InvalidArgumentError(absl::StrCat(
        "nodes must be in [1, 65536], threads in [1, ", kMaxThreads, "] and prefetch in [1, ",
        kMaxPrefetch, "], got ", o.nodes, ", ", o.threads, " and ", o.prefetch));
  }
  if (!std::isfinite(o.evaluation_ms) || o.evaluation_ms <= 0 || o.evaluation_ms > 3.6e6) {
    return absl::InvalidArgumentError(absl::StrCat(
        "the evaluation time must be in (0, 3 600 000] ms, got ", o.evaluation_ms));
  }
  if (o.result_linger_ms < 0 || o.heartbeat_interval_ms <= 0 || o.liveness <= 0) {
    return absl::InvalidArgumentError(
        "the result linger must not be negative, the heartbeat interval and liveness positive");
  }
  return impl_->Run(stop);
}

EmulatorStats Emulator::last_stats() const { return impl_->Stats(); }

}  // namespace shepherd::worker::testing
