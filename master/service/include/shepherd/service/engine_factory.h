// How the master makes and restores engines. The default uses the design engines
// (engine::CreateEngine / RestoreEngine); tests and benchmarks of the service pass another one
// (the synthetic engine of shepherd_service_testing, shepherd/service/testing/synthetic_engine.h).
#pragma once

#include <functional>
#include <memory>

#include "absl/status/statusor.h"
#include "shepherd/engine/engine.h"

namespace shepherd::service {

struct EngineFactory {
  std::function<absl::StatusOr<std::unique_ptr<engine::Engine>>(const proto::EngineConfig&)>
      create;
  std::function<absl::StatusOr<std::unique_ptr<engine::Engine>>(const proto::EngineState&)>
      restore;
};

// engine::CreateEngine / RestoreEngine.
EngineFactory DefaultEngineFactory();

}  // namespace shepherd::service
