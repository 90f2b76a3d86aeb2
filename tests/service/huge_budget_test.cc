// A job with the largest budget a job may have does not hold the master's
// loop: another client is answered at once, and a budget above the cap is refused at submit
// with one line naming the field.
#include <chrono>
#include <future>
#include <limits>

#include "gtest/gtest.h"
#include "shepherd/engine/engine.h"
#include "shepherd/job/job_spec.h"
#include "test_util.h"

namespace shepherd::service {
namespace {

using namespace std::chrono_literals;

proto::JobSpec PistacchioJob(std::int64_t budget) {
  proto::JobSpec spec;
  spec.set_name("huge");
  spec.set_method(proto::METHOD_PISTACCHIO);
  spec.set_scenario("herding-c2");
  spec.set_budget(budget);
  spec.set_seed(1);
  return spec;
}

TEST(HugeBudgetTest, AJobAtTheBudgetCapLeavesOtherClientsServed) {
  const std::string dir = test::TempDir("huge-budget");
  MasterOptions options = test::FastMasterOptions(dir);
  options.engines = DefaultEngineFactory();  // the real Iterated F-race
  test::MasterThread master(std::move(options));
  // The submit builds the engine on the master's loop; it runs on its own client and thread.
  auto submitted = std::async(std::launch::async, [&] {
    Client submitter(master.endpoint(), 30000);
    return submitter.Submit(PistacchioJob(engine::kMaxBudget));
  });
  std::this_thread::sleep_for(100ms);  // the submit reaches the master first
  Client other(master.endpoint(), 10000);
  const auto start = std::chrono::steady_clock::now();
  auto jobs = other.Jobs();
  const auto waited = std::chrono::steady_clock::now() - start;
  ASSERT_TRUE(jobs.ok()) << jobs.status();
  // Generous: building the engine at the cap takes a few tens of milliseconds.
  EXPECT_LT(waited, 1s) << "ListJobs answered after "
                        << std::chrono::duration_cast<std::chrono::milliseconds>(waited).count()
                        << " ms";
  auto reply = submitted.get();
  ASSERT_TRUE(reply.ok()) << reply.status();
  auto status = other.Status(reply->job_id());
  ASSERT_TRUE(status.ok()) << status.status();
  EXPECT_EQ(status->state(), proto::JOB_QUEUED);  // open, and no worker has taken it
  EXPECT_EQ(status->budget(), engine::kMaxBudget);

  // Above the cap: refused with one line naming the field; the master keeps serving.
  Client third(master.endpoint(), 10000);
  auto refused = third.Submit(PistacchioJob(std::numeric_limits<std::int64_t>::max()));
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.status().code(), absl::StatusCode::kInvalidArgument) << refused.status();
  EXPECT_NE(refused.status().message().find("budget: must be at most 1000000000"), std::string::npos)
      << refused.status();
  EXPECT_EQ(refused.status().message().find('\n'), std::string::npos);
  ASSERT_TRUE(other.Jobs().ok());
  master.Stop();
  EXPECT_TRUE(master.status().ok()) << master.status();
}

}  // namespace
}  // namespace shepherd::service
