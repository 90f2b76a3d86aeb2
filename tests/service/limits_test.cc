// The master's limits (docs/service.md "Limits"): open jobs per client and in all, evaluations
// per job, oversized frames, floods. Clients get distinct identities by connecting from
// different loopback addresses (127.0.0.2, 127.0.0.3, ...: all of 127/8 is local on Linux),
// which the master sees as their Peer-Address.
#include <unistd.h>

#include <fstream>
#include <optional>

#include "gtest/gtest.h"
#include "shepherd/service/master.h"
#include "shepherd/wire/wire.h"
#include "test_util.h"
#include "zmq.hpp"

namespace shepherd::service {
namespace {

using namespace std::chrono_literals;

// "tcp://127.0.0.1:PORT" reached from `source_ip` (libzmq's "tcp://SOURCE:0;HOST:PORT").
std::string From(const std::string& source_ip, const std::string& endpoint) {
  return "tcp://" + source_ip + ":0;" + endpoint.substr(std::string("tcp://").size());
}

MasterOptions LimitedOptions(const std::string& dir, int per_client, int global) {
  MasterOptions o = test::FastMasterOptions(dir);
  o.max_open_jobs_per_client = per_client;
  o.max_open_jobs = global;
  return o;
}

absl::StatusOr<std::uint64_t> TrySubmit(Client& client, const proto::JobSpec& spec) {
  proto::Envelope req;
  *req.mutable_submit_job()->mutable_spec() = spec;
  auto reply = client.Call(req);
  if (!reply.ok()) return reply.status();
  return reply->submit_job_reply().job_id();
}

absl::StatusOr<std::vector<proto::JobStatus>> ListJobs(Client& client) {
  proto::Envelope req;
  req.mutable_list_jobs();
  auto reply = client.Call(req);
  if (!reply.ok()) return reply.status();
  return std::vector<proto::JobStatus>(reply->list_jobs_reply().jobs().begin(),
                                       reply->list_jobs_reply().jobs().end());
}

void Cancel(Client& client, std::uint64_t job) {
  proto::Envelope req;
  req.mutable_cancel_job()->set_job_id(job);
  auto reply = client.Call(req);
  ASSERT_TRUE(reply.ok()) << reply.status();
  EXPECT_EQ(reply->job_status().state(), proto::JOB_CANCELLED);
}

proto::JobStatus Status(Client& client, std::uint64_t job) {
  proto::Envelope req;
  req.mutable_get_job_status()->set_job_id(job);
  auto reply = client.Call(req);
  EXPECT_TRUE(reply.ok()) << reply.status();
  return reply.ok() ? reply->job_status() : proto::JobStatus();
}

// Expects a refusal naming `flag`.
void ExpectRefused(const absl::StatusOr<std::uint64_t>& submitted, const std::string& flag) {
  ASSERT_FALSE(submitted.ok()) << "accepted as job " << *submitted;
  EXPECT_TRUE(absl::IsResourceExhausted(submitted.status())) << submitted.status();
  EXPECT_NE(submitted.status().message().find(flag), absl::string_view::npos)
      << submitted.status();
}

std::int64_t ResidentBytes() {
  std::ifstream statm("/proc/self/statm");
  std::int64_t pages = 0, resident = 0;
  statm >> pages >> resident;
  return resident * sysconf(_SC_PAGESIZE);
}

// A DEALER that sends raw frames and reads raw replies. `small_queues`: its receive queue
// holds 1 message and its TCP receive buffer 2 KiB, so that a peer not reading fills up soon.
class RawPeer {
 public:
  explicit RawPeer(const std::string& endpoint, bool small_queues = false) {
    socket_.set(zmq::sockopt::linger, 0);
    if (small_queues) {
      socket_.set(zmq::sockopt::rcvhwm, 1);
      socket_.set(zmq::sockopt::rcvbuf, 2048);
    }
    socket_.connect(endpoint);
  }
  void Send(const std::string& frame) { socket_.send(zmq::buffer(frame), zmq::send_flags::none); }
  std::optional<proto::Envelope> Receive(std::chrono::milliseconds timeout) {
    zmq::pollitem_t items[] = {{socket_.handle(), 0, ZMQ_POLLIN, 0}};
    zmq::poll(items, 1, timeout);
    if (!(items[0].revents & ZMQ_POLLIN)) return std::nullopt;
    zmq::message_t reply;
    (void)socket_.recv(reply);
    proto::Envelope e;
    EXPECT_TRUE(e.ParseFromArray(reply.data(), static_cast<int>(reply.size())));
    return e;
  }
  zmq::socket_t& socket() { return socket_; }

 private:
  zmq::context_t context_{1};
  zmq::socket_t socket_{context_, zmq::socket_type::dealer};
};

std::string ListJobsFrame(std::uint64_t request_id) {
  proto::Envelope e = wire::NewEnvelope(request_id);
  e.mutable_list_jobs();
  return wire::Encode(e);
}

TEST(LimitsTest, AFloodFromOneClientIsRefusedPastItsLimitAndOthersAreServed) {
  const std::string dir = test::TempDir("limits");
  test::MasterThread master(LimitedOptions(dir, 16, 256));
  const std::string ep = master.endpoint();
  test::WorkerThread worker(test::FastWorkerOptions(ep, 2, 1));
  Client other(From("127.0.0.1", ep), 2000);
  const std::uint64_t running = test::Submit(other, test::SyntheticJob(1000000, 5));
  while (Status(other, running).results() == 0) std::this_thread::sleep_for(5ms);

  std::atomic<int> floods_left{2};
  std::int64_t accepted = 0, refused = 0, other_errors = 0;
  std::string refusal;
  // A client submitting 200 jobs as fast as the master answers.
  std::thread submitter([&] {
    Client flood(From("127.0.0.2", ep), 5000);
    for (int i = 0; i < 200; ++i) {
      auto id = TrySubmit(flood, test::SyntheticJob(1000000, 100 + static_cast<std::uint64_t>(i)));
      if (id.ok()) {
        ++accepted;
      } else if (absl::IsResourceExhausted(id.status())) {
        ++refused;
        refusal = std::string(id.status().message());
      } else {
        ++other_errors;
      }
    }
    --floods_left;
  });
  // A peer pipelining 10 000 list requests and garbage frames, with small receive queues and
  // not reading for 2 s; then it reads, and probes until the master answers.
  std::int64_t raw_sent = 0, raw_replies = 0;
  bool probe_answered = false;
  std::thread spammer([&] {
    RawPeer spam(From("127.0.0.3", ep), /*small_queues=*/true);
    spam.socket().set(zmq::sockopt::sndtimeo, 5000);
    const std::string list = ListJobsFrame(1);
    for (int i = 0; i < 10000; ++i) {
      if (!spam.socket().send(zmq::buffer(i % 2 ? list : std::string("\x01garbage")),
                              zmq::send_flags::none)) {
        break;
      }
      ++raw_sent;
    }
    std::this_thread::sleep_for(2s);
    const auto deadline = std::chrono::steady_clock::now() + 20s;
    while (!probe_answered && std::chrono::steady_clock::now() < deadline) {
      spam.Send(ListJobsFrame(424242));  // again, in case a full queue dropped the answer
      for (auto reply = spam.Receive(1000ms); reply && !probe_answered;
           reply = spam.Receive(200ms)) {
        ++raw_replies;
        probe_answered = reply->request_id() == 424242;
      }
    }
    --floods_left;
  });

  // Meanwhile another client lists and submits, and the running job goes on.
  const std::int64_t results_before = Status(other, running).results();
  std::chrono::steady_clock::duration worst{};
  int calls = 0;
  std::vector<std::uint64_t> mine;
  while (floods_left.load() > 0 || calls < 20) {
    auto t0 = std::chrono::steady_clock::now();
    auto jobs = ListJobs(other);
    auto t1 = std::chrono::steady_clock::now();
    ASSERT_TRUE(jobs.ok()) << jobs.status();
    worst = std::max(worst, t1 - t0);
    if (mine.size() < 3) {
      auto id = TrySubmit(other, test::SyntheticJob(1000000, 900 + mine.size()));
      worst = std::max(worst, std::chrono::steady_clock::now() - t1);
      ASSERT_TRUE(id.ok()) << id.status();
      mine.push_back(*id);
    }
    ++calls;
    std::this_thread::sleep_for(2ms);
  }
  submitter.join();
  spammer.join();
  std::this_thread::sleep_for(300ms);
  const std::int64_t results_after = Status(other, running).results();

  EXPECT_EQ(accepted, 16);
  EXPECT_EQ(refused, 184);
  EXPECT_EQ(other_errors, 0);
  EXPECT_NE(refusal.find("client 127.0.0.2"), std::string::npos) << refusal;
  EXPECT_NE(refusal.find("--max-open-jobs-per-client 16"), std::string::npos) << refusal;
  EXPECT_EQ(raw_sent, 10000);
  EXPECT_TRUE(probe_answered) << "the master did not get through the pipelined requests";
  // Replies beyond what the queues between them hold were dropped, not kept by the master.
  std::printf("the peer that did not read got %lld of its 10000 replies\n",
              static_cast<long long>(raw_replies - 1));
  EXPECT_LT(raw_replies, 10000);
  const auto worst_ms = std::chrono::duration_cast<std::chrono::milliseconds>(worst).count();
  std::printf("worst latency of the other client during the flood: %lld ms (%d calls)\n",
              static_cast<long long>(worst_ms), calls);
  EXPECT_LT(worst_ms, 2000);
  EXPECT_GT(results_after, results_before) << "the running job stalled during the flood";

  auto jobs = ListJobs(other);
  ASSERT_TRUE(jobs.ok()) << jobs.status();
  int flooder_jobs = 0, other_jobs = 0;
  for (const proto::JobStatus& j : *jobs) {
    flooder_jobs += j.owner() == "127.0.0.2";
    other_jobs += j.owner() == "127.0.0.1";
  }
  EXPECT_EQ(flooder_jobs, 16);
  EXPECT_EQ(other_jobs, 4);
  master.Stop();
  EXPECT_TRUE(master.status().ok()) << master.status();
}

TEST(LimitsTest, OversizedFramesAreRefusedWithoutHoldingMemory) {
  const std::string dir = test::TempDir("limits");
  test::MasterThread master(test::FastMasterOptions(dir));
  Client other(master.endpoint(), 2000);
  const std::uint64_t job = test::Submit(other, test::SyntheticJob(100000, 3));
  RawPeer big(master.endpoint());
  // Just over the protocol's cap: read, refused with ERROR_TOO_LARGE, and freed.
  const std::string over(wire::kMaxMessageBytes + (64 << 10), 'x');
  auto exchange = [&] {
    big.Send(over);
    auto reply = big.Receive(3000ms);
    ASSERT_TRUE(reply.has_value()) << "no reply to an oversized frame";
    EXPECT_EQ(reply->error().code(), proto::ERROR_TOO_LARGE);
  };
  for (int i = 0; i < 2; ++i) exchange();  // the allocator's pools settle
  const std::int64_t before = ResidentBytes();
  constexpr int kFrames = 16;
  for (int i = 0; i < kFrames; ++i) exchange();
  const std::int64_t growth = ResidentBytes() - before;
  std::printf("resident memory growth over %d frames of %zu bytes: %lld bytes\n", kFrames,
              over.size(), static_cast<long long>(growth));
  // Holding on to them would be kFrames x 16 MiB.
  EXPECT_LT(growth, static_cast<std::int64_t>(kFrames / 2 * over.size()));
  ASSERT_TRUE(ListJobs(other).ok());

  // Far over the cap: libzmq drops the connection before allocating; nothing is answered.
  big.Send(std::string(wire::kMaxMessageBytes + (2 << 20), 'y'));
  EXPECT_FALSE(big.Receive(1000ms).has_value());
  auto jobs = ListJobs(other);
  ASSERT_TRUE(jobs.ok()) << jobs.status();
  EXPECT_EQ(jobs->size(), 1u);
  EXPECT_EQ(Status(other, job).state(), proto::JOB_QUEUED);  // open; no worker has taken it
  // The peer's socket reconnects and is served like anyone else.
  big.Send(ListJobsFrame(7));
  auto reply = big.Receive(3000ms);
  ASSERT_TRUE(reply.has_value());
  EXPECT_EQ(reply->request_id(), 7u);
  EXPECT_TRUE(reply->has_list_jobs_reply());
  master.Stop();
  EXPECT_TRUE(master.status().ok()) << master.status();
}

TEST(LimitsTest, TheGlobalCapCountsEveryClient) {
  const std::string dir = test::TempDir("limits");
  test::MasterThread master(LimitedOptions(dir, 0, 3));  // no per-client limit
  Client a(From("127.0.0.2", master.endpoint()), 2000);
  Client b(From("127.0.0.3", master.endpoint()), 2000);
  auto a1 = TrySubmit(a, test::SyntheticJob(100000, 1));
  auto a2 = TrySubmit(a, test::SyntheticJob(100000, 2));
  auto b1 = TrySubmit(b, test::SyntheticJob(100000, 3));
  ASSERT_TRUE(a1.ok() && a2.ok() && b1.ok());
  ExpectRefused(TrySubmit(b, test::SyntheticJob(100000, 4)), "--max-open-jobs 3");
  ExpectRefused(TrySubmit(a, test::SyntheticJob(100000, 5)), "--max-open-jobs 3");
  Cancel(a, *a1);
  auto b2 = TrySubmit(b, test::SyntheticJob(100000, 6));
  EXPECT_TRUE(b2.ok()) << b2.status();
  ExpectRefused(TrySubmit(a, test::SyntheticJob(100000, 7)), "--max-open-jobs 3");
}

TEST(LimitsTest, OnlyOpenJobsCountAndOwnersSurviveARestart) {
  const std::string dir = test::TempDir("limits");
  const std::string long_flag = "--max-open-jobs-per-client 2";
  std::uint64_t long2 = 0, long3 = 0;
  {
    test::MasterThread master(LimitedOptions(dir, 2, 256));
    Client a(From("127.0.0.2", master.endpoint()), 2000);
    Client b(From("127.0.0.3", master.endpoint()), 2000);
    auto long1 = TrySubmit(a, test::SyntheticJob(1000000, 1));
    auto short1 = TrySubmit(a, test::SyntheticJob(48, 2));
    ASSERT_TRUE(long1.ok() && short1.ok());
    ExpectRefused(TrySubmit(a, test::SyntheticJob(48, 3)), long_flag);
    // Another client has its own allowance.
    EXPECT_TRUE(TrySubmit(b, test::SyntheticJob(48, 4)).ok());
    // A cancelled job no longer counts.
    Cancel(a, *long1);
    auto l2 = TrySubmit(a, test::SyntheticJob(1000000, 5));
    ASSERT_TRUE(l2.ok()) << l2.status();
    long2 = *l2;
    ExpectRefused(TrySubmit(a, test::SyntheticJob(48, 6)), long_flag);
    // Nor does a finished one.
    test::WorkerThread worker(test::FastWorkerOptions(master.endpoint(), 2, 1));
    EXPECT_EQ(test::WaitForJob(a, *short1, 30s).state(), proto::JOB_DONE);
    auto l3 = TrySubmit(a, test::SyntheticJob(1000000, 7));
    ASSERT_TRUE(l3.ok()) << l3.status();
    long3 = *l3;
    ExpectRefused(TrySubmit(a, test::SyntheticJob(48, 8)), long_flag);
  }
  // The master restarts: the store knows whose the resumed jobs are.
  test::MasterThread master(LimitedOptions(dir, 2, 256));
  Client a(From("127.0.0.2", master.endpoint()), 2000);
  EXPECT_EQ(Status(a, long2).owner(), "127.0.0.2");
  const proto::JobState resumed = Status(a, long3).state();  // open: queued, or running if
  EXPECT_TRUE(resumed == proto::JOB_QUEUED || resumed == proto::JOB_RUNNING)  // results were kept
      << proto::JobState_Name(resumed);
  ExpectRefused(TrySubmit(a, test::SyntheticJob(48, 9)), long_flag);
  Cancel(a, long3);
  EXPECT_TRUE(TrySubmit(a, test::SyntheticJob(48, 10)).ok());
}

TEST(LimitsTest, AJobMayHoldOnlySoManyEvaluations) {
  const std::string dir = test::TempDir("limits");
  MasterOptions o = test::FastMasterOptions(dir);
  o.max_evaluations_per_job = 100;
  test::MasterThread master(o);
  Client client(master.endpoint(), 2000);
  // Refused up front: a generation of 20 x 10 evaluations.
  proto::JobSpec big = test::SyntheticJob(1000, 1);
  big.mutable_engine()->mutable_evolution()->set_population(20);
  big.mutable_engine()->mutable_evolution()->set_seeds_per_generation(10);
  ExpectRefused(TrySubmit(client, big), "--max-evaluations-per-job 100");
  // Its configuration promises steps of one evaluation (F-race options), but the (synthetic)
  // engine hands out 200 at once: the job fails, the master goes on.
  proto::JobSpec liar = big;
  liar.set_method(proto::METHOD_PISTACCHIO);
  liar.mutable_engine()->mutable_frace()->set_max_configurations(1);
  liar.mutable_engine()->mutable_frace()->set_first_test(1);
  auto failed = TrySubmit(client, liar);
  ASSERT_TRUE(failed.ok()) << failed.status();
  proto::JobStatus s = Status(client, *failed);
  EXPECT_EQ(s.state(), proto::JOB_FAILED);
  EXPECT_NE(s.error().find("--max-evaluations-per-job 100"), std::string::npos) << s.error();
  // Within the limit: runs to the end.
  proto::JobSpec fits = big;
  fits.mutable_engine()->mutable_evolution()->set_population(10);
  auto ok = TrySubmit(client, fits);
  ASSERT_TRUE(ok.ok()) << ok.status();
  test::WorkerThread worker(test::FastWorkerOptions(master.endpoint(), 2, 1));
  EXPECT_EQ(test::WaitForJob(client, *ok, 30s).state(), proto::JOB_DONE);
}

// The synthetic engine with every controller padded to 4 KiB (" #####..."), so that a few
// thousand messages fill the kernel's socket buffers.
class PaddedEngine final : public engine::Engine {
 public:
  explicit PaddedEngine(std::unique_ptr<engine::Engine> inner) : inner_(std::move(inner)) {}
  std::vector<engine::EvaluationTask> TakeReadyTasks() override {
    std::vector<engine::EvaluationTask> tasks = inner_->TakeReadyTasks();
    for (engine::EvaluationTask& t : tasks) t.controller += " " + std::string(4096, '#');
    return tasks;
  }
  absl::Status AddResult(const engine::EvaluationResult& r) override {
    return inner_->AddResult(r);
  }
  bool Done() const override { return inner_->Done(); }
  engine::Progress GetProgress() const override { return inner_->GetProgress(); }
  std::optional<engine::Design> BestDesign() const override { return inner_->BestDesign(); }
  proto::EngineState SaveState() const override { return inner_->SaveState(); }

 private:
  std::unique_ptr<engine::Engine> inner_;
};

EngineFactory PaddedEngineFactory() {
  EngineFactory synthetic = SyntheticEngineFactory();
  auto wrap = [](absl::StatusOr<std::unique_ptr<engine::Engine>> e)
      -> absl::StatusOr<std::unique_ptr<engine::Engine>> {
    if (!e.ok()) return e.status();
    return std::unique_ptr<engine::Engine>(new PaddedEngine(std::move(*e)));
  };
  return {[synthetic, wrap](const proto::EngineConfig& c) { return wrap(synthetic.create(c)); },
          [synthetic, wrap](const proto::EngineState& s) { return wrap(synthetic.restore(s)); }};
}

TEST(LimitsTest, AWorkerThatDoesNotReadKeepsOnlyWhatFitsInItsQueue) {
  const std::string dir = test::TempDir("limits");
  MasterOptions o = test::FastMasterOptions(dir);
  o.engines = PaddedEngineFactory();
  o.max_batch = 1;  // one message per evaluation, so that the worker's queue fills
  test::MasterThread master(o);
  Client client(master.endpoint(), 2000);
  proto::JobSpec spec = test::SyntheticJob(16000, 4);
  spec.mutable_engine()->mutable_evolution()->set_population(1000);
  spec.mutable_engine()->mutable_evolution()->set_seeds_per_generation(16);
  const std::uint64_t job = test::Submit(client, spec);
  // A worker asking for a million evaluations that heartbeats but never reads.
  std::atomic<bool> stop{false};
  std::thread stuck([&] {
    RawPeer peer(master.endpoint(), /*small_queues=*/true);
    proto::Envelope hello = wire::NewEnvelope();
    hello.mutable_hello()->set_worker_id("stuck");
    hello.mutable_hello()->set_threads(1);
    hello.mutable_hello()->set_slots(1000000);
    peer.Send(wire::Encode(hello));
    proto::Envelope beat = wire::NewEnvelope();
    beat.mutable_heartbeat();
    while (!stop) {
      peer.Send(wire::Encode(beat));
      std::this_thread::sleep_for(30ms);
    }
  });
  std::this_thread::sleep_for(500ms);
  worker::WorkerOptions wo = test::FastWorkerOptions(master.endpoint(), 2, 1);
  wo.evaluate = [](const proto::Evaluation& e, const proto::SimulationSettings&)
      -> absl::StatusOr<eval::EvaluationOutcome> {
    const std::string controller = e.controller().substr(0, e.controller().find(" #"));
    return worker::SyntheticEvaluate(controller, e.instance(), e.seed());
  };
  std::int64_t held_by_stuck = -1, ran = 0;
  {
    test::WorkerThread good(wo);
    const auto deadline = std::chrono::steady_clock::now() + 20s;
    while (std::chrono::steady_clock::now() < deadline && Status(client, job).results() < 5000) {
      std::this_thread::sleep_for(20ms);
    }
    ran = good.evaluations_run();
    proto::Envelope req;
    req.mutable_list_workers();
    auto workers = client.Call(req);
    ASSERT_TRUE(workers.ok()) << workers.status();
    for (const proto::WorkerInfo& w : workers->list_workers_reply().workers()) {
      if (w.worker_id() == "stuck") held_by_stuck = w.in_flight();
    }
  }
  stop = true;
  stuck.join();
  std::printf("the worker that did not read holds %lld evaluations; the other ran %lld\n",
              static_cast<long long>(held_by_stuck), static_cast<long long>(ran));
  // Batches that did not fit stayed in the job's queue and went to the worker that reads.
  EXPECT_GT(held_by_stuck, 0);
  EXPECT_LT(held_by_stuck, 11000);
  EXPECT_GE(ran, 5000);
}

TEST(LimitsTest, NegativeLimitsAreRefused) {
  MasterOptions o = test::FastMasterOptions(test::TempDir("limits"));
  o.max_open_jobs_per_client = -1;
  auto m = Master::Create(o);
  ASSERT_FALSE(m.ok());
  EXPECT_TRUE(absl::IsInvalidArgument(m.status()));
  EXPECT_NE(m.status().message().find("max_open_jobs_per_client"), absl::string_view::npos);
}

}  // namespace
}  // namespace shepherd::service
