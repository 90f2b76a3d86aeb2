// The master's state directory: owned by one master, its loss never
// silent, an unreadable checkpoint rebuilt from the journal, a damaged journal reported.
// Synthetic engine, zero-cost workers, loopback.
#include <sqlite3.h>

#include <fstream>
#include <sstream>

#include "gtest/gtest.h"
#include "process.h"

namespace shepherd::e2e {
namespace {

namespace fs = std::filesystem;

std::string TempDir(const std::string& name) { return UniqueTempDir("state-" + name); }

std::string JobFile(const std::string& dir, int budget = 2000) {
  const std::string path = dir + "/job.txtpb";
  std::ofstream(path) << "name: \"state\"\nmethod: METHOD_EVOCMY\nscenario: \"herding-c2\"\n"
                      << "budget: " << budget << "\nseed: 11\n";
  return path;
}

// A master (synthetic engine) on `state` that is expected to refuse to start: its exit code
// and the last line of its output.
std::pair<int, std::string> StartRefused(const std::string& state,
                                         std::vector<std::string> extra = {}) {
  std::vector<std::string> args = {SyntheticMasterBinary(), "--listen", "tcp://127.0.0.1:*",
                                   "--status", "tcp://127.0.0.1:*", "--state-dir", state};
  args.insert(args.end(), extra.begin(), extra.end());
  const std::string log = state + "/../refused.log";
  fs::remove(log);
  Process p(args, log);
  const int code = p.Wait(std::chrono::milliseconds(10000));
  std::string out = Trim(ReadAll(log));
  return {code, out.substr(out.rfind('\n') == std::string::npos ? 0 : out.rfind('\n') + 1)};
}

std::unique_ptr<Process> Master(const std::string& state, MasterEndpoints* ep,
                                std::vector<std::string> extra = {}) {
  return StartMaster(state, "tcp://127.0.0.1:*", "tcp://127.0.0.1:*", ep, std::move(extra),
                     SyntheticMasterBinary());
}

// Submits the job and stops the master cleanly (SIGTERM): the directory held a job.
void StoreOneJob(const std::string& dir, const std::string& state, int budget = 2000) {
  MasterEndpoints ep;
  auto master = Master(state, &ep);
  CommandResult submit = RunCli("submit " + JobFile(dir, budget) + " --master " + ep.listen);
  ASSERT_EQ(submit.exit_code, 0) << submit.output;
  master->Kill(SIGTERM);
  ASSERT_EQ(master->Wait(), 0);
}

// Runs job 1 of the master on `state` to its end with one zero-cost worker; returns the best
// design as `shepherd result` prints it (without the CSV's path).
std::string FinishJob(const std::string& dir, const std::string& state,
                      std::vector<std::string> extra = {}) {
  MasterEndpoints ep;
  auto master = Master(state, &ep, std::move(extra));
  auto worker = StartWorker(ep.listen, 2, dir + "/worker.log", {"--zero-cost"});
  const std::string m = " --master " + ep.listen;
  CommandResult watch = RunCli("watch 1" + m);
  EXPECT_EQ(watch.exit_code, 0) << watch.output;
  CommandResult result = RunCli("result 1" + m);
  EXPECT_EQ(result.exit_code, 0) << result.output;
  std::istringstream lines(result.output);
  std::string line, design;
  while (std::getline(lines, line)) {
    if (line.rfind("evaluations: ", 0) != 0) design += line + "\n";
  }
  EXPECT_NE(design.find("best design: synthetic"), std::string::npos) << result.output;
  return design;
}

// The first column of the first row of `sql`'s answer (-1 on error).
long long SqlValue(const std::string& db_path, const std::string& sql) {
  sqlite3* db = nullptr;
  long long v = -1;
  if (sqlite3_open_v2(db_path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr) == SQLITE_OK) {
    sqlite3_stmt* s = nullptr;
    if (sqlite3_prepare_v2(db, sql.c_str(), -1, &s, nullptr) == SQLITE_OK &&
        sqlite3_step(s) == SQLITE_ROW) {
      v = sqlite3_column_int64(s, 0);
    }
    sqlite3_finalize(s);
  }
  sqlite3_close(db);
  return v;
}

void Sql(const std::string& db_path, const std::string& sql) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(db_path.c_str(), &db), SQLITE_OK);
  char* err = nullptr;
  EXPECT_EQ(sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &err), SQLITE_OK)
      << (err ? err : "");
  sqlite3_free(err);
  sqlite3_close(db);
}

TEST(StateDirE2eTest, ASecondMasterOnTheDirectoryExitsNamingTheHolder) {
  // Old code: both ran (no lock), the second one overwrote master.endpoints.
  const std::string dir = TempDir("lock");
  MasterEndpoints ep;
  auto first = Master(dir + "/state", &ep);
  auto [code, line] = StartRefused(dir + "/state");
  EXPECT_EQ(code, 1) << line;
  EXPECT_NE(line.find("is in use by another master (pid " + std::to_string(first->pid())),
            std::string::npos)
      << line;
  EXPECT_TRUE(first->Running());
  // The first master still serves, on its own endpoints.
  EXPECT_EQ(RunCli("jobs --master " + ep.listen).exit_code, 0);
}

TEST(StateDirE2eTest, ADeletedOrEmptiedDatabaseIsRefusedUnlessAccepted) {
  // Old code: the master started empty and said nothing.
  for (const bool truncate : {false, true}) {
    const std::string dir = TempDir(truncate ? "truncated" : "deleted");
    const std::string state = dir + "/state";
    StoreOneJob(dir, state);
    if (truncate) {
      fs::resize_file(state + "/jobs.db", 0);
    } else {
      fs::remove(state + "/jobs.db");
    }
    auto [code, line] = StartRefused(state);
    EXPECT_EQ(code, 1) << line;
    EXPECT_NE(line.find("held jobs but its database"), std::string::npos) << line;
    EXPECT_NE(line.find("--accept-empty-state"), std::string::npos) << line;
    // Told so, it starts (empty).
    MasterEndpoints ep;
    auto master = Master(state, &ep, {"--accept-empty-state"});
    EXPECT_TRUE(master->Running());
    EXPECT_EQ(RunCli("status 1 --master " + ep.listen).exit_code, 1);
  }
}

TEST(StateDirE2eTest, ADeletedWriteAheadLogAfterKill9IsRefused) {
  // Old code: the master started from jobs.db alone, without the jobs and results in the WAL.
  const std::string dir = TempDir("wal");
  const std::string state = dir + "/state";
  StoreOneJob(dir, state);  // in jobs.db itself (a clean stop merges the log)
  {
    MasterEndpoints ep;
    auto master = Master(state, &ep);
    ASSERT_EQ(RunCli("submit " + JobFile(dir) + " --master " + ep.listen).exit_code, 0);
    master->Kill(SIGKILL);
    master->Wait();
  }
  ASSERT_TRUE(fs::exists(state + "/jobs.db-wal"));
  fs::remove(state + "/jobs.db-wal");
  fs::remove(state + "/jobs.db-shm");
  auto [code, line] = StartRefused(state);
  EXPECT_EQ(code, 1) << line;
  EXPECT_NE(line.find("its last master stopped uncleanly and the store lost what it wrote (the "
                      "write-ahead log"),
            std::string::npos)
      << line;
  // A clean stop merges the log: no WAL afterwards is not a loss.
  MasterEndpoints ep;
  auto accepted = Master(state, &ep, {"--accept-empty-state"});
  accepted->Kill(SIGTERM);
  EXPECT_EQ(accepted->Wait(), 0);
  EXPECT_FALSE(fs::exists(state + "/jobs.db-wal"));
  auto again = Master(state, &ep);
  EXPECT_TRUE(again->Running());
}

TEST(StateDirE2eTest, AGarbageCheckpointIsRebuiltFromTheJournal) {
  // Old code: the job failed ("cannot restore the engine: checkpoint is not an EngineState").
  const std::string dir = TempDir("checkpoint");
  StoreOneJob(dir, dir + "/undisturbed", 6000);
  const std::string undisturbed = FinishJob(dir, dir + "/undisturbed");

  const std::string state = dir + "/state";
  StoreOneJob(dir, state, 6000);
  {
    // Some results journaled (one slow-fed worker), then a kill -9.
    MasterEndpoints ep;
    auto master = Master(state, &ep);
    auto worker =
        StartWorker(ep.listen, 1, dir + "/worker.log", {"--zero-cost", "--prefetch", "1"});
    for (int i = 0; i < 5000; ++i) {
      if (SqlValue(state + "/jobs.db", "SELECT COUNT(*) FROM evaluations") > 100) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    master->Kill(SIGKILL);
    master->Wait();
  }
  const long long journaled = SqlValue(state + "/jobs.db", "SELECT COUNT(*) FROM evaluations");
  ASSERT_GT(journaled, 0);
  ASSERT_LT(journaled, 6000) << "the job ended before the kill; nothing to rebuild";
  Sql(state + "/jobs.db", "UPDATE checkpoints SET engine_state = x'deadbeef0102' WHERE job_id=1");
  EXPECT_EQ(FinishJob(dir, state), undisturbed);
  EXPECT_NE(ReadAll(state + "/master.log").find("rebuilding it from the journal"),
            std::string::npos);
}

TEST(StateDirE2eTest, EvaluationRowsMissingFromADoneJobAreReported) {
  // Old code: the job stayed JOB_DONE with rows missing from its CSV, and nothing was logged.
  const std::string dir = TempDir("rows");
  const std::string state = dir + "/state";
  StoreOneJob(dir, state);
  FinishJob(dir, state);
  Sql(state + "/jobs.db", "DELETE FROM evaluations WHERE job_id=1 AND evaluation_id IN (SELECT evaluation_id FROM "
      "evaluations WHERE job_id=1 ORDER BY evaluation_id LIMIT 148)");
  MasterEndpoints ep;
  auto master = Master(state, &ep);
  master->Kill(SIGTERM);
  master->Wait();
  const std::string log = ReadAll(state + "/master.log");
  EXPECT_NE(log.find("job 1 (JOB_DONE): the journal holds 1852 of its 2000 recorded "
                     "evaluations: 148 lost"),
            std::string::npos)
      << log;
  EXPECT_NE(log.find("the journal lost 148 evaluations of 1 jobs"), std::string::npos) << log;
}

}  // namespace
}  // namespace shepherd::e2e
