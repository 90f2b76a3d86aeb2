// The one reader of hand-written input files (job, experiment, parameter, instances, scenario,
// FSM and genome files): reads at most a cap, so that /dev/zero or a huge file is refused at
// once instead of filling memory.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "absl/status/statusor.h"

namespace shepherd {

// Every hand-written input file is at most this long (docs/service.md).
inline constexpr std::size_t kMaxInputFileBytes = std::size_t{1} << 20;  // 1 MiB

// The whole text of the file at `path`. Errors name `what` ("job file") and the path:
// NotFound when there is no such file; InvalidArgument for a directory or a file longer than
// `max_bytes` (reading stops just past the cap); Internal when reading fails.
absl::StatusOr<std::string> ReadBoundedFile(const std::string& path, std::string_view what,
                                            std::size_t max_bytes = kMaxInputFileBytes);

}  // namespace shepherd
