// The master's dispatch: a batch smaller than the workers' credit is spread over every idle
// worker thread instead of filling the first worker's prefetch (a race step of a few
// configurations must run in parallel, not queue behind one worker).
#include <map>

#include "gtest/gtest.h"
#include "shepherd/service/job_store.h"
#include "test_util.h"

namespace shepherd::service {
namespace {

using namespace std::chrono_literals;

int Workers(Client& client) {
  proto::Envelope req;
  req.mutable_list_workers();
  auto reply = client.Call(req);
  return reply.ok() ? reply->list_workers_reply().workers_size() : -1;
}

TEST(DispatchTest, SmallBatchesAreSpreadOverIdleWorkers) {
  const std::string dir = test::TempDir("dispatch");
  test::MasterThread master(test::FastMasterOptions(dir));
  Client client(master.endpoint(), 2000);
  std::vector<std::unique_ptr<test::WorkerThread>> workers;
  for (const char* id : {"worker-a", "worker-b"}) {
    worker::WorkerOptions o = test::FastWorkerOptions(master.endpoint(), 1);
    o.prefetch = 8;  // credit 8 each: either worker alone could take a whole generation
    o.worker_id = id;
    workers.push_back(std::make_unique<test::WorkerThread>(o));
  }
  const auto deadline = std::chrono::steady_clock::now() + 5s;
  while (Workers(client) < 2 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(10ms);
  }
  ASSERT_EQ(Workers(client), 2);
  proto::JobSpec spec = test::SyntheticJob(40, 3);
  spec.mutable_engine()->mutable_evolution()->set_population(4);  // generations of 4
  spec.mutable_engine()->mutable_evolution()->set_seeds_per_generation(1);
  const std::uint64_t job = test::Submit(client, spec);
  ASSERT_EQ(test::WaitForJob(client, job, 20s).state(), proto::JOB_DONE);

  auto store = JobStore::Open(dir + "/jobs.db");
  ASSERT_TRUE(store.ok());
  auto records = (*store)->LoadEvaluations(job);
  ASSERT_TRUE(records.ok());
  ASSERT_EQ(records->size(), 40u);
  std::sort(records->begin(), records->end(),
            [](const auto& a, const auto& b) { return a.evaluation_id < b.evaluation_id; });
  // Each generation (4 consecutive ids) is dispatched when both workers are idle: 2 each.
  for (std::size_t g = 0; g < 10; ++g) {
    std::map<std::string, int> per_worker;
    for (std::size_t i = 4 * g; i < 4 * g + 4; ++i) ++per_worker[(*records)[i].worker];
    EXPECT_EQ(per_worker["worker-a"], 2) << "generation " << g;
    EXPECT_EQ(per_worker["worker-b"], 2) << "generation " << g;
  }
}

}  // namespace
}  // namespace shepherd::service
