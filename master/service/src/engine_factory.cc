#include "shepherd/service/engine_factory.h"

#include "testing/synthetic_engine.h"

namespace shepherd::service {

EngineFactory DefaultEngineFactory() {
  EngineFactory f;
#ifdef SHEPHERD_HAVE_ENGINE
  f.create = [](const proto::EngineConfig& c) { return engine::CreateEngine(c); };
  f.restore = [](const proto::EngineState& s) { return engine::RestoreEngine(s); };
#else
  f.create = [](const proto::EngineConfig&) -> absl::StatusOr<std::unique_ptr<engine::Engine>> {
    return absl::UnimplementedError(
        "this master was built without the design engines (master/engine); use "
        "--synthetic-engine");
  };
  f.restore = [](const proto::EngineState&) -> absl::StatusOr<std::unique_ptr<engine::Engine>> {
    return absl::UnimplementedError("this master was built without the design engines");
  };
#endif
  return f;
}

EngineFactory SyntheticEngineFactory() {
  return {testing::CreateSyntheticEngine, testing::RestoreSyntheticEngine};
}

}  // namespace shepherd::service
