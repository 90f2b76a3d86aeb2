# shepherd_json: the one JSON convention of every `shepherd ... --json` (docs/service.md): JSON
# strings, numbers as numbers (int64 and uint64 included, printed exactly), protobuf messages
# with their proto field names.
shepherd_library(shepherd_json
  SOURCES src/json.cc
  PUBLIC_LIBS shepherd_proto absl::strings)
