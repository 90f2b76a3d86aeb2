// What `shepherd tune` knows of an Iterated F-race as it runs: every experiment, the
// configurations each race step eliminated, every iteration's elites with their mean costs and
// instance counts; optionally written as a race log, one JSON object a line (docs/engines.md,
// "The race log"):
//   {"event":"experiment","iteration":1,"step":1,"configuration":3,"instance":2,"seed":..,"cost":..}
//   {"event":"elimination","iteration":1,"step":5,"configuration":7}
//   {"event":"elites","iteration":1,"elites":[{"configuration":3,"mean_cost":..,"instances":5},..]}
//   {"event":"test","configuration":3,"instance":1,"seed":..,"cost":..}
// `instance` is irace's 1-based instance id (the line of the instances file).
// Driven from RunEngine's driving thread only; not thread-safe.
#pragma once

#include <cstdint>
#include <cstdio>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "shepherd/engine/engine.h"
#include "shepherd/engine/frace.h"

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
  // not owned) receives the race log.
  RaceRecord(const engine::Engine& engine, std::FILE* log);

  // After the engine accepted `result` of `task` (local::ResultCallback).
  void OnResult(const engine::EvaluationTask& task, const engine::EvaluationResult& result);
  // When the engine is done: logs the last race's elites.
  void Finish();
  // A test-phase experiment (not part of the race or its budget).
  void OnTest(const engine::EvaluationTask& task, double cost);

  // The elites of the last finished race, best first.
  std::vector<EliteSummary> Elites() const;
  int iterations() const { return logged_iteration_; }

 private:
  void LogElites(int iteration);

  const engine::Engine& engine_;
  std::FILE* log_;
  engine::RaceSnapshot last_;
  int logged_iteration_ = 0;  // last iteration whose elites were logged
  struct Costs {
    std::map<int, double> by_row;  // instance row -> cost
    std::string switches;
  };
  std::map<std::uint64_t, Costs> costs_;  // by configuration
};

}  // namespace shepherd::local
