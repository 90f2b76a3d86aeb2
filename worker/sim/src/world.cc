// World (world.h): the robots' bookkeeping; the physics is physics.cc, the sensors
// sensors.cc (with the neighbour grid, neighbour_grid.cc).
#include "shepherd/sim/world.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "world_state.h"

namespace shepherd::sim {

World::World(ArenaModel arena, const SimulationSettings& settings)
    : state_(std::make_unique<State>(std::move(arena), settings)) {}

World::~World() = default;

int World::AddRobot(Role role, Vec2 position, double heading, std::uint64_t noise_seed, Led led) {
  State& s = *state_;
  const int id = num_robots();
  RobotState robot;
  robot.role = role;
  robot.led = led;
  robot.noise = Rng(noise_seed);
  robot.FillGroundHistory(FloorValue(FloorColor::kGray));
  s.robots.push_back(robot);
  s.physics.AddBody(position, heading);
  s.sensors.AddRobot();
  s.physics.ReadPoses(s.robots);
  s.near_lists_current = false;
  return id;
}

int World::num_robots() const { return static_cast<int>(state_->robots.size()); }
const ArenaModel& World::arena() const { return state_->arena; }
const SimulationSettings& World::settings() const { return state_->settings; }

void World::Sense() {
  state_->sensors.Sense(state_->robots);
  state_->near_lists_current = true;
}

const Readings& World::readings(int id) const { return state_->robots[id].readings; }

void World::RecordBlobs(bool on) { state_->sensors.RecordBlobs(on); }
std::span<const Blob> World::blobs(int id) const { return state_->sensors.blobs(id); }

void World::SetReads(int id, SensorReads reads) { state_->sensors.SetReads(id, reads); }

void World::SetActuators(int id, const Actuators& actuators) {
  RobotState& r = state_->robots[id];
  const double limit = state_->settings.max_wheel_speed;
  r.target_left = std::clamp(actuators.left_speed, -limit, limit);
  r.target_right = std::clamp(actuators.right_speed, -limit, limit);
  r.led = actuators.led;
}

void World::Advance() {
  State& s = *state_;
  const NearLists near = s.sensors.near_lists();
  s.physics.Advance(s.robots, s.near_lists_current ? &near : nullptr);
  s.near_lists_current = false;
}

Vec2 World::position(int id) const { return state_->robots[id].position; }

double World::heading(int id) const {
  const RobotState& r = state_->robots[id];
  return std::atan2(r.sin_heading, r.cos_heading);
}

Led World::led(int id) const { return state_->robots[id].led; }
Role World::role(int id) const { return state_->robots[id].role; }

RobotSnapshot World::Snapshot(int id) const {
  const RobotState& r = state_->robots[id];
  return RobotSnapshot{id, r.role, r.position.x, r.position.y, heading(id), r.led};
}

bool World::IsAsleep(int id) const { return state_->physics.IsAsleep(id); }

std::int64_t World::single_step_periods() const { return state_->physics.contact_free_periods(); }

double World::MaxOverlap() const {
  const std::vector<RobotState>& robots = state_->robots;
  double worst = 0.0;
  for (int i = 0; i < num_robots(); ++i) {
    const Vec2 p = robots[i].position;
    for (const Wall& w : state_->sensors.walls()) {
      worst = std::max(worst, Dot(w.normal, p) + kRobotRadius - w.offset);
    }
    for (int j = i + 1; j < num_robots(); ++j) {
      worst = std::max(worst, 2.0 * kRobotRadius - (robots[j].position - p).Length());
    }
  }
  return worst;
}

}  // namespace shepherd::sim
