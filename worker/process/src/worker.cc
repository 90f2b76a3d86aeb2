#include "shepherd/worker/worker.h"

#include <unistd.h>

#include <chrono>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <system_error>
#include <thread>
#include <vector>

#include "absl/strings/str_cat.h"
#include "evaluation_queue.h"
#include "shepherd/common/clock.h"
#include "shepherd/common/rng.h"
#include "shepherd/wire/wire.h"
#include "shepherd/worker/result_hold.h"
#include "shepherd/worker/synthetic.h"
#include "spdlog/spdlog.h"
#include "zmq.hpp"
#include "zmq_addon.hpp"

namespace shepherd::worker {
namespace {

using wire::Decode;
using wire::Encode;
using wire::NewEnvelope;
using Key = std::pair<std::uint64_t, std::uint64_t>;  // (job, evaluation)
// The worker's evaluator: eval::Evaluate's outcome, or Cancelled once `stop` is true.
using StoppableFn = std::function<absl::StatusOr<eval::EvaluationOutcome>(
    const proto::Evaluation&, const BatchSettings&, const std::atomic<bool>*)>;

std::int64_t NowMs() { return SystemClock().NowMillis(); }

std::string DefaultWorkerId() {
  char host[256] = {0};
  gethostname(host, sizeof(host) - 1);
  // The random part tells two processes with a recycled pid apart; it is not a seed.
  const auto t = static_cast<std::uint64_t>(
      std::chrono::steady_clock::now().time_since_epoch().count());
  return absl::StrCat(host, ":", getpid(), ":", MixBits(t) % 100000);
}

}  // namespace

proto::EvaluationResult ResultOf(std::uint64_t job_id, std::uint64_t evaluation_id,
                                 std::uint64_t seed,
                                 const absl::StatusOr<eval::EvaluationOutcome>& out,
                                 double measured_wall_seconds) {
  proto::EvaluationResult r;
  r.set_job_id(job_id);
  r.set_evaluation_id(evaluation_id);
  r.set_seed(seed);
  if (out.ok()) {
    r.set_cost(out->cost);
    r.set_score(out->score);
    r.set_wall_seconds(out->wall_seconds > 0 ? out->wall_seconds : measured_wall_seconds);
  } else {
    r.set_error(std::string(out.status().message()));
    r.set_wall_seconds(measured_wall_seconds);
  }
  return r;
}

EvaluateFn ZeroCostEvaluator() {
  return [](const proto::Evaluation& e,
            const BatchSettings&) -> absl::StatusOr<eval::EvaluationOutcome> {
    return SyntheticEvaluate(e.controller(), e.instance(), e.seed());
  };
}

class Worker::Impl {
 public:
  Impl(Worker* owner, const WorkerOptions& options)
      : owner_(owner), options_(options), queue_(options.threads, options.threads * options.prefetch) {
    if (options_.evaluate || options_.zero_cost) {
      EvaluateFn plain = options_.evaluate ? options_.evaluate : ZeroCostEvaluator();
      evaluate_ = [plain](const proto::Evaluation& e, const BatchSettings& s,
                          const std::atomic<bool>*) { return plain(e, s); };
    } else {
      evaluate_ = Simulate;
    }
    worker_id_ = options_.worker_id.empty() ? DefaultWorkerId() : options_.worker_id;
    capacity_ = options_.threads * options_.prefetch;
    // Each evaluation thread has a socket; libzmq's default limit is 1023 a context.
    context_.set(zmq::ctxopt::max_sockets, options_.threads + 64);
    interval_ms_ = options_.heartbeat_interval_ms;
    liveness_ = options_.liveness;
  }

  absl::Status Run(const std::atomic<bool>& stop);

 private:
  // Runs queued evaluations until stopping_; `notify` wakes the loop (PUSH to wakeup_).
  void EvaluationThread(zmq::socket_t notify);
  // The wakeup socket and the evaluation threads. Error: a resource limit, in one line.
  absl::Status Start();
  // Error: the master's address or the CURVE keys are unusable (one line).
  absl::Status Connect();
  void SendHello();
  void Send(const proto::Envelope& e);
  void HandleMessage(proto::Envelope& e, std::int64_t now);  // e's batch is completed in place
  void QueueBatch(const proto::EvaluationBatch& batch);
  // The master's CancelEvaluations: stops the job's running evaluations, drops its queued ones.
  void CancelJob(std::uint64_t job_id);
  // Asks the master for the slots stopped or dropped evaluations left free.
  void SendFreedSlots();
  // Sends the finished results if it is time (see WorkerOptions::result_linger_ms); returns
  // the milliseconds until held results must go (-1: none held).
  int SendFinished(bool force);
  void SendResults(std::vector<proto::EvaluationResult> results, int slots);
  // The result, or nullopt when the evaluation was stopped (`stop` turned true).
  std::optional<proto::EvaluationResult> RunOne(std::uint64_t job_id,
                                                const proto::Evaluation& ev,
                                                const BatchSettings& sim,
                                                const std::atomic<bool>* stop);

  Worker* owner_;
  WorkerOptions options_;
  StoppableFn evaluate_;
  std::string worker_id_;
  int capacity_ = 1;
  int interval_ms_ = 1000;
  absl::Status fatal_;  // the master refused this worker for good (its key's role): stop
  int liveness_ = 3;

  zmq::context_t context_{1};
  std::unique_ptr<zmq::socket_t> socket_;
  std::unique_ptr<shepherd::HandshakeWatch> watch_;  // of socket_: why the master is silent
  std::unique_ptr<zmq::socket_t> wakeup_;  // PULL: evaluation threads say "results ready"
  std::string wakeup_endpoint_;
  std::int64_t last_recv_ms_ = 0;
  std::int64_t last_sent_ms_ = 0;
  std::int64_t last_hello_ms_ = 0;
  bool connected_ = false;

  EvaluationQueue queue_;  // shared with the evaluation threads
  std::vector<std::thread> threads_;

  std::map<Key, proto::EvaluationResult> unacked_;
  // The evaluations' mean wall time, for the linger (result_hold.h).
  double mean_evaluation_ms_ = 0;
  std::int64_t evaluations_timed_ = 0;
};

std::optional<proto::EvaluationResult> Worker::Impl::RunOne(std::uint64_t job_id,
                                                            const proto::Evaluation& ev,
                                                            const BatchSettings& sim,
                                                            const std::atomic<bool>* stop) {
  const auto start = std::chrono::steady_clock::now();
  absl::StatusOr<eval::EvaluationOutcome> out = evaluate_(ev, sim, stop);
  if (!out.ok() && out.status().code() == absl::StatusCode::kCancelled && stop != nullptr &&
      stop->load()) {
    return std::nullopt;  // stopped: the master has forgotten the job, or the worker stops
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  owner_->evaluations_run_.fetch_add(1);
  return ResultOf(job_id, ev.evaluation_id(), ev.seed(), out, wall);
}

void Worker::Impl::EvaluationThread(zmq::socket_t notify) {
  auto wake_loop = [&notify] {
    try {
      notify.send(zmq::message_t(), zmq::send_flags::dontwait);
    } catch (const zmq::error_t&) {
    }
  };
  for (;;) {
    bool flush_now = false;
    std::optional<EvaluationQueue::Item> item = queue_.Take(&flush_now);
    if (!item) return;  // the worker stops
    if (flush_now) wake_loop();
    std::optional<proto::EvaluationResult> r =
        RunOne(item->job_id, item->evaluation, *item->simulation, item->stop.get());
    if (queue_.Finish(*item, std::move(r), NowMs())) wake_loop();
  }
}

void Worker::Impl::Send(const proto::Envelope& e) {
  if (!socket_) return;
  std::string payload = Encode(e);
  try {
    socket_->send(zmq::buffer(payload), zmq::send_flags::dontwait);
  } catch (const zmq::error_t& err) {
    spdlog::debug("worker: send failed: {}", err.what());
  }
  last_sent_ms_ = NowMs();
}

void Worker::Impl::SendHello() {
  // A new session: evaluations queued for the previous one will be dispatched again by the
  // master, so they are dropped here (the running ones finish and are reported).
  queue_.NewSession();
  proto::Envelope hello = NewEnvelope();
  proto::Hello* h = hello.mutable_hello();
  h->set_worker_id(worker_id_);
  h->set_threads(options_.threads);
  h->set_slots(capacity_);
  char host[256] = {0};
  gethostname(host, sizeof(host) - 1);
  h->set_hostname(host);
  h->set_zero_cost(options_.zero_cost);
  h->set_numeric_platform(options_.numeric_platform);
  h->set_repeated_controllers(true);
  Send(hello);
  last_hello_ms_ = NowMs();
  if (!unacked_.empty()) {
    std::vector<proto::EvaluationResult> again;
    for (auto& [key, r] : unacked_) again.push_back(r);
    spdlog::info("worker: sending {} unacknowledged results again", again.size());
    SendResults(std::move(again), 0);
  }
}

absl::Status Worker::Impl::Start() {
  try {
    wakeup_endpoint_ =
        absl::StrCat("inproc://shepherd-worker-", reinterpret_cast<std::uintptr_t>(this));
    wakeup_ = std::make_unique<zmq::socket_t>(context_, zmq::socket_type::pull);
    wakeup_->set(zmq::sockopt::linger, 0);
    wakeup_->bind(wakeup_endpoint_);
    if (options_.zero_cost) return absl::OkStatus();
    for (int i = 0; i < options_.threads; ++i) {
      zmq::socket_t notify(context_, zmq::socket_type::push);
      notify.set(zmq::sockopt::linger, 0);
      notify.connect(wakeup_endpoint_);
      threads_.emplace_back(
          [this, n = std::move(notify)]() mutable { EvaluationThread(std::move(n)); });
    }
  } catch (const zmq::error_t& e) {
    return absl::ResourceExhaustedError(absl::StrCat(
        "cannot start ", options_.threads, " evaluation threads: ", e.what(),
        " (lower --threads or raise the open-files limit, ulimit -n)"));
  } catch (const std::system_error& e) {
    return absl::ResourceExhaustedError(absl::StrCat(
        "cannot start ", options_.threads, " evaluation threads: ", e.what(),
        " (lower --threads)"));
  }
  return absl::OkStatus();
}

absl::Status Worker::Impl::Connect() {
  try {
    socket_ = std::make_unique<zmq::socket_t>(context_, zmq::socket_type::dealer);
    socket_->set(zmq::sockopt::linger, 0);
    socket_->set(zmq::sockopt::maxmsgsize, wire::kHardMaxMessageBytes);
    socket_->set(zmq::sockopt::sndhwm, 100000);
    socket_->set(zmq::sockopt::rcvhwm, 100000);
    if (absl::Status st = shepherd::ApplyCurveClient(socket_->handle(), options_.curve);
        !st.ok()) {
      socket_.reset();
      return st;
    }
    watch_.reset();
    watch_ = std::make_unique<shepherd::HandshakeWatch>(context_.handle(), socket_->handle(),
                                                       options_.curve.enabled());
    socket_->connect(options_.master_endpoint);
  } catch (const zmq::error_t& e) {
    socket_.reset();
    return absl::InvalidArgumentError(absl::StrCat(
        "cannot connect to ", options_.master_endpoint, ": ", e.what(),
        e.num() == EINVAL ? " (expected tcp://HOST:PORT)" : ""));
  }
  owner_->connections_.fetch_add(1);
  last_recv_ms_ = NowMs();
  connected_ = false;
  SendHello();
  return absl::OkStatus();
}

void Worker::Impl::QueueBatch(const proto::EvaluationBatch& batch) {
  if (options_.zero_cost) {
    std::vector<proto::EvaluationResult> results;
    results.reserve(batch.evaluations_size());
    const BatchSettings settings(batch.simulation(), batch.scenario_text());
    for (const proto::Evaluation& ev : batch.evaluations()) {
      results.push_back(*RunOne(batch.job_id(), ev, settings, nullptr));
    }
    for (const proto::EvaluationResult& r : results) {
      unacked_[{r.job_id(), r.evaluation_id()}] = r;
    }
    const int n = static_cast<int>(results.size());
    SendResults(std::move(results), n);
    return;
  }
  queue_.Add(batch.job_id(), batch.evaluations(),
             std::make_shared<const BatchSettings>(batch.simulation(), batch.scenario_text()));
}

void Worker::Impl::CancelJob(std::uint64_t job_id) {
  const int dropped = queue_.Cancel(job_id);
  spdlog::info("worker {}: job {} cancelled; {} queued evaluations dropped", worker_id_, job_id,
               dropped);
  SendFreedSlots();
}

void Worker::Impl::SendFreedSlots() {
  const int slots = queue_.TakeFreedSlots();
  if (slots <= 0) return;
  proto::Envelope e = NewEnvelope();
  e.mutable_work_request()->set_slots(slots);
  Send(e);
}

void Worker::Impl::SendResults(std::vector<proto::EvaluationResult> results, int slots) {
  proto::Envelope e = NewEnvelope();
  proto::ResultBatch* b = e.mutable_result_batch();
  for (proto::EvaluationResult& r : results) *b->add_results() = std::move(r);
  b->set_slots(slots);
  Send(e);
}

int Worker::Impl::SendFinished(bool force) {
  int wait_ms = -1;
  const int linger_ms =
      EffectiveLingerMs(options_.result_linger_ms, options_.threads, mean_evaluation_ms_);
  std::vector<EvaluationQueue::Done> done =
      queue_.TakeDone(force, NowMs(), linger_ms, capacity_, &wait_ms);
  if (done.empty()) return wait_ms;
  for (const EvaluationQueue::Done& d : done) {  // a running mean over the last ~64 results
    evaluations_timed_ = std::min<std::int64_t>(evaluations_timed_ + 1, 64);
    mean_evaluation_ms_ += (1000 * d.result.wall_seconds() - mean_evaluation_ms_) /
                           static_cast<double>(evaluations_timed_);
  }
  const std::uint64_t session = queue_.session();
  int slots = 0;
  std::vector<proto::EvaluationResult> results;
  results.reserve(done.size());
  for (EvaluationQueue::Done& d : done) {
    if (d.session == session) ++slots;  // a slot of this session is free again
    unacked_[{d.result.job_id(), d.result.evaluation_id()}] = d.result;
    results.push_back(std::move(d.result));
  }
  SendResults(std::move(results), slots);
  return -1;
}

void Worker::Impl::HandleMessage(proto::Envelope& e, std::int64_t now) {
  switch (e.body_case()) {
    case proto::Envelope::kWelcome:
      connected_ = true;
      if (e.welcome().heartbeat_interval_ms() > 0) interval_ms_ = e.welcome().heartbeat_interval_ms();
      if (e.welcome().liveness() > 0) liveness_ = e.welcome().liveness();
      spdlog::info("worker {}: connected to {} ({} threads, {} slots)", worker_id_,
                   options_.master_endpoint, options_.threads, capacity_);
      return;
    case proto::Envelope::kEvaluationBatch: {
      const auto& ack = e.evaluation_batch().ack();
      for (int i = 0; i < ack.job_ids_size() && i < ack.evaluation_ids_size(); ++i) {
        unacked_.erase({ack.job_ids(i), ack.evaluation_ids(i)});
      }
      if (absl::Status st = wire::RestoreControllers(*e.mutable_evaluation_batch()); !st.ok()) {
        // Left as sent: the evaluations without a controller fail and say so.
        spdlog::warn("worker {}: {}", worker_id_, std::string(st.message()));
      }
      QueueBatch(e.evaluation_batch());
      return;
    }
    case proto::Envelope::kResultAck: {
      const auto& ack = e.result_ack();
      for (int i = 0; i < ack.job_ids_size() && i < ack.evaluation_ids_size(); ++i) {
        unacked_.erase({ack.job_ids(i), ack.evaluation_ids(i)});
      }
      return;
    }
    case proto::Envelope::kCancelEvaluations:
      CancelJob(e.cancel_evaluations().job_id());
      return;
    case proto::Envelope::kHeartbeat:
      return;
    case proto::Envelope::kError:
      if (e.error().code() == proto::ERROR_UNKNOWN_WORKER) {
        // The master restarted or declared us dead: introduce ourselves again.
        if (now - last_hello_ms_ > 200) {
          spdlog::info("worker {}: the master does not know us; saying hello again", worker_id_);
          SendHello();
        }
        return;
      }
      if (e.error().code() == proto::ERROR_PERMISSION_DENIED ||
          e.error().code() == proto::ERROR_INCOMPATIBLE) {
        // Retrying cannot help: the key has to change, or this worker's scores would differ
        // from the other workers' (its numeric platform).
        spdlog::error("worker {}: the master refuses this worker: {}", worker_id_,
                      e.error().message());
        const std::string why = absl::StrCat("the master at ", options_.master_endpoint,
                                             " refuses this worker: ", e.error().message());
        fatal_ = e.error().code() == proto::ERROR_PERMISSION_DENIED
                     ? absl::PermissionDeniedError(why)
                     : absl::FailedPreconditionError(why);
        return;
      }
      spdlog::warn("worker: master reports {}: {}", proto::ErrorCode_Name(e.error().code()),
                   e.error().message());
      return;
    default:
      spdlog::warn("worker: dropped an unexpected message (field {})",
                   static_cast<int>(e.body_case()));
      return;
  }
}

absl::Status Worker::Impl::Run(const std::atomic<bool>& stop) {
  fatal_ = Start();
  int backoff = options_.initial_backoff_ms;
  int linger_left_ms = -1;  // until held results must be sent
  while (!stop.load() && fatal_.ok()) {
    if (absl::Status st = Connect(); !st.ok()) {
      fatal_ = st;
      break;
    }
    bool alive = true;
    while (!stop.load() && alive && fatal_.ok()) {
      zmq::pollitem_t items[] = {{socket_->handle(), 0, ZMQ_POLLIN, 0},
                                 {wakeup_->handle(), 0, ZMQ_POLLIN, 0}};
      try {
        int timeout = std::min(50, interval_ms_);
        if (linger_left_ms >= 0) timeout = std::min(timeout, linger_left_ms);
        zmq::poll(items, 2, std::chrono::milliseconds(timeout));
      } catch (const zmq::error_t& e) {
        if (e.num() != EINTR) spdlog::warn("worker: poll: {}", e.what());
      }
      std::int64_t now = NowMs();
      if (items[0].revents & ZMQ_POLLIN) {
        for (int n = 0; n < 1024; ++n) {
          zmq::message_t frame;
          zmq::recv_result_t got;
          try {
            got = socket_->recv(frame, zmq::recv_flags::dontwait);
          } catch (const zmq::error_t&) {
            break;
          }
          if (!got) break;
          last_recv_ms_ = now;
          proto::ErrorCode code;
          auto envelope = Decode(frame.to_string_view(), &code);
          if (!envelope.ok()) {
            spdlog::warn("worker: dropped a frame from the master: {}",
                         std::string(envelope.status().message()));
            continue;
          }
          if (connected_ || envelope->has_welcome() || envelope->has_error()) {
            backoff = options_.initial_backoff_ms;
          }
          HandleMessage(*envelope, now);
        }
      }
      if (items[1].revents & ZMQ_POLLIN) {
        zmq::message_t m;
        while (wakeup_->recv(m, zmq::recv_flags::dontwait)) {
        }
      }
      linger_left_ms = SendFinished(/*force=*/false);
      SendFreedSlots();
      now = NowMs();
      if (now - last_recv_ms_ > static_cast<std::int64_t>(interval_ms_) * liveness_) {
        const std::string why = watch_ ? watch_->LastFailure() : "";
        spdlog::warn("worker {}: no word from the master at {} for {} ms{}; reconnecting in {} ms",
                     worker_id_, options_.master_endpoint, now - last_recv_ms_,
                     why.empty() ? "" : absl::StrCat(" (", why, ")"), backoff);
        alive = false;
      } else if (now - last_sent_ms_ >= interval_ms_) {
        proto::Envelope beat = NewEnvelope();
        beat.mutable_heartbeat();
        Send(beat);
      }
    }
    if (stop.load() || !fatal_.ok()) break;
    socket_.reset();
    for (int waited = 0; waited < backoff && !stop.load(); waited += 10) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    backoff = std::min(backoff * 2, options_.max_backoff_ms);
  }
  // Running simulations stop at their next control step; queued ones are not started.
  queue_.StopAll();
  for (std::thread& t : threads_) t.join();
  threads_.clear();
  if (socket_) {
    SendFinished(/*force=*/true);  // finished work is not thrown away
    proto::Envelope bye = NewEnvelope();
    bye.mutable_goodbye();
    Send(bye);
    socket_->set(zmq::sockopt::linger, 200);  // let the goodbye leave
    socket_.reset();
  }
  if (fatal_.ok()) {
    spdlog::info("worker {}: stopped after {} evaluations", worker_id_,
                 owner_->evaluations_run());
  }
  return fatal_;
}

Worker::Worker(WorkerOptions options) : options_(std::move(options)) {}
Worker::~Worker() = default;

absl::Status Worker::Run(const std::atomic<bool>& stop) {
  if (options_.threads < 1 || options_.threads > kMaxThreads || options_.prefetch < 1 ||
      options_.prefetch > kMaxPrefetch) {
    return absl::InvalidArgumentError(absl::StrCat(
        "--threads must be in [1, ", kMaxThreads, "] and --prefetch in [1, ", kMaxPrefetch,
        "], got ", options_.threads, " and ", options_.prefetch));
  }
  if (options_.liveness <= 0 ||
      options_.heartbeat_interval_ms <= 0 || options_.initial_backoff_ms <= 0 ||
      options_.result_linger_ms < 0) {
    return absl::InvalidArgumentError(
        "threads, prefetch, liveness, heartbeat interval and backoff must be positive and the "
        "result linger not negative");
  }
  Impl impl(this, options_);
  return impl.Run(stop);
}

}  // namespace shepherd::worker
