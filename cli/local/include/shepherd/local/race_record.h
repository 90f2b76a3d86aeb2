// What `shepherd tune` knows of an Iterated F-race as it runs: every experiment, the
// configurations each race step eliminated, every iteration's elites with their mean costs and
// instance counts; optionally written to its log (race_log.h). `instance_id` is irace's 1-based
// instance id (the line of the instances file). Driven from RunEngine's driving thread only;
// not thread-safe.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "shepherd/engine/engine.h"
#include "shepherd/engine/frace.h"
#include "shepherd/local/race_log.h"

namespace shepherd::local {

struct EliteSummary {
  std::uint64_t configuration = 0;
  double mean_cost = 0.0;  // over every experiment of it (irace's "mean value")
  int instances = 0;       // instances it was evaluated on
  std::string switches;    // its command line, as the target runner gets it
};

class RaceRecord {
 public:
  // `engine` must be an Iterated F-race engine that outlives this record; `log` (may be null,
  // not owned) receives the race's events.
  RaceRecord(const engine::Engine& engine, RaceLog* log);

  // After the engine accepted `result` of `task` (local::ResultCallback).
  void OnResult(const engine::EvaluationTask& task, const engine::EvaluationResult& result);
  // When the engine is done: logs the last race's elites.
  void Finish();

  // The elites of the last finished race, best first.
  std::vector<EliteSummary> Elites() const;
  int iterations() const { return logged_iteration_; }

 private:
  void LogElites(int iteration);

  const engine::Engine& engine_;
  RaceLog* log_;
  engine::RaceSnapshot last_;
  int logged_iteration_ = 0;  // last iteration whose elites were logged
  struct Costs {
    std::map<int, double> by_row;  // instance row -> cost
    std::string switches;
  };
  std::map<std::uint64_t, Costs> costs_;  // by configuration
};

}  // namespace shepherd::local
