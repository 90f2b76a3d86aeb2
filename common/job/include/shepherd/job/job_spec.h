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

// Parses job-file text and validates it (ValidateJobSpec: the job's rules; the engine's, the
// budget among them, are engine::ValidateJob's). Errors name `source_name`, the line
// and the column ("quick.txtpb:3:5: Message type ... has no field named ..."), or the invalid
// field.
absl::StatusOr<proto::JobSpec> ParseJobSpec(std::string_view text, std::string_view source_name);
// Reads (at most kMaxInputFileBytes, common/bounded_file.h) and parses a job file. Errors: a
// missing, unreadable or too long file (named), or as ParseJobSpec.
absl::StatusOr<proto::JobSpec> LoadJobSpecFile(const std::string& path);

// What evaluates a job's tasks: the simulator (a master's job, `shepherd design`, `run`,
// experiments), so its scenario and engine.instances are scenarios; or a target runner
// (`shepherd tune`), so its instances are lines of an irace instances file and its texts the
// user's files as they are (such a job never goes on the wire), which no rule here checks.
enum class EvaluatedBy { kSimulator, kTargetRunner };

absl::Status ValidateJobSpec(const proto::JobSpec& spec,
                             EvaluatedBy evaluated_by = EvaluatedBy::kSimulator);

}  // namespace shepherd
