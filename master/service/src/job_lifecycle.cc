#include "src/job_lifecycle.h"

#include <set>

#include "absl/strings/str_cat.h"
#include "shepherd/engine/job_config.h"
#include "spdlog/spdlog.h"
#include "src/checkpoint_rule.h"
#include "src/fmt_absl.h"

namespace shepherd::service {
namespace {

void SetDesign(const engine::Design& d, proto::DesignInfo* out) {
  out->set_candidate(d.candidate);
  out->set_controller(d.controller);
  out->set_estimated_cost(d.estimated_cost);
  out->set_evaluations(d.evaluations);
}

}  // namespace

bool Finished(proto::JobState s) {
  return s == proto::JOB_DONE || s == proto::JOB_FAILED || s == proto::JOB_CANCELLED;
}

absl::Status JobLifecycle::ReportJournalLosses() {
  if (const std::int64_t dropped = store_.wal_frames_dropped(); dropped > 0) {
    spdlog::error("master: the journal's write-ahead log was torn: {} committed frames after a "
                  "damaged one were dropped; results they held are lost and will be run again",
                  dropped);
  }
  auto gaps = store_.JournalGaps();
  if (!gaps.ok()) return gaps.status();
  std::int64_t lost = 0;
  for (const JournalGap& g : *gaps) {
    lost += g.recorded - g.journaled;
    spdlog::error("job {} ({}): the journal holds {} of its {} recorded evaluations: {} lost{}",
                  g.job_id, proto::JobState_Name(g.state), g.journaled, g.recorded,
                  g.recorded - g.journaled,
                  Finished(g.state) ? " (its evaluations CSV misses them)"
                                    : " (they will be run again)");
  }
  if (!gaps->empty()) {
    spdlog::error("master: the journal lost {} evaluations of {} jobs", lost, gaps->size());
  }
  return absl::OkStatus();
}

absl::Status JobLifecycle::Restore() {
  if (absl::Status st = ReportJournalLosses(); !st.ok()) return st;
  auto rows = store_.ListJobs();
  if (!rows.ok()) return rows.status();
  for (proto::JobStatus& row : *rows) {
    if (Finished(row.state())) continue;
    Job job;
    job.spec = row.spec();
    job.status = row;
    job.work.job_id = row.job_id();
    job.work.simulation = job.spec.simulation();
    job.work.scenario_text = job.spec.scenario_text();
    auto checkpoint = store_.LoadCheckpoint(row.job_id());
    if (!checkpoint.ok()) return checkpoint.status();
    absl::StatusOr<std::unique_ptr<engine::Engine>> engine;
    bool from_checkpoint = false;
    if (checkpoint->has_value()) {
      proto::EngineState state;
      engine = state.ParseFromString(**checkpoint)
                   ? options_.engines.restore(state)
                   : absl::DataLossError("it is not an EngineState");
      from_checkpoint = engine.ok();
      if (!engine.ok()) {
        // The journal alone keeps the results: a new engine given them back in order reaches
        // the same state (engines are deterministic).
        spdlog::warn("job {}: its checkpoint cannot be read ({}); rebuilding it from the "
                     "journal",
                     row.job_id(), engine.status().message());
      }
    }
    if (!from_checkpoint) engine = options_.engines.create(engine::EngineConfigForJob(job.spec));
    auto records = store_.LoadEvaluations(row.job_id());
    if (!records.ok()) return records.status();
    job.status.set_results(static_cast<std::int64_t>(records->size()));
    auto [it, inserted] = jobs_.emplace(row.job_id(), std::move(job));
    Job& j = it->second;
    if (!engine.ok()) {
      Fail(j, absl::StrCat("cannot restore the engine: ", engine.status().message()));
      continue;
    }
    j.engine = std::move(*engine);
    for (EvaluationRecord& r : *records) j.stored.emplace(r.evaluation_id, std::move(r));
    j.status.set_state(proto::JOB_RUNNING);
    j.taken = j.status.results() > 0;
    spdlog::info("job {}: resumed with {} journaled evaluations{}", row.job_id(),
                 j.status.results(), from_checkpoint ? " from its checkpoint" : "");
    PullTasks(j);
    MaybeFinish(j);
  }
  return absl::OkStatus();
}

absl::StatusOr<std::unique_ptr<engine::Engine>> JobLifecycle::CreateEngine(
    const proto::JobSpec& spec) const {
  return engine::CreateEngineForJob(spec, options_.engines.create);
}

absl::StatusOr<std::uint64_t> JobLifecycle::Start(const proto::JobSpec& spec,
                                                  std::unique_ptr<engine::Engine> engine,
                                                  const std::string& owner) {
  auto id = store_.InsertJob(spec, clock_.UnixMillis(), owner);
  if (!id.ok()) return id.status();
  if (job_stored_) job_stored_();
  Job job;
  job.spec = spec;
  job.engine = std::move(engine);
  job.work.job_id = *id;
  job.work.simulation = spec.simulation();
  job.work.scenario_text = spec.scenario_text();
  job.status.set_job_id(*id);
  job.status.set_name(spec.name());
  job.status.set_owner(owner);
  job.status.set_state(proto::JOB_RUNNING);
  job.status.set_created_unix_ms(clock_.UnixMillis());
  Job& j = jobs_.emplace(*id, std::move(job)).first->second;
  Checkpoint(j);  // the job row says "running" from now on
  spdlog::info("job {}: submitted by {} ({}, {}, budget {})", *id, owner,
               proto::Method_Name(spec.method()), spec.scenario(), j.status.budget());
  PullTasks(j);
  MaybeFinish(j);
  PublishJob(j, "state");
  return *id;
}

std::optional<std::int64_t> JobLifecycle::AddResults(const std::string& worker_id,
                                                     const proto::ResultBatch& batch) {
  const std::int64_t staged = StageResults(worker_id, batch);
  if (!JournalStaged()) return std::nullopt;
  return staged;
}

std::int64_t JobLifecycle::StageResults(const std::string& worker_id,
                                        const proto::ResultBatch& batch) {
  const std::size_t before = staged_.size();
  const std::int64_t now_unix = clock_.UnixMillis();
  std::int64_t ignored = 0;
  for (const proto::EvaluationResult& r : batch.results()) {
    auto job_it = jobs_.find(r.job_id());
    if (job_it == jobs_.end() || job_it->second.status.state() != proto::JOB_RUNNING) {
      ++ignored;
      continue;
    }
    Job& job = job_it->second;
    auto o = job.work.outstanding.find(r.evaluation_id());
    if (o == job.work.outstanding.end() || o->second.task.seed != r.seed() ||
        !staged_keys_.insert({r.job_id(), r.evaluation_id()}).second) {
      ++ignored;  // late (already journaled), duplicate, or not ours
      continue;
    }
    if (!r.error().empty()) {
      Fail(job, absl::StrCat("evaluation ", r.evaluation_id(), " failed on worker ", worker_id,
                             ": ", r.error()));
      continue;
    }
    const engine::EvaluationTask& t = o->second.task;
    EvaluationRecord rec;
    rec.job_id = r.job_id();
    rec.evaluation_id = t.id;
    rec.candidate = t.candidate;
    rec.instance_index = t.instance_index;
    rec.instance = t.instance;
    rec.seed = t.seed;
    // The controller is stored once per candidate (the store ignores repeats anyway).
    if (job.candidates_journaled.insert(t.candidate).second) rec.controller = t.controller;
    rec.cost = r.cost();
    rec.score = r.score();
    rec.worker = worker_id;
    rec.wall_seconds = r.wall_seconds();
    rec.finished_unix_ms = now_unix;
    staged_.push_back(std::move(rec));
  }
  if (ignored > 0) spdlog::debug("master: ignored {} late or duplicate results", ignored);
  return static_cast<std::int64_t>(staged_.size() - before);
}

bool JobLifecycle::JournalStaged() {
  if (!fatal_.ok()) return false;
  if (staged_.empty()) return true;
  std::vector<EvaluationRecord> records;
  records.swap(staged_);
  staged_keys_.clear();
  // A job cancelled or failed since its results were staged keeps none of them (as if they had
  // come after): its engine and queues may be gone.
  std::erase_if(records, [this](const EvaluationRecord& rec) {
    auto it = jobs_.find(rec.job_id);
    return it == jobs_.end() || it->second.status.state() != proto::JOB_RUNNING;
  });
  // Journal first: only a committed result is acknowledged or shown to an engine.
  if (absl::Status st = store_.AppendEvaluations(records); !st.ok()) {
    spdlog::error("master: cannot journal results, stopping: {}", st.message());
    fatal_ = st;
    return false;
  }
  std::set<std::uint64_t> touched;
  for (const EvaluationRecord& rec : records) {
    Job& job = jobs_.at(rec.job_id);
    if (job.status.state() != proto::JOB_RUNNING) continue;  // failed in this batch
    auto o = job.work.outstanding.find(rec.evaluation_id);
    if (!o->second.worker.empty()) {
      --job.work.in_flight;
      if (Worker* holder = workers_.Find(o->second.worker)) {
        holder->in_flight.erase({rec.job_id, rec.evaluation_id});
      }
    }
    job.work.outstanding.erase(o);
    job.status.set_results(job.status.results() + 1);
    if (absl::Status st = FeedResult(job, rec); !st.ok()) {
      Fail(job, std::string(st.message()));
      continue;
    }
    touched.insert(rec.job_id);
  }
  for (std::uint64_t id : touched) {
    Job& job = jobs_.at(id);
    if (job.status.state() != proto::JOB_RUNNING) continue;
    PullTasks(job);
    MaybeFinish(job);
  }
  return true;
}

absl::Status JobLifecycle::FeedResult(Job& job, const EvaluationRecord& r) {
  engine::EvaluationResult result;
  result.task_id = r.evaluation_id;
  result.cost = r.cost;
  result.score = r.score;
  absl::Status st = job.engine->AddResult(result);
  if (absl::IsFailedPrecondition(st)) {
    spdlog::debug("job {}: engine dropped result {}: {}", job.status.job_id(), r.evaluation_id,
                  st.message());
    return absl::OkStatus();
  }
  if (!st.ok()) {
    return absl::InvalidArgumentError(
        absl::StrCat("engine refused the result of evaluation ", r.evaluation_id, ": ",
                     st.message()));
  }
  return absl::OkStatus();
}

void JobLifecycle::PullTasks(Job& job) {
  for (;;) {
    std::vector<engine::EvaluationTask> tasks = job.engine->TakeReadyTasks();
    if (tasks.empty()) return;
    bool fed = false;
    for (engine::EvaluationTask& t : tasks) {
      auto stored = job.stored.find(t.id);
      if (stored != job.stored.end() && stored->second.seed == t.seed) {
        // Finished before a restart: give the journaled result back instead of re-running it.
        if (absl::Status st = FeedResult(job, stored->second); !st.ok()) {
          Fail(job, std::string(st.message()));
          return;
        }
        job.stored.erase(stored);
        fed = true;
        continue;
      }
      job.work.Add(std::move(t));
    }
    const std::int64_t held = static_cast<std::int64_t>(job.work.outstanding.size());
    if (options_.max_evaluations_per_job > 0 && held > options_.max_evaluations_per_job) {
      // The engine cannot take tasks back: failing the job is what frees them.
      Fail(job, absl::StrCat("its engine handed out ", held,
                             " evaluations at once, more than a job may hold in the master "
                             "(--max-evaluations-per-job ",
                             options_.max_evaluations_per_job, ")"));
      return;
    }
    if (!fed) return;
  }
}

void JobLifecycle::MaybeFinish(Job& job) {
  if (job.status.state() != proto::JOB_RUNNING || !job.engine->Done()) return;
  job.status.set_state(proto::JOB_DONE);
  job.status.set_finished_unix_ms(clock_.UnixMillis());
  job.work.queue.clear();
  job.work.outstanding.clear();
  job.stored.clear();
  RefreshStatus(job);
  if (absl::Status st = store_.FinishJob(job.status); !st.ok()) {
    spdlog::error("job {}: cannot record its end: {}", job.status.job_id(), st.message());
    fatal_ = st;
  }
  spdlog::info("job {}: done, best cost {} ({} evaluations)", job.status.job_id(),
               job.status.best().estimated_cost(), job.status.results());
  PublishJob(job, "state");
  Release(job);
}

void JobLifecycle::Release(Job& job) {
  // Assigning empty containers (not clear()) gives their memory back; the status (and the
  // in-flight and dispatched counts it shows) stays for replies, the store has the rest.
  job.engine.reset();
  job.spec = proto::JobSpec();
  job.work.simulation = proto::SimulationSettings();
  job.work.scenario_text.clear();
  job.work.outstanding = {};
  job.work.queue = {};
  job.stored = {};
  job.candidates_journaled = {};
  job.rate_samples = {};
}

void JobLifecycle::Fail(Job& job, const std::string& why) {
  spdlog::error("job {}: failed: {}", job.status.job_id(), why);
  job.status.set_state(proto::JOB_FAILED);
  job.status.set_error(why);
  job.status.set_finished_unix_ms(clock_.UnixMillis());
  const std::vector<std::string> holders = workers_.ForgetJob(job.status.job_id());
  if (stopped_ && !holders.empty()) stopped_(job.status.job_id(), holders);  // their simulations stop
  job.work.queue.clear();
  job.work.outstanding.clear();
  job.work.in_flight = 0;
  if (absl::Status st = store_.UpdateJob(job.status); !st.ok()) {
    spdlog::error("job {}: cannot record the failure: {}", job.status.job_id(), st.message());
  }
  PublishJob(job, "state");
  Release(job);
}

absl::Status JobLifecycle::Cancel(Job& job) {
  const std::uint64_t job_id = job.status.job_id();
  Checkpoint(job);
  job.status.set_state(proto::JOB_CANCELLED);
  job.status.set_finished_unix_ms(clock_.UnixMillis());
  const std::vector<std::string> holders = workers_.ForgetJob(job_id);
  if (stopped_ && !holders.empty()) stopped_(job_id, holders);  // their simulations stop
  job.work.queue.clear();
  job.work.outstanding.clear();
  job.work.in_flight = 0;
  if (absl::Status st = store_.UpdateJob(job.status); !st.ok()) return st;
  spdlog::info("job {}: cancelled", job_id);
  PublishJob(job, "state");
  Release(job);
  return absl::OkStatus();
}

void JobLifecycle::Timers(std::int64_t now) {
  for (auto& [id, job] : jobs_) {
    if (job.status.state() != proto::JOB_RUNNING) continue;
    if (now - job.last_checkpoint_ms >= options_.checkpoint_interval_ms && CheckpointWorthIt(job)) {
      Checkpoint(job);
    }
    if (now - job.last_progress_ms >= options_.progress_interval_ms &&
        job.status.results() != job.results_at_progress) {
      job.last_progress_ms = now;
      job.results_at_progress = job.status.results();
      PublishJob(job, "progress");
    }
  }
}

bool JobLifecycle::CheckpointWorthIt(const Job& job) {
  return service::CheckpointWorthIt(job.status.results(), job.results_at_checkpoint);
}

std::int64_t JobLifecycle::NextDue(std::int64_t due) const {
  for (const auto& [id, job] : jobs_) {
    if (job.status.state() != proto::JOB_RUNNING) continue;
    if (CheckpointWorthIt(job)) {
      due = std::min<std::int64_t>(due, job.last_checkpoint_ms + options_.checkpoint_interval_ms);
    }
    if (job.status.results() != job.results_at_progress) {
      due = std::min<std::int64_t>(due, job.last_progress_ms + options_.progress_interval_ms);
    }
  }
  return due;
}

void JobLifecycle::CheckpointRunning() {
  for (auto& [id, job] : jobs_) {
    if (job.status.state() == proto::JOB_RUNNING) Checkpoint(job);
  }
}

void JobLifecycle::Checkpoint(Job& job) {
  job.last_checkpoint_ms = clock_.NowMillis();
  job.results_at_checkpoint = job.status.results();
  RefreshStatus(job);
  std::string state = job.engine->SaveState().SerializeAsString();
  if (absl::Status st = store_.SaveCheckpoint(job.status, state); !st.ok()) {
    spdlog::error("job {}: checkpoint failed: {}", job.status.job_id(), st.message());
    fatal_ = st;
  }
}

void JobLifecycle::RefreshStatus(Job& job) {
  if (job.engine) {
    engine::Progress p = job.engine->GetProgress();
    job.status.set_budget(p.budget);
    job.status.set_budget_used(p.budget_used);
    job.status.set_iteration(p.iteration);
    std::optional<engine::Design> best = job.engine->BestDesign();
    if (best) SetDesign(*best, job.status.mutable_best());
  }
  job.status.set_workers(static_cast<int>(workers_.size()));
  job.status.set_in_flight(job.work.in_flight);
  job.status.set_dispatched(job.work.dispatched);
  const std::int64_t now = clock_.NowMillis();
  job.rate_samples.emplace_back(now, job.status.results());
  while (job.rate_samples.size() > 2 && now - job.rate_samples.front().first > 3000) {
    job.rate_samples.pop_front();
  }
  const auto& [t0, r0] = job.rate_samples.front();
  job.status.set_evaluations_per_second(
      now > t0 ? 1000.0 * static_cast<double>(job.status.results() - r0) /
                     static_cast<double>(now - t0)
               : 0.0);
}

proto::JobStatus JobLifecycle::Reported(Job& job) {
  RefreshStatus(job);
  if (job.status.state() == proto::JOB_RUNNING && !job.taken) {
    job.taken = job.work.dispatched > 0 || job.status.results() > 0;
  }
  proto::JobStatus s = job.status;
  if (s.state() == proto::JOB_RUNNING && !job.taken) s.set_state(proto::JOB_QUEUED);
  return s;
}

void JobLifecycle::AnnounceTaken() {
  for (auto& [id, job] : jobs_) {
    if (job.taken || job.status.state() != proto::JOB_RUNNING || job.work.dispatched == 0) continue;
    PublishJob(job, "state");  // sets taken: JOB_RUNNING
  }
}

void JobLifecycle::PublishJob(Job& job, const char* kind) {
  publisher_.Job(Reported(job), kind);
}

Job* JobLifecycle::Find(std::uint64_t job_id) {
  auto it = jobs_.find(job_id);
  return it == jobs_.end() ? nullptr : &it->second;
}

std::vector<JobQueue*> JobLifecycle::RunningQueues() {
  std::vector<JobQueue*> queues;
  for (auto& [id, job] : jobs_) {
    if (job.status.state() == proto::JOB_RUNNING) queues.push_back(&job.work);
  }
  return queues;
}

std::pair<std::int64_t, std::int64_t> JobLifecycle::OpenJobs(const std::string& owner) const {
  std::int64_t open = 0, open_of_owner = 0;
  for (const auto& [id, job] : jobs_) {
    if (Finished(job.status.state())) continue;
    ++open;
    open_of_owner += job.status.owner() == owner;
  }
  return {open, open_of_owner};
}

int JobLifecycle::RunningJobs() const {
  int running = 0;
  for (const auto& [id, job] : jobs_) running += job.status.state() == proto::JOB_RUNNING;
  return running;
}

}  // namespace shepherd::service
