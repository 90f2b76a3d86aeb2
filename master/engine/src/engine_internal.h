// Factories of the two engines, used by engine.cc's CreateEngine / RestoreEngine, and their
// step sizes.
#pragma once

#include <cstdint>
#include <memory>

#include "absl/status/statusor.h"
#include "shepherd/engine.pb.h"
#include "shepherd/engine/engine.h"

namespace shepherd::engine {

inline constexpr std::uint32_t kStateFormatVersion = 1;

// One step's evaluations before the budget's cap (engine.h, EvaluationsPerStep), each from its
// engine's own defaults.
std::int64_t EvolutionEvaluationsPerStep(const proto::EngineConfig& config);
std::int64_t FRaceEvaluationsPerStep(const proto::EngineConfig& config);

absl::StatusOr<std::unique_ptr<Engine>> CreateEvolutionEngine(const proto::EngineConfig& config);
absl::StatusOr<std::unique_ptr<Engine>> RestoreEvolutionEngine(const proto::EngineState& state);

absl::StatusOr<std::unique_ptr<Engine>> CreateFRaceEngine(const proto::EngineConfig& config);
absl::StatusOr<std::unique_ptr<Engine>> RestoreFRaceEngine(const proto::EngineState& state);

}  // namespace shepherd::engine
