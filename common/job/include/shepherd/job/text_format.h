// Protobuf text format (job files, experiment files): one parser and one error format for
// every file a user writes by hand.
#pragma once

#include <string_view>

#include "absl/status/status.h"
#include "google/protobuf/message.h"
#include "google/protobuf/text_format.h"

namespace shepherd {

// Parses `text` into `out` (cleared first by protobuf). Error: InvalidArgument
// "SOURCE:LINE:COLUMN: message" (1-based) for the first syntax error; an unknown field or enum
// value is pointed at by its own name, not at the token after it.
// With `locations`, the position of every field parsed is recorded there (FieldPosition).
absl::Status ParseTextFormat(std::string_view text, std::string_view source_name,
                             google::protobuf::Message& out,
                             google::protobuf::TextFormat::ParseInfoTree* locations = nullptr);

// "LINE:COLUMN" (1-based) of the field at `path` ("others[1].start.radius") of a message of
// type `type` parsed with `locations`, or of the deepest field on that path that the text
// holds; empty when the text holds none of them.
std::string FieldPosition(const google::protobuf::TextFormat::ParseInfoTree& locations,
                          const google::protobuf::Descriptor& type, std::string_view path);

}  // namespace shepherd
