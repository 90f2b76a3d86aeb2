#include "engine_internal.h"
namespace shepherd::engine {
absl::StatusOr<std::unique_ptr<Engine>> CreateFRaceEngine(const proto::EngineConfig&) {
  return absl::UnimplementedError("Iterated F-race: not yet implemented");
}
absl::StatusOr<std::unique_ptr<Engine>> RestoreFRaceEngine(const proto::EngineState&) {
  return absl::UnimplementedError("Iterated F-race: not yet implemented");
}
}  // namespace shepherd::engine
