// The durability rule seen from a worker: a result is acknowledged only once it is in the
// journal, also when the results of several messages share one transaction (group commit). A
// fake worker (a DEALER in the test) answers each batch with two result messages at once and
// looks every acknowledged result up in the master's store.
#include <chrono>
#include <set>
#include <utility>

#include "gtest/gtest.h"
#include "shepherd/service/job_store.h"
#include "shepherd/wire/wire.h"
#include "test_util.h"
#include "zmq.hpp"

namespace shepherd::service {
namespace {

using namespace std::chrono_literals;

TEST(AckTest, EveryAcknowledgedResultIsAlreadyJournaled) {
  const std::string dir = test::TempDir("ack");
  test::MasterThread master(test::FastMasterOptions(dir));
  Client client(master.endpoint(), 5000);
  auto submitted = client.Submit(test::SyntheticJob(300, 3));
  ASSERT_TRUE(submitted.ok()) << submitted.status();
  const std::uint64_t job_id = submitted->job_id();
  auto store = JobStore::Open(dir + "/jobs.db");  // a second connection, reading
  ASSERT_TRUE(store.ok()) << store.status();

  zmq::context_t context;
  zmq::socket_t worker(context, zmq::socket_type::dealer);
  worker.set(zmq::sockopt::linger, 0);
  worker.connect(master.endpoint());
  auto send = [&](const proto::Envelope& e) { worker.send(zmq::buffer(wire::Encode(e))); };
  proto::Envelope hello = wire::NewEnvelope();
  hello.mutable_hello()->set_worker_id("fake-worker");
  hello.mutable_hello()->set_threads(1);
  hello.mutable_hello()->set_slots(40);
  send(hello);

  std::set<std::pair<std::uint64_t, std::uint64_t>> answered, acked;
  int checked = 0, missing = 0;
  auto check_acks = [&](const proto::ResultAck& ack) {
    for (int i = 0; i < ack.job_ids_size(); ++i) {
      const std::uint64_t id = ack.evaluation_ids(i);
      EXPECT_TRUE(answered.count({ack.job_ids(i), id})) << "acknowledged before it was sent";
      auto rows = (*store)->LoadEvaluationsFrom(ack.job_ids(i), id, 1);
      ASSERT_TRUE(rows.ok()) << rows.status();
      if (rows->empty() || rows->front().evaluation_id != id) ++missing;
      acked.insert({ack.job_ids(i), id});
      ++checked;
    }
  };
  const auto deadline = std::chrono::steady_clock::now() + 20s;
  while (std::chrono::steady_clock::now() < deadline && checked < 300) {
    zmq::pollitem_t items[] = {{worker.handle(), 0, ZMQ_POLLIN, 0}};
    zmq::poll(items, 1, 50ms);
    if (!(items[0].revents & ZMQ_POLLIN)) continue;
    zmq::message_t frame;
    if (!worker.recv(frame)) continue;
    proto::ErrorCode code;
    auto e = wire::Decode(frame.to_string_view(), &code);
    ASSERT_TRUE(e.ok()) << e.status();
    if (e->has_result_ack()) check_acks(e->result_ack());
    if (!e->has_evaluation_batch()) continue;
    const proto::EvaluationBatch& batch = e->evaluation_batch();
    check_acks(batch.ack());
    // The batch's results in two messages sent back to back: one round of the master, one
    // transaction, and no ack may leave before it.
    proto::Envelope halves[2] = {wire::NewEnvelope(), wire::NewEnvelope()};
    std::string controller;
    for (int i = 0; i < batch.evaluations_size(); ++i) {
      const proto::Evaluation& ev = batch.evaluations(i);
      if (!ev.same_controller()) controller = ev.controller();
      const eval::EvaluationOutcome out =
          worker::SyntheticEvaluate(controller, ev.instance(), ev.seed());
      proto::ResultBatch* half = halves[i % 2].mutable_result_batch();
      proto::EvaluationResult* r = half->add_results();
      r->set_job_id(batch.job_id());
      r->set_evaluation_id(ev.evaluation_id());
      r->set_seed(ev.seed());
      r->set_cost(out.cost);
      r->set_score(out.score);
      half->set_slots(half->slots() + 1);
      answered.insert({batch.job_id(), ev.evaluation_id()});
    }
    for (const proto::Envelope& h : halves) {
      if (h.result_batch().results_size() > 0) send(h);
    }
  }
  EXPECT_GE(checked, 300);
  EXPECT_EQ(missing, 0);
  EXPECT_EQ(acked.size(), static_cast<std::size_t>(checked));
  EXPECT_EQ(test::WaitForJob(client, job_id, 10s).state(), proto::JOB_DONE);
}

}  // namespace
}  // namespace shepherd::service
