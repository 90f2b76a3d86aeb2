// What a job means to its engine, written once for the master, `shepherd design`, `shepherd
// tune` and experiments (so a local run and a master run of the same job are the same run),
// and the one refusal path of a job: every engine made for a job, and ValidateJob, go through
// CreateEngineForJob.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "shepherd/engine.pb.h"
#include "shepherd/engine/engine.h"
#include "shepherd/job.pb.h"
#include "shepherd/job/job_spec.h"

namespace shepherd::engine {

// The engine configuration of a job: spec.engine with method, budget and instances filled from
// the job when unset there (instances: the job's scenario), and the engine's seed
// EngineSeedForJob(spec.seed) unless spec.engine.seed is set.
proto::EngineConfig EngineConfigForJob(const proto::JobSpec& spec);
// The engine seed of a job with seed `job_seed` (and no engine.seed): DeriveSeed(job_seed,
// "engine", 0) (common/seeds.h).
std::uint64_t EngineSeedForJob(std::uint64_t job_seed);

using EngineCreator =
    std::function<absl::StatusOr<std::unique_ptr<Engine>>(const proto::EngineConfig&)>;

// The budget rule (CheckBudget, engine.h) for a job: the budget its engine gets
// (EngineConfigForJob: engine.budget when set, else budget), and budget within the bound even
// when engine.budget overrides it. Error names the field ("engine.budget: must be at most ...").
absl::Status CheckJobBudget(const proto::JobSpec& spec);

// The engine of a job, and the one way every caller starts one (the master at submit with its
// engine factory, `shepherd design`, `shepherd tune` with kTargetRunner, experiments):
// ValidateJobSpec (common/job: what the simulator and the job's meaning need), CheckJobBudget,
// then `create`(EngineConfigForJob(spec))
// (the engine's own checks). Error: InvalidArgument, one line naming the field
// ("simulation.physics_substeps must be in [1, 100], got 1000", "budget: must be at most
// 1000000000, got 1000000001"); the engine's refusals are prefixed "engine: ".
absl::StatusOr<std::unique_ptr<Engine>> CreateEngineForJob(
    const proto::JobSpec& spec, const EngineCreator& create = CreateEngine,
    EvaluatedBy evaluated_by = EvaluatedBy::kSimulator);

// CreateEngineForJob(spec) with the design engines, the engine dropped: OK when the master
// (with the real engines) would accept the job.
absl::Status ValidateJob(const proto::JobSpec& spec);

}  // namespace shepherd::engine
