// The master with CURVE (docs/security.md), in one process: its sockets are CURVE servers with
// a ZAP handler; workers and clients with allowed, unknown or no keys; the status socket; the
// per-client limits per key; the roles of allowed/workers/ and allowed/clients/.
#include <chrono>
#include <filesystem>
#include <iterator>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "curve_test_util.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "shepherd/curve/curve.h"
#include "shepherd/status.pb.h"
#include "src/server_security.h"
#include "zmq.hpp"
#include "zmq_addon.hpp"

namespace shepherd::service {
namespace {

using namespace std::chrono_literals;
using ::testing::HasSubstr;
using ::testing::Not;
using test::Allow;
using test::CaptureLog;
using test::CurveMasterOptions;
using test::KeyRing;
using test::ListJobs;
using test::MakeKeys;

// --- the master with CURVE ---

TEST(CurveMasterTest, AllowedWorkerAndClientRunAJob) {
  KeyRing ring;
  test::MasterThread master(CurveMasterOptions(ring));
  worker::WorkerOptions wo = test::FastWorkerOptions(master.endpoint(), 2, 1);
  wo.curve = ring.Client("worker");
  test::WorkerThread worker(wo);
  Client client(master.endpoint(), 3000, ring.Client("alice"));
  const std::uint64_t job = test::Submit(client, test::SyntheticJob(120, 5));
  ASSERT_NE(job, 0u);
  proto::JobStatus status = test::WaitForJob(client, job, 20s);
  EXPECT_EQ(status.state(), proto::JOB_DONE);
  EXPECT_EQ(status.results(), 120);
  EXPECT_GE(worker.evaluations_run(), 120);
}

TEST(CurveMasterTest, ClientsWithoutAnAllowedKeyAreRefusedAndSubmitNothing) {
  auto log = CaptureLog();
  KeyRing ring;
  test::MasterThread master(CurveMasterOptions(ring));
  proto::Envelope submit;
  *submit.mutable_submit_job()->mutable_spec() = test::SyntheticJob(50, 1);

  Client no_key(master.endpoint(), 1000);
  auto plain = no_key.Call(submit);
  ASSERT_FALSE(plain.ok());
  EXPECT_TRUE(absl::IsUnavailable(plain.status())) << plain.status();
  EXPECT_THAT(std::string(plain.status().message()), HasSubstr("give --curve-master-key"));

  Client unknown(master.endpoint(), 1000, ring.Client("mallory"));
  auto refused = unknown.Call(submit);
  ASSERT_FALSE(refused.ok());
  EXPECT_TRUE(absl::IsUnavailable(refused.status())) << refused.status();
  EXPECT_THAT(std::string(refused.status().message()), HasSubstr("refused this peer's CURVE key"));

  // A client that knows a wrong master key cannot talk either.
  CurveClientKeys wrong = ring.Client("alice");
  wrong.server_public_key = ring.mallory.public_key;
  Client wrong_master(master.endpoint(), 500, wrong);
  EXPECT_FALSE(wrong_master.Call(submit).ok());

  // An unknown worker gets no work and is not listed.
  worker::WorkerOptions wo = test::FastWorkerOptions(master.endpoint(), 1, 2);
  wo.curve = ring.Client("mallory");
  test::WorkerThread intruder(wo);

  Client alice(master.endpoint(), 3000, ring.Client("alice"));
  auto jobs = alice.Call(ListJobs());
  ASSERT_TRUE(jobs.ok()) << jobs.status();
  EXPECT_EQ(jobs->list_jobs_reply().jobs_size(), 0);
  std::this_thread::sleep_for(300ms);  // the intruder has had time to say hello
  proto::Envelope list_workers;
  list_workers.mutable_list_workers();
  auto workers = alice.Call(list_workers);
  ASSERT_TRUE(workers.ok());
  EXPECT_EQ(workers->list_workers_reply().workers_size(), 0);
  EXPECT_EQ(intruder.evaluations_run(), 0);

  // Logged: who was refused (address and key), and the peer without CURVE.
  EXPECT_TRUE(log->Contains("refused 127.0.0.1: its CURVE public key " + ring.mallory.public_key +
                            " is not in " + ring.allowed))
      << log->All();
  // (Its address is read when the connection is accepted: best effort, not asserted.)
  EXPECT_TRUE(log->Contains(" on " + master.endpoint() + ": ")) << log->All();
  EXPECT_TRUE(log->Contains("does not speak CURVE")) << log->All();
}

TEST(CurveMasterTest, KeysAddedToTheAllowedFolderCountWithoutARestart) {
  KeyRing ring;
  test::MasterThread master(CurveMasterOptions(ring));
  Client before(master.endpoint(), 400, ring.Client("mallory"));
  EXPECT_FALSE(before.Call(ListJobs()).ok());
  std::filesystem::copy_file(ring.keys + "/mallory.pub", ring.allowed + "/mallory.pub");
  std::this_thread::sleep_for(1100ms);  // the folder is re-read at most once a second
  Client after(master.endpoint(), 3000, ring.Client("mallory"));
  EXPECT_TRUE(after.Call(ListJobs()).ok());
  std::filesystem::remove(ring.allowed + "/alice.pub");
  std::this_thread::sleep_for(1100ms);
  Client removed(master.endpoint(), 400, ring.Client("alice"));
  EXPECT_FALSE(removed.Call(ListJobs()).ok());
}

// The ZAP User-Id of a connection is the name of its allowed .pub file: a ROUTER set up as the
// master sets up its own sees it on every message (the property per-client limits read).
TEST(CurveMasterTest, TheAllowedKeysNameIsTheUserId) {
  KeyRing ring;
  zmq::context_t context;
  std::unique_ptr<ServerSecurity> security;  // outlives the socket
  zmq::socket_t router(context, zmq::socket_type::router);
  router.set(zmq::sockopt::linger, 0);
  auto started = ServerSecurity::Start(context, ring.Server(), {{&router, "tcp://127.0.0.1:*"}});
  ASSERT_TRUE(started.ok()) << started.status();
  security = std::move(*started);
  router.bind("tcp://127.0.0.1:*");
  zmq::socket_t dealer(context, zmq::socket_type::dealer);
  dealer.set(zmq::sockopt::linger, 0);
  ASSERT_TRUE(ApplyCurveClient(dealer.handle(), ring.Client("alice")).ok());
  dealer.connect(router.get(zmq::sockopt::last_endpoint));
  dealer.send(zmq::str_buffer("hello"));
  router.set(zmq::sockopt::rcvtimeo, 3000);
  std::vector<zmq::message_t> parts;
  ASSERT_TRUE(zmq::recv_multipart(router, std::back_inserter(parts)));
  ASSERT_EQ(parts.size(), 2u);
  EXPECT_EQ(parts[1].to_string(), "hello");
  EXPECT_STREQ(parts[1].gets("User-Id"), "alice");
}

TEST(CurveMasterTest, StatusEventsOnlyReachAllowedSubscribers) {
  KeyRing ring;
  test::MasterThread master(CurveMasterOptions(ring));
  worker::WorkerOptions wo = test::FastWorkerOptions(master.endpoint(), 2, 3);
  wo.curve = ring.Client("worker");
  test::WorkerThread worker(wo);
  zmq::context_t context;
  auto subscriber = [&](const CurveClientKeys* keys) {
    auto sub = std::make_unique<zmq::socket_t>(context, zmq::socket_type::sub);
    sub->set(zmq::sockopt::linger, 0);
    if (keys) {
      EXPECT_TRUE(ApplyCurveClient(sub->handle(), *keys).ok());
    }
    sub->set(zmq::sockopt::subscribe, "");
    sub->connect(master.status_endpoint());
    return sub;
  };
  const CurveClientKeys alice = ring.Client("alice");
  const CurveClientKeys mallory = ring.Client("mallory");
  auto allowed = subscriber(&alice);
  auto unknown = subscriber(&mallory);
  auto plain = subscriber(nullptr);
  int got[3] = {0, 0, 0};
  zmq::socket_t* subs[3] = {allowed.get(), unknown.get(), plain.get()};
  bool done = false;
  std::uint64_t job = 0;
  // Receives on all three until `until` holds or `timeout` passes.
  auto receive = [&](auto until, std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < deadline && !until()) {
      zmq::pollitem_t items[3];
      for (int i = 0; i < 3; ++i) items[i] = {subs[i]->handle(), 0, ZMQ_POLLIN, 0};
      zmq::poll(items, 3, 50ms);
      for (int i = 0; i < 3; ++i) {
        if (!(items[i].revents & ZMQ_POLLIN)) continue;
        std::vector<zmq::message_t> parts;
        if (!zmq::recv_multipart(*subs[i], std::back_inserter(parts),
                                 zmq::recv_flags::dontwait)) {
          continue;
        }
        ++got[i];
        proto::StatusEvent event;
        if (i == 0 && job != 0 && parts.size() == 2 &&
            event.ParseFromArray(parts[1].data(), static_cast<int>(parts[1].size())) &&
            event.has_job() && event.job().job_id() == job &&
            event.job().state() == proto::JOB_DONE) {
          done = true;
        }
      }
    }
  };
  // First the master's beat (every second) reaches the allowed subscriber: it is connected.
  receive([&] { return got[0] > 0; }, 5000ms);
  ASSERT_GT(got[0], 0) << "the allowed subscriber received nothing";
  Client client(master.endpoint(), 3000, alice);
  job = test::Submit(client, test::SyntheticJob(200, 9));
  receive([&] { return done; }, 20000ms);
  EXPECT_TRUE(done) << "the allowed subscriber did not see the job end";
  EXPECT_GT(got[0], 1);
  EXPECT_EQ(got[1], 0) << "a subscriber with an unknown key received status events";
  EXPECT_EQ(got[2], 0) << "a subscriber without a key received status events";
}

// The limits and CURVE together: with keys, a client is its key's name, so two clients on one
// host (one IP address) have an allowance each, and the refusal names the key.
TEST(CurveMasterTest, ThePerClientLimitCountsPerKey) {
  KeyRing ring;
  std::filesystem::copy_file(ring.keys + "/mallory.pub", ring.allowed + "/mallory.pub");
  MasterOptions options = CurveMasterOptions(ring);
  options.max_open_jobs_per_client = 2;
  test::MasterThread master(options);  // no workers: submitted jobs stay open
  Client alice(master.endpoint(), 3000, ring.Client("alice"));
  Client mallory(master.endpoint(), 3000, ring.Client("mallory"));
  proto::Envelope submit;
  *submit.mutable_submit_job()->mutable_spec() = test::SyntheticJob(50, 1);
  ASSERT_TRUE(alice.Call(submit).ok());
  ASSERT_TRUE(alice.Call(submit).ok());
  auto third = alice.Call(submit);
  ASSERT_FALSE(third.ok());
  EXPECT_TRUE(absl::IsResourceExhausted(third.status())) << third.status();
  EXPECT_THAT(std::string(third.status().message()), HasSubstr("client alice has 2 open jobs"));
  // Same address, another key: its own allowance.
  EXPECT_TRUE(mallory.Call(submit).ok());
  EXPECT_TRUE(mallory.Call(submit).ok());
  EXPECT_FALSE(mallory.Call(submit).ok());
  auto jobs = alice.Call(ListJobs());
  ASSERT_TRUE(jobs.ok());
  ASSERT_EQ(jobs->list_jobs_reply().jobs_size(), 4);
  EXPECT_EQ(jobs->list_jobs_reply().jobs(0).owner(), "alice");
  EXPECT_EQ(jobs->list_jobs_reply().jobs(3).owner(), "mallory");
}


// --- roles: workers/ and clients/ ---

TEST(CurveMasterTest, RolesLimitWhatAKeyMayDo) {
  auto log = CaptureLog();
  KeyRing ring;
  MakeKeys(ring.keys, "node");
  MakeKeys(ring.keys, "carol");
  Allow(ring, "node", "workers");
  Allow(ring, "carol", "clients");
  test::MasterThread master(CurveMasterOptions(ring));

  // A worker key runs evaluations of a client key's job.
  worker::WorkerOptions wo = test::FastWorkerOptions(master.endpoint(), 2, 1);
  wo.curve = ring.Client("node");
  test::WorkerThread node(wo);
  Client carol(master.endpoint(), 3000, ring.Client("carol"));
  const std::uint64_t job = test::Submit(carol, test::SyntheticJob(60, 4));
  ASSERT_NE(job, 0u);
  EXPECT_EQ(test::WaitForJob(carol, job, 20s).state(), proto::JOB_DONE);
  EXPECT_GE(node.evaluations_run(), 60);

  // The worker key may not act as a client: not submit, list, read or cancel.
  Client as_client(master.endpoint(), 3000, ring.Client("node"));
  proto::Envelope submit;
  *submit.mutable_submit_job()->mutable_spec() = test::SyntheticJob(50, 1);
  auto submitted = as_client.Call(submit);
  ASSERT_FALSE(submitted.ok());
  EXPECT_TRUE(absl::IsPermissionDenied(submitted.status())) << submitted.status();
  EXPECT_THAT(std::string(submitted.status().message()), HasSubstr("'node' is a worker key"));
  EXPECT_TRUE(absl::IsPermissionDenied(as_client.Call(ListJobs()).status()));
  proto::Envelope cancel;
  cancel.mutable_cancel_job()->set_job_id(job);
  EXPECT_TRUE(absl::IsPermissionDenied(as_client.Call(cancel).status()));
  auto jobs = carol.Call(ListJobs());
  ASSERT_TRUE(jobs.ok());
  EXPECT_EQ(jobs->list_jobs_reply().jobs_size(), 1);  // nothing was submitted by node

  // The client key may not run as a worker: the worker stops with the reason, having run nothing.
  worker::WorkerOptions fake = test::FastWorkerOptions(master.endpoint(), 1, 2);
  fake.curve = ring.Client("carol");
  test::WorkerThread impostor(fake);
  const std::uint64_t second = test::Submit(carol, test::SyntheticJob(40, 5));
  ASSERT_NE(second, 0u);
  std::optional<absl::Status> exit = impostor.WaitForExit(5000ms);
  ASSERT_TRUE(exit.has_value()) << "a worker with a client key kept running";
  EXPECT_TRUE(absl::IsPermissionDenied(*exit)) << *exit;
  EXPECT_THAT(std::string(exit->message()), HasSubstr("'carol' is a client key"));
  EXPECT_EQ(impostor.evaluations_run(), 0);
  EXPECT_EQ(test::WaitForJob(carol, second, 20s).state(), proto::JOB_DONE);
  proto::Envelope list_workers;
  list_workers.mutable_list_workers();
  auto workers = carol.Call(list_workers);
  ASSERT_TRUE(workers.ok());
  EXPECT_EQ(workers->list_workers_reply().workers_size(), 1);
  EXPECT_TRUE(log->Contains("is a client key (clients/carol.pub)")) << log->All();
}

TEST(CurveMasterTest, ClientKeysCancelOnlyTheirOwnJobs) {
  KeyRing ring;  // alice at the top of the folder
  MakeKeys(ring.keys, "carol");
  MakeKeys(ring.keys, "dave");
  Allow(ring, "carol", "clients");
  Allow(ring, "dave", "clients");
  test::MasterThread master(CurveMasterOptions(ring));  // no workers: jobs stay open
  Client carol(master.endpoint(), 3000, ring.Client("carol"));
  Client dave(master.endpoint(), 3000, ring.Client("dave"));
  Client alice(master.endpoint(), 3000, ring.Client("alice"));
  const std::uint64_t first = test::Submit(carol, test::SyntheticJob(50, 1));
  const std::uint64_t second = test::Submit(carol, test::SyntheticJob(50, 2));
  ASSERT_NE(first, 0u);
  ASSERT_NE(second, 0u);
  auto cancel = [](Client& client, std::uint64_t job) {
    proto::Envelope e;
    e.mutable_cancel_job()->set_job_id(job);
    return client.Call(e);
  };
  auto refused = cancel(dave, first);
  ASSERT_FALSE(refused.ok());
  EXPECT_TRUE(absl::IsPermissionDenied(refused.status())) << refused.status();
  EXPECT_THAT(std::string(refused.status().message()),
              HasSubstr("job " + std::to_string(first) + " belongs to 'carol'"));
  auto own = cancel(carol, first);
  ASSERT_TRUE(own.ok()) << own.status();
  EXPECT_EQ(own->job_status().state(), proto::JOB_CANCELLED);
  auto by_top_level_key = cancel(alice, second);
  ASSERT_TRUE(by_top_level_key.ok()) << by_top_level_key.status();
  EXPECT_EQ(by_top_level_key->job_status().state(), proto::JOB_CANCELLED);
  EXPECT_TRUE(absl::IsNotFound(cancel(dave, 999).status()));  // unknown stays NotFound
}

TEST(CurveMasterTest, WorkerKeysMayNotReadTheStatusSocket) {
  auto log = CaptureLog();
  KeyRing ring;
  MakeKeys(ring.keys, "node");
  MakeKeys(ring.keys, "carol");
  Allow(ring, "node", "workers");
  Allow(ring, "carol", "clients");
  test::MasterThread master(CurveMasterOptions(ring));
  zmq::context_t context;
  auto subscriber = [&](const std::string& name) {
    auto sub = std::make_unique<zmq::socket_t>(context, zmq::socket_type::sub);
    sub->set(zmq::sockopt::linger, 0);
    EXPECT_TRUE(ApplyCurveClient(sub->handle(), ring.Client(name)).ok());
    sub->set(zmq::sockopt::subscribe, "");
    sub->connect(master.status_endpoint());
    return sub;
  };
  auto carol = subscriber("carol");
  auto node = subscriber("node");
  auto alice = subscriber("alice");  // top of the folder: may do anything
  zmq::socket_t* subs[3] = {carol.get(), node.get(), alice.get()};
  int got[3] = {0, 0, 0};
  // The master beats every second: 3 s give the allowed subscribers several events.
  const auto deadline = std::chrono::steady_clock::now() + 3000ms;
  while (std::chrono::steady_clock::now() < deadline) {
    zmq::pollitem_t items[3];
    for (int i = 0; i < 3; ++i) items[i] = {subs[i]->handle(), 0, ZMQ_POLLIN, 0};
    zmq::poll(items, 3, 50ms);
    for (int i = 0; i < 3; ++i) {
      std::vector<zmq::message_t> parts;
      if ((items[i].revents & ZMQ_POLLIN) &&
          zmq::recv_multipart(*subs[i], std::back_inserter(parts), zmq::recv_flags::dontwait)) {
        ++got[i];
      }
    }
  }
  EXPECT_GT(got[0], 0) << "a client key received no status event";
  EXPECT_GT(got[2], 0) << "a key at the top of the folder received no status event";
  EXPECT_EQ(got[1], 0) << "a worker key received status events";
  EXPECT_TRUE(log->Contains("'node' is a worker key (workers/) and may not read the status socket"))
      << log->All();
}

}  // namespace
}  // namespace shepherd::service
