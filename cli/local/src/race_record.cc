#include "shepherd/local/race_record.h"

namespace shepherd::local {
namespace {

engine::RaceSnapshot SnapshotOf(const engine::Engine& engine) {
  std::optional<engine::RaceSnapshot> s = engine::InspectRace(engine);
  return s ? *s : engine::RaceSnapshot{};
}

}  // namespace

RaceRecord::RaceRecord(const engine::Engine& engine, RaceLog* log)
    : engine_(engine), log_(log), last_(SnapshotOf(engine)) {}

void RaceRecord::OnResult(const engine::EvaluationTask& task, const engine::EvaluationResult& result) {
  Costs& c = costs_[task.candidate];
  c.by_row[task.instance_index] = result.cost;
  if (c.switches.empty()) c.switches = task.controller;
  if (log_ != nullptr) {
    LogExperiment e;
    e.iteration = last_.iteration;
    e.step = last_.step;
    e.task = task.id;
    e.configuration = task.candidate;
    e.instance_id = std::to_string(task.instance_position + 1);
    e.instance = task.instance;
    e.seed = task.seed;
    e.cost = result.cost;
    e.time = result.time;
    e.switches = task.controller;
    log_->Experiment(e);
  }
  engine::RaceSnapshot now = SnapshotOf(engine_);
  if (now.members == last_.members && now.iteration == last_.iteration) {
    for (std::size_t i = 0; i < now.alive.size() && i < last_.alive.size(); ++i) {
      if (last_.alive[i] && !now.alive[i] && log_ != nullptr) {
        log_->Eliminated(last_.iteration, last_.step, now.members[i]);
      }
    }
  } else {
    LogElites(last_.iteration);  // the race of last_ ended: its elites are the engine's now
  }
  last_ = std::move(now);
}

void RaceRecord::Finish() {
  if (logged_iteration_ < last_.iteration) LogElites(last_.iteration);
}

std::vector<EliteSummary> RaceRecord::Elites() const {
  std::vector<EliteSummary> out;
  for (std::uint64_t id : SnapshotOf(engine_).elites) {
    EliteSummary e;
    e.configuration = id;
    auto c = costs_.find(id);
    if (c != costs_.end()) {
      double sum = 0;
      for (const auto& [row, cost] : c->second.by_row) sum += cost;
      e.instances = static_cast<int>(c->second.by_row.size());
      e.mean_cost = e.instances > 0 ? sum / e.instances : 0.0;
      e.switches = c->second.switches;
    }
    out.push_back(std::move(e));
  }
  return out;
}

void RaceRecord::LogElites(int iteration) {
  logged_iteration_ = iteration;
  if (log_ == nullptr) return;
  int rank = 0;
  for (const EliteSummary& e : Elites()) {
    log_->Elite(iteration, ++rank, e.configuration, e.mean_cost, e.instances, e.switches);
  }
}

}  // namespace shepherd::local
