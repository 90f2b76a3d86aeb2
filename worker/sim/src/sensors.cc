#include "sensors.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#ifdef __SSE2__
#include <emmintrin.h>
#endif

namespace shepherd::sim {
namespace {

// The API angles that come with the readings (for P), and the rays' own directions (SPEC 1).
constexpr std::array<double, kNumProximity> kApiDegrees = {17, 50, 90, 150, 210, 270, 310, 343};
constexpr double kFirstRayDegrees = 11.25, kRaySpacingDegrees = 45.0;

struct RayTable {
  std::array<double, kNumProximity> api{}, api_cos{}, api_sin{};  // for P
  std::array<double, kNumProximity> ray{}, cos{}, sin{};          // the rays
  RayTable() {
    for (int k = 0; k < kNumProximity; ++k) {
      api[k] = kApiDegrees[k] * std::numbers::pi / 180.0;
      api_cos[k] = std::cos(api[k]);
      api_sin[k] = std::sin(api[k]);
      ray[k] = (kFirstRayDegrees + kRaySpacingDegrees * k) * std::numbers::pi / 180.0;
      cos[k] = std::cos(ray[k]);
      sin[k] = std::sin(ray[k]);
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

// Centre to centre (m) from which only the two rays around a robot's direction can meet it
// (RayDistances).
constexpr double kBracketFrom = 0.06;
// Blobs at d >= 6 cm are summed into V_c (squared, in m^2).
constexpr double kSummedFrom2 = 0.06 * 0.06;
// The LEDs' largest distance from their robot's centre.
const double kLedReach = [] {
  double r = 0.0;
  for (Vec2 led : kLedOffsets) r = std::max(r, led.Length());
  return r;
}();

// std::clamp(v, 0.0, 1.0), the same value for every v, without branches: the noisy readings
// fall on either side of 0 at random, and the mispredicted branches of std::clamp cost more
// than the rest of a ray (perf, docs/performance.md). GCC keeps the branches of the ternaries,
// so x86-64 spells out SSE2's maxsd/minsd, which are these ternaries exactly (max(a, b) =
// a > b ? a : b, min(a, b) = a < b ? a : b, b when equal or unordered).
inline double Clamp01(double v) {
#ifdef __SSE2__
  const __m128d low = _mm_max_sd(_mm_setzero_pd(), _mm_set_sd(v));  // v < 0 ? 0 : v
  return _mm_cvtsd_f64(_mm_min_sd(_mm_set_sd(1.0), low));           // 1 < v ? 1 : v
#else
  v = v < 0.0 ? 0.0 : v;
  return 1.0 < v ? 1.0 : v;
#endif
}

// Distance t >= 0 along the unit ray o + t u to the disc (centre c, radius r); +inf if none.
// A ray starting inside the disc does not see it (SPEC 1). Without branches (the square root is
// taken and dropped when there is no hit): which robots a ray meets is not predictable.
inline double RayDisc(Vec2 o, Vec2 u, Vec2 c, double r) {
  const Vec2 w = o - c;
  const double cc = w.SquaredLength() - r * r;
  const double b = Dot(w, u);  // b >= 0: pointing away
  const double disc = b * b - cc;
#ifdef __SSE2__
  // GCC keeps branches for the selects and for std::sqrt's errno; in SSE2, the same values.
  const __m128d zero = _mm_setzero_pd(), vb = _mm_set_sd(b), vdisc = _mm_set_sd(disc);
  const __m128d hit = _mm_and_pd(_mm_and_pd(_mm_cmpgt_sd(_mm_set_sd(cc), zero),
                                            _mm_cmplt_sd(vb, zero)),
                                 _mm_cmpge_sd(vdisc, zero));
  const __m128d root = _mm_sqrt_sd(zero, _mm_max_sd(vdisc, zero));  // disc > 0 ? disc : 0
  const __m128d t = _mm_sub_sd(_mm_sub_sd(zero, vb), root);          // -b - root
  const __m128d none = _mm_set_sd(std::numeric_limits<double>::infinity());
  return _mm_cvtsd_f64(_mm_or_pd(_mm_and_pd(hit, t), _mm_andnot_pd(hit, none)));
#else
  const bool hit = (cc > 0.0) & (b < 0.0) & (disc >= 0.0);
  const double root = std::sqrt(disc < 0.0 ? 0.0 : disc);
  return hit ? -b - root : std::numeric_limits<double>::infinity();
#endif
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

std::span<const double> ProximityAngles() { return Rays().api; }
std::span<const double> ProximityRayAngles() { return Rays().ray; }

double CameraLedRange(double camera_height, double led_height, double aperture_degrees) {
  const double range = camera_height * std::tan(aperture_degrees * std::numbers::pi / 180.0);
  const double dz = camera_height - led_height;
  return std::sqrt(std::max(0.0, range * range - dz * dz));
}

double ProximityValue(double d) {
  return Clamp01(298.701 * d * d - 36.8961 * d + 1.08212);
}

// The grid's cells are as wide as the camera's reach (an LED's range plus its offset from the
// centre) or the proximity reach if larger, so a 3 x 3 block of cells holds every robot a
// robot can see or touch, and one pair visit finds all three LEDs of each robot.
Sensors::Sensors(const ArenaModel& arena, const SimulationSettings& settings)
    : arena_(arena),
      noise_(settings.noise),
      proximity_noise_(settings.proximity_noise),
      ground_noise_(settings.ground_noise),
      proximity_range_(settings.proximity_range),
      ray_reach_(kProximityRayStart + settings.proximity_range),
      proximity_reach_(kProximityRayStart + settings.proximity_range + kRobotRadius),
      // The reading's curve is SPEC 1's over 0.05 m, stretched to the range.
      curve_scale_(settings.proximity_range == kProximityRange ? 1.0
                                                               : kProximityRange / settings.proximity_range),
      walls_(arena.Walls()),
      grid_(arena.CircumRadius() + kRobotRadius,
            std::max(settings.camera_range + kLedReach, proximity_reach_)),
      near_grid_(arena.CircumRadius() + kRobotRadius, proximity_reach_) {
  base_floor_value_ = FloorValue(arena_.base_floor);
  camera_range2_ = settings.camera_range * settings.camera_range;
  const double reach = settings.camera_range + kLedReach;
  camera_reach2_ = reach * reach;
  // Every LED of a robot at centre distance in [from, to) is in range and summed.
  const double from = std::sqrt(kSummedFrom2) + kLedReach;
  const double to = std::max(0.0, settings.camera_range - kLedReach);
  inner_from2_ = from * from;
  inner_to2_ = to * to;
  const double wall_free = arena_.InRadius() - ray_reach_;
  wall_free_radius2_ = wall_free > 0.0 ? wall_free * wall_free : 0.0;
}

void Sensors::AddRobot() {
  positions_.emplace_back();
  colours_.push_back(-1);
  reads_.push_back(kAllCameraColors);
  reads_proximity_.push_back(1);
  leds_.emplace_back();
  cameras_.emplace_back();
  blobs_.emplace_back();
  near_count_.push_back(0);
  near_.resize(near_.size() + kMaxNear, 0);
}

void Sensors::Sense(std::vector<RobotState>& robots) {
  const int n = static_cast<int>(robots.size());
  robots_ = robots.data();
  for (int i = 0; i < n; ++i) positions_[i] = robots[i].position;
  FindNeighbours();
  for (int i = 0; i < n; ++i) SenseRobot(robots[i], i);
  robots_ = nullptr;
}

void Sensors::AppendBlobs(int viewer, int owner, int colour, Vec2 rel) {
  const RobotState& v = robots_[viewer];
  for (int k = 0; k < kNumLeds; ++k) {
    const Vec2 q = rel + leds_[owner][k];
    if (q.SquaredLength() >= camera_range2_) continue;
    const Vec2 local{v.cos_heading * q.x + v.sin_heading * q.y,
                     -v.sin_heading * q.x + v.cos_heading * q.y};
    blobs_[viewer].push_back(
        Blob{owner, k, static_cast<CameraColor>(colour), 100.0 * q.Length(), local.Angle()});
  }
}

// Inlined into the pair pass, the three LEDs unrolled and summed in registers; `inner`: the
// pair's centres are so far apart that every LED is summed (d >= 6 cm) and so close that every
// LED is in range, so no LED needs a test. Measured on a lit crowd (BM_SenseLitCrowd): a call
// per robot of a pair, a store per LED and the per-LED tests cost 40% of the camera.
[[gnu::always_inline]] inline void Sensors::SeeLeds(int viewer, int owner, int colour, Vec2 rel,
                                                    bool inner) {
  const std::array<Vec2, kNumLeds>& leds = leds_[owner];
  double vx = 0.0, vy = 0.0;
  bool seen = inner;
  if (inner) {
#pragma GCC unroll 3
    for (int k = 0; k < kNumLeds; ++k) {
      const double qx = rel.x + leds[k].x, qy = rel.y + leds[k].y;
      const double q2 = qx * qx + qy * qy;
      // (cos t, sin t) / (d_cm + 1) = q / (d (100 d + 1)) = q / (100 d^2 + d), world frame.
      const double w = 1.0 / (100.0 * q2 + std::sqrt(q2));
      vx += w * qx;
      vy += w * qy;
    }
  } else {
    const double range2 = camera_range2_;
#pragma GCC unroll 3
    for (int k = 0; k < kNumLeds; ++k) {
      const double qx = rel.x + leds[k].x, qy = rel.y + leds[k].y;
      const double q2 = qx * qx + qy * qy;
      if (q2 >= range2) continue;
      seen = true;
      if (q2 >= kSummedFrom2) {  // d_cm >= 6
        const double w = 1.0 / (100.0 * q2 + std::sqrt(q2));
        vx += w * qx;
        vy += w * qy;
      }
    }
  }
  if (seen) {
    ColorSignal& signal = cameras_[viewer][colour];
    signal.seen = true;
    signal.vector += Vec2{vx, vy};
    if (record_blobs_) [[unlikely]] AppendBlobs(viewer, owner, colour, rel);
  }
}

void Sensors::VisitPair(int i, int j) {
  const Vec2 d = positions_[j] - positions_[i];
  const double d2 = d.SquaredLength();
  if (d2 < proximity_reach_ * proximity_reach_) {
    // Fewer than kMaxNear discs fit within reach of one without large overlaps.
    if (near_count_[i] < kMaxNear) near_[i * kMaxNear + near_count_[i]++] = j;
    if (near_count_[j] < kMaxNear) near_[j * kMaxNear + near_count_[j]++] = i;
  }
  // What each camera reports of the other: its LED's colour when lit and read (SetReads).
  const int led_i = colours_[i], led_j = colours_[j];
  const int colour_j = led_j >= 0 && ((reads_[i] >> led_j) & 1) ? led_j : -1;  // i sees j
  const int colour_i = led_i >= 0 && ((reads_[j] >> led_i) & 1) ? led_i : -1;  // j sees i
  if (d2 >= camera_reach2_ || (colour_i < 0 && colour_j < 0)) return;
  const bool inner = d2 >= inner_from2_ && d2 < inner_to2_;
#ifdef __SSE2__
  if (colour_i >= 0 && colour_j >= 0) {
    SeeLedsBoth(i, j, colour_i, colour_j, d, inner);
    return;
  }
#endif
  if (colour_j >= 0) SeeLeds(i, j, colour_j, d, inner);
  if (colour_i >= 0) SeeLeds(j, i, colour_i, -d, inner);
}

#ifdef __SSE2__
// SeeLeds for both robots of a pair at once: lane 0 is i seeing j's LEDs (rel = d), lane 1 is
// j seeing i's (rel = -d). Packed SSE2 operations round exactly as the scalar ones and every
// lane does SeeLeds' operations in SeeLeds' order (a lane's sum is kept, not added to, where
// SeeLeds skips an LED), so the readings are bit for bit those of two SeeLeds calls; the gain
// is one sqrt and one division instruction for two LEDs. Measured in docs/performance.md.
[[gnu::always_inline]] inline void Sensors::SeeLedsBoth(int i, int j, int colour_i, int colour_j,
                                                        Vec2 d, bool inner) {
  const std::array<Vec2, kNumLeds>& leds_i = leds_[i];
  const std::array<Vec2, kNumLeds>& leds_j = leds_[j];
  const __m128d rx = _mm_set_pd(-d.x, d.x), ry = _mm_set_pd(-d.y, d.y);  // (lane 1, lane 0)
  const __m128d hundred = _mm_set1_pd(100.0), one = _mm_set1_pd(1.0);
  __m128d vx = _mm_setzero_pd(), vy = _mm_setzero_pd();
  __m128d seen = inner ? _mm_castsi128_pd(_mm_set1_epi32(-1)) : _mm_setzero_pd();
  if (inner) {
#pragma GCC unroll 3
    for (int k = 0; k < kNumLeds; ++k) {
      const __m128d qx = _mm_add_pd(rx, _mm_set_pd(leds_i[k].x, leds_j[k].x));
      const __m128d qy = _mm_add_pd(ry, _mm_set_pd(leds_i[k].y, leds_j[k].y));
      const __m128d q2 = _mm_add_pd(_mm_mul_pd(qx, qx), _mm_mul_pd(qy, qy));
      const __m128d w = _mm_div_pd(one, _mm_add_pd(_mm_mul_pd(hundred, q2), _mm_sqrt_pd(q2)));
      vx = _mm_add_pd(vx, _mm_mul_pd(w, qx));
      vy = _mm_add_pd(vy, _mm_mul_pd(w, qy));
    }
  } else {
    const __m128d range2 = _mm_set1_pd(camera_range2_), from2 = _mm_set1_pd(kSummedFrom2);
#pragma GCC unroll 3
    for (int k = 0; k < kNumLeds; ++k) {
      const __m128d qx = _mm_add_pd(rx, _mm_set_pd(leds_i[k].x, leds_j[k].x));
      const __m128d qy = _mm_add_pd(ry, _mm_set_pd(leds_i[k].y, leds_j[k].y));
      const __m128d q2 = _mm_add_pd(_mm_mul_pd(qx, qx), _mm_mul_pd(qy, qy));
      const __m128d in_range = _mm_cmplt_pd(q2, range2);
      seen = _mm_or_pd(seen, in_range);
      const __m128d summed = _mm_and_pd(in_range, _mm_cmpge_pd(q2, from2));
      // Lanes not summed may divide by zero or take a root of anything: their w is dropped.
      const __m128d w = _mm_div_pd(one, _mm_add_pd(_mm_mul_pd(hundred, q2), _mm_sqrt_pd(q2)));
      const __m128d sx = _mm_add_pd(vx, _mm_mul_pd(w, qx));
      const __m128d sy = _mm_add_pd(vy, _mm_mul_pd(w, qy));
      vx = _mm_or_pd(_mm_and_pd(summed, sx), _mm_andnot_pd(summed, vx));
      vy = _mm_or_pd(_mm_and_pd(summed, sy), _mm_andnot_pd(summed, vy));
    }
  }
  const int seen_mask = _mm_movemask_pd(seen);
  alignas(16) double x[2], y[2];
  _mm_store_pd(x, vx);
  _mm_store_pd(y, vy);
  if (seen_mask & 1) {
    ColorSignal& signal = cameras_[i][colour_j];
    signal.seen = true;
    signal.vector += Vec2{x[0], y[0]};
    if (record_blobs_) [[unlikely]] AppendBlobs(i, j, colour_j, d);
  }
  if (seen_mask & 2) {
    ColorSignal& signal = cameras_[j][colour_i];
    signal.seen = true;
    signal.vector += Vec2{x[1], y[1]};
    if (record_blobs_) [[unlikely]] AppendBlobs(j, i, colour_i, -d);
  }
}
#endif

void Sensors::FindNeighbours() {
  const int n = static_cast<int>(positions_.size());
  unsigned lit = 0, read = 0;  // colours some LED shows, colours some camera reports
  for (int i = 0; i < n; ++i) {
    const RobotState& r = robots_[i];
    colours_[i] = static_cast<std::int8_t>(CameraIndex(r.led));
    if (colours_[i] >= 0) {
      for (int k = 0; k < kNumLeds; ++k) {
        const Vec2 o = kLedOffsets[k];
        leds_[i][k] = {r.cos_heading * o.x - r.sin_heading * o.y,
                       r.sin_heading * o.x + r.cos_heading * o.y};
      }
    }
    near_count_[i] = 0;
    cameras_[i] = {};
    if (record_blobs_) blobs_[i].clear();
    if (colours_[i] >= 0) lit |= 1u << colours_[i];
    read |= reads_[i];
  }
  // No camera reports a colour that some LED shows: no pair has anything to see, so the grid of
  // the rays' reach finds the same near lists with far fewer pairs (the readings are the same:
  // only camera sums depend on the pair order).
  if ((lit & read) != 0) {
    grid_.Build(positions_);
    grid_.ForEachPair([this](int i, int j) { VisitPair(i, j); });
  } else if (n <= kMaxNear + 1) {
    FindNearByEveryPair();
  } else {
    near_grid_.Build(positions_);
    near_grid_.ForEachPair([this](int i, int j) { VisitPair(i, j); });
  }
}

// The near lists alone, from every pair in id order: their order is not the grid's, which
// changes no reading (the rays take a minimum over them, the physics asks whether any pair
// may touch), and no list can be cut short (a robot has at most kMaxNear others). At 15 robots
// the 105 distance tests cost less than the grid's sort and cell loops (docs/performance.md).
// Without branches: which pairs are near is not predictable.
void Sensors::FindNearByEveryPair() {
  const int n = static_cast<int>(positions_.size());
  const double kReach2 = proximity_reach_ * proximity_reach_;
  for (int i = 0; i < n; ++i) {
    const Vec2 p = positions_[i];
    int* near_i = near_.data() + i * kMaxNear;
    for (int j = i + 1; j < n; ++j) {
      const Vec2 d = positions_[j] - p;
      const int hit = d.SquaredLength() < kReach2;
      // Written whether or not it is near: a slot is kept only when counted. A robot has at
      // most n - 1 <= kMaxNear others, so every slot written is inside its list.
      near_i[near_count_[i]] = j;
      near_[j * kMaxNear + near_count_[j]] = i;
      near_count_[i] += hit;
      near_count_[j] += hit;
    }
  }
}

// Every ray against every wall in wall_ids, then every robot in `near` against the rays that
// can meet it: a ray meets a disc only if its line passes within kRobotRadius of the disc's
// centre, which a ray 45 degrees or more off the centre's direction does not once the centres
// are kBracketFrom apart (it passes at D sin 45 >= 0.042 m), so there only the two rays around
// the centre's direction are tested. The others would return +inf, and a minimum of the same
// values is the same in any order: the distances are exactly those of testing every pair.
void Sensors::RayDistances(Vec2 p, double c, double s, std::span<const int> wall_ids,
                           std::span<const int> near,
                           std::array<double, kNumProximity>& t) const {
  const RayTable& rays = Rays();
  // Each ray's direction u and start o; plain arrays: Vec2's zero-initialisation of an array
  // cost a `rep stos` per robot (perf).
  double ux[kNumProximity], uy[kNumProximity], ox[kNumProximity], oy[kNumProximity];
  for (int k = 0; k < kNumProximity; ++k) {
    const Vec2 u{c * rays.cos[k] - s * rays.sin[k], s * rays.cos[k] + c * rays.sin[k]};
    const Vec2 o = p + kProximityRayStart * u;
    ux[k] = u.x, uy[k] = u.y, ox[k] = o.x, oy[k] = o.y;
    t[k] = std::numeric_limits<double>::infinity();
    for (int w : wall_ids) {
      const Wall& wall = walls_[w];
      const double towards = Dot(wall.normal, u);
      const double gap = wall.offset - Dot(wall.normal, o);
      // A ray starting inside the wall's half-plane does not see that wall (SPEC 1). The arena
      // is convex: the nearest wall line the ray crosses is the wall it hits.
      if (towards <= 0.0 || gap <= 0.0) continue;
      t[k] = std::min(t[k], gap / towards);
    }
  }
  auto ray_disc = [&](int k, Vec2 centre) {
    t[k] = std::min(t[k], RayDisc({ox[k], oy[k]}, {ux[k], uy[k]}, centre, kRobotRadius));
  };
  // Ray k points at 45 k degrees in the frame turned by ray 0's direction u[0]. The octant of a
  // centre in that frame from its signs and whether |y| > |x|: (y < 0, x < 0, steep) -> octant.
  static constexpr std::array<int, 8> kOctant = {0, 1, 3, 2, 7, 6, 4, 5};
  for (int j : near) {
    const Vec2 centre = positions_[j];
    const Vec2 rel = centre - p;
    if (rel.SquaredLength() < kBracketFrom * kBracketFrom) {  // overlapping: every ray
      for (int k = 0; k < kNumProximity; ++k) ray_disc(k, centre);
      continue;
    }
    const double x = ux[0] * rel.x + uy[0] * rel.y, y = ux[0] * rel.y - uy[0] * rel.x;
    const int octant = kOctant[(y < 0.0) << 2 | (x < 0.0) << 1 | (std::abs(y) > std::abs(x))];
    ray_disc(octant, centre);
    ray_disc((octant + 1) % kNumProximity, centre);
  }
}

void Sensors::SenseRobot(RobotState& self, int id) {
  Readings& out = self.readings;
  const Vec2 p = self.position;
  const double c = self.cos_heading, s = self.sin_heading;
  const bool noise = noise_;

  // The camera's blobs and the robots close enough to cut a ray, from FindNeighbours. The
  // nearest hit is a minimum, so the order of the near list does not matter.
  // V_c was summed in the world frame; into the robot's frame once per colour.
  for (int colour = 0; colour < kNumColors; ++colour) {
    const ColorSignal& world = cameras_[id][colour];
    out.camera[colour] = {world.seen, {c * world.vector.x + s * world.vector.y,
                                       -s * world.vector.x + c * world.vector.y}};
  }
  // The robot's generator in a local copy for the step's 11 draws: in registers rather than
  // stored back to the robot after each draw (the readings' stores might alias it).
  Rng noise_rng = self.noise;
  const RayTable& rays = Rays();
  if (reads_proximity_[id] == 0) {
    // Left out (SetReads): the readings stay 0; the noise is drawn all the same, so that the
    // generator's later draws do not depend on what the controller reads.
    if (noise) {
      for (int k = 0; k < kNumProximity; ++k) {
        noise_rng.Uniform(-proximity_noise_, proximity_noise_);
      }
    }
    out.proximity = {};
    out.proximity_vector = {};
  } else {
    const std::span<const int> near(near_.data() + id * kMaxNear, near_count_[id]);
    const int num_near = near_count_[id];

    // Walls within reach of a ray; none while the robot is well inside the inscribed circle.
    std::array<int, kMaxArenaWalls> wall_ids;
    int num_walls = 0;
    const int walls_to_check =
        p.SquaredLength() < wall_free_radius2_ ? 0 : static_cast<int>(walls_.size());
    for (int w = 0; w < walls_to_check; ++w) {
      if (Dot(walls_[w].normal, p) > walls_[w].offset - ray_reach_ &&
          num_walls < static_cast<int>(wall_ids.size())) {
        wall_ids[num_walls++] = w;
      }
    }

    Vec2 sum{};
    std::array<double, kNumProximity> t;
    const bool anything_in_reach = num_walls > 0 || num_near > 0;
    if (anything_in_reach) {
      RayDistances(p, c, s, std::span<const int>(wall_ids.data(), num_walls), near, t);
    }
    for (int k = 0; k < kNumProximity; ++k) {
      double value = 0.0;
      if (anything_in_reach && t[k] <= proximity_range_) value = ProximityValue(curve_scale_ * t[k]);
      if (noise) {
        value = Clamp01(value + noise_rng.Uniform(-proximity_noise_, proximity_noise_));
      }
      out.proximity[k] = value;
      sum += value * Vec2{rays.api_cos[k], rays.api_sin[k]};
    }
    const double length = std::sqrt(sum.SquaredLength());
    out.proximity_vector = length > 1.0 ? sum * (1.0 / length) : sum;
  }

  // Ground: this step's three samples into the 5-step history, then the majority filter.
  // Far from every floor disc all three sensors see the base colour.
  bool near_disc = false;
  for (const FloorDisc& d : arena_.discs) {
    const double reach = d.radius + kGroundSensorReach;
    near_disc = near_disc || (p - d.centre).SquaredLength() <= reach * reach;
  }
  for (const FloorRect& r : arena_.rects) {
    near_disc = near_disc || (p.x >= r.min.x - kGroundSensorReach && p.x <= r.max.x + kGroundSensorReach &&
                              p.y >= r.min.y - kGroundSensorReach && p.y <= r.max.y + kGroundSensorReach);
  }
  for (int g = 0; g < kNumGround; ++g) {
    double value = base_floor_value_;
    if (near_disc) {
      const Vec2 local = kGroundSensors[g];
      const Vec2 at = p + Vec2{c * local.x - s * local.y, s * local.x + c * local.y};
      value = FloorValue(arena_.FloorAt(at));
    }
    if (noise) {
      value = Clamp01(value + noise_rng.Uniform(-ground_noise_, ground_noise_));
    }
    out.ground_samples[g] = value;
    self.PushGroundSample(value);
  }
  self.noise = noise_rng;
  out.ground = self.ground_black > 10   ? FloorColor::kBlack
               : self.ground_white > 10 ? FloorColor::kWhite
                                        : FloorColor::kGray;
}

}  // namespace shepherd::sim
