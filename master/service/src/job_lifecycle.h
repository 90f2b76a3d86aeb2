// The master's jobs from submit to their end: engine creation and restore, the tasks the
// engine hands out (into the job's JobQueue), results journaled before the engine sees them,
// checkpoints, progress events, and the end (done, failed, cancelled), after which a job keeps
// only its status.
//
// Guarantees: a result is in the store before its engine is given it; a result journaled
// before a restart is given back to the restored engine instead of being run again; a job
// that holds more than max_evaluations_per_job evaluations fails (the engine cannot take
// tasks back). A store failure that breaks these promises is kept in fatal(): the master stops.
#pragma once

#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <set>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "absl/container/flat_hash_set.h"
#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "shepherd/common/clock.h"
#include "shepherd/engine/engine.h"
#include "shepherd/protocol.pb.h"
#include "shepherd/service/job_store.h"
#include "shepherd/service/master_options.h"
#include "src/scheduler.h"
#include "src/status_publisher.h"
#include "src/worker_registry.h"

namespace shepherd::service {

struct Job {
  proto::JobStatus status;
  proto::JobSpec spec;
  std::unique_ptr<engine::Engine> engine;
  JobQueue work;
  // Results journaled before a restart that the restored engine has not seen yet.
  std::unordered_map<std::uint64_t, EvaluationRecord> stored;
  absl::flat_hash_set<std::uint64_t> candidates_journaled;  // controller text already stored
  std::int64_t last_checkpoint_ms = 0;
  std::int64_t results_at_checkpoint = -1;
  std::int64_t last_progress_ms = 0;
  std::int64_t results_at_progress = -1;
  std::deque<std::pair<std::int64_t, std::int64_t>> rate_samples;  // (ms, results)
  bool taken = false;  // a worker took one of its evaluations (or it has results): not queued
};

bool Finished(proto::JobState s);

class JobLifecycle {
 public:
  // Every reference must outlive the object. `job_stored` is called after each new job is
  // stored (the state directory marks that it held jobs).
  JobLifecycle(const MasterOptions& options, JobStore& store, const Clock& clock,
               StatusPublisher& publisher, WorkerRegistry& workers,
               std::function<void()> job_stored = {})
      : options_(options), store_(store), clock_(clock), publisher_(publisher),
        workers_(workers), job_stored_(std::move(job_stored)) {}

  // Called when a running job fails or is cancelled, with the identities of the workers that
  // held some of its evaluations (the master tells them to stop those simulations).
  using StoppedListener = std::function<void(std::uint64_t job_id, const std::vector<std::string>& holders)>;
  void OnJobStopped(StoppedListener listener) { stopped_ = std::move(listener); }

  // Reports what the journal lost (a torn write-ahead log, jobs with fewer evaluations than
  // they recorded: logged as errors, never silent), then resumes every unfinished job of the
  // store from its checkpoint with its journaled results; an unreadable checkpoint is rebuilt
  // by replaying the journal into a new engine; a job whose engine cannot be built fails.
  // Error: the store cannot be read.
  absl::Status Restore();
  // The engine of a new job (engine::CreateEngineForJob: the job's rules, then its engine's
  // checks). Error: InvalidArgument naming the field the rules or the engine refuse.
  absl::StatusOr<std::unique_ptr<engine::Engine>> CreateEngine(const proto::JobSpec& spec) const;
  // Stores and starts a new job of `owner` with `engine`; returns its id. Error: the store.
  absl::StatusOr<std::uint64_t> Start(const proto::JobSpec& spec,
                                      std::unique_ptr<engine::Engine> engine,
                                      const std::string& owner);
  // Journals the results of `batch` from worker `worker_id` (those of running jobs that the
  // job still waits for; the others are ignored), gives them to the engines and queues what
  // they hand out next. Returns how many were journaled; nullopt if the store failed (fatal).
  std::optional<std::int64_t> AddResults(const std::string& worker_id,
                                         const proto::ResultBatch& batch);
  // AddResults in two steps, so that results of many messages share one transaction (group
  // commit): StageResults checks and holds them (returns how many), JournalStaged commits
  // every held result, then gives them to the engines. A held result is not durable: nothing
  // may acknowledge it before JournalStaged returned true (false: the store failed, fatal).
  std::int64_t StageResults(const std::string& worker_id, const proto::ResultBatch& batch);
  bool JournalStaged();
  // Cancels a running job (checkpointed first). Error: the store could not record it.
  absl::Status Cancel(Job& job);

  // Checkpoints and publishes progress of the running jobs whose interval has passed at `now`.
  void Timers(std::int64_t now);
  // The earliest time at which Timers() has something to do, or `due` if earlier.
  std::int64_t NextDue(std::int64_t due) const;
  // Checkpoints every running job (the master stops).
  void CheckpointRunning();

  // Refreshes the job's live fields (engine progress, best design, workers, rates).
  void RefreshStatus(Job& job);
  // RefreshStatus, then the status as clients see it: a running job whose evaluations no worker
  // has taken yet (none dispatched, no result) is JOB_QUEUED.
  proto::JobStatus Reported(Job& job);
  // After a dispatch: publishes `job.<id>.state` (JOB_RUNNING) for each job a worker took its
  // first evaluation of.
  void AnnounceTaken();

  Job* Find(std::uint64_t job_id);
  // The queues of the running jobs, in id order (for the scheduler).
  std::vector<JobQueue*> RunningQueues();
  // Unfinished jobs: of everyone, and of `owner`.
  std::pair<std::int64_t, std::int64_t> OpenJobs(const std::string& owner) const;
  int RunningJobs() const;
  const absl::Status& fatal() const { return fatal_; }

 private:
  // Moves the engine's ready tasks into the queue, feeding back stored results first.
  void PullTasks(Job& job);
  absl::Status FeedResult(Job& job, const EvaluationRecord& r);
  void MaybeFinish(Job& job);
  void Fail(Job& job, const std::string& why);
  // A finished job keeps only its status: the engine and the queues go.
  void Release(Job& job);
  void Checkpoint(Job& job);
  // Enough new results since the job's last checkpoint for another (see the .cc).
  static bool CheckpointWorthIt(const Job& job);
  void PublishJob(Job& job, const char* kind);
  // Logs what the journal lost (see Restore). Error: the store cannot be read.
  absl::Status ReportJournalLosses();

  const MasterOptions& options_;
  JobStore& store_;
  const Clock& clock_;
  StatusPublisher& publisher_;
  WorkerRegistry& workers_;
  std::function<void()> job_stored_;
  StoppedListener stopped_;
  std::map<std::uint64_t, Job> jobs_;  // unfinished jobs (and finished ones of this session)
  std::vector<EvaluationRecord> staged_;  // StageResults' results, not journaled yet
  absl::flat_hash_set<std::pair<std::uint64_t, std::uint64_t>> staged_keys_;  // their (job, evaluation)
  absl::Status fatal_;
};

}  // namespace shepherd::service
