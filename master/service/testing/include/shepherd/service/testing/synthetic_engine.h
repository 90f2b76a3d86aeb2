// A small, real engine for tests and benchmarks of the service: generational random search
// over three reals in [0, 1], proposing controllers "synthetic X Y Z" (see
// worker/synthetic.h for their cost). It honours engine.h's whole contract (batches that only
// advance when complete, budget, seeds drawn from its own generator, SaveState / Restore with
// re-issue of the tasks that had no result), so the service can be tested end to end without
// the real engines. Population: config.evolution.population (default 8); seeds per
// generation: config.evolution.seeds_per_generation (default 3).
//
// Test code: target shepherd_service_testing, linked by tests/, bench/ and fuzz/ and by the
// test-only shepherd-master-testing, never by shepherd-master.
#pragma once

#include <memory>

#include "absl/status/statusor.h"
#include "shepherd/engine/engine.h"
#include "shepherd/service/engine_factory.h"

namespace shepherd::service {
namespace testing {

absl::StatusOr<std::unique_ptr<engine::Engine>> CreateSyntheticEngine(
    const proto::EngineConfig& config);
absl::StatusOr<std::unique_ptr<engine::Engine>> RestoreSyntheticEngine(
    const proto::EngineState& state);

}  // namespace testing

// testing::SyntheticEngine for every job, whatever its method.
EngineFactory SyntheticEngineFactory();

}  // namespace shepherd::service
