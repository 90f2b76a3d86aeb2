// A job that stops, by failing as well as by a cancel, tells the workers that hold its
// in-flight evaluations to stop them (CancelEvaluations), so a failed job's long simulations do
// not keep a worker from the next job. Two workers are raw DEALER sockets speaking the protocol,
// so the test sees exactly what the master sends to each.
#include <zmq.hpp>

#include <atomic>
#include <mutex>
#include <thread>

#include "shepherd/wire/wire.h"
#include "test_util.h"

namespace shepherd::service {
namespace {

using namespace std::chrono_literals;
using client::Client;

// A worker that heartbeats and records what the master sends it (on its own thread, which owns
// the socket): the evaluations handed out and the jobs it is told to cancel.
class RawWorker {
 public:
  RawWorker(const std::string& endpoint, const std::string& id, int slots)
      : thread_([this, endpoint, id, slots] { Run(endpoint, id, slots); }) {}
  ~RawWorker() {
    stop_ = true;
    thread_.join();
  }
  void Send(const proto::Envelope& e) {
    std::lock_guard<std::mutex> lock(mu_);
    outbox_.push_back(wire::Encode(e));
  }
  std::vector<std::pair<std::uint64_t, proto::Evaluation>> Held() {
    std::lock_guard<std::mutex> lock(mu_);
    return held_;
  }
  std::vector<std::uint64_t> Cancelled() {
    std::lock_guard<std::mutex> lock(mu_);
    return cancelled_;
  }

 private:
  void Run(const std::string& endpoint, const std::string& id, int slots) {
    zmq::context_t context(1);
    zmq::socket_t socket(context, zmq::socket_type::dealer);
    socket.set(zmq::sockopt::linger, 0);
    socket.connect(endpoint);
    auto send = [&](const std::string& frame) { socket.send(zmq::buffer(frame), zmq::send_flags::none); };
    proto::Envelope hello = wire::NewEnvelope();
    hello.mutable_hello()->set_worker_id(id);
    hello.mutable_hello()->set_threads(1);
    hello.mutable_hello()->set_slots(slots);
    send(wire::Encode(hello));
    proto::Envelope beat = wire::NewEnvelope();
    beat.mutable_heartbeat();
    const std::string beat_frame = wire::Encode(beat);
    auto last_beat = std::chrono::steady_clock::now();
    while (!stop_) {
      std::vector<std::string> out;
      {
        std::lock_guard<std::mutex> lock(mu_);
        out.swap(outbox_);
      }
      for (const std::string& f : out) send(f);
      if (std::chrono::steady_clock::now() - last_beat > 40ms) {
        send(beat_frame);
        last_beat = std::chrono::steady_clock::now();
      }
      zmq::pollitem_t items[] = {{socket.handle(), 0, ZMQ_POLLIN, 0}};
      zmq::poll(items, 1, 10ms);
      if (!(items[0].revents & ZMQ_POLLIN)) continue;
      zmq::message_t m;
      (void)socket.recv(m);
      proto::Envelope e;
      if (!e.ParseFromArray(m.data(), static_cast<int>(m.size()))) continue;
      std::lock_guard<std::mutex> lock(mu_);
      if (e.has_evaluation_batch()) {
        for (const proto::Evaluation& ev : e.evaluation_batch().evaluations()) {
          held_.push_back({e.evaluation_batch().job_id(), ev});
        }
      }
      if (e.has_cancel_evaluations()) cancelled_.push_back(e.cancel_evaluations().job_id());
    }
  }

  std::atomic<bool> stop_{false};
  std::mutex mu_;
  std::vector<std::string> outbox_;
  std::vector<std::pair<std::uint64_t, proto::Evaluation>> held_;
  std::vector<std::uint64_t> cancelled_;
  std::thread thread_;  // last: starts after the members it uses
};

// Waits up to 2 s for `done`.
template <typename F>
bool Eventually(F done) {
  for (int i = 0; i < 100; ++i) {
    if (done()) return true;
    std::this_thread::sleep_for(20ms);
  }
  return done();
}

proto::JobStatus Status(Client& client, std::uint64_t job) {
  proto::Envelope req;
  req.mutable_get_job_status()->set_job_id(job);
  auto reply = client.Call(req);
  EXPECT_TRUE(reply.ok()) << reply.status();
  return reply.ok() ? reply->job_status() : proto::JobStatus();
}

// Old code: only a cancel sent CancelEvaluations; a job that failed left its other evaluations
// running on their workers.
TEST(JobStopTest, AFailedJobTellsTheWorkersHoldingItsEvaluationsToStop) {
  const std::string dir = test::TempDir("job-stop");
  test::MasterThread master(test::FastMasterOptions(dir));
  Client client(master.endpoint(), 2000);
  RawWorker a(master.endpoint(), "a", 4), b(master.endpoint(), "b", 4);
  std::this_thread::sleep_for(300ms);  // both registered before the job comes
  const std::uint64_t job = test::Submit(client, test::SyntheticJob(10000, 3));
  ASSERT_TRUE(Eventually([&] { return !a.Held().empty() && !b.Held().empty(); }));
  // Worker a reports that its first evaluation failed: the job fails.
  const auto [job_id, first] = a.Held()[0];
  proto::Envelope failed = wire::NewEnvelope();
  proto::EvaluationResult* r = failed.mutable_result_batch()->add_results();
  r->set_job_id(job_id);
  r->set_evaluation_id(first.evaluation_id());
  r->set_seed(first.seed());
  r->set_error("simulated failure");
  a.Send(failed);
  ASSERT_TRUE(Eventually([&] { return Status(client, job).state() == proto::JOB_FAILED; }));
  // b still held evaluations of the job; so did a (it was sent 4): both are told to stop them.
  EXPECT_TRUE(Eventually([&] { return !a.Cancelled().empty() && !b.Cancelled().empty(); }));
  EXPECT_EQ(b.Cancelled(), std::vector<std::uint64_t>{job});
  EXPECT_EQ(a.Cancelled(), std::vector<std::uint64_t>{job});
}

// A cancel tells only the workers that hold the job's evaluations.
TEST(JobStopTest, ACancelTellsTheHoldersOnly) {
  const std::string dir = test::TempDir("job-stop");
  test::MasterThread master(test::FastMasterOptions(dir));
  Client client(master.endpoint(), 2000);
  RawWorker a(master.endpoint(), "a", 4);
  std::this_thread::sleep_for(300ms);
  const std::uint64_t job = test::Submit(client, test::SyntheticJob(10000, 3));
  ASSERT_TRUE(Eventually([&] { return !a.Held().empty(); }));
  RawWorker idle(master.endpoint(), "idle", 0);  // a worker asking for nothing
  proto::Envelope list;
  list.mutable_list_workers();
  ASSERT_TRUE(Eventually([&] {
    auto workers = client.Call(list);
    return workers.ok() && workers->list_workers_reply().workers_size() == 2;
  }));
  proto::Envelope cancel;
  cancel.mutable_cancel_job()->set_job_id(job);
  ASSERT_TRUE(client.Call(cancel).ok());
  EXPECT_TRUE(Eventually([&] { return !a.Cancelled().empty(); }));
  std::this_thread::sleep_for(300ms);
  EXPECT_EQ(a.Cancelled(), std::vector<std::uint64_t>{job});
  EXPECT_TRUE(idle.Cancelled().empty());
  EXPECT_TRUE(idle.Held().empty());
}

}  // namespace
}  // namespace shepherd::service
