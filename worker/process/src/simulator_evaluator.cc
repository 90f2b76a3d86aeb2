// The worker's real evaluator: protocol messages -> eval::Evaluate (the simulator).
#include "absl/strings/str_cat.h"
#include "shepherd/worker/worker.h"

#include "shepherd/eval/evaluate.h"
#include "shepherd/common/scenario.h"

namespace shepherd::worker {

EvaluateFn SimulatorEvaluator() {
  return [](const proto::Evaluation& e,
            const proto::SimulationSettings& s) -> absl::StatusOr<eval::EvaluationOutcome> {
    eval::EvaluationRequest request;
    auto scenario = shepherd::ParseScenario(e.instance());
    if (!scenario.ok()) return scenario.status();
    request.controller = e.controller();
    request.scenario = *scenario;
    request.seed = e.seed();
    sim::SimulationSettings& out = request.settings;
    if (s.has_shepherds()) out.shepherds = s.shepherds();
    if (s.has_sheep()) out.sheep = s.sheep();
    if (s.has_control_steps()) out.control_steps = s.control_steps();
    if (s.has_control_period()) out.control_period = s.control_period();
    if (s.has_physics_substeps()) out.physics_substeps = s.physics_substeps();
    if (s.has_velocity_iterations()) out.velocity_iterations = s.velocity_iterations();
    if (s.has_position_iterations()) out.position_iterations = s.position_iterations();
    if (s.has_noise()) out.noise = s.noise();
    if (s.has_camera_range()) out.camera_range = s.camera_range();
    return eval::Evaluate(request);
  };
}

}  // namespace shepherd::worker
