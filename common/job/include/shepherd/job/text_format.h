// Protobuf text format (job files, experiment files): one parser and one error format for
// every file a user writes by hand.
#pragma once

#include <string_view>

#include "absl/status/status.h"
#include "google/protobuf/message.h"

namespace shepherd {

// Parses `text` into `out` (cleared first by protobuf). Error: InvalidArgument
// "SOURCE:LINE:COLUMN: message" (1-based) for the first syntax error; an unknown field or enum
// value is pointed at by its own name, not at the token after it.
absl::Status ParseTextFormat(std::string_view text, std::string_view source_name,
                             google::protobuf::Message& out);

}  // namespace shepherd
