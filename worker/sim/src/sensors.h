// The RM 3.3 sensors of every robot (SPEC 1): eight proximity rays against the walls and the
// nearby robots, three ground sensors with the 5-step majority filter, and the omnidirectional
// camera's blobs (three LEDs a robot, SPEC 1). Private to shepherd_sim (World::Sense is the way in).
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "neighbour_grid.h"
#include "physics.h"
#include "robot_state.h"
#include "shepherd/sim/arena.h"
#include "shepherd/sim/episode.h"
#include "shepherd/sim/world.h"

namespace shepherd::sim {

class Sensors {
 public:
  // Near-list slots a robot: fewer than this many discs fit within reach of one without large
  // overlaps (the reach is at most kProximityRayStart + kMaxProximityRange + kRobotRadius =
  // 0.131 m, which holds about 20).
  static constexpr int kMaxNear = 24;

  // `arena` must outlive this object.
  Sensors(const ArenaModel& arena, const SimulationSettings& settings);

  // Makes room for one more robot (before the first Sense).
  void AddRobot();

  // Every robot's readings for this control step from the robots' current poses and LEDs
  // (draws sensor noise, advances the ground filter). Allocates nothing after the first call.
  void Sense(std::vector<RobotState>& robots);

  const std::vector<Wall>& walls() const { return walls_; }

  // The robots near each robot (within reach of a proximity ray, centre to centre) at the poses
  // of the last Sense; valid until the robots move or are added.
  NearLists near_lists() const { return {near_count_.data(), near_.data(), kMaxNear, proximity_reach_}; }

  // What robot `id`'s readings need (World::SetReads; all by default).
  void SetReads(int id, SensorReads reads) {
    reads_[id] = reads.camera_colors;
    reads_proximity_[id] = reads.proximity;
  }

  // Whether Sense also keeps every robot's blobs (World::RecordBlobs), and those of the last Sense.
  void RecordBlobs(bool on) { record_blobs_ = on; }
  std::span<const Blob> blobs(int id) const { return blobs_[id]; }

 private:
  // The neighbour pass: for a pair of robots, who may cut whose rays, and what each camera
  // sees of the other's LED.
  void VisitPair(int i, int j);
  // What `viewer`'s camera sees of `owner`'s LEDs (colour index `colour`); `rel` = owner - viewer.
  // `inner`: the centres' distance is such that every LED is in range and summed.
  void SeeLeds(int viewer, int owner, int colour, Vec2 rel, bool inner);
  // Both SeeLeds of a pair whose robots are both lit, in two SIMD lanes (x86-64's SSE2 only).
  void SeeLedsBoth(int i, int j, int colour_i, int colour_j, Vec2 d, bool inner);
  // Appends the blobs `viewer` sees of `owner`'s LEDs to blobs_ (only with record_blobs_).
  void AppendBlobs(int viewer, int owner, int colour, Vec2 rel);
  void FindNeighbours();
  void FindNearByEveryPair();
  void SenseRobot(RobotState& self, int id);
  // Noise-free distances t[k] along ray k (from its start; +inf: nothing) of a robot at p with
  // heading (c, s) to the given walls and robots.
  void RayDistances(Vec2 p, double c, double s, std::span<const int> wall_ids,
                    std::span<const int> near, std::array<double, kNumProximity>& t) const;

  const ArenaModel& arena_;
  bool noise_;
  // The robot model (SimulationSettings): noise levels, and the rays' range and reaches.
  double proximity_noise_, ground_noise_, proximity_range_;
  double ray_reach_;        // a ray's end from its robot's centre
  double proximity_reach_;  // centre to centre within which another robot's disc can cut a ray
  double curve_scale_;      // ProximityValue's argument per metre along a ray (1 at 0.05 m)
  std::vector<Wall> walls_;
  double wall_free_radius2_ = 0.0;  // inside this radius (squared) no ray reaches a wall
  double base_floor_value_ = 0.5;
  double camera_range2_ = 0.0;        // an LED's horizontal distance, squared
  double camera_reach2_ = 0.0;        // centre to centre within which some LED may be seen
  double inner_from2_ = 0.0, inner_to2_ = 0.0;  // centre to centre: every LED seen and summed
  bool record_blobs_ = false;
  NeighbourGrid grid_;       // cells of the camera's reach
  NeighbourGrid near_grid_;  // cells of the rays' reach: for steps in which no camera sees anything

  // Per robot, for the neighbour pass (compact copies for cache-friendly pair loops).

  const RobotState* robots_ = nullptr;  // during Sense
  std::vector<Vec2> positions_;
  std::vector<std::int8_t> colours_;  // CameraColor index of the LED, -1 when off
  std::vector<std::uint8_t> reads_;   // CameraColorBit set of the colours each robot's camera reports
  std::vector<char> reads_proximity_;  // whether each robot's rays are computed
  std::vector<std::array<Vec2, kNumLeds>> leds_;  // LED offsets in the world frame
  // V_c in the world frame during the pass (rotated into each robot's frame once, in SenseRobot).
  std::vector<std::array<ColorSignal, kNumColors>> cameras_;
  std::vector<std::vector<Blob>> blobs_;  // only with record_blobs_
  std::vector<int> near_count_;
  std::vector<int> near_;  // kMaxNear slots a robot: robots that may cut its rays
};

}  // namespace shepherd::sim
