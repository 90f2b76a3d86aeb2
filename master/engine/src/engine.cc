// CreateEngine / ValidateEngineConfig / RestoreEngine: dispatch on the method.
#include "shepherd/engine/engine.h"

#include "absl/strings/str_cat.h"
#include "engine_internal.h"
#include "shepherd/job/job_spec.h"

namespace shepherd::engine {

namespace {

// The one budget bound (kMaxJobBudget, common/job): what keeps an engine's size bounded.
absl::Status CheckBudgetBound(const proto::EngineConfig& config) {
  if (config.budget() > kMaxJobBudget) {
    return absl::InvalidArgumentError(
        absl::StrCat("budget: must be at most ", kMaxJobBudget, ", got ", config.budget()));
  }
  return absl::OkStatus();
}

}  // namespace

absl::StatusOr<std::unique_ptr<Engine>> CreateEngine(const proto::EngineConfig& config) {
  if (config.budget() <= 0) return absl::InvalidArgumentError("budget must be positive");
  if (absl::Status s = CheckBudgetBound(config); !s.ok()) return s;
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
  if (absl::Status s = CheckBudgetBound(state.config()); !s.ok()) return s;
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
