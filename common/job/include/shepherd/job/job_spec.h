// Job files (protobuf text format, configs/jobs/*.txtpb) and the rules a job must follow so
// that every evaluation it asks for can run: used by the master at submit (with the engine's
// own checks, engine/job_config.h), by `shepherd submit` / `shepherd run` and by experiments.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "shepherd/job.pb.h"

namespace shepherd {

// The largest budget a job (spec.budget or engine.budget) may ask for: 10^9 evaluations, four
// orders of magnitude above the paper's 10^5 a run. Above it a job is refused at submit; the
// engines refuse it too (engine::CreateEngine), so no budget makes one grow without bound.
inline constexpr std::int64_t kMaxJobBudget = 1'000'000'000;

// Parses job-file text and validates it (ValidateJobSpec). Errors name `source_name`, the line
// and the column ("quick.txtpb:3:5: Message type ... has no field named ..."), or the invalid
// field.
absl::StatusOr<proto::JobSpec> ParseJobSpec(std::string_view text, std::string_view source_name);
// Reads (at most kMaxInputFileBytes, common/bounded_file.h) and parses a job file. Errors: a
// missing, unreadable or too long file (named), or as ParseJobSpec.
absl::StatusOr<proto::JobSpec> LoadJobSpecFile(const std::string& path);

// Checks what the simulator and the job's meaning need: text fields in UTF-8; a method; a scenario or
// engine.instances, each a valid scenario name (the simulator runs nothing else); engine.method
// unset or equal to method; budget in [1, kMaxJobBudget] (here or in engine); simulation settings within
// ValidateSimulationSettings' bounds (common/simulation_settings.h). It does not run the
// engine's own checks (engine::ValidateJob does both). Error: InvalidArgument, one line
// naming the field ("simulation.physics_substeps must be in [1, 100], got 1000").
absl::Status ValidateJobSpec(const proto::JobSpec& spec);

}  // namespace shepherd
