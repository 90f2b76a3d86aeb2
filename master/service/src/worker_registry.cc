#include "src/worker_registry.h"

#include <algorithm>

namespace shepherd::service {

WorkerRegistry::WorkerRegistry(std::int64_t heartbeat_interval_ms, std::int64_t liveness)
    : heartbeat_interval_ms_(heartbeat_interval_ms), liveness_(liveness) {}

Worker* WorkerRegistry::Find(const std::string& identity) {
  auto it = workers_.find(identity);
  return it == workers_.end() ? nullptr : &it->second;
}

std::vector<std::string> WorkerRegistry::Replaced(const std::string& identity,
                                                  const std::string& worker_id) const {
  std::vector<std::string> replaced;
  for (const auto& [id, w] : workers_) {
    if (id == identity || w.info.worker_id() == worker_id) replaced.push_back(id);
  }
  return replaced;
}

Worker& WorkerRegistry::Add(const std::string& identity, const proto::Hello& hello,
                            std::int64_t now, std::int64_t now_unix_ms) {
  Worker w;
  w.identity = identity;
  w.info.set_worker_id(hello.worker_id());
  w.info.set_hostname(hello.hostname());
  w.info.set_threads(hello.threads());
  w.info.set_zero_cost(hello.zero_cost());
  w.info.set_numeric_platform(hello.numeric_platform());
  w.info.set_connected_unix_ms(now_unix_ms);
  w.credit = std::min<std::int64_t>(hello.slots(), kMaxCredit);
  w.repeated_controllers = hello.repeated_controllers();
  w.last_seen_ms = now;
  return workers_.insert_or_assign(identity, std::move(w)).first->second;
}

void WorkerRegistry::Erase(const std::string& identity) { workers_.erase(identity); }

void WorkerRegistry::AddCredit(Worker& w, std::int64_t slots) {
  w.credit = std::clamp<std::int64_t>(w.credit + slots, 0, kMaxCredit);
}

std::vector<std::string> WorkerRegistry::ForgetJob(std::uint64_t job_id) {
  std::vector<std::string> holders;
  for (auto& [id, w] : workers_) {
    bool held = false;
    for (auto it = w.in_flight.begin(); it != w.in_flight.end();) {
      if (it->first == job_id) {
        held = true;
        it = w.in_flight.erase(it);
      } else {
        ++it;
      }
    }
    if (held) holders.push_back(w.identity);
  }
  return holders;
}

std::vector<std::string> WorkerRegistry::Silent(std::int64_t now) const {
  std::vector<std::string> silent;
  for (const auto& [id, w] : workers_) {
    if (now - w.last_seen_ms > deadline_ms()) silent.push_back(id);
  }
  return silent;
}

std::vector<Worker*> WorkerRegistry::HeartbeatDue(std::int64_t now) {
  std::vector<Worker*> due;
  for (auto& [id, w] : workers_) {
    if (now - w.last_sent_ms >= heartbeat_interval_ms_) due.push_back(&w);
  }
  return due;
}

std::int64_t WorkerRegistry::NextDue(std::int64_t due) const {
  for (const auto& [id, w] : workers_) {
    due = std::min({due, w.last_seen_ms + deadline_ms() + 1,
                    w.last_sent_ms + heartbeat_interval_ms_});
  }
  return due;
}

proto::WorkerInfo WorkerRegistry::InfoOf(const Worker& w, std::int64_t now) {
  proto::WorkerInfo info = w.info;
  info.set_in_flight(static_cast<std::int64_t>(w.in_flight.size()));
  info.set_last_seen_ms_ago(now - w.last_seen_ms);
  return info;
}

std::vector<Worker*> WorkerRegistry::All() {
  std::vector<Worker*> all;
  all.reserve(workers_.size());
  for (auto& [id, w] : workers_) all.push_back(&w);
  return all;
}

}  // namespace shepherd::service
