// proto::SimulationSettings (jobs, experiments, evaluation batches) -> the simulator's
// settings: written once, for the master (at submit), the worker and the client side.
#pragma once

#include "shepherd/common/simulation_settings.h"
#include "shepherd/job.pb.h"

namespace shepherd {

// The defaults (SPEC 1-2) with every field set in `settings` in their place. Does not validate:
// ValidateSimulationSettings(result) does (and RunEpisode calls it).
SimulationSettings SimulationSettingsFromProto(const proto::SimulationSettings& settings);

}  // namespace shepherd
