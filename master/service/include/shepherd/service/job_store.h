// The master's durable state: one SQLite database (WAL mode) in the state directory holding
// jobs, every finished evaluation, the candidates' controllers and engine checkpoints. It is
// plain SQL, so it can be queried with the sqlite3 shell while the master runs (docs/service.md
// lists the schema).
//
// Durability: a method returns OK only after its transaction committed; a master killed with
// SIGKILL loses nothing that was committed (WAL, synchronous=NORMAL: a power loss may lose the
// last transactions, a process crash does not).
// Not thread-safe: the master's single thread owns the store.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "shepherd/common/evaluation_record.h"
#include "shepherd/job.pb.h"
#include "shepherd/status.pb.h"

struct sqlite3;
struct sqlite3_stmt;

namespace shepherd::service {

class WalCheckpointer;  // src/wal_checkpointer.h

// A job whose journal holds fewer evaluations than its row recorded (jobs.results): rows were
// lost (a torn write-ahead log, rows deleted by hand).
struct JournalGap {
  std::uint64_t job_id = 0;
  proto::JobState state = proto::JOB_STATE_UNSPECIFIED;
  std::int64_t recorded = 0;   // jobs.results
  std::int64_t journaled = 0;  // rows in evaluations
};

class JobStore {
 public:
  // Opens (creating if needed) `path`. Error: the database cannot be opened or migrated.
  static absl::StatusOr<std::unique_ptr<JobStore>> Open(const std::string& path);
  // Committed write-ahead-log frames that SQLite dropped when it opened the store (the log was
  // torn: a frame before them is damaged); 0 for an intact log.
  std::int64_t wal_frames_dropped() const { return wal_frames_dropped_; }
  ~JobStore();
  JobStore(const JobStore&) = delete;
  JobStore& operator=(const JobStore&) = delete;

  // A new job in state JOB_QUEUED; returns its id (1, 2, ...). `owner`: who submitted it
  // (JobStatus.owner), kept so that per-client limits survive a restart.
  absl::StatusOr<std::uint64_t> InsertJob(const proto::JobSpec& spec, std::int64_t now_unix_ms,
                                          const std::string& owner = "");
  // Writes the job's state, progress, best design and error (status.job_id names the row).
  absl::Status UpdateJob(const proto::JobStatus& status);
  // The jobs with id >= `from`, in id order, at most `limit` of them (negative: all).
  absl::StatusOr<std::vector<proto::JobStatus>> ListJobs(std::uint64_t from = 0,
                                                         std::int64_t limit = -1);
  absl::StatusOr<std::int64_t> CountJobs();
  // The number of the last master session that opened the store (0: none), and a new one,
  // committed: a session missing after an unclean stop means the store lost its latest writes.
  absl::StatusOr<std::int64_t> Session();
  absl::StatusOr<std::int64_t> BeginSession();
  // A named setting of the master kept with its jobs (e.g. "numeric_platform"): its value,
  // nullopt if none; SaveSetting with nullopt deletes it. Each write is its own transaction.
  absl::StatusOr<std::optional<std::string>> LoadSetting(const std::string& key);
  absl::Status SaveSetting(const std::string& key, const std::optional<std::string>& value);
  // The jobs whose evaluations are fewer than their recorded results, in id order.
  absl::StatusOr<std::vector<JournalGap>> JournalGaps();
  // NotFound if there is no such job.
  absl::StatusOr<proto::JobStatus> GetJob(std::uint64_t job_id);

  // Journals finished evaluations in one transaction. A (job, evaluation) already stored is
  // left unchanged (duplicates are ignored, not an error).
  absl::Status AppendEvaluations(std::span<const EvaluationRecord> records);
  absl::StatusOr<std::vector<EvaluationRecord>> LoadEvaluations(std::uint64_t job_id);
  // The job's evaluations with evaluation_id >= `from`, in evaluation order, at most `limit`
  // (controller left empty).
  absl::StatusOr<std::vector<EvaluationRecord>> LoadEvaluationsFrom(std::uint64_t job_id,
                                                                    std::uint64_t from,
                                                                    std::int64_t limit);
  absl::StatusOr<std::int64_t> CountEvaluations(std::uint64_t job_id);

  // Replaces the job's checkpoint (an engine's serialized state) and its progress row, in one
  // transaction.
  absl::Status SaveCheckpoint(const proto::JobStatus& status, const std::string& engine_state);
  absl::StatusOr<std::optional<std::string>> LoadCheckpoint(std::uint64_t job_id);
  // Writes a finished job's row and drops its checkpoint (nothing restores a finished job's
  // engine: its row and journal are its record), in one transaction.
  absl::Status FinishJob(const proto::JobStatus& status);

  // Writes every evaluation of the job as CSV: job, evaluation, candidate, instance_index,
  // instance, seed, cost, score, worker, wall_seconds.
  absl::Status WriteEvaluationsCsv(std::uint64_t job_id, const std::string& path);

 private:
  explicit JobStore(sqlite3* db);
  absl::Status Exec(const char* sql);
  absl::Status AddOwnerColumn();
  absl::StatusOr<sqlite3_stmt*> Prepare(const char* sql);
  absl::Status Error(absl::string_view what) const;

  sqlite3* db_;
  std::unique_ptr<WalCheckpointer> checkpointer_;  // copies the log back on its own thread
  std::int64_t wal_frames_dropped_ = 0;
  sqlite3_stmt* insert_evaluation_ = nullptr;   // one row
  sqlite3_stmt* insert_evaluations_ = nullptr;  // kRowsPerInsert rows (job_store.cc)
  sqlite3_stmt* insert_candidate_ = nullptr;
  sqlite3_stmt* begin_ = nullptr;   // BEGIN IMMEDIATE / COMMIT, prepared once: one pair a
  sqlite3_stmt* commit_ = nullptr;  // result message is the master's hottest SQL
  // Runs a prepared statement that returns no rows (and resets it).
  absl::Status Step(sqlite3_stmt* statement, absl::string_view what);
};

}  // namespace shepherd::service
