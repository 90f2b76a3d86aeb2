#include "shepherd/service/job_store.h"

#include <sqlite3.h>

#include <fstream>
#include <sstream>

#include "gtest/gtest.h"
#include "test_util.h"

namespace shepherd::service {
namespace {

EvaluationRecord Record(std::uint64_t job, std::uint64_t id, double cost) {
  EvaluationRecord r;
  r.job_id = job;
  r.evaluation_id = id;
  r.candidate = id / 2;
  r.instance_index = static_cast<int>(id % 2);
  r.instance = "herding-c2";
  r.seed = 0xFFFFFFFFFFFFFFF0ull + id;  // above 2^63: stored as the same 64 bits
  r.controller = "--nstates 1 --s0 1 --cle0 0";
  r.cost = cost;
  r.score = -cost;
  r.worker = "w1";
  r.wall_seconds = 0.004;
  r.finished_unix_ms = 1000 + static_cast<std::int64_t>(id);
  return r;
}

TEST(JobStoreTest, OwnersAreStoredAndOlderStoresGetTheColumn) {
  std::string dir = test::TempDir("store");
  const std::string path = dir + "/jobs.db";
  {
    auto store = JobStore::Open(path);
    ASSERT_TRUE(store.ok()) << store.status();
    ASSERT_TRUE((*store)->InsertJob(test::SyntheticJob(100, 1), 111).ok());
  }
  // Make it a store of before owners existed.
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(db, "ALTER TABLE jobs DROP COLUMN owner", nullptr, nullptr, nullptr),
            SQLITE_OK)
      << sqlite3_errmsg(db);
  sqlite3_close(db);
  auto store = JobStore::Open(path);
  ASSERT_TRUE(store.ok()) << store.status();
  auto old = (*store)->GetJob(1);
  ASSERT_TRUE(old.ok()) << old.status();
  EXPECT_EQ(old->owner(), "");
  auto id = (*store)->InsertJob(test::SyntheticJob(100, 2), 222, "10.0.0.7");
  ASSERT_TRUE(id.ok()) << id.status();
  auto jobs = (*store)->ListJobs();
  ASSERT_TRUE(jobs.ok());
  ASSERT_EQ(jobs->size(), 2u);
  EXPECT_EQ((*jobs)[1].owner(), "10.0.0.7");
  // Opening again leaves the column alone.
  store->reset();
  auto again = JobStore::Open(path);
  ASSERT_TRUE(again.ok()) << again.status();
  EXPECT_EQ((*again)->GetJob(*id)->owner(), "10.0.0.7");
}

TEST(JobStoreTest, JobsRoundTripAndUpdate) {
  std::string dir = test::TempDir("store");
  auto store = JobStore::Open(dir + "/jobs.db");
  ASSERT_TRUE(store.ok()) << store.status();
  proto::JobSpec spec = test::SyntheticJob(100, 7);
  auto a = (*store)->InsertJob(spec, 111);
  auto b = (*store)->InsertJob(spec, 222);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(*a, 1u);
  EXPECT_EQ(*b, 2u);
  auto job = (*store)->GetJob(*a);
  ASSERT_TRUE(job.ok());
  EXPECT_EQ(job->state(), proto::JOB_QUEUED);
  EXPECT_EQ(job->spec().budget(), 100);
  EXPECT_EQ(job->created_unix_ms(), 111);
  EXPECT_FALSE(job->has_best());

  job->set_state(proto::JOB_DONE);
  job->set_results(100);
  job->mutable_best()->set_controller("synthetic 0.3 0.6 0.5");
  job->mutable_best()->set_estimated_cost(-0.125);
  ASSERT_TRUE((*store)->UpdateJob(*job).ok());
  auto again = (*store)->GetJob(*a);
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(again->state(), proto::JOB_DONE);
  EXPECT_EQ(again->best().controller(), "synthetic 0.3 0.6 0.5");
  EXPECT_EQ(again->best().estimated_cost(), -0.125);
  auto all = (*store)->ListJobs();
  ASSERT_TRUE(all.ok());
  EXPECT_EQ(all->size(), 2u);
  EXPECT_TRUE(absl::IsNotFound((*store)->GetJob(99).status()));
  proto::JobStatus missing;
  missing.set_job_id(99);
  EXPECT_TRUE(absl::IsNotFound((*store)->UpdateJob(missing)));
}

TEST(JobStoreTest, EvaluationsAreJournaledOnceAndSurviveReopening) {
  std::string dir = test::TempDir("store");
  {
    auto store = JobStore::Open(dir + "/jobs.db");
    ASSERT_TRUE(store.ok());
    std::vector<EvaluationRecord> batch = {Record(1, 1, 0.5), Record(1, 2, 0.25)};
    ASSERT_TRUE((*store)->AppendEvaluations(batch).ok());
    // A duplicate (same job and evaluation) leaves the first result in place.
    std::vector<EvaluationRecord> dup = {Record(1, 2, 9.0), Record(1, 3, 0.125)};
    ASSERT_TRUE((*store)->AppendEvaluations(dup).ok());
    proto::JobStatus no_such_job;
    no_such_job.set_job_id(1);
    // Job 1 has no row: the checkpoint's transaction is rolled back as a whole.
    EXPECT_TRUE(absl::IsNotFound((*store)->SaveCheckpoint(no_such_job, "engine-bytes")));
  }
  auto store = JobStore::Open(dir + "/jobs.db");
  ASSERT_TRUE(store.ok());
  auto loaded = (*store)->LoadEvaluations(1);
  ASSERT_TRUE(loaded.ok());
  ASSERT_EQ(loaded->size(), 3u);
  EXPECT_EQ((*loaded)[1].cost, 0.25);
  EXPECT_EQ((*loaded)[1].seed, 0xFFFFFFFFFFFFFFF2ull);
  EXPECT_EQ((*loaded)[1].controller, "--nstates 1 --s0 1 --cle0 0");
  EXPECT_EQ(*(*store)->CountEvaluations(1), 3);
  EXPECT_EQ(*(*store)->CountEvaluations(2), 0);
  auto checkpoint = (*store)->LoadCheckpoint(1);
  ASSERT_TRUE(checkpoint.ok());
  EXPECT_FALSE(checkpoint->has_value());
}

TEST(JobStoreTest, EvaluationPagesStartAtTheirFirstIdAndKeepOrder) {
  auto store = JobStore::Open(test::TempDir("store") + "/jobs.db");
  ASSERT_TRUE(store.ok());
  std::vector<EvaluationRecord> batch;
  for (std::uint64_t id : {4, 0, 2, 1, 3}) batch.push_back(Record(1, id, 0.5 * id));
  batch.push_back(Record(2, 0, 9.0));  // another job's row is never returned
  ASSERT_TRUE((*store)->AppendEvaluations(batch).ok());
  auto ids = [&](std::uint64_t from, std::int64_t limit) {
    std::vector<std::uint64_t> out;
    auto page = (*store)->LoadEvaluationsFrom(1, from, limit);
    EXPECT_TRUE(page.ok()) << page.status();
    for (const EvaluationRecord& r : *page) out.push_back(r.evaluation_id);
    return out;
  };
  EXPECT_EQ(ids(0, 2), (std::vector<std::uint64_t>{0, 1}));
  EXPECT_EQ(ids(2, 10), (std::vector<std::uint64_t>{2, 3, 4}));
  EXPECT_EQ(ids(5, 10), (std::vector<std::uint64_t>{}));
  auto first = (*store)->LoadEvaluationsFrom(1, 3, 1);
  ASSERT_TRUE(first.ok());
  ASSERT_EQ(first->size(), 1u);
  EXPECT_EQ((*first)[0].cost, 1.5);
  EXPECT_EQ((*first)[0].seed, 0xFFFFFFFFFFFFFFF3ull);
  EXPECT_EQ((*first)[0].worker, "w1");
}

// Large batches go in as multi-row statements plus one-row ones for the rest: every row of
// every size of batch is stored exactly once, field for field, duplicates within the batch
// and of earlier rows included.
TEST(JobStoreTest, BatchesOfEverySizeStoreEveryRowOnce) {
  auto store = JobStore::Open(test::TempDir("store") + "/jobs.db");
  ASSERT_TRUE(store.ok());
  std::uint64_t next = 1;
  std::vector<EvaluationRecord> expected;
  for (int size : {1, 15, 16, 17, 33, 48, 100}) {
    std::vector<EvaluationRecord> batch;
    for (int k = 0; k < size; ++k) {
      EvaluationRecord r = Record(1, next, 0.001 * static_cast<double>(next));
      r.worker = "worker-" + std::to_string(next % 3);
      ++next;
      batch.push_back(r);
      expected.push_back(r);
    }
    // A repeat of a row of this batch and of the very first row: both ignored.
    EvaluationRecord again = batch.front();
    again.cost = 99.0;
    batch.insert(batch.begin() + size / 2 + 1, again);
    EvaluationRecord first = expected.front();
    first.cost = 98.0;
    batch.push_back(first);
    ASSERT_TRUE((*store)->AppendEvaluations(batch).ok()) << size;
  }
  auto loaded = (*store)->LoadEvaluations(1);
  ASSERT_TRUE(loaded.ok());
  ASSERT_EQ(loaded->size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    const EvaluationRecord& a = (*loaded)[i];
    const EvaluationRecord& b = expected[i];
    EXPECT_EQ(a.evaluation_id, b.evaluation_id);
    EXPECT_EQ(a.candidate, b.candidate);
    EXPECT_EQ(a.instance_index, b.instance_index);
    EXPECT_EQ(a.instance, b.instance);
    EXPECT_EQ(a.seed, b.seed);
    EXPECT_EQ(a.cost, b.cost) << a.evaluation_id;
    EXPECT_EQ(a.score, b.score);
    EXPECT_EQ(a.worker, b.worker);
    EXPECT_EQ(a.wall_seconds, b.wall_seconds);
    EXPECT_EQ(a.finished_unix_ms, b.finished_unix_ms);
    EXPECT_EQ(a.controller, b.controller);
  }
}

TEST(JobStoreTest, CheckpointsReplaceEachOtherAndKeepBinaryData) {
  std::string dir = test::TempDir("store");
  auto store = JobStore::Open(dir + "/jobs.db");
  ASSERT_TRUE(store.ok());
  auto id = (*store)->InsertJob(test::SyntheticJob(10, 1), 0);
  ASSERT_TRUE(id.ok());
  proto::JobStatus s;
  s.set_job_id(*id);
  s.set_state(proto::JOB_RUNNING);
  s.set_results(4);
  ASSERT_TRUE((*store)->SaveCheckpoint(s, std::string("first", 5)).ok());
  std::string binary("a\0b\xff", 4);
  ASSERT_TRUE((*store)->SaveCheckpoint(s, binary).ok());
  auto checkpoint = (*store)->LoadCheckpoint(*id);
  ASSERT_TRUE(checkpoint.ok() && checkpoint->has_value());
  EXPECT_EQ(**checkpoint, binary);
  EXPECT_EQ((*store)->GetJob(*id)->state(), proto::JOB_RUNNING);
}

TEST(JobStoreTest, AFinishedJobKeepsItsRowAndDropsItsCheckpoint) {
  std::string dir = test::TempDir("store");
  auto store = JobStore::Open(dir + "/jobs.db");
  ASSERT_TRUE(store.ok());
  auto id = (*store)->InsertJob(test::SyntheticJob(10, 1), 0);
  ASSERT_TRUE(id.ok());
  proto::JobStatus s;
  s.set_job_id(*id);
  s.set_state(proto::JOB_RUNNING);
  s.set_results(4);
  ASSERT_TRUE((*store)->SaveCheckpoint(s, "state").ok());
  s.set_state(proto::JOB_DONE);
  s.set_results(10);
  ASSERT_TRUE((*store)->FinishJob(s).ok());
  auto checkpoint = (*store)->LoadCheckpoint(*id);
  ASSERT_TRUE(checkpoint.ok());
  EXPECT_FALSE(checkpoint->has_value());
  EXPECT_EQ((*store)->GetJob(*id)->state(), proto::JOB_DONE);
  EXPECT_EQ((*store)->GetJob(*id)->results(), 10);
  s.set_job_id(*id + 1);  // no such job: refused, nothing changed
  EXPECT_FALSE((*store)->FinishJob(s).ok());
}

TEST(JobStoreTest, CsvHasEveryEvaluationWithExactCosts) {
  std::string dir = test::TempDir("store");
  auto store = JobStore::Open(dir + "/jobs.db");
  ASSERT_TRUE(store.ok());
  std::vector<EvaluationRecord> batch = {Record(3, 1, 0.1), Record(3, 2, 1.0 / 3.0)};
  ASSERT_TRUE((*store)->AppendEvaluations(batch).ok());
  ASSERT_TRUE((*store)->WriteEvaluationsCsv(3, dir + "/out.csv").ok());
  std::ifstream in(dir + "/out.csv");
  std::string header, line1, line2, extra;
  std::getline(in, header);
  std::getline(in, line1);
  std::getline(in, line2);
  EXPECT_FALSE(std::getline(in, extra));
  EXPECT_EQ(header,
            "job,evaluation,candidate,instance_index,instance,seed,cost,score,worker,wall_seconds");
  EXPECT_EQ(line2, "3,2,1,0,herding-c2,18446744073709551602,0.33333333333333331,"
                   "-0.33333333333333331,w1,0.004000");
  EXPECT_EQ(std::stod(line1.substr(line1.find(",0.1") + 1)), 0.1);
}

TEST(JobStoreTest, UnopenablePathIsNamed) {
  auto store = JobStore::Open("/nonexistent-dir/x/jobs.db");
  ASSERT_FALSE(store.ok());
  EXPECT_NE(store.status().message().find("/nonexistent-dir/x/jobs.db"), std::string::npos);
}

}  // namespace
}  // namespace shepherd::service

namespace shepherd::service {
namespace {

// A crash image of a store whose write-ahead log holds 40 result transactions: the files as a
// kill -9 leaves them (copied while the store is open, so the log is not merged).
std::string CrashImage(const std::string& name) {
  const std::string dir = test::TempDir(name);
  const std::string live = dir + "/live.db";
  auto store = JobStore::Open(live);
  EXPECT_TRUE(store.ok()) << store.status();
  EXPECT_TRUE((*store)->InsertJob(test::SyntheticJob(100, 1), 111).ok());
  for (std::uint64_t id = 0; id < 40; ++id) {
    std::vector<EvaluationRecord> one = {Record(1, id, 0.5)};
    EXPECT_TRUE((*store)->AppendEvaluations(one).ok());
  }
  std::filesystem::copy_file(live, dir + "/jobs.db");
  std::filesystem::copy_file(live + "-wal", dir + "/jobs.db-wal");
  return dir + "/jobs.db";
}

TEST(JobStoreTest, AnIntactLogDropsNothing) {
  const std::string path = CrashImage("wal-intact");
  auto store = JobStore::Open(path);
  ASSERT_TRUE(store.ok()) << store.status();
  EXPECT_EQ((*store)->wal_frames_dropped(), 0);
  EXPECT_EQ(*(*store)->CountEvaluations(1), 40);
}

TEST(JobStoreTest, ATornLogIsCountedNotSilent) {
  // Old code: SQLite kept the frames before the damaged one and the store said nothing.
  const std::string path = CrashImage("wal-torn");
  {
    // One byte of a page in the middle of the log.
    std::fstream wal(path + "-wal", std::ios::in | std::ios::out | std::ios::binary);
    wal.seekg(0, std::ios::end);
    const std::streamoff size = wal.tellg();
    wal.seekp(size / 2);
    char byte = 0;
    wal.seekg(size / 2);
    wal.read(&byte, 1);
    byte = static_cast<char>(byte ^ 0x5a);
    wal.seekp(size / 2);
    wal.write(&byte, 1);
  }
  auto store = JobStore::Open(path);
  ASSERT_TRUE(store.ok()) << store.status();
  EXPECT_GT((*store)->wal_frames_dropped(), 0);
  EXPECT_LT(*(*store)->CountEvaluations(1), 40);
}

TEST(JobStoreTest, JobsWithFewerRowsThanTheyRecordedAreListed) {
  const std::string dir = test::TempDir("gaps");
  auto store = JobStore::Open(dir + "/jobs.db");
  ASSERT_TRUE(store.ok()) << store.status();
  ASSERT_TRUE((*store)->InsertJob(test::SyntheticJob(100, 1), 111).ok());
  ASSERT_TRUE((*store)->InsertJob(test::SyntheticJob(100, 2), 111).ok());
  std::vector<EvaluationRecord> rows = {Record(1, 0, 1), Record(1, 1, 1), Record(2, 0, 1)};
  ASSERT_TRUE((*store)->AppendEvaluations(rows).ok());
  proto::JobStatus done;
  done.set_job_id(1);
  done.set_state(proto::JOB_DONE);
  done.set_results(5);  // two journaled
  ASSERT_TRUE((*store)->UpdateJob(done).ok());
  auto gaps = (*store)->JournalGaps();
  ASSERT_TRUE(gaps.ok()) << gaps.status();
  ASSERT_EQ(gaps->size(), 1u);
  EXPECT_EQ((*gaps)[0].job_id, 1u);
  EXPECT_EQ((*gaps)[0].state, proto::JOB_DONE);
  EXPECT_EQ((*gaps)[0].recorded, 5);
  EXPECT_EQ((*gaps)[0].journaled, 2);
}

TEST(JobStoreTest, SessionsCount) {
  const std::string dir = test::TempDir("sessions");
  auto store = JobStore::Open(dir + "/jobs.db");
  ASSERT_TRUE(store.ok()) << store.status();
  EXPECT_EQ(*(*store)->Session(), 0);
  EXPECT_EQ(*(*store)->BeginSession(), 1);
  EXPECT_EQ(*(*store)->BeginSession(), 2);
  EXPECT_EQ(*(*store)->Session(), 2);
}

}  // namespace
}  // namespace shepherd::service
