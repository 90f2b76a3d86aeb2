#include "shepherd/dashboard/board.h"

#include <algorithm>

namespace shepherd::dashboard {
namespace {

// Keeps the curve short: every other point of the older half goes when it is full (the last
// point, the current best, always stays).
void Thin(std::vector<CurvePoint>& curve) {
  if (curve.size() < Board::kMaxCurvePoints) return;
  std::vector<CurvePoint> kept;
  const std::size_t half = curve.size() / 2;
  for (std::size_t i = 0; i < curve.size(); ++i) {
    if (i >= half || i % 2 == 0) kept.push_back(curve[i]);
  }
  curve.swap(kept);
}

}  // namespace

Board::Board(std::string master) { state_.master = std::move(master); }

void Board::UpdateJob(const proto::JobStatus& status) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto [it, added] = job_index_.try_emplace(status.job_id(), state_.jobs.size());
  if (added) {
    JobView view;
    view.status = status;
    // Keep id order: insert and renumber the index.
    auto at = std::lower_bound(state_.jobs.begin(), state_.jobs.end(), status.job_id(),
                               [](const JobView& j, std::uint64_t id) {
                                 return j.status.job_id() < id;
                               });
    state_.jobs.insert(at, std::move(view));
    for (std::size_t i = 0; i < state_.jobs.size(); ++i) {
      job_index_[state_.jobs[i].status.job_id()] = i;
    }
  }
  JobView& job = state_.jobs[job_index_[status.job_id()]];
  // A listing may be older than an event already seen: never go back.
  if (!added && status.results() < job.status.results()) return;
  // Listings and events carry no spec (GetJobStatus does): keep the one seen.
  proto::JobSpec spec = job.status.spec();
  job.status = status;
  if (!status.has_spec()) *job.status.mutable_spec() = std::move(spec);
  if (status.has_best()) {
    const double cost = status.best().estimated_cost();
    if (job.curve.empty() || job.curve.back().best_cost != cost ||
        job.curve.back().results != status.results()) {
      job.curve.push_back({status.results(), cost});
      Thin(job.curve);
    }
  }
  Changed();
}

void Board::SetWorkers(const std::vector<proto::WorkerInfo>& workers,
                       std::chrono::steady_clock::time_point now) {
  std::lock_guard<std::mutex> lock(mutex_);
  const double seconds = std::chrono::duration<double>(now - last_poll_).count();
  std::vector<WorkerView> views;
  std::map<std::string, std::int64_t> completed;
  for (const proto::WorkerInfo& w : workers) {
    WorkerView view;
    view.info = w;
    auto last = last_completed_.find(w.worker_id());
    if (last != last_completed_.end() && seconds > 0) {
      view.evaluations_per_second = std::max<double>(0, w.completed() - last->second) / seconds;
    }
    completed[w.worker_id()] = w.completed();
    views.push_back(std::move(view));
  }
  last_completed_.swap(completed);
  last_poll_ = now;
  state_.workers.swap(views);
  Changed();
}

void Board::SetError(const std::string& error) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (state_.error == error) return;
  state_.error = error;
  Changed();
}

Snapshot Board::Get() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return state_;
}

std::uint64_t Board::WaitForChange(std::uint64_t seen, std::chrono::milliseconds timeout) const {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait_for(lock, timeout, [&] { return state_.version != seen; });
  return state_.version;
}

void Board::Changed() {
  ++state_.version;
  changed_.notify_all();
}

}  // namespace shepherd::dashboard
