#include "shepherd/dashboard/feed.h"

#include <chrono>
#include <memory>
#include <set>
#include <vector>

#include "shepherd/client/client.h"
#include "shepherd/client/status_watch.h"

namespace shepherd::dashboard {

using std::chrono::steady_clock;

Feed::Feed(MasterConnection connection, Board* board)
    : connection_(std::move(connection)), board_(board), thread_([this] { Run(); }) {}

Feed::~Feed() { Stop(); }

void Feed::Stop() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
}

void Feed::Run() {
  while (!stop_) {
    Follow();
    for (int i = 0; i < 10 && !stop_; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
}

void Feed::Follow() {
  client::Client client(connection_.master, connection_.timeout_ms, connection_.curve);
  auto fail = [&](const absl::Status& status) { board_->SetError(std::string(status.message())); };
  std::set<std::uint64_t> described;  // jobs whose spec (method, scenario) the board has
  auto update = [&](const proto::JobStatus& job) -> bool {
    if (described.insert(job.job_id()).second) {
      auto full = client.Status(job.job_id());  // the only reply with the spec
      if (!full.ok() && !absl::IsNotFound(full.status())) return fail(full.status()), false;
      if (full.ok()) board_->UpdateJob(*full);
    }
    board_->UpdateJob(job);
    return true;
  };
  auto list_jobs = [&]() -> bool {
    auto jobs = client.Jobs();
    if (!jobs.ok()) return fail(jobs.status()), false;
    for (const proto::JobStatus& job : jobs->jobs()) {
      if (!update(job)) return false;
    }
    return true;
  };
  auto list_workers = [&]() -> bool {
    auto workers = client.Workers();
    if (!workers.ok()) return fail(workers.status()), false;
    board_->SetWorkers({workers->workers().begin(), workers->workers().end()}, steady_clock::now());
    return true;
  };
  auto watch = client::StatusWatch::Open(client, 0);
  if (!watch.ok()) return fail(watch.status());
  if (!list_jobs() || !list_workers()) return;
  board_->SetError("");
  auto last_workers = steady_clock::now();
  auto last_jobs = steady_clock::now();
  while (!stop_) {
    auto event = (*watch)->Next(std::chrono::milliseconds(200));
    if (!event.ok()) return fail(event.status());
    if (event->has_value() && !update(**event)) return;
    const auto now = steady_clock::now();
    if (now - last_workers >= std::chrono::seconds(1)) {
      if (!list_workers()) return;
      last_workers = now;
    }
    // Publications are best effort: a listing now and then catches what the socket missed.
    if (now - last_jobs >= std::chrono::seconds(5)) {
      if (!list_jobs()) return;
      last_jobs = now;
    }
  }
}

}  // namespace shepherd::dashboard
