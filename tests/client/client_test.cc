// The client library's typed calls against a real master (synthetic engine, workers on
// threads): what each call returns, its paging, and its errors.
#include "shepherd/client/client.h"

#include <chrono>
#include <fstream>
#include <iterator>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "shepherd/client/status_watch.h"
#include "shepherd/wire/wire.h"
#include "test_util.h"

namespace shepherd::client {
namespace {

using namespace std::chrono_literals;
namespace st = service::test;
using ::testing::HasSubstr;

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

bool Finished(proto::JobState s) {
  return s == proto::JOB_DONE || s == proto::JOB_FAILED || s == proto::JOB_CANCELLED;
}

// Options of a master that keeps any number of one client's jobs open.
service::MasterOptions OpenMasterOptions(const std::string& name) {
  service::MasterOptions options = st::FastMasterOptions(st::TempDir(name));
  options.max_open_jobs_per_client = 0;
  return options;
}

TEST(ClientTest, SubmitStatusResultAndEvaluationsOfAFinishedJob) {
  st::MasterThread master(st::FastMasterOptions(st::TempDir("client-run")));
  st::WorkerThread worker(st::FastWorkerOptions(master.endpoint(), 2, 4));
  Client client(master.endpoint(), 2000);
  auto submitted = client.Submit(st::SyntheticJob(60, 5));
  ASSERT_TRUE(submitted.ok()) << submitted.status();
  const std::uint64_t job = submitted->job_id();
  EXPECT_EQ(job, 1u);
  ASSERT_EQ(st::WaitForJob(client, job, 30s).state(), proto::JOB_DONE);

  auto status = client.Status(job);
  ASSERT_TRUE(status.ok()) << status.status();
  EXPECT_EQ(status->job_id(), job);
  EXPECT_EQ(status->state(), proto::JOB_DONE);
  EXPECT_EQ(status->results(), 60);
  ASSERT_TRUE(status->has_best());

  auto result = client.Result(job);
  ASSERT_TRUE(result.ok()) << result.status();
  EXPECT_EQ(result->status().job_id(), job);
  EXPECT_EQ(result->best().controller(), status->best().controller());
  ASSERT_FALSE(result->evaluations_csv().empty());

  auto paged = client.Evaluations(job, 7);  // 9 pages
  ASSERT_TRUE(paged.ok()) << paged.status();
  ASSERT_EQ(paged->size(), 60u);
  for (std::size_t i = 1; i < paged->size(); ++i) {
    EXPECT_LT((*paged)[i - 1].evaluation_id(), (*paged)[i].evaluation_id());
  }
  auto whole = client.Evaluations(job);  // the master's page: one page
  ASSERT_TRUE(whole.ok()) << whole.status();
  ASSERT_EQ(whole->size(), paged->size());
  for (std::size_t i = 0; i < whole->size(); ++i) {
    EXPECT_EQ((*whole)[i].SerializeAsString(), (*paged)[i].SerializeAsString()) << i;
  }
  // The client's CSV is the master's file, byte for byte.
  const std::string on_master = ReadFile(result->evaluations_csv());
  ASSERT_FALSE(on_master.empty());
  EXPECT_EQ(EvaluationsCsv(job, *paged), on_master);
}

TEST(ClientTest, EvaluationsPageStartsAtTheGivenEvaluationAndSaysWhetherMoreFollow) {
  st::MasterThread master(st::FastMasterOptions(st::TempDir("client-pages")));
  st::WorkerThread worker(st::FastWorkerOptions(master.endpoint(), 2, 6));
  Client client(master.endpoint(), 2000);
  auto submitted = client.Submit(st::SyntheticJob(30, 8));
  ASSERT_TRUE(submitted.ok()) << submitted.status();
  const std::uint64_t job = submitted->job_id();
  ASSERT_EQ(st::WaitForJob(client, job, 30s).state(), proto::JOB_DONE);
  auto all = client.Evaluations(job);
  ASSERT_TRUE(all.ok()) << all.status();
  ASSERT_EQ(all->size(), 30u);

  auto middle = client.EvaluationsPage(job, (*all)[10].evaluation_id(), 5);
  ASSERT_TRUE(middle.ok()) << middle.status();
  EXPECT_EQ(middle->job_id(), job);
  ASSERT_EQ(middle->rows_size(), 5);
  EXPECT_EQ(middle->rows(0).evaluation_id(), (*all)[10].evaluation_id());
  EXPECT_EQ(middle->rows(4).evaluation_id(), (*all)[14].evaluation_id());
  EXPECT_TRUE(middle->more());

  auto tail = client.EvaluationsPage(job, all->back().evaluation_id(), 5);
  ASSERT_TRUE(tail.ok()) << tail.status();
  ASSERT_EQ(tail->rows_size(), 1);
  EXPECT_FALSE(tail->more());
}

TEST(ClientTest, JobsComeInIdOrderAcrossPagesAndLastKeepsTheNewest) {
  st::MasterThread master(OpenMasterOptions("client-jobs"));
  Client client(master.endpoint(), 2000);  // no worker: the jobs stay queued
  for (int i = 0; i < 9; ++i) {
    auto submitted = client.Submit(st::SyntheticJob(40, static_cast<std::uint64_t>(i)));
    ASSERT_TRUE(submitted.ok()) << submitted.status();
  }
  auto ids = [](const proto::ListJobsReply& reply) {
    std::vector<std::uint64_t> out;
    for (const proto::JobStatus& j : reply.jobs()) out.push_back(j.job_id());
    return out;
  };
  auto paged = client.Jobs(0, 4);  // 3 pages
  ASSERT_TRUE(paged.ok()) << paged.status();
  EXPECT_EQ(ids(*paged), (std::vector<std::uint64_t>{1, 2, 3, 4, 5, 6, 7, 8, 9}));
  EXPECT_FALSE(paged->more());

  auto last = client.Jobs(3, 4);
  ASSERT_TRUE(last.ok()) << last.status();
  EXPECT_EQ(ids(*last), (std::vector<std::uint64_t>{7, 8, 9}));

  auto more_than_all = client.Jobs(20);
  ASSERT_TRUE(more_than_all.ok()) << more_than_all.status();
  EXPECT_EQ(more_than_all->jobs_size(), 9);

  auto page = client.JobsPage(5, 2);
  ASSERT_TRUE(page.ok()) << page.status();
  EXPECT_EQ(ids(*page), (std::vector<std::uint64_t>{5, 6}));
  EXPECT_TRUE(page->more());
}

TEST(ClientTest, CancelEndsAQueuedJob) {
  st::MasterThread master(st::FastMasterOptions(st::TempDir("client-cancel")));
  Client client(master.endpoint(), 2000);  // no worker: the job stays queued
  auto submitted = client.Submit(st::SyntheticJob(40, 1));
  ASSERT_TRUE(submitted.ok()) << submitted.status();
  auto cancelled = client.Cancel(submitted->job_id());
  ASSERT_TRUE(cancelled.ok()) << cancelled.status();
  EXPECT_EQ(cancelled->job_id(), submitted->job_id());
  EXPECT_EQ(cancelled->state(), proto::JOB_CANCELLED);
  auto status = client.Status(submitted->job_id());
  ASSERT_TRUE(status.ok()) << status.status();
  EXPECT_EQ(status->state(), proto::JOB_CANCELLED);
}

TEST(ClientTest, TheMastersRefusalsKeepTheirKind) {
  st::MasterThread master(st::FastMasterOptions(st::TempDir("client-errors")));
  Client client(master.endpoint(), 2000);
  EXPECT_TRUE(absl::IsNotFound(client.Status(99).status())) << client.Status(99).status();
  EXPECT_TRUE(absl::IsNotFound(client.Cancel(99).status()));
  EXPECT_TRUE(absl::IsNotFound(client.Result(99).status()));
  EXPECT_TRUE(absl::IsNotFound(client.EvaluationsPage(99, 0, 0).status()));
  EXPECT_TRUE(absl::IsNotFound(client.Evaluations(99).status()));
  proto::JobSpec no_method = st::SyntheticJob(40, 1);
  no_method.clear_method();
  auto refused = client.Submit(no_method);
  EXPECT_TRUE(absl::IsInvalidArgument(refused.status())) << refused.status();
  EXPECT_THAT(std::string(refused.status().message()), HasSubstr("method"));
}

TEST(ClientTest, NoMasterIsUnavailableAfterTheTimeout) {
  Client client("tcp://127.0.0.1:1", 200);
  const auto start = std::chrono::steady_clock::now();
  auto status = client.Status(1);
  EXPECT_GE(std::chrono::steady_clock::now() - start, 190ms);  // the timeout, to the ms
  EXPECT_TRUE(absl::IsUnavailable(status.status())) << status.status();
  EXPECT_THAT(std::string(status.status().message()),
              HasSubstr("no reply from the master at tcp://127.0.0.1:1 within 200 ms"));
}

TEST(ClientTest, WorkersAndMasterInfo) {
  st::MasterThread master(st::FastMasterOptions(st::TempDir("client-workers")));
  Client client(master.endpoint(), 2000);
  auto info = client.MasterInfo();
  ASSERT_TRUE(info.ok()) << info.status();
  EXPECT_EQ(info->protocol_version(), wire::kProtocolVersion);
  auto status_endpoint = client.StatusEndpoint();
  ASSERT_TRUE(status_endpoint.ok()) << status_endpoint.status();
  EXPECT_EQ(*status_endpoint, master.status_endpoint());

  auto none = client.Workers();
  ASSERT_TRUE(none.ok()) << none.status();
  EXPECT_EQ(none->workers_size(), 0);
  st::WorkerThread worker(st::FastWorkerOptions(master.endpoint(), 3));
  proto::ListWorkersReply workers;
  const auto deadline = std::chrono::steady_clock::now() + 10s;
  while (workers.workers_size() == 0 && std::chrono::steady_clock::now() < deadline) {
    auto reply = client.Workers();
    ASSERT_TRUE(reply.ok()) << reply.status();
    workers = *reply;
    if (workers.workers_size() == 0) std::this_thread::sleep_for(20ms);
  }
  ASSERT_EQ(workers.workers_size(), 1);
  EXPECT_EQ(workers.workers(0).threads(), 3);
}

TEST(ClientTest, StatusWatchFollowsItsJobToTheEndAndOnlyItsJob) {
  st::MasterThread master(st::FastMasterOptions(st::TempDir("client-watch")));
  Client client(master.endpoint(), 2000);
  auto submitted = client.Submit(st::SyntheticJob(200, 2));
  ASSERT_TRUE(submitted.ok()) << submitted.status();
  const std::uint64_t job = submitted->job_id();
  auto watch = StatusWatch::Open(client, job);
  ASSERT_TRUE(watch.ok()) << watch.status();
  auto other = StatusWatch::Open(client, job + 1);
  ASSERT_TRUE(other.ok()) << other.status();
  st::WorkerThread worker(st::FastWorkerOptions(master.endpoint(), 2, 3));

  int events = 0;
  std::optional<proto::JobStatus> last;
  const auto deadline = std::chrono::steady_clock::now() + 30s;
  while (!(last && Finished(last->state())) && std::chrono::steady_clock::now() < deadline) {
    auto next = (*watch)->Next(500ms);
    ASSERT_TRUE(next.ok()) << next.status();
    if (!next->has_value()) continue;
    EXPECT_EQ((*next)->job_id(), job);
    last = **next;
    ++events;
  }
  ASSERT_TRUE(last.has_value());
  EXPECT_GE(events, 1);
  EXPECT_EQ(last->state(), proto::JOB_DONE);
  EXPECT_EQ(last->results(), 200);
  auto nothing = (*other)->Next(100ms);
  ASSERT_TRUE(nothing.ok()) << nothing.status();
  EXPECT_FALSE(nothing->has_value()) << (*nothing)->DebugString();
}

// A request over the protocol's cap is refused by the client, naming the cap, instead
// of waiting for a reply that never comes ("no reply ... is it running?").
TEST(ClientTest, ARequestOverTheCapNamesTheCap) {
  Client client("tcp://127.0.0.1:1", 5000);
  proto::JobSpec spec;
  spec.set_name(std::string(wire::kMaxMessageBytes + 1, 'n'));
  auto reply = client.Submit(spec);
  ASSERT_FALSE(reply.ok());
  EXPECT_EQ(reply.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(reply.status().message()), HasSubstr("over the cap of 16 MiB"));
}

}  // namespace
}  // namespace shepherd::client
