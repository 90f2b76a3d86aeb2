#include "shepherd/service/engine_factory.h"

#include "testing/synthetic_engine.h"

namespace shepherd::service {

EngineFactory DefaultEngineFactory() {
  EngineFactory f;
  f.create = [](const proto::EngineConfig& c) { return engine::CreateEngine(c); };
  f.restore = [](const proto::EngineState& s) { return engine::RestoreEngine(s); };
  return f;
}

EngineFactory SyntheticEngineFactory() {
  return {testing::CreateSyntheticEngine, testing::RestoreSyntheticEngine};
}

}  // namespace shepherd::service
