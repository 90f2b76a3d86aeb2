// The e-pucks' bodies in a Box2D world inside the arena's walls, driven as differential-drive
// robots (SPEC 1, SPEC 9). Only physics.cc knows Box2D and its units. Private to shepherd_sim.
#pragma once

#include <memory>
#include <vector>

#include "robot_state.h"
#include "shepherd/sim/arena.h"
#include "shepherd/sim/episode.h"

class b2Body;
class b2World;

namespace shepherd::sim {

class Physics {
 public:
  Physics(const ArenaModel& arena, const SimulationSettings& settings);
  ~Physics();
  Physics(const Physics&) = delete;
  Physics& operator=(const Physics&) = delete;

  // Adds the body of the next robot (ids in order of addition).
  void AddBody(Vec2 position, double heading);

  // One control period: draws each robot's wheel noise once (from its own generator), works
  // out the tick's velocity from the wheels (the reference's transient and heading lag, world.h),
  // then settings.physics_substeps Box2D steps with that velocity set at each.
  void Advance(std::vector<RobotState>& robots);

  // Copies every body's pose into its robot.
  void ReadPoses(std::vector<RobotState>& robots) const;

  bool IsAsleep(int id) const;

 private:
  SimulationSettings settings_;
  std::unique_ptr<b2World> world_;
  std::vector<b2Body*> bodies_;  // by robot id
  // Per robot, for the current control period: the velocity in Box2D units (fixed for the
  // tick), and whether the robot starts the next tick from rest (its targets were both zero).
  std::vector<float> vx_, vy_, turn_rate_;
  std::vector<char> at_rest_;
};

}  // namespace shepherd::sim
