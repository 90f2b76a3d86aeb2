// A test driver for engines: hands results back in a scrambled order, optionally checkpoints
// and restores the engine along the way, and records every evaluation it was asked for.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "shepherd/common/rng.h"
#include "shepherd/engine/engine.h"

namespace shepherd::engine::testing {

using CostFunction = std::function<double(const EvaluationTask&)>;

struct RunRecord {
  std::map<std::uint64_t, std::string> tasks;  // id -> description of the evaluation
  std::vector<std::uint64_t> order;            // ids in the order first handed out
  std::optional<Design> design;
  std::int64_t max_tasks_created = 0;
  int restores = 0;
};

inline std::string Describe(const EvaluationTask& t) {
  return std::to_string(t.candidate) + "|" + t.controller + "|" + std::to_string(t.instance_index) +
         "|" + std::to_string(t.instance_position) + "|" + t.instance + "|" + std::to_string(t.seed);
}

// Runs `engine` to completion. Results come back a few at a time in a random order (from
// `scramble_seed`); every `checkpoint_every` results (0: never) the state is serialized,
// parsed and restored into a fresh engine.
inline RunRecord Drive(std::unique_ptr<Engine> engine, const CostFunction& cost,
                       std::uint64_t scramble_seed, int checkpoint_every, std::int64_t budget) {
  RunRecord record;
  Rng scramble(scramble_seed);
  std::vector<EvaluationTask> outstanding;
  std::int64_t results = 0;
  for (int guard = 0; guard < 10000000 && !engine->Done(); ++guard) {
    for (EvaluationTask& t : engine->TakeReadyTasks()) {
      const std::string d = Describe(t);
      auto [it, inserted] = record.tasks.emplace(t.id, d);
      if (inserted) {
        record.order.push_back(t.id);
      } else {
        EXPECT_EQ(it->second, d) << "task " << t.id << " changed";
      }
      if (std::none_of(outstanding.begin(), outstanding.end(),
                       [&](const EvaluationTask& o) { return o.id == t.id; })) {
        outstanding.push_back(t);
      }
    }
    record.max_tasks_created = std::max(record.max_tasks_created, engine->GetProgress().budget_used);
    EXPECT_LE(engine->GetProgress().budget_used, budget);
    if (outstanding.empty()) {
      ADD_FAILURE() << "engine not done but has no task";
      break;
    }
    // Deliver a random number of random outstanding results.
    const int deliver = static_cast<int>(scramble.UniformInt(1, static_cast<std::int64_t>(outstanding.size())));
    for (int i = 0; i < deliver && !outstanding.empty(); ++i) {
      const size_t pick = static_cast<size_t>(scramble.UniformInt(0, static_cast<std::int64_t>(outstanding.size()) - 1));
      const EvaluationTask t = outstanding[pick];
      outstanding.erase(outstanding.begin() + static_cast<std::ptrdiff_t>(pick));
      const double c = cost(t);
      const absl::Status s = engine->AddResult({t.id, c, -c});
      EXPECT_TRUE(s.ok()) << s;
      ++results;
      if (checkpoint_every > 0 && results % checkpoint_every == 0) {
        const std::string bytes = engine->SaveState().SerializeAsString();
        proto::EngineState parsed;
        EXPECT_TRUE(parsed.ParseFromString(bytes));
        auto restored = RestoreEngine(parsed);
        EXPECT_TRUE(restored.ok()) << restored.status();
        if (!restored.ok()) return record;
        engine = std::move(*restored);
        ++record.restores;
        // The restored engine hands out again every task that had no result.
        // (It may also hand out tasks that were ready but not yet taken.)
        const std::vector<EvaluationTask> again = engine->TakeReadyTasks();
        for (const EvaluationTask& o : outstanding) {
          EXPECT_TRUE(std::any_of(again.begin(), again.end(),
                                  [&](const EvaluationTask& t) { return t.id == o.id; }))
              << "task " << o.id << " not handed out again after restore";
        }
        outstanding.clear();
        for (const EvaluationTask& t : again) {
          auto it = record.tasks.find(t.id);
          if (it == record.tasks.end()) {
            record.tasks.emplace(t.id, Describe(t));
            record.order.push_back(t.id);
          } else {
            EXPECT_EQ(it->second, Describe(t));
          }
          outstanding.push_back(t);
        }
      }
      if (engine->Done()) break;
    }
  }
  EXPECT_TRUE(engine->Done());
  record.design = engine->BestDesign();
  EXPECT_EQ(static_cast<std::int64_t>(record.tasks.size()), engine->GetProgress().budget_used);
  return record;
}

}  // namespace shepherd::engine::testing
