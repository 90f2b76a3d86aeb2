#include "shepherd/service/engine_factory.h"

namespace shepherd::service {

EngineFactory DefaultEngineFactory() {
  EngineFactory f;
  f.create = [](const proto::EngineConfig& c) { return engine::CreateEngine(c); };
  f.restore = [](const proto::EngineState& s) { return engine::RestoreEngine(s); };
  return f;
}

}  // namespace shepherd::service
