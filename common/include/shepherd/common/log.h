// Logging set-up shared by every binary (spdlog). Components log through spdlog's default
// logger; binaries call InitLogging once, before any thread starts.
#pragma once

#include <string_view>

#include "absl/status/status.h"

namespace shepherd {

// level: trace, debug, info, warn, error, critical or off. Logs go to stderr, so that a
// command's stdout carries only its result. Unknown level: InvalidArgument, nothing changed.
absl::Status InitLogging(std::string_view level, std::string_view program_name);

}  // namespace shepherd
