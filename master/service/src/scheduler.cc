#include "src/scheduler.h"

#include <algorithm>
#include <map>
#include <set>
#include <utility>

#include "google/protobuf/arena.h"
#include "shepherd/wire/wire.h"

namespace shepherd::service {

void JobQueue::Add(engine::EvaluationTask task) {
  const std::uint64_t id = task.id;
  outstanding[id] = Outstanding{std::move(task), {}};
  queue.push_back(id);
}

Outstanding* JobQueue::NextQueued() {
  while (!queue.empty()) {
    auto o = outstanding.find(queue.front());
    if (o != outstanding.end() && o->second.worker.empty()) return &o->second;
    queue.pop_front();  // stale: finished or already running elsewhere
  }
  return nullptr;
}

bool JobQueue::Unassign(std::uint64_t id, const std::string& worker) {
  auto o = outstanding.find(id);
  if (o == outstanding.end() || o->second.worker != worker) return false;
  o->second.worker.clear();
  --in_flight;
  queue.push_front(id);
  return true;
}

void Scheduler::Dispatch(const std::vector<JobQueue*>& jobs, const std::vector<Worker*>& workers,
                         BatchSink& sink) {
  if (workers.empty()) return;
  // The jobs with queued evaluations (stale ids at the front dropped).
  std::vector<JobQueue*> ready;
  for (JobQueue* job : jobs) {
    if (job->NextQueued() != nullptr) ready.push_back(job);
  }
  if (ready.empty()) return;
  std::vector<Worker*> order;
  for (Worker* w : workers) {
    if (w->credit > 0) order.push_back(w);
  }
  if (order.empty()) return;
  std::rotate(order.begin(), order.begin() + (cursor_++ % order.size()), order.end());
  // The round's batches live on one arena: their thousands of small messages and strings are
  // allocated by bumping a pointer and freed at once when the round ends (a sink that keeps a
  // batch copies it).
  google::protobuf::Arena arena;
  // A batch being filled, and the last controller written into it in full.
  struct Open {
    proto::Envelope* e = nullptr;
    const std::string* last_controller = nullptr;
  };
  std::map<std::pair<Worker*, JobQueue*>, Open> batches;
  std::set<Worker*> blocked;  // a send failed: nothing more for it this round
  // Gives the batch's evaluations back: in their place at the front of the job's queue.
  auto take_back = [&](Worker& w, JobQueue& job, proto::Envelope& e) {
    proto::EvaluationBatch* batch = e.mutable_evaluation_batch();
    for (int i = batch->evaluations_size() - 1; i >= 0; --i) {
      const std::uint64_t id = batch->evaluations(i).evaluation_id();
      job.outstanding[id].worker.clear();
      w.in_flight.erase({job.job_id, id});
      job.queue.push_front(id);
    }
    const std::int64_t n = batch->evaluations_size();
    job.in_flight -= n;
    job.dispatched -= n;
    w.credit += n;
  };
  auto send = [&](Worker& w, JobQueue& job, proto::Envelope& e) {
    if (blocked.count(&w) || !sink.SendBatch(w, e)) {
      take_back(w, job, e);
      blocked.insert(&w);
    }
  };
  const auto threads = [](const Worker* x) {
    return std::max<std::int64_t>(1, x->info.threads());
  };
  std::uint64_t w_last_id = 0;  // the evaluation add() handed out last
  // Hands `next` (job's first queued evaluation) to w in the open batch of (w, job); false
  // when that batch was sent (it reached max_batch) and a run must not go on.
  auto add = [&](Worker& w, JobQueue& job, Outstanding& next) {
    job.queue.pop_front();
    Open& open = batches[{&w, &job}];
    if (open.e == nullptr) {
      open.e = google::protobuf::Arena::CreateMessage<proto::Envelope>(&arena);
      *open.e = wire::NewEnvelope();
      open.last_controller = nullptr;
    }
    proto::Envelope& e = *open.e;
    proto::EvaluationBatch* batch = e.mutable_evaluation_batch();
    if (batch->evaluations_size() == 0) {
      batch->set_job_id(job.job_id);
      batch->set_batch_id(next_batch_id_++);
      *batch->mutable_simulation() = job.simulation;
      if (!job.scenario_text.empty()) batch->set_scenario_text(job.scenario_text);
    }
    next.worker = w.identity;
    const engine::EvaluationTask& t = next.task;
    proto::Evaluation* ev = batch->add_evaluations();
    ev->set_evaluation_id(t.id);
    ev->set_candidate(t.candidate);
    if (w.repeated_controllers && open.last_controller != nullptr &&
        *open.last_controller == t.controller) {
      ev->set_same_controller(true);  // the worker copies the previous one (protocol.proto)
    } else {
      ev->set_controller(t.controller);
      open.last_controller = &t.controller;
    }
    ev->set_instance_index(t.instance_index);
    ev->set_instance(t.instance);
    ev->set_seed(t.seed);
    w.in_flight.insert({job.job_id, t.id});
    ++job.in_flight;
    ++job.dispatched;
    --w.credit;
    w_last_id = t.id;
    if (batch->evaluations_size() >= max_batch_) {
      send(w, job, e);
      batches.erase({&w, &job});
      return false;
    }
    return true;
  };
  for (;;) {
    Worker* w = nullptr;
    for (Worker* c : order) {
      if (c->credit <= 0 || blocked.count(c)) continue;
      // c less loaded than w: in_flight/threads compared without division.
      if (w == nullptr || static_cast<std::int64_t>(c->in_flight.size()) * threads(w) <
                              static_cast<std::int64_t>(w->in_flight.size()) * threads(c)) {
        w = c;
      }
    }
    if (w == nullptr) break;
    JobQueue* job = nullptr;
    Outstanding* next = nullptr;
    for (JobQueue* j : ready) {
      if (job != nullptr && j->in_flight >= job->in_flight) continue;
      if (Outstanding* o = j->NextQueued()) {
        job = j;
        next = o;
      }
    }
    if (job == nullptr) break;
    if (!add(*w, *job, *next) || !w->repeated_controllers) continue;
    // The job's next tasks with the same controller (a candidate's seeds or instances) go to
    // the same worker while it stays at most one evaluation a thread ahead of the least loaded
    // other worker: the controller is then sent once for the run (same_controller), not once
    // an evaluation, and the load stays balanced within one evaluation a thread.
    const Worker* least = nullptr;
    for (Worker* c : order) {
      if (c == w || c->credit <= 0 || blocked.count(c)) continue;
      if (least == nullptr || static_cast<std::int64_t>(c->in_flight.size()) * threads(least) <
                                  static_cast<std::int64_t>(least->in_flight.size()) * threads(c)) {
        least = c;
      }
    }
    const std::string& controller = job->outstanding.at(w_last_id).task.controller;
    while (w->credit > 0) {
      Outstanding* more = job->NextQueued();
      if (more == nullptr || more->task.controller != controller) break;
      if (least != nullptr &&
          (static_cast<std::int64_t>(w->in_flight.size()) + 1) * threads(least) >
              (static_cast<std::int64_t>(least->in_flight.size()) + threads(least)) * threads(w)) {
        break;
      }
      if (!add(*w, *job, *more)) break;
    }
  }
  for (auto& [key, open] : batches) send(*key.first, *key.second, *open.e);
}

}  // namespace shepherd::service
