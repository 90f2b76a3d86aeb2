// The JSON every `--json` prints (docs/service.md, "JSON output"), written once:
// - numbers are JSON numbers, integers of every width included (protobuf's own printer quotes
//   int64 and uint64; this one does not), printed exactly; ids (job, task, configuration) are
//   below 2^53, so any JSON reader holds them exactly; 64-bit seeds are printed exactly too and
//   need a reader that keeps integers (not JavaScript's Number) to be read back exactly;
// - doubles in their shortest round-trip form; NaN and infinities as null;
// - protobuf messages: an object with the proto field names, every field (primitive fields at
//   their default included; message and optional fields only when set), enums by name, bytes
//   in base64, repeated fields as arrays.
// Stateless functions, thread-safe.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace google::protobuf {
class Message;
}

namespace shepherd::json {

// `text` as a quoted JSON string (", \ and control characters escaped; UTF-8 passed through).
std::string String(std::string_view text);
// `x` shortest round-trip ("0.5", "1", "1e+20"); null when not finite.
std::string Number(double x);
std::string Number(std::int64_t x);
std::string Number(std::uint64_t x);
inline std::string Number(int x) { return Number(static_cast<std::int64_t>(x)); }

// `message` as one JSON object on one line.
std::string FromMessage(const google::protobuf::Message& message);

}  // namespace shepherd::json
