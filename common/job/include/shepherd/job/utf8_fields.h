// Text fields must be UTF-8 (protobuf refuses to send anything else): checked as a job rule, so
// that a bad byte in a job file is refused with the field's name before anything is sent.
#pragma once

#include "absl/status/status.h"
#include "google/protobuf/message.h"

namespace shepherd {

// Every set string field of `message`, nested messages included. Error: InvalidArgument naming
// the first bad field by its path ("name: not valid UTF-8 (byte 4)", "engine.instances[1]: ...").
absl::Status ValidateUtf8Fields(const google::protobuf::Message& message);

}  // namespace shepherd
