// What bench/engine_bench runs and prints, for the benchmark and for the test that pins its
// digests (tests/pinned): the benchmark's job, its instant results, and a digest of every task
// an engine hands out (equal digests: the same tasks, ids, seeds and controllers in the same
// order). Header-only; thread-compatible.
#pragma once

#include <algorithm>
#include <cstdint>
#include <functional>
#include <string>

#include "shepherd/engine/engine.h"
#include "shepherd/job/job_spec.h"

namespace shepherd::engine::testing {

// engine_bench's job: herding-c2, seed 1, the method's defaults; for EvoCMY a population > 0
// (elites a fifth of it) and seeds a generation > 0 replace the defaults.
inline proto::JobSpec BenchJobSpec(const std::string& method, std::int64_t budget,
                                   int population = 0, int seeds_per_generation = 0) {
  proto::JobSpec spec;
  spec.set_method(method == "evocmy" ? proto::METHOD_EVOCMY : proto::METHOD_PISTACCHIO);
  spec.set_scenario("herding-c2");
  spec.set_budget(budget);
  spec.set_seed(1);
  if (method == "evocmy" && population > 0) {
    auto* ev = spec.mutable_engine()->mutable_evolution();
    ev->set_population(population);
    ev->set_elites(std::max(1, population / 5));
    if (seeds_per_generation > 0) ev->set_seeds_per_generation(seeds_per_generation);
  }
  return spec;
}

// The benchmark's result for a task, at once: a cost from the controller's hash, so that races
// eliminate and evolution selects.
inline EvaluationResult InstantResult(const EvaluationTask& t) {
  const double cost = static_cast<double>(std::hash<std::string>{}(t.controller) % 1000);
  return EvaluationResult{t.id, cost, cost};
}

// FNV-1a over each task's controller hash, id, candidate, seed, instance index and position.
class TaskDigest {
 public:
  void Add(const EvaluationTask& t) {
    for (std::uint64_t v : {static_cast<std::uint64_t>(std::hash<std::string>{}(t.controller)),
                            t.id, t.candidate, t.seed, std::uint64_t(t.instance_index),
                            std::uint64_t(t.instance_position)}) {
      value_ = (value_ ^ v) * 1099511628211ull;
    }
  }
  std::uint64_t value() const { return value_; }

 private:
  std::uint64_t value_ = 1469598103934665603ull;
};

}  // namespace shepherd::engine::testing
