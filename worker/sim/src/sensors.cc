#include "sensors.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace shepherd::sim {
namespace {

constexpr std::array<double, kNumProximity> kProximityDegrees = {17, 50, 90, 150,
                                                                 210, 270, 310, 343};

struct RayTable {
  std::array<double, kNumProximity> angle{}, cos{}, sin{};
  RayTable() {
    for (int k = 0; k < kNumProximity; ++k) {
      angle[k] = kProximityDegrees[k] * std::numbers::pi / 180.0;
      cos[k] = std::cos(angle[k]);
      sin[k] = std::sin(angle[k]);
    }
  }
};
// Built once at start-up (a function-local static would cost a guard check per call).
const RayTable kRays;
const RayTable& Rays() { return kRays; }

constexpr std::array<Vec2, kNumGround> kGroundSensors = {
    Vec2{0.03, -0.009}, Vec2{0.03, 0.0}, Vec2{0.03, 0.009}};
// Distance from the centre beyond which no ground sensor lies (sqrt(0.03^2 + 0.009^2) < 0.032).
constexpr double kGroundSensorReach = 0.032;

// Reach within which another robot's disc can cut a proximity ray (centre to centre).
constexpr double kProximityReach = 2.0 * kRobotRadius + kProximityRange;

// Distance t >= 0 along the unit ray o + t u to the disc (centre c, radius r); +inf if none.
// A ray starting inside the disc hits at 0.
inline double RayDisc(Vec2 o, Vec2 u, Vec2 c, double r) {
  const Vec2 w = o - c;
  const double cc = w.SquaredLength() - r * r;
  if (cc <= 0.0) return 0.0;
  const double b = Dot(w, u);
  if (b >= 0.0) return std::numeric_limits<double>::infinity();  // pointing away
  const double disc = b * b - cc;
  if (disc < 0.0) return std::numeric_limits<double>::infinity();
  return -b - std::sqrt(disc);
}

int CameraIndex(Led led) {
  switch (led) {
    case Led::kCyan: return static_cast<int>(CameraColor::kCyan);
    case Led::kMagenta: return static_cast<int>(CameraColor::kMagenta);
    case Led::kYellow: return static_cast<int>(CameraColor::kYellow);
    case Led::kOff: return -1;
  }
  return -1;
}

}  // namespace

std::span<const double> ProximityAngles() { return Rays().angle; }

double ProximityValue(double d) {
  return std::clamp(298.701 * d * d - 36.8961 * d + 1.08212, 0.0, 1.0);
}

// The grid's cells are as wide as the camera range (or the proximity reach if larger), so a
// 3 x 3 block of cells holds every robot a robot can see or touch.
Sensors::Sensors(const ArenaModel& arena, const SimulationSettings& settings)
    : arena_(arena),
      noise_(settings.noise),
      walls_(arena.Walls()),
      grid_(arena.CircumRadius() + kRobotRadius, std::max(settings.camera_range, kProximityReach)) {
  base_floor_value_ = FloorValue(arena_.base_floor);
  camera_range2_ = settings.camera_range * settings.camera_range;
  const double wall_free = arena_.apothem - (kRobotRadius + kProximityRange);
  wall_free_radius2_ = wall_free > 0.0 ? wall_free * wall_free : 0.0;
}

void Sensors::AddRobot() {
  positions_.emplace_back();
  colours_.push_back(-1);
  cameras_.emplace_back();
  near_count_.push_back(0);
  near_.resize(near_.size() + kMaxNear, 0);
}

void Sensors::Sense(std::vector<RobotState>& robots) {
  const int n = static_cast<int>(robots.size());
  robots_ = robots.data();
  for (int i = 0; i < n; ++i) positions_[i] = robots[i].position;
  grid_.Build(positions_);
  FindNeighbours();
  for (int i = 0; i < n; ++i) SenseRobot(robots[i], i);
  robots_ = nullptr;
}

void Sensors::VisitPair(int i, int j) {
  const Vec2 d = positions_[j] - positions_[i];
  const double d2 = d.SquaredLength();
  if (d2 < kProximityReach * kProximityReach) {
    // Fewer than kMaxNear discs fit within reach of one without large overlaps.
    if (near_count_[i] < kMaxNear) near_[i * kMaxNear + near_count_[i]++] = j;
    if (near_count_[j] < kMaxNear) near_[j * kMaxNear + near_count_[j]++] = i;
  }
  const int colour_i = colours_[i], colour_j = colours_[j];
  if (d2 > camera_range2_ || (colour_i < 0 && colour_j < 0)) return;
  const double dist = std::sqrt(d2);
  const double dist_cm = 100.0 * dist;
  const bool summed = dist_cm >= 6.0;
  // (cos t, sin t) / (d_cm + 1) = offset / (d (d_cm + 1)), rotated into the viewer's frame.
  const double weight = summed ? 1.0 / (dist * (dist_cm + 1.0)) : 0.0;
  if (colour_j >= 0) {
    const RobotState& viewer = robots_[i];
    ColorSignal& signal = cameras_[i][colour_j];
    signal.seen = true;
    if (summed) {
      const double c = viewer.cos_heading, s = viewer.sin_heading;
      signal.vector += weight * Vec2{c * d.x + s * d.y, -s * d.x + c * d.y};
    }
  }
  if (colour_i >= 0) {
    const RobotState& viewer = robots_[j];
    ColorSignal& signal = cameras_[j][colour_i];
    signal.seen = true;
    if (summed) {
      const double c = viewer.cos_heading, s = viewer.sin_heading;
      signal.vector += weight * Vec2{-(c * d.x + s * d.y), -(-s * d.x + c * d.y)};
    }
  }
}

void Sensors::FindNeighbours() {
  const int n = static_cast<int>(positions_.size());
  for (int i = 0; i < n; ++i) {
    colours_[i] = static_cast<std::int8_t>(CameraIndex(robots_[i].led));
    near_count_[i] = 0;
    cameras_[i] = {};
  }
  grid_.ForEachPair([this](int i, int j) { VisitPair(i, j); });
}

double Sensors::RayReading(Vec2 p, double c, double s, int k, std::span<const int> wall_ids,
                           std::span<const int> near) const {
  const RayTable& rays = Rays();
  const Vec2 u{c * rays.cos[k] - s * rays.sin[k], s * rays.cos[k] + c * rays.sin[k]};
  const Vec2 o = p + kRobotRadius * u;
  double t = std::numeric_limits<double>::infinity();
  for (int w : wall_ids) {
    const Wall& wall = walls_[w];
    const double towards = Dot(wall.normal, u);
    if (towards <= 0.0) continue;
    // The arena is convex: the nearest wall line the ray crosses is the wall it hits.
    t = std::min(t, std::max(0.0, (wall.offset - Dot(wall.normal, o)) / towards));
  }
  for (int j : near) t = std::min(t, RayDisc(o, u, positions_[j], kRobotRadius));
  return t <= kProximityRange ? ProximityValue(t) : 0.0;
}

void Sensors::SenseRobot(RobotState& self, int id) {
  Readings& out = self.readings;
  const Vec2 p = self.position;
  const double c = self.cos_heading, s = self.sin_heading;
  const bool noise = noise_;

  // The camera's blobs and the robots close enough to cut a ray, from FindNeighbours. The
  // nearest hit is a minimum, so the order of the near list does not matter.
  out.camera = cameras_[id];
  const std::span<const int> near(near_.data() + id * kMaxNear, near_count_[id]);
  const int num_near = near_count_[id];

  // Walls within reach of a ray; none while the robot is well inside the inscribed circle.
  std::array<int, 8> wall_ids;
  int num_walls = 0;
  const int walls_to_check = p.SquaredLength() < wall_free_radius2_ ? 0 : static_cast<int>(walls_.size());
  for (int w = 0; w < walls_to_check; ++w) {
    if (Dot(walls_[w].normal, p) > walls_[w].offset - (kRobotRadius + kProximityRange) &&
        num_walls < static_cast<int>(wall_ids.size())) {
      wall_ids[num_walls++] = w;
    }
  }

  const RayTable& rays = Rays();
  Vec2 sum{};
  const bool anything_in_reach = num_walls > 0 || num_near > 0;
  for (int k = 0; k < kNumProximity; ++k) {
    double value = 0.0;
    if (anything_in_reach) {
      value = RayReading(p, c, s, k, std::span<const int>(wall_ids.data(), num_walls), near);
    }
    if (noise) {
      value = std::clamp(value + self.noise.Uniform(-kProximityNoise, kProximityNoise), 0.0, 1.0);
    }
    out.proximity[k] = value;
    sum += value * Vec2{rays.cos[k], rays.sin[k]};
  }
  const double length = std::sqrt(sum.SquaredLength());
  out.proximity_vector = length > 1.0 ? sum * (1.0 / length) : sum;

  // Ground: this step's three samples into the 5-step history, then the majority filter.
  // Far from every floor disc all three sensors see the base colour.
  bool near_disc = false;
  for (const FloorDisc& d : arena_.discs) {
    const double reach = d.radius + kGroundSensorReach;
    near_disc = near_disc || (p - d.centre).SquaredLength() <= reach * reach;
  }
  for (int g = 0; g < kNumGround; ++g) {
    double value = base_floor_value_;
    if (near_disc) {
      const Vec2 local = kGroundSensors[g];
      const Vec2 at = p + Vec2{c * local.x - s * local.y, s * local.x + c * local.y};
      value = FloorValue(arena_.FloorAt(at));
    }
    if (noise) {
      value = std::clamp(value + self.noise.Uniform(-kGroundNoise, kGroundNoise), 0.0, 1.0);
    }
    out.ground_samples[g] = value;
    self.ground_history[self.ground_cursor] = value;
    if (++self.ground_cursor == static_cast<int>(self.ground_history.size())) self.ground_cursor = 0;
  }
  int black = 0, white = 0;
  for (double v : self.ground_history) {
    black += v < 0.1;
    white += v > 0.8;
  }
  out.ground = black > 10 ? FloorColor::kBlack : white > 10 ? FloorColor::kWhite : FloorColor::kGray;
}

}  // namespace shepherd::sim
