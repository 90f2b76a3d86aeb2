// JOB_QUEUED: a job no worker has taken an evaluation of is queued, in its status and on the
// status socket; when a worker joins and takes one, it is running (a `job.<id>.state` event).
#include <thread>

#include "gtest/gtest.h"
#include "shepherd/service/master.h"
#include "shepherd/status.pb.h"
#include "test_util.h"
#include "zmq.hpp"
#include "zmq_addon.hpp"

namespace shepherd::service {
namespace {

using namespace std::chrono_literals;

proto::JobStatus Status(Client& client, std::uint64_t job) {
  proto::Envelope req;
  req.mutable_get_job_status()->set_job_id(job);
  auto reply = client.Call(req);
  EXPECT_TRUE(reply.ok()) << reply.status();
  return reply.ok() ? reply->job_status() : proto::JobStatus();
}

proto::JobState Listed(Client& client, std::uint64_t job) {
  proto::Envelope req;
  req.mutable_list_jobs();
  auto reply = client.Call(req);
  EXPECT_TRUE(reply.ok()) << reply.status();
  if (reply.ok()) {
    for (const proto::JobStatus& s : reply->list_jobs_reply().jobs()) {
      if (s.job_id() == job) return s.state();
    }
  }
  return proto::JOB_STATE_UNSPECIFIED;
}

TEST(QueuedTest, AJobIsQueuedUntilAWorkerTakesItsFirstEvaluation) {
  test::MasterThread master(test::FastMasterOptions(test::TempDir("queued")));
  zmq::context_t context;
  zmq::socket_t sub(context, zmq::socket_type::sub);
  sub.set(zmq::sockopt::linger, 0);
  sub.set(zmq::sockopt::subscribe, "job.");
  sub.connect(master.status_endpoint());
  std::this_thread::sleep_for(300ms);  // the subscription reaches the master
  std::vector<proto::JobState> states;  // of the job's `state` events, in order
  std::uint64_t job = 0;
  auto receive = [&](std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < deadline) {
      std::vector<zmq::message_t> parts;
      sub.set(zmq::sockopt::rcvtimeo, 50);
      if (!zmq::recv_multipart(sub, std::back_inserter(parts))) continue;
      proto::StatusEvent event;
      if (parts.size() == 2 && parts[0].to_string() == "job." + std::to_string(job) + ".state" &&
          event.ParseFromArray(parts[1].data(), static_cast<int>(parts[1].size()))) {
        states.push_back(event.job().state());
      }
    }
  };
  Client client(master.endpoint(), 2000);
  job = test::Submit(client, test::SyntheticJob(100, 4));
  receive(500ms);
  EXPECT_EQ(Status(client, job).state(), proto::JOB_QUEUED);
  EXPECT_EQ(Listed(client, job), proto::JOB_QUEUED);
  ASSERT_EQ(states, std::vector<proto::JobState>{proto::JOB_QUEUED});

  test::WorkerThread worker(test::FastWorkerOptions(master.endpoint(), 2, 1));
  const proto::JobStatus done = test::WaitForJob(client, job, 30s);
  EXPECT_EQ(done.state(), proto::JOB_DONE);
  receive(500ms);
  ASSERT_GE(states.size(), 3u);
  EXPECT_EQ(states[1], proto::JOB_RUNNING);
  EXPECT_EQ(states.back(), proto::JOB_DONE);
}

}  // namespace
}  // namespace shepherd::service
