#include "shepherd/engine/job_config.h"

#include "absl/strings/str_cat.h"
#include "shepherd/common/seeds.h"
#include "shepherd/job/job_spec.h"

namespace shepherd::engine {

std::uint64_t EngineSeedForJob(std::uint64_t job_seed) { return DeriveSeed(job_seed, "engine", 0); }

proto::EngineConfig EngineConfigForJob(const proto::JobSpec& spec) {
  proto::EngineConfig config = spec.engine();
  if (config.method() == proto::METHOD_UNSPECIFIED) config.set_method(spec.method());
  if (config.budget() <= 0) config.set_budget(spec.budget());
  if (config.seed() == 0) config.set_seed(EngineSeedForJob(spec.seed()));
  if (config.instances().empty() && !spec.scenario().empty()) {
    config.add_instances(spec.scenario());
  }
  return config;
}

absl::Status CheckJobBudget(const proto::JobSpec& spec) {
  if (spec.engine().budget() <= 0) return CheckBudget(spec.budget(), "budget");
  if (absl::Status s = CheckBudget(spec.engine().budget(), "engine.budget"); !s.ok()) return s;
  // A budget set beside engine.budget is ignored, but must still obey the rule.
  return spec.budget() > 0 ? CheckBudget(spec.budget(), "budget") : absl::OkStatus();
}

absl::StatusOr<std::unique_ptr<Engine>> CreateEngineForJob(const proto::JobSpec& spec,
                                                           const EngineCreator& create,
                                                           EvaluatedBy evaluated_by) {
  if (absl::Status s = ValidateJobSpec(spec, evaluated_by); !s.ok()) return s;
  if (absl::Status s = CheckJobBudget(spec); !s.ok()) return s;
  auto engine = create(EngineConfigForJob(spec));
  if (!engine.ok()) {
    return absl::InvalidArgumentError(absl::StrCat("engine: ", engine.status().message()));
  }
  return engine;
}

absl::Status ValidateJob(const proto::JobSpec& spec) { return CreateEngineForJob(spec).status(); }

}  // namespace shepherd::engine
