// The worker's result batching, seen from a fake master (a ROUTER socket in the test): finished
// results are held while every thread still has queued work and sent together, but never held
// when a thread would run dry (a race step's last results must not wait for the linger).
#include <chrono>
#include <memory>
#include <mutex>
#include <thread>

#include "gtest/gtest.h"
#include "shepherd/wire/wire.h"
#include "test_util.h"
#include "zmq.hpp"
#include "zmq_addon.hpp"

namespace shepherd::service {
namespace {

using namespace std::chrono_literals;

// A ROUTER bound on a loopback port, speaking just enough of the protocol to one worker.
class FakeMaster {
 public:
  FakeMaster() : router_(context_, zmq::socket_type::router) {
    router_.set(zmq::sockopt::linger, 0);
    router_.bind("tcp://127.0.0.1:*");
    endpoint_ = router_.get(zmq::sockopt::last_endpoint);
  }
  const std::string& endpoint() const { return endpoint_; }

  // The next envelope from the worker within `timeout` (heartbeats skipped), or none.
  std::optional<proto::Envelope> Receive(std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < deadline) {
      zmq::pollitem_t items[] = {{router_.handle(), 0, ZMQ_POLLIN, 0}};
      zmq::poll(items, 1, 10ms);
      if (!(items[0].revents & ZMQ_POLLIN)) continue;
      std::vector<zmq::message_t> parts;
      if (!zmq::recv_multipart(router_, std::back_inserter(parts))) continue;
      EXPECT_EQ(parts.size(), 2u);
      identity_ = parts[0].to_string();
      proto::ErrorCode code;
      auto e = wire::Decode(parts[1].to_string_view(), &code);
      EXPECT_TRUE(e.ok()) << e.status();
      if (!e.ok() || e->has_heartbeat()) continue;
      return *e;
    }
    return std::nullopt;
  }

  void Send(const proto::Envelope& e) {
    const std::string payload = wire::Encode(e);
    router_.send(zmq::buffer(identity_), zmq::send_flags::sndmore);
    router_.send(zmq::buffer(payload));
  }

  // Waits for the worker's Hello and welcomes it; returns its slots.
  int Greet() {
    auto hello = Receive(5s);
    EXPECT_TRUE(hello && hello->has_hello());
    proto::Envelope welcome = wire::NewEnvelope();
    welcome.mutable_welcome()->set_heartbeat_interval_ms(1000);
    welcome.mutable_welcome()->set_liveness(10);
    Send(welcome);
    return hello && hello->has_hello() ? hello->hello().slots() : 0;
  }

  void SendBatch(int evaluations) {
    proto::Envelope e = wire::NewEnvelope();
    proto::EvaluationBatch* b = e.mutable_evaluation_batch();
    b->set_job_id(1);
    b->set_batch_id(1);
    for (int i = 0; i < evaluations; ++i) {
      proto::Evaluation* ev = b->add_evaluations();
      ev->set_evaluation_id(static_cast<std::uint64_t>(i + 1));
      ev->set_controller("synthetic 0.5 0.5 0.5");
      ev->set_instance("herding-c2");
      ev->set_seed(static_cast<std::uint64_t>(100 + i));
    }
    Send(e);
  }

  // Result messages received until `results` results have arrived (or the timeout).
  std::vector<int> CollectResults(int results, std::chrono::milliseconds timeout) {
    std::vector<int> sizes;
    int got = 0;
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (got < results && std::chrono::steady_clock::now() < deadline) {
      auto e = Receive(deadline - std::chrono::steady_clock::now() > 0ms
                           ? std::chrono::duration_cast<std::chrono::milliseconds>(
                                 deadline - std::chrono::steady_clock::now())
                           : 0ms);
      if (!e || !e->has_result_batch()) continue;
      sizes.push_back(e->result_batch().results_size());
      got += e->result_batch().results_size();
    }
    return sizes;
  }

 private:
  zmq::context_t context_;
  zmq::socket_t router_;
  std::string endpoint_;
  std::string identity_;
};

worker::WorkerOptions OneThreadWorker(const std::string& endpoint, int linger_ms,
                                      std::chrono::milliseconds evaluation = 3ms) {
  worker::WorkerOptions o;
  o.master_endpoint = endpoint;
  o.threads = 1;
  o.prefetch = 8;
  o.result_linger_ms = linger_ms;
  o.evaluate = [evaluation](const proto::Evaluation& e, const proto::SimulationSettings&)
      -> absl::StatusOr<eval::EvaluationOutcome> {
    std::this_thread::sleep_for(evaluation);  // long enough for results to pile up
    return worker::SyntheticEvaluate(e.controller(), e.instance(), e.seed());
  };
  return o;
}

TEST(WorkerResultsTest, ResultsAreSentTogetherWhileTheQueueKeepsTheThreadBusy) {
  FakeMaster master;
  test::WorkerThread worker(OneThreadWorker(master.endpoint(), /*linger_ms=*/10000, 20ms));
  ASSERT_EQ(master.Greet(), 8);
  master.SendBatch(8);
  // 8 slots: four results wait until they hold half of them ({4, ...}: the master refills
  // while half the slots are still queued), the next until the thread takes the last queued
  // evaluation, the eighth goes as soon as it is done, long before the 10 s linger: {4, 3, 1}
  // (a fifth in the first message when the worker's loop was not scheduled within 20 ms).
  // Never one message a result, never one held back, never more than half the slots at once.
  const std::vector<int> sizes = master.CollectResults(8, 5s);
  int total = 0;
  for (int n : sizes) total += n;
  EXPECT_EQ(total, 8);
  ASSERT_GE(sizes.size(), 2u) << ::testing::PrintToString(sizes);
  EXPECT_LE(sizes.size(), 4u) << ::testing::PrintToString(sizes);
  EXPECT_GE(sizes[0], 4) << ::testing::PrintToString(sizes);
  EXPECT_LE(sizes[0], 5) << ::testing::PrintToString(sizes);
}

TEST(WorkerResultsTest, WithoutLingerEveryResultGoesAtOnce) {
  FakeMaster master;
  test::WorkerThread worker(OneThreadWorker(master.endpoint(), /*linger_ms=*/0));
  ASSERT_EQ(master.Greet(), 8);
  master.SendBatch(8);
  const std::vector<int> sizes = master.CollectResults(8, 5s);
  int total = 0;
  for (int n : sizes) total += n;
  EXPECT_EQ(total, 8);
  EXPECT_GE(sizes.size(), 6u);  // 3 ms apart: at most a rare pair shares a message
}

TEST(WorkerResultsTest, ALoneResultIsNotHeldForTheLinger) {
  FakeMaster master;
  test::WorkerThread worker(OneThreadWorker(master.endpoint(), /*linger_ms=*/10000));
  ASSERT_EQ(master.Greet(), 8);
  const auto start = std::chrono::steady_clock::now();
  master.SendBatch(1);
  const std::vector<int> sizes = master.CollectResults(1, 5s);
  EXPECT_EQ(sizes, (std::vector<int>{1}));
  EXPECT_LT(std::chrono::steady_clock::now() - start, 2s);  // not the 10 s linger
}

TEST(WorkerResultsTest, ALeftOutControllerIsThePreviousEvaluationsOne) {
  // The worker says it restores left-out controllers, and its evaluator sees each one whole.
  FakeMaster master;
  auto seen = std::make_shared<std::vector<std::string>>();
  auto seen_mutex = std::make_shared<std::mutex>();
  worker::WorkerOptions o = OneThreadWorker(master.endpoint(), /*linger_ms=*/0);
  o.evaluate = [seen, seen_mutex](const proto::Evaluation& e, const proto::SimulationSettings&)
      -> absl::StatusOr<eval::EvaluationOutcome> {
    std::lock_guard<std::mutex> lock(*seen_mutex);
    seen->push_back(e.controller());
    return worker::SyntheticEvaluate(e.controller(), e.instance(), e.seed());
  };
  test::WorkerThread worker(o);
  auto hello = master.Receive(5s);
  ASSERT_TRUE(hello && hello->has_hello());
  EXPECT_TRUE(hello->hello().repeated_controllers());
  proto::Envelope welcome = wire::NewEnvelope();
  welcome.mutable_welcome()->set_heartbeat_interval_ms(1000);
  welcome.mutable_welcome()->set_liveness(10);
  master.Send(welcome);
  proto::Envelope e = wire::NewEnvelope();
  proto::EvaluationBatch* b = e.mutable_evaluation_batch();
  b->set_job_id(1);
  b->set_batch_id(1);
  const std::vector<std::string> controllers = {"synthetic 0.1 0.2 0.3", "", "",
                                                "synthetic 0.4 0.5 0.6", ""};
  for (std::size_t i = 0; i < controllers.size(); ++i) {
    proto::Evaluation* ev = b->add_evaluations();
    ev->set_evaluation_id(i + 1);
    if (controllers[i].empty()) {
      ev->set_same_controller(true);
    } else {
      ev->set_controller(controllers[i]);
    }
    ev->set_instance("herding-c2");
    ev->set_seed(100 + i);
  }
  master.Send(e);
  const std::vector<int> sizes = master.CollectResults(5, 5s);
  int total = 0;
  for (int n : sizes) total += n;
  ASSERT_EQ(total, 5);
  std::lock_guard<std::mutex> lock(*seen_mutex);
  EXPECT_EQ(*seen, (std::vector<std::string>{"synthetic 0.1 0.2 0.3", "synthetic 0.1 0.2 0.3",
                                             "synthetic 0.1 0.2 0.3", "synthetic 0.4 0.5 0.6",
                                             "synthetic 0.4 0.5 0.6"}));
}

}  // namespace
}  // namespace shepherd::service
