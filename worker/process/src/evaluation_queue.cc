#include "evaluation_queue.h"

#include "shepherd/worker/result_hold.h"

namespace shepherd::worker {

void EvaluationQueue::NewSession() {
  std::lock_guard<std::mutex> lock(mu_);
  queue_.clear();
  freed_slots_ = 0;
  session_.fetch_add(1);
}

void EvaluationQueue::Add(std::uint64_t job_id,
                          const google::protobuf::RepeatedPtrField<proto::Evaluation>& evaluations,
                          std::shared_ptr<const BatchSettings> simulation) {
  {
    std::lock_guard<std::mutex> lock(mu_);
    StopFlag& stop = stops_[job_id];
    if (!stop) stop = std::make_shared<std::atomic<bool>>(false);
    for (const proto::Evaluation& ev : evaluations) {
      queue_.push_back({session_.load(), job_id, ev, simulation, stop});
    }
  }
  cv_.notify_all();
}

int EvaluationQueue::Cancel(std::uint64_t job_id) {
  std::lock_guard<std::mutex> lock(mu_);
  if (auto it = stops_.find(job_id); it != stops_.end()) {
    it->second->store(true);  // running ones stop at their next control step
    stops_.erase(it);
  }
  const std::uint64_t session = session_.load();
  int dropped = 0;
  for (auto it = queue_.begin(); it != queue_.end();) {
    if (it->job_id != job_id) {
      ++it;
      continue;
    }
    if (it->session == session) ++dropped;
    it = queue_.erase(it);
  }
  freed_slots_ += dropped;
  return dropped;
}

int EvaluationQueue::TakeFreedSlots() {
  std::lock_guard<std::mutex> lock(mu_);
  const int slots = freed_slots_;
  freed_slots_ = 0;
  return slots;
}

void EvaluationQueue::StopAll() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    stopping_ = true;
    for (auto& [job, stop] : stops_) stop->store(true);
  }
  cv_.notify_all();
}

std::optional<EvaluationQueue::Item> EvaluationQueue::Take(bool* flush_now) {
  std::unique_lock<std::mutex> lock(mu_);
  cv_.wait(lock, [&] { return stopping_ || !queue_.empty(); });
  if (stopping_) return std::nullopt;
  Item item = std::move(queue_.front());
  queue_.pop_front();
  *flush_now = !done_.empty() && RunningLowLocked();
  return item;
}

bool EvaluationQueue::Finish(const Item& item, std::optional<proto::EvaluationResult> result,
                             std::int64_t now_ms) {
  std::lock_guard<std::mutex> lock(mu_);
  if (!result) {
    if (item.session == session_.load()) ++freed_slots_;  // the loop asks for it again
    return true;
  }
  if (done_.empty()) first_done_ms_ = now_ms;
  // Start the linger clock, or flush now.
  const bool wake = done_.empty() || RunningLowLocked() ||
                    ResultsHoldHalfTheSlots(done_.size() + 1, capacity_);
  done_.push_back({item.session, std::move(*result)});
  return wake;
}

std::vector<EvaluationQueue::Done> EvaluationQueue::TakeDone(bool force, std::int64_t now_ms,
                                                             int linger_ms, int capacity,
                                                             int* wait_ms) {
  std::vector<Done> done;
  *wait_ms = -1;
  std::lock_guard<std::mutex> lock(mu_);
  const std::int64_t wait = ResultsMayWaitMs(force, done_.size(), queue_.size(), threads_,
                                             capacity, first_done_ms_, linger_ms, now_ms);
  if (wait < 0) return done;
  if (wait > 0) {
    *wait_ms = static_cast<int>(wait);
    return done;
  }
  done.swap(done_);
  return done;
}

}  // namespace shepherd::worker
