// What the dashboard shows, as the feed last saw it: every job's latest status with its
// convergence curve (best cost against finished evaluations), the master's workers with their
// throughput, and whether the master answers.
//
// Thread safety: every method may be called from any thread (one mutex inside); the feed
// writes, the HTTP handlers read snapshots and wait for changes.
#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <mutex>
#include <condition_variable>
#include <string>
#include <vector>

#include "shepherd/status.pb.h"

namespace shepherd::dashboard {

struct CurvePoint {
  std::int64_t results = 0;  // finished evaluations when the best cost was seen
  double best_cost = 0;
};

struct JobView {
  proto::JobStatus status;
  std::vector<CurvePoint> curve;  // in order of results; at most kMaxCurvePoints
};

struct WorkerView {
  proto::WorkerInfo info;
  double evaluations_per_second = 0;  // from `completed` between the last two polls
};

struct Snapshot {
  std::uint64_t version = 0;  // grows with every change
  std::string master;
  std::string error;          // empty while the master answers
  std::vector<JobView> jobs;  // in id order
  std::vector<WorkerView> workers;
};

class Board {
 public:
  static constexpr std::size_t kMaxCurvePoints = 600;

  explicit Board(std::string master);

  // A job's status (from the status socket or a listing): replaces the last one and extends
  // its curve when the best cost or the finished count moved.
  void UpdateJob(const proto::JobStatus& status);
  // The master's live workers at `now` (a poll of ListWorkers).
  void SetWorkers(const std::vector<proto::WorkerInfo>& workers,
                  std::chrono::steady_clock::time_point now);
  // The master stopped answering (`error` non-empty) or answers again (empty).
  void SetError(const std::string& error);

  Snapshot Get() const;
  // Blocks until the version differs from `seen` or `timeout` passes; returns the version.
  std::uint64_t WaitForChange(std::uint64_t seen, std::chrono::milliseconds timeout) const;

 private:
  void Changed();  // with mutex_ held

  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;
  Snapshot state_;
  std::map<std::uint64_t, std::size_t> job_index_;
  std::map<std::string, std::int64_t> last_completed_;
  std::chrono::steady_clock::time_point last_poll_{};
};

}  // namespace shepherd::dashboard
