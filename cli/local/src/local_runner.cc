#include "shepherd/local/local_runner.h"

#include <condition_variable>
#include <deque>
#include <mutex>
#include <optional>
#include <thread>
#include <unordered_map>
#include <vector>

#include "absl/strings/str_cat.h"

namespace shepherd::local {
namespace {

// A queue of tasks for the workers and a queue of outcomes for the driver.
class WorkQueue {
 public:
  void Push(engine::EvaluationTask task) {
    std::lock_guard lock(mu_);
    tasks_.push_back(std::move(task));
    task_ready_.notify_one();
  }
  std::optional<engine::EvaluationTask> PopTask() {
    std::unique_lock lock(mu_);
    task_ready_.wait(lock, [&] { return closed_ || !tasks_.empty(); });
    if (tasks_.empty()) return std::nullopt;
    engine::EvaluationTask t = std::move(tasks_.front());
    tasks_.pop_front();
    return t;
  }
  void PushOutcome(absl::StatusOr<engine::EvaluationResult> outcome) {
    std::lock_guard lock(mu_);
    outcomes_.push_back(std::move(outcome));
    outcome_ready_.notify_one();
  }
  absl::StatusOr<engine::EvaluationResult> PopOutcome() {
    std::unique_lock lock(mu_);
    outcome_ready_.wait(lock, [&] { return !outcomes_.empty(); });
    auto o = std::move(outcomes_.front());
    outcomes_.pop_front();
    return o;
  }
  void Close() {
    std::lock_guard lock(mu_);
    closed_ = true;
    tasks_.clear();
    task_ready_.notify_all();
  }

 private:
  std::mutex mu_;
  std::condition_variable task_ready_, outcome_ready_;
  std::deque<engine::EvaluationTask> tasks_;
  std::deque<absl::StatusOr<engine::EvaluationResult>> outcomes_;
  bool closed_ = false;
};

}  // namespace

absl::StatusOr<engine::Design> RunEngine(engine::Engine& engine, const TaskEvaluator& evaluator,
                                         int threads, const ProgressCallback& progress,
                                         const ResultCallback& on_result,
                                         const StopRequested& stop) {
  if (threads < 1) return absl::InvalidArgumentError("threads must be at least 1");
  WorkQueue queue;
  std::vector<std::thread> workers;
  for (int i = 0; i < threads; ++i) {
    workers.emplace_back([&] {
      while (auto task = queue.PopTask()) {
        absl::StatusOr<engine::EvaluationResult> r = evaluator(*task);
        if (r.ok()) r->task_id = task->id;
        queue.PushOutcome(std::move(r));
      }
    });
  }
  absl::Status error;
  std::int64_t in_flight = 0;
  std::unordered_map<std::uint64_t, engine::EvaluationTask> running;  // by id, for on_result
  while (!engine.Done()) {
    if (stop && stop()) {
      error = absl::CancelledError("stopped before the engine was done");
      break;
    }
    for (engine::EvaluationTask& t : engine.TakeReadyTasks()) {
      if (on_result) running.emplace(t.id, t);
      queue.Push(std::move(t));
      ++in_flight;
    }
    if (in_flight == 0) {
      error = absl::InternalError("engine is not done but has no task to run");
      break;
    }
    absl::StatusOr<engine::EvaluationResult> outcome = queue.PopOutcome();
    --in_flight;
    if (!outcome.ok()) {
      error = outcome.status();
      break;
    }
    if (absl::Status s = engine.AddResult(*outcome); !s.ok()) {
      error = s;
      break;
    }
    if (on_result) {
      auto task = running.find(outcome->task_id);
      if (task != running.end()) {
        on_result(task->second, *outcome);
        running.erase(task);
      }
    }
    if (progress) progress(engine.GetProgress());
  }
  queue.Close();
  // Workers finish the evaluation they are running; drain their outcomes.
  for (auto& w : workers) w.join();
  if (!error.ok()) return error;
  auto design = engine.BestDesign();
  if (!design) return absl::InternalError("engine finished without a design");
  return *design;
}

}  // namespace shepherd::local
