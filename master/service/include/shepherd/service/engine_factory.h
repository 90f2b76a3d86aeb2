// How the master makes and restores engines. The default uses the design engines
// (engine::CreateEngine / RestoreEngine); the synthetic one (testing/synthetic_engine.h) serves
// benchmarks and tests of the service without the real engines' cost.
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

// engine::CreateEngine / RestoreEngine; Unimplemented errors when the engines are not built in.
EngineFactory DefaultEngineFactory();
// testing::SyntheticEngine for every job, whatever its method.
EngineFactory SyntheticEngineFactory();

}  // namespace shepherd::service
