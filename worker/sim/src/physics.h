// The e-pucks' bodies in a Box2D world inside the arena's walls, driven as differential-drive
// robots (SPEC 1, SPEC 9). Only physics.cc knows Box2D and its units. Private to shepherd_sim.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "drive.h"
#include "robot_state.h"
#include "shepherd/sim/arena.h"
#include "shepherd/sim/episode.h"

class b2Body;
class b2World;

namespace shepherd::sim {

// The robots near each robot (centre distance below `reach`), as the sensors found them at the
// current poses: robot i's are ids[i * stride, i * stride + counts[i]); a count of `stride`
// means the list may be cut short. Owned by the caller (Sensors), read during Advance only.
struct NearLists {
  const int* counts = nullptr;
  const int* ids = nullptr;
  int stride = 0;
  double reach = 0.0;  // m, centre to centre
};

class Physics {
 public:
  Physics(const ArenaModel& arena, const SimulationSettings& settings);
  ~Physics();
  Physics(const Physics&) = delete;
  Physics& operator=(const Physics&) = delete;

  // Adds the body of the next robot (ids in order of addition).
  void AddBody(Vec2 position, double heading);

  // One control period: draws each robot's wheel noise once (from its own generator), works
  // out the tick's motion from the wheels (the reference's drive, drive.h),
  // then settings.physics_substeps Box2D steps with that velocity set at each, or one step when
  // settings.substep_only_near_contact and `near` (the robots near each robot at the current
  // poses; null: unknown) show that no body can touch another body or a wall in this period.
  void Advance(std::vector<RobotState>& robots, const NearLists* near);

  // Copies every body's pose into its robot.
  void ReadPoses(std::vector<RobotState>& robots) const;

  bool IsAsleep(int id) const;

  // How many control periods took one Box2D step for want of any possible contact.
  std::int64_t contact_free_periods() const { return contact_free_periods_; }

 private:
  // Whether, with the velocities of this period, no two bodies and no body and wall can touch
  // during it (each body moving straight at its set speed, as it does while it touches nothing).
  bool ContactFree(const std::vector<RobotState>& robots, const NearLists& near) const;

  SimulationSettings settings_;
  std::unique_ptr<b2World> world_;
  std::vector<b2Body*> bodies_;  // by robot id
  // Per robot, for the current control period: the velocity in Box2D units (fixed for the
  // tick), and the drive's velocity that carries into the next tick (drive.h).
  std::vector<float> vx_, vy_, turn_rate_;
  std::vector<double> move_;  // m, the farthest each body goes this period (if it touches nothing)
  std::vector<DriveState> drive_;
  std::vector<Wall> walls_;  // the real walls (not Box2D's pushed-out loop)
  double apothem_ = 0.0;  // m, the arena's in-radius (ArenaModel::InRadius)
  std::int64_t contact_free_periods_ = 0;
};

}  // namespace shepherd::sim
