// The form of a ZeroMQ endpoint given on a command line (--listen, --status, --master), checked
// before any socket is made so that a typo is one line, not a warning or an abort.
#pragma once

#include <string_view>

#include "absl/status/status.h"

namespace shepherd {

// tcp://HOST:PORT (PORT 0-65535, or * (or 0) to bind any free port; an optional "SOURCE;" before
// HOST), ipc://PATH or inproc://NAME. Error: InvalidArgument "'garbage' is not an endpoint
// (...)", naming what is wrong.
absl::Status ValidateEndpoint(std::string_view endpoint);

}  // namespace shepherd
