// Job files (protobuf text format, configs/jobs/*.txtpb) and what a job means to its engine.
#pragma once

#include <string>
#include <string_view>

#include "absl/status/statusor.h"
#include "shepherd/engine.pb.h"
#include "shepherd/job.pb.h"

namespace shepherd::service {

// Parses job-file text. Errors name `source_name`, the line and the column
// ("quick.txtpb:3:5: Message type ... has no field named ..."), or the invalid field.
absl::StatusOr<proto::JobSpec> ParseJobSpec(std::string_view text, std::string_view source_name);
// Reads and parses a job file. Errors: unreadable file (named), or as ParseJobSpec.
absl::StatusOr<proto::JobSpec> LoadJobSpecFile(const std::string& path);

// Checks the fields a job needs: method, scenario (a valid scenario name), budget > 0,
// simulation settings in range. Error: InvalidArgument naming the field.
absl::Status ValidateJobSpec(const proto::JobSpec& spec);

// The engine configuration of a job: spec.engine with method, budget and instances filled from
// the job when unset there, and the engine's seed DeriveSeed(spec.seed, "engine", 0)
// (common/seeds.h) unless spec.engine.seed is set.
proto::EngineConfig EngineConfigForJob(const proto::JobSpec& spec);

}  // namespace shepherd::service
