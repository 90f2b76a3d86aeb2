// Iterated F-race's sizing and instance plan (irace 3.5's computeMinimumBudget,
// computeNbConfigurations and generateInstances), apart from the engine's state machine
// (frace.cc) so that each can be read alone.
#pragma once

#include <cstdint>
#include <vector>

#include "race.h"
#include "shepherd/common/rng.h"

namespace shepherd::engine {

inline std::int64_t CeilDiv(std::int64_t a, std::int64_t b) { return (a + b - 1) / b; }

// irace's computeMinimumBudget (elitist) for `iterations` iterations; saturates at INT64_MAX
// (options near 2^31).
std::int64_t MinimumBudget(const FRaceOptions& options, int iterations);

// irace's computeNbConfigurations: how many configurations an iteration with `budget` races.
std::int64_t NbConfigurations(const FRaceOptions& options, std::int64_t budget, int iteration,
                              std::int64_t n_elites, std::int64_t n_old, std::int64_t n_new);

struct InstanceRow {
  int instance = 0;        // index into EngineConfig.instances
  std::uint32_t seed = 0;  // in [1, 2^31 - 1]
};

// irace's generateInstances: blocks of the k instances (a random permutation each when
// `sample`, else in their order), each entry with its own seed, until n more rows exist
// (`deterministic`: one block, each instance once).
void AddInstanceRows(int k, std::int64_t n, bool sample, bool deterministic, Rng& rng,
                     std::vector<InstanceRow>& rows);

}  // namespace shepherd::engine
