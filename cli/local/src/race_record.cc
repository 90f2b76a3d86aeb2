#include "shepherd/local/race_record.h"

#include "absl/strings/str_cat.h"
#include "shepherd/json/json.h"

namespace shepherd::local {
namespace {

engine::RaceSnapshot SnapshotOf(const engine::Engine& engine) {
  std::optional<engine::RaceSnapshot> s = engine::InspectRace(engine);
  return s ? *s : engine::RaceSnapshot{};
}

}  // namespace

RaceRecord::RaceRecord(const engine::Engine& engine, std::FILE* log)
    : engine_(engine), log_(log), last_(SnapshotOf(engine)) {}

void RaceRecord::OnResult(const engine::EvaluationTask& task, const engine::EvaluationResult& result) {
  Costs& c = costs_[task.candidate];
  c.by_row[task.instance_index] = result.cost;
  if (c.switches.empty()) c.switches = task.controller;
  if (log_ != nullptr) {
    std::fprintf(log_, "%s\n",
                 absl::StrCat("{\"event\":\"experiment\",\"iteration\":", last_.iteration,
                              ",\"step\":", last_.step, ",\"configuration\":", task.candidate,
                              ",\"instance\":", task.instance_position + 1, ",\"seed\":", task.seed,
                              ",\"cost\":", json::Number(result.cost), "}")
                     .c_str());
  }
  engine::RaceSnapshot now = SnapshotOf(engine_);
  if (now.members == last_.members && now.iteration == last_.iteration) {
    for (std::size_t i = 0; i < now.alive.size() && i < last_.alive.size(); ++i) {
      if (last_.alive[i] && !now.alive[i] && log_ != nullptr) {
        std::fprintf(log_, "{\"event\":\"elimination\",\"iteration\":%d,\"step\":%d,\"configuration\":%s}\n",
                     last_.iteration, last_.step, json::Number(now.members[i]).c_str());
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

void RaceRecord::OnTest(const engine::EvaluationTask& task, double cost) {
  if (log_ == nullptr) return;
  std::fprintf(log_, "%s\n",
               absl::StrCat("{\"event\":\"test\",\"configuration\":", task.candidate,
                            ",\"instance\":", task.instance_position + 1, ",\"seed\":", task.seed,
                            ",\"cost\":", json::Number(cost), "}")
                   .c_str());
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
  std::string line = absl::StrCat("{\"event\":\"elites\",\"iteration\":", iteration, ",\"elites\":[");
  bool first = true;
  for (const EliteSummary& e : Elites()) {
    absl::StrAppend(&line, first ? "" : ",", "{\"configuration\":", e.configuration,
                    ",\"mean_cost\":", json::Number(e.mean_cost), ",\"instances\":", e.instances, "}");
    first = false;
  }
  std::fprintf(log_, "%s]}\n", line.c_str());
}

}  // namespace shepherd::local
