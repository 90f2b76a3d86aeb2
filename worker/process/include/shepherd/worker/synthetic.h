// The synthetic evaluator: a cost that is a pure function of (controller, instance, seed) and
// takes no time. It stands in for the simulator in the worker's --zero-cost mode (benchmarks of
// the service) and in tests of the service that must not depend on the simulator.
#pragma once

#include <cstdint>
#include <string_view>

#include "shepherd/eval/evaluate.h"

namespace shepherd::worker {

// The same in two steps, for many seeds of one (controller, instance): the part that reads the
// text once, then At(seed). SyntheticCost(c, i).At(s) is SyntheticEvaluate(c, i, s), bit for bit.
class SyntheticCost {
 public:
  SyntheticCost(std::string_view controller, std::string_view instance);
  eval::EvaluationOutcome At(std::uint64_t seed) const;

 private:
  std::uint64_t text_hash_ = 0;
  double base_ = 0;
};

// For a controller "synthetic X Y Z" (what the synthetic test engine proposes): a smooth bowl
// with its minimum at (0.3, 0.6, 0.5) plus seed-dependent noise; for any other controller a
// hash of the text, in [0, 1), plus the same noise. score = -cost, wall_seconds = 0 (the
// outcome eval::Evaluate would give, without simulating). Thread-safe, pure.
eval::EvaluationOutcome SyntheticEvaluate(std::string_view controller, std::string_view instance,
                                   std::uint64_t seed);

}  // namespace shepherd::worker
