// CreateEngine / ValidateEngineConfig / RestoreEngine / EvaluationsPerStep: dispatch on the
// method; CheckBudget, the one budget rule.
#include "shepherd/engine/engine.h"

#include <algorithm>

#include "absl/strings/str_cat.h"
#include "engine_internal.h"

namespace shepherd::engine {

absl::Status CheckBudget(std::int64_t budget, std::string_view field_name) {
  const absl::string_view field(field_name.data(), field_name.size());
  if (budget <= 0) {
    return absl::InvalidArgumentError(absl::StrCat(field, ": must be > 0, got ", budget));
  }
  if (budget > kMaxBudget) {
    return absl::InvalidArgumentError(
        absl::StrCat(field, ": must be at most ", kMaxBudget, ", got ", budget));
  }
  return absl::OkStatus();
}

std::int64_t EvaluationsPerStep(const proto::EngineConfig& config) {
  const std::int64_t step = config.method() == proto::METHOD_EVOCMY
                                ? EvolutionEvaluationsPerStep(config)
                                : FRaceEvaluationsPerStep(config);
  return std::min<std::int64_t>(step, std::max<std::int64_t>(config.budget(), 0));
}

absl::StatusOr<std::unique_ptr<Engine>> CreateEngine(const proto::EngineConfig& config) {
  if (absl::Status s = CheckBudget(config.budget()); !s.ok()) return s;
  switch (config.method()) {
    case proto::METHOD_EVOCMY:
      return CreateEvolutionEngine(config);
    case proto::METHOD_PISTACCHIO:
    case proto::METHOD_IRACE:
      return CreateFRaceEngine(config);
    default:
      return absl::InvalidArgumentError(absl::StrCat("method: unknown value ", config.method()));
  }
}

absl::Status ValidateEngineConfig(const proto::EngineConfig& config) {
  return CreateEngine(config).status();
}

absl::StatusOr<std::unique_ptr<Engine>> RestoreEngine(const proto::EngineState& state) {
  if (state.format_version() != kStateFormatVersion) {
    return absl::InvalidArgumentError(
        absl::StrCat("engine state: format_version ", state.format_version(), ", expected ",
                     kStateFormatVersion));
  }
  if (absl::Status s = CheckBudget(state.config().budget(), "engine state: budget"); !s.ok()) {
    return s;
  }
  switch (state.config().method()) {
    case proto::METHOD_EVOCMY:
      return RestoreEvolutionEngine(state);
    case proto::METHOD_PISTACCHIO:
    case proto::METHOD_IRACE:
      return RestoreFRaceEngine(state);
    default:
      return absl::InvalidArgumentError(
          absl::StrCat("engine state: unknown method ", state.config().method()));
  }
}

}  // namespace shepherd::engine
