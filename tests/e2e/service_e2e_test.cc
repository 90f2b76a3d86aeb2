// The service as processes: shepherd-master, shepherd-worker (real engines and simulator),
// compared with the same job run in-process (shepherd_local), under worker and master kills.
#include <algorithm>
#include <mutex>

#include "gtest/gtest.h"
#include "process.h"
#include "shepherd/client/client.h"
#include "shepherd/common/rng.h"
#include "shepherd/engine/engine.h"
#include "shepherd/local/local_runner.h"
#include "shepherd/engine/job_config.h"
#include "shepherd/service/job_store.h"
#include "shepherd/wire/wire.h"
#include "shepherd/worker/worker.h"
#include "zmq.hpp"

namespace shepherd::e2e {
namespace {

using namespace std::chrono_literals;

struct Row {
  std::uint64_t id, candidate, seed;
  double cost;
  bool operator==(const Row&) const = default;
};

struct Reference {
  std::vector<Row> rows;
  engine::Design best;
};

proto::JobSpec SmallEvoJob(std::int64_t budget, std::uint64_t seed) {
  proto::JobSpec spec;
  spec.set_name("e2e");
  spec.set_method(proto::METHOD_EVOCMY);
  spec.set_scenario("herding-c2");
  spec.set_budget(budget);
  spec.set_seed(seed);
  spec.mutable_engine()->mutable_evolution()->set_population(10);
  spec.mutable_engine()->mutable_evolution()->set_elites(2);
  spec.mutable_engine()->mutable_evolution()->set_seeds_per_generation(2);
  return spec;
}

Reference RunInProcess(const proto::JobSpec& spec) {
  auto engine = engine::CreateEngine(engine::EngineConfigForJob(spec));
  EXPECT_TRUE(engine.ok()) << engine.status();
  Reference ref;
  std::mutex mu;
  local::TaskEvaluator simulator = local::SimulatorEvaluator();
  auto recording = [&](const engine::EvaluationTask& t) -> absl::StatusOr<engine::EvaluationResult> {
    auto r = simulator(t);
    if (r.ok()) {
      std::lock_guard<std::mutex> lock(mu);
      ref.rows.push_back({t.id, t.candidate, t.seed, r->cost});
    }
    return r;
  };
  auto best = local::RunEngine(**engine, recording, 2);
  EXPECT_TRUE(best.ok()) << best.status();
  ref.best = *best;
  std::sort(ref.rows.begin(), ref.rows.end(), [](const Row& a, const Row& b) { return a.id < b.id; });
  return ref;
}

std::vector<Row> Stored(const std::string& state_dir, std::uint64_t job) {
  auto store = service::JobStore::Open(state_dir + "/jobs.db");
  EXPECT_TRUE(store.ok()) << store.status();
  if (!store.ok()) return {};
  auto records = (*store)->LoadEvaluations(job);
  EXPECT_TRUE(records.ok());
  std::vector<Row> rows;
  for (const auto& r : *records) rows.push_back({r.evaluation_id, r.candidate, r.seed, r.cost});
  return rows;
}

std::uint64_t Submit(client::Client& client, const proto::JobSpec& spec) {
  proto::Envelope req;
  *req.mutable_submit_job()->mutable_spec() = spec;
  auto reply = client.Call(req);
  EXPECT_TRUE(reply.ok()) << reply.status();
  return reply.ok() ? reply->submit_job_reply().job_id() : 0;
}

proto::JobStatus Status(client::Client& client, std::uint64_t job) {
  proto::Envelope req;
  req.mutable_get_job_status()->set_job_id(job);
  auto reply = client.Call(req);
  return reply.ok() ? reply->job_status() : proto::JobStatus();
}

proto::JobStatus WaitDone(client::Client& client, std::uint64_t job,
                          std::chrono::seconds timeout = 120s) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  proto::JobStatus s;
  while (std::chrono::steady_clock::now() < deadline) {
    s = Status(client, job);
    if (s.state() == proto::JOB_DONE || s.state() == proto::JOB_FAILED) return s;
    std::this_thread::sleep_for(50ms);
  }
  ADD_FAILURE() << "job " << job << " did not finish; results " << s.results();
  return s;
}

std::string TempDir(const std::string& name) { return UniqueTempDir("e2e-" + name); }

class ServiceE2eTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    spec_ = new proto::JobSpec(SmallEvoJob(200, 17));
    reference_ = new Reference(RunInProcess(*spec_));
  }
  static void TearDownTestSuite() {
    delete spec_;
    delete reference_;
  }
  void ExpectReference(const proto::JobStatus& s, const std::string& dir, std::uint64_t job) {
    EXPECT_EQ(s.state(), proto::JOB_DONE) << s.error();
    EXPECT_EQ(s.results(), 200);
    EXPECT_EQ(s.best().controller(), reference_->best.controller);
    EXPECT_EQ(s.best().estimated_cost(), reference_->best.estimated_cost);
    std::vector<Row> rows = Stored(dir, job);
    EXPECT_EQ(rows.size(), reference_->rows.size());
    EXPECT_TRUE(rows == reference_->rows) << "stored evaluations differ from the in-process run";
  }
  static proto::JobSpec* spec_;
  static Reference* reference_;
};
proto::JobSpec* ServiceE2eTest::spec_ = nullptr;
Reference* ServiceE2eTest::reference_ = nullptr;

TEST_F(ServiceE2eTest, OneWorkerGivesTheInProcessResult) {
  const std::string dir = TempDir("one");
  MasterEndpoints ep;
  auto master = StartMaster(dir, "tcp://127.0.0.1:*", "tcp://127.0.0.1:*", &ep);
  auto worker = StartWorker(ep.listen, 2, dir + "/worker.log");
  client::Client client(ep.listen, 3000);
  const std::uint64_t job = Submit(client, *spec_);
  proto::JobStatus s = WaitDone(client, job);
  worker->Kill(SIGTERM);
  EXPECT_EQ(worker->Wait(), 0);
  master->Kill(SIGTERM);
  EXPECT_EQ(master->Wait(), 0);
  ExpectReference(s, dir, job);
}

TEST_F(ServiceE2eTest, ThreeWorkersGiveTheInProcessResult) {
  const std::string dir = TempDir("three");
  MasterEndpoints ep;
  auto master = StartMaster(dir, "tcp://127.0.0.1:*", "tcp://127.0.0.1:*", &ep);
  std::vector<std::unique_ptr<Process>> workers;
  for (int i = 0; i < 3; ++i) {
    workers.push_back(StartWorker(ep.listen, 1, dir + "/worker" + std::to_string(i) + ".log"));
  }
  client::Client client(ep.listen, 3000);
  const std::uint64_t job = Submit(client, *spec_);
  proto::JobStatus s = WaitDone(client, job);
  for (auto& w : workers) w->Kill(SIGTERM);
  for (auto& w : workers) EXPECT_EQ(w->Wait(), 0);
  master->Kill(SIGTERM);
  EXPECT_EQ(master->Wait(), 0);
  ExpectReference(s, dir, job);
}

TEST_F(ServiceE2eTest, KilledWorkerAndLateWorker) {
  const std::string dir = TempDir("killworker");
  MasterEndpoints ep;
  auto master = StartMaster(dir, "tcp://127.0.0.1:*", "tcp://127.0.0.1:*", &ep);
  auto doomed = StartWorker(ep.listen, 2, dir + "/doomed.log");
  client::Client client(ep.listen, 3000);
  const std::uint64_t job = Submit(client, *spec_);
  while (Status(client, job).results() < 40) std::this_thread::sleep_for(10ms);
  doomed->Kill(SIGKILL);  // with evaluations in flight
  EXPECT_EQ(doomed->Wait(), -SIGKILL);
  EXPECT_LT(Status(client, job).results(), 200);
  auto late = StartWorker(ep.listen, 2, dir + "/late.log");
  proto::JobStatus s = WaitDone(client, job);
  proto::Envelope req;
  req.mutable_list_workers();
  auto workers = client.Call(req);
  ASSERT_TRUE(workers.ok());
  ASSERT_EQ(workers->list_workers_reply().workers_size(), 1);  // the dead one was dropped
  EXPECT_GT(workers->list_workers_reply().workers(0).completed(), 0);
  late->Kill(SIGTERM);
  master->Kill(SIGTERM);
  EXPECT_EQ(late->Wait(), 0);
  EXPECT_EQ(master->Wait(), 0);
  ExpectReference(s, dir, job);
}

TEST_F(ServiceE2eTest, KilledMasterResumesOnItsStateDirectory) {
  const std::string dir = TempDir("killmaster");
  const std::string listen = "tcp://127.0.0.1:" + std::to_string(FreePort());
  const std::string status = "tcp://127.0.0.1:" + std::to_string(FreePort());
  MasterEndpoints ep;
  auto master = StartMaster(dir, listen, status, &ep);
  auto w1 = StartWorker(listen, 1, dir + "/w1.log");
  auto w2 = StartWorker(listen, 1, dir + "/w2.log");
  std::uint64_t job = 0;
  {
    client::Client client(listen, 3000);
    job = Submit(client, *spec_);
    while (Status(client, job).results() < 70) std::this_thread::sleep_for(5ms);
  }
  master->Kill(SIGKILL);
  EXPECT_EQ(master->Wait(), -SIGKILL);
  const std::int64_t journaled = static_cast<std::int64_t>(Stored(dir, job).size());
  EXPECT_GE(journaled, 70);
  EXPECT_LT(journaled, 200);
  std::this_thread::sleep_for(300ms);  // the workers notice nothing in particular
  auto again = StartMaster(dir, listen, status, &ep);
  client::Client client(listen, 3000);
  proto::JobStatus s = WaitDone(client, job);
  // Only the evaluations that were not journaled were dispatched again.
  EXPECT_LE(s.dispatched(), 200 - journaled);
  w1->Kill(SIGTERM);
  w2->Kill(SIGTERM);
  again->Kill(SIGTERM);
  EXPECT_EQ(w1->Wait(), 0);
  EXPECT_EQ(w2->Wait(), 0);
  EXPECT_EQ(again->Wait(), 0);
  ExpectReference(s, dir, job);
}

// 20 worker kills and 10 master kills (SIGKILL) at random moments
// (deterministic: Rng seed 13 picks the order and the delays), with the job running throughout;
// the job then finishes with the evaluations and the design of the undisturbed in-process run.
TEST(KillE2eTest, TwentyWorkerAndTenMasterKillsLeaveTheResultsUnchanged) {
  const proto::JobSpec spec = SmallEvoJob(600, 23);
  const Reference reference = RunInProcess(spec);
  const std::string dir = TempDir("kills");
  const std::string listen = "tcp://127.0.0.1:" + std::to_string(FreePort());
  const std::string status = "tcp://127.0.0.1:" + std::to_string(FreePort());
  MasterEndpoints ep;
  auto master = StartMaster(dir, listen, status, &ep);
  std::vector<std::unique_ptr<Process>> workers;
  for (int i = 0; i < 2; ++i) workers.push_back(StartWorker(listen, 1, dir + "/w" + std::to_string(i) + ".log"));
  std::uint64_t job = 0;
  {
    client::Client client(listen, 3000);
    job = Submit(client, spec);
  }
  std::vector<char> kills(20, 'w');
  kills.insert(kills.end(), 10, 'm');
  Rng rng(13);
  for (std::size_t i = kills.size() - 1; i > 0; --i) {
    std::swap(kills[i], kills[static_cast<std::size_t>(rng.UniformInt(0, static_cast<std::int64_t>(i)))]);
  }
  int worker_kills = 0, master_kills = 0;
  for (char what : kills) {
    std::this_thread::sleep_for(std::chrono::milliseconds(rng.UniformInt(100, 400)));
    if (what == 'w') {
      const std::size_t k = static_cast<std::size_t>(rng.UniformInt(0, 1));
      workers[k]->Kill(SIGKILL);
      EXPECT_EQ(workers[k]->Wait(), -SIGKILL);
      workers[k] = StartWorker(listen, 1, dir + "/w" + std::to_string(k) + ".log");
      ++worker_kills;
    } else {
      master->Kill(SIGKILL);
      EXPECT_EQ(master->Wait(), -SIGKILL);
      master = StartMaster(dir, listen, status, &ep);
      ++master_kills;
    }
  }
  client::Client client(listen, 3000);
  const proto::JobStatus before_end = Status(client, job);
  proto::JobStatus s = WaitDone(client, job, 300s);
  for (auto& w : workers) w->Kill(SIGTERM);
  master->Kill(SIGTERM);
  for (auto& w : workers) EXPECT_EQ(w->Wait(), 0);
  EXPECT_EQ(master->Wait(), 0);
  EXPECT_EQ(worker_kills, 20);
  EXPECT_EQ(master_kills, 10);
  // Every kill came while the job was running (else the test would prove less than it says).
  EXPECT_EQ(before_end.state(), proto::JOB_RUNNING) << "the job ended before the last kill";
  EXPECT_EQ(s.state(), proto::JOB_DONE) << s.error();
  EXPECT_EQ(s.results(), 600);
  EXPECT_EQ(s.best().controller(), reference.best.controller);
  EXPECT_EQ(s.best().estimated_cost(), reference.best.estimated_cost);
  std::vector<Row> rows = Stored(dir, job);
  EXPECT_EQ(rows.size(), reference.rows.size());
  EXPECT_TRUE(rows == reference.rows) << "stored evaluations differ from the in-process run";
}

// Iterated F-race (Pistacchio) with its smallest budget and shorter missions: the race's
// statistics see results in whatever order three workers return them.
TEST(PistacchioE2eTest, ThreeWorkersGiveTheInProcessRace) {
  proto::JobSpec spec;
  spec.set_name("e2e-pistacchio");
  spec.set_method(proto::METHOD_PISTACCHIO);
  spec.set_scenario("herding-c2");
  spec.set_budget(1008);
  spec.set_seed(4);
  spec.mutable_simulation()->set_control_steps(200);
  // In process: shepherd_local's runner with the worker's own simulator call (same settings).
  auto engine = engine::CreateEngine(engine::EngineConfigForJob(spec));
  ASSERT_TRUE(engine.ok()) << engine.status();
  worker::EvaluateFn simulate = worker::SimulatorEvaluator();
  std::mutex mu;
  std::vector<Row> expected;
  auto evaluator = [&](const engine::EvaluationTask& t) -> absl::StatusOr<engine::EvaluationResult> {
    proto::Evaluation e;
    e.set_evaluation_id(t.id);
    e.set_controller(t.controller);
    e.set_instance(t.instance);
    e.set_seed(t.seed);
    auto out = simulate(e, spec.simulation());
    if (!out.ok()) return out.status();
    std::lock_guard<std::mutex> lock(mu);
    expected.push_back({t.id, t.candidate, t.seed, out->cost});
    return engine::EvaluationResult{t.id, out->cost, out->score};
  };
  auto best = local::RunEngine(**engine, evaluator, 2);
  ASSERT_TRUE(best.ok()) << best.status();
  std::sort(expected.begin(), expected.end(), [](const Row& a, const Row& b) { return a.id < b.id; });

  const std::string dir = TempDir("pistacchio");
  MasterEndpoints ep;
  auto master = StartMaster(dir, "tcp://127.0.0.1:*", "tcp://127.0.0.1:*", &ep);
  std::vector<std::unique_ptr<Process>> workers;
  for (int i = 0; i < 3; ++i) {
    workers.push_back(StartWorker(ep.listen, 1, dir + "/worker" + std::to_string(i) + ".log"));
  }
  client::Client client(ep.listen, 3000);
  const std::uint64_t job = Submit(client, spec);
  proto::JobStatus s = WaitDone(client, job, 600s);
  for (auto& w : workers) w->Kill(SIGTERM);
  master->Kill(SIGTERM);
  for (auto& w : workers) EXPECT_EQ(w->Wait(), 0);
  EXPECT_EQ(master->Wait(), 0);
  EXPECT_EQ(s.state(), proto::JOB_DONE) << s.error();
  EXPECT_EQ(s.best().controller(), best->controller);
  EXPECT_EQ(s.best().estimated_cost(), best->estimated_cost);
  std::vector<Row> rows = Stored(dir, job);
  EXPECT_EQ(rows.size(), expected.size());
  EXPECT_TRUE(rows == expected) << "stored evaluations differ from the in-process race";
}

// Raw bytes on a TCP port: not even ZeroMQ's handshake.
void SendRawTcp(const std::string& endpoint, const std::string& bytes) {
  const int port = std::stoi(endpoint.substr(endpoint.rfind(':') + 1));
  int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  addr.sin_port = htons(static_cast<std::uint16_t>(port));
  if (connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) == 0) {
    (void)!write(fd, bytes.data(), bytes.size());
    std::this_thread::sleep_for(20ms);
  }
  close(fd);
}

TEST_F(ServiceE2eTest, HostileInputOnEverySocket) {
  const std::string dir = TempDir("hostile");
  MasterEndpoints ep;
  auto master = StartMaster(dir, "tcp://127.0.0.1:*", "tcp://127.0.0.1:*", &ep);
  auto worker = StartWorker(ep.listen, 2, dir + "/worker.log");
  client::Client client(ep.listen, 3000);
  const std::uint64_t job = Submit(client, *spec_);
  // Not ZeroMQ at all, on both sockets.
  for (const std::string& endpoint : {ep.listen, ep.status}) {
    SendRawTcp(endpoint, "GET / HTTP/1.0\r\n\r\n");
    SendRawTcp(endpoint, std::string("\xff\x00\x00\x00\x00\x00\x00\x00\x01\x7f", 10));
    SendRawTcp(endpoint, std::string(100000, '\xab'));
  }
  // ZeroMQ peers with bad frames: a SUB on the status socket sending junk subscriptions, a
  // DEALER sending garbage, truncated, oversized and wrong-version frames.
  zmq::context_t context{1};
  {
    zmq::socket_t xsub(context, zmq::socket_type::xsub);
    xsub.set(zmq::sockopt::linger, 0);
    xsub.connect(ep.status);
    xsub.send(zmq::str_buffer("\x01job."), zmq::send_flags::none);
    xsub.send(zmq::str_buffer("\x07garbage"), zmq::send_flags::none);
    xsub.send(zmq::buffer(std::string(1 << 20, 'z')), zmq::send_flags::none);
  }
  zmq::socket_t dealer(context, zmq::socket_type::dealer);
  dealer.set(zmq::sockopt::linger, 0);
  dealer.connect(ep.listen);
  proto::Envelope old = wire::NewEnvelope(1);
  old.set_version(2);
  old.mutable_list_jobs();
  proto::Envelope hello = wire::NewEnvelope(1);
  hello.mutable_hello()->set_worker_id("x");
  const std::string truncated = wire::Encode(hello).substr(0, 5);
  const std::vector<std::pair<std::string, proto::ErrorCode>> cases = {
      {"garbage\x01\x02", proto::ERROR_MALFORMED},
      {truncated, proto::ERROR_MALFORMED},
      {std::string(wire::kMaxMessageBytes + 10, 'q'), proto::ERROR_TOO_LARGE},
      {wire::Encode(old), proto::ERROR_VERSION},
  };
  for (const auto& [frame, code] : cases) {
    dealer.send(zmq::buffer(frame), zmq::send_flags::none);
    zmq::pollitem_t items[] = {{dealer.handle(), 0, ZMQ_POLLIN, 0}};
    zmq::poll(items, 1, 3000ms);
    ASSERT_TRUE(items[0].revents & ZMQ_POLLIN) << "no error reply";
    zmq::message_t reply;
    (void)dealer.recv(reply);
    proto::Envelope e;
    ASSERT_TRUE(e.ParseFromArray(reply.data(), static_cast<int>(reply.size())));
    EXPECT_EQ(e.error().code(), code);
  }
  // Over ZeroMQ's own cap: libzmq drops the connection, the master goes on.
  {
    zmq::socket_t huge(context, zmq::socket_type::dealer);
    huge.set(zmq::sockopt::linger, 0);
    huge.connect(ep.listen);
    huge.send(zmq::buffer(std::string(wire::kHardMaxMessageBytes + 1, 'h')),
              zmq::send_flags::none);
    std::this_thread::sleep_for(200ms);
  }
  proto::JobStatus s = WaitDone(client, job);
  EXPECT_TRUE(master->Running());
  worker->Kill(SIGTERM);
  master->Kill(SIGTERM);
  EXPECT_EQ(worker->Wait(), 0);
  EXPECT_EQ(master->Wait(), 0);
  ExpectReference(s, dir, job);
}

}  // namespace
}  // namespace shepherd::e2e
