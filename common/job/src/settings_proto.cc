#include "shepherd/job/settings_proto.h"

namespace shepherd {

SimulationSettings SimulationSettingsFromProto(const proto::SimulationSettings& p) {
  SimulationSettings s;
  if (p.has_shepherds()) s.shepherds = p.shepherds();
  if (p.has_sheep()) s.sheep = p.sheep();
  if (p.has_control_steps()) s.control_steps = p.control_steps();
  if (p.has_control_period()) s.control_period = p.control_period();
  if (p.has_physics_substeps()) s.physics_substeps = p.physics_substeps();
  if (p.has_velocity_iterations()) s.velocity_iterations = p.velocity_iterations();
  if (p.has_position_iterations()) s.position_iterations = p.position_iterations();
  if (p.has_noise()) s.noise = p.noise();
  if (p.has_camera_range()) s.camera_range = p.camera_range();
  return s;
}

}  // namespace shepherd
