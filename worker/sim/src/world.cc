#include "shepherd/sim/world.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>

#include "box2d/box2d.h"

namespace shepherd::sim {
namespace {

// Box2D is tuned for bodies of 0.1-10 units; its contact slop (b2_linearSlop, 5 mm in
// metres) would let e-pucks (3.5 cm) sink 5 mm into each other. Box2D therefore works in
// decimetres: 1 m = 10 units, so the slop is 0.5 mm. Only this file knows.
constexpr double kUnitsPerMetre = 10.0;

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

struct World::Physics {
  b2World world{b2Vec2(0.0f, 0.0f)};
  std::vector<b2Body*> bodies;  // by robot id
  // Per robot, for the current control period: actual wheel speeds and the rotation by half
  // a sub-step's turn (the chord direction of a sub-step's arc, see Advance).
  std::vector<double> speed, turn_rate, half_cos, half_sin;
};

World::World(ArenaModel arena, const SimulationSettings& settings)
    : arena_(std::move(arena)),
      settings_(settings),
      walls_(arena_.Walls()),
      physics_(std::make_unique<Physics>()) {
  b2World& w = physics_->world;
  w.SetContinuousPhysics(false);  // SPEC 9: costs 30%, no fewer overlaps
  w.SetAllowSleeping(settings_.sleeping);

  // The walls: one chain loop. Box2D gives chain edges a skin of b2_polygonRadius, so the
  // loop is pushed out by the skin to put the contact surface on the real wall. Chain edges
  // collide on their right side only, so the loop runs clockwise (right = inwards).
  const double skin = b2_polygonRadius / kUnitsPerMetre;
  ArenaModel outer = arena_;
  outer.apothem += skin;
  const std::vector<Wall> outer_walls = outer.Walls();
  std::vector<b2Vec2> corners;
  for (auto it = outer_walls.rbegin(); it != outer_walls.rend(); ++it) {
    corners.emplace_back(static_cast<float>(it->b.x * kUnitsPerMetre),
                         static_cast<float>(it->b.y * kUnitsPerMetre));
  }
  b2BodyDef wall_def;
  b2Body* wall_body = w.CreateBody(&wall_def);
  b2ChainShape loop;
  loop.CreateLoop(corners.data(), static_cast<int32>(corners.size()));
  b2FixtureDef wall_fixture;
  wall_fixture.shape = &loop;
  wall_fixture.friction = 0.0f;
  wall_body->CreateFixture(&wall_fixture);

  base_floor_value_ = FloorValue(arena_.base_floor);
  camera_range2_ = settings_.camera_range * settings_.camera_range;
  const double wall_free = arena_.apothem - (kRobotRadius + kProximityRange);
  wall_free_radius2_ = wall_free > 0.0 ? wall_free * wall_free : 0.0;

  // Grid of cells as wide as the camera range (or the proximity reach if larger): a 3 x 3
  // block of cells holds every robot a robot can see or touch. Half-range cells (a 5 x 5
  // block, 30% less area) measured 8% more instructions: the cell loops cost more than the
  // distance tests they save (docs/simulator.md). Two cells pair up if their nearest points
  // are within reach.
  const double extent = arena_.CircumRadius() + kRobotRadius;
  const double reach = std::max(settings_.camera_range, kProximityReach);
  grid_cell_ = reach;
  const int span = static_cast<int>(std::ceil(reach / grid_cell_));
  for (int dy = 0; dy <= span; ++dy) {
    for (int dx = -span; dx <= span; ++dx) {
      if (dy == 0 && dx <= 0) continue;  // the cell itself, and the backward half
      const double gx = std::max(0, std::abs(dx) - 1) * grid_cell_;
      const double gy = std::max(0, std::abs(dy) - 1) * grid_cell_;
      if (gx * gx + gy * gy <= reach * reach) forward_cells_.push_back({dx, dy});
    }
  }
  grid_width_ = grid_height_ = std::max(1, static_cast<int>(std::ceil(2.0 * extent / grid_cell_)));
  grid_origin_x_ = grid_origin_y_ = -0.5 * grid_width_ * grid_cell_;
  cell_start_.assign(static_cast<std::size_t>(grid_width_) * grid_height_ + 1, 0);
}

World::~World() = default;

int World::AddRobot(Role role, Vec2 position, double heading, std::uint64_t noise_seed, Led led) {
  const int id = num_robots();
  Robot robot;
  robot.role = role;
  robot.led = led;
  robot.noise = Rng(noise_seed);
  robot.ground_history.fill(FloorValue(FloorColor::kGray));
  robots_.push_back(robot);

  b2BodyDef def;
  def.type = b2_dynamicBody;
  def.position.Set(static_cast<float>(position.x * kUnitsPerMetre),
                   static_cast<float>(position.y * kUnitsPerMetre));
  def.angle = static_cast<float>(heading);
  def.allowSleep = settings_.sleeping;
  b2Body* body = physics_->world.CreateBody(&def);
  b2CircleShape circle;
  circle.m_radius = static_cast<float>(kRobotRadius * kUnitsPerMetre);
  b2FixtureDef fixture;
  fixture.shape = &circle;
  fixture.density = static_cast<float>(
      kRobotMass / (std::numbers::pi * circle.m_radius * circle.m_radius));
  fixture.friction = 0.0f;
  fixture.restitution = 0.0f;
  body->CreateFixture(&fixture);
  physics_->bodies.push_back(body);
  physics_->speed.push_back(0.0);
  physics_->turn_rate.push_back(0.0);
  physics_->half_cos.push_back(1.0);
  physics_->half_sin.push_back(0.0);
  cell_of_robot_.push_back(0);
  cell_items_.push_back(0);
  positions_.push_back(position);
  colours_.push_back(-1);
  cameras_.emplace_back();
  near_count_.push_back(0);
  near_.resize(near_.size() + kMaxNear, 0);
  ReadPoses();
  return id;
}

double World::heading(int id) const {
  return std::atan2(robots_[id].sin_heading, robots_[id].cos_heading);
}

RobotSnapshot World::Snapshot(int id) const {
  const Robot& r = robots_[id];
  return RobotSnapshot{id, r.role, r.position.x, r.position.y, heading(id), r.led};
}

bool World::IsAsleep(int id) const { return !physics_->bodies[id]->IsAwake(); }

void World::ReadPoses() {
  for (int i = 0; i < num_robots(); ++i) {
    const b2Transform& t = physics_->bodies[i]->GetTransform();
    Robot& r = robots_[i];
    r.position = {t.p.x / kUnitsPerMetre, t.p.y / kUnitsPerMetre};
    positions_[i] = r.position;
    // Box2D's own cos/sin of the body angle (float): no trigonometry per step here.
    r.cos_heading = t.q.c;
    r.sin_heading = t.q.s;
  }
}

void World::BuildGrid() {
  // Counting sort of robot ids by cell: ids stay in increasing order inside a cell, so the
  // neighbour order (and every floating-point sum over neighbours) is deterministic.
  std::fill(cell_start_.begin(), cell_start_.end(), 0);
  for (int i = 0; i < num_robots(); ++i) {
    const Vec2 p = robots_[i].position;
    const int cx = std::clamp(static_cast<int>((p.x - grid_origin_x_) / grid_cell_), 0,
                              grid_width_ - 1);
    const int cy = std::clamp(static_cast<int>((p.y - grid_origin_y_) / grid_cell_), 0,
                              grid_height_ - 1);
    cell_of_robot_[i] = cy * grid_width_ + cx;
    ++cell_start_[cell_of_robot_[i] + 1];
  }
  for (std::size_t c = 1; c < cell_start_.size(); ++c) cell_start_[c] += cell_start_[c - 1];
  // cell_start_[c] is now where cell c begins; fill using a moving cursor per cell, kept in
  // cell_start_[c] itself and restored afterwards.
  for (int i = 0; i < num_robots(); ++i) cell_items_[cell_start_[cell_of_robot_[i]]++] = i;
  for (std::size_t c = cell_start_.size() - 1; c > 0; --c) cell_start_[c] = cell_start_[c - 1];
  cell_start_[0] = 0;
}

void World::Sense() {
  started_ = true;
  BuildGrid();
  FindNeighbours();
  for (int i = 0; i < num_robots(); ++i) SenseRobot(i);
}

void World::VisitPair(int i, int j) {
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
    const Robot& viewer = robots_[i];
    ColorSignal& signal = cameras_[i][colour_j];
    signal.seen = true;
    if (summed) {
      const double c = viewer.cos_heading, s = viewer.sin_heading;
      signal.vector += weight * Vec2{c * d.x + s * d.y, -s * d.x + c * d.y};
    }
  }
  if (colour_i >= 0) {
    const Robot& viewer = robots_[j];
    ColorSignal& signal = cameras_[j][colour_i];
    signal.seen = true;
    if (summed) {
      const double c = viewer.cos_heading, s = viewer.sin_heading;
      signal.vector += weight * Vec2{-(c * d.x + s * d.y), -(-s * d.x + c * d.y)};
    }
  }
}

void World::FindNeighbours() {
  const int n = num_robots();
  for (int i = 0; i < n; ++i) {
    colours_[i] = static_cast<std::int8_t>(CameraIndex(robots_[i].led));
    near_count_[i] = 0;
    cameras_[i] = {};
  }
  // Each unordered pair of robots in cells that may be within range once: a cell with
  // itself, then with its "forward" neighbours. The visiting order depends only on positions.
  for (int cy = 0; cy < grid_height_; ++cy) {
    for (int cx = 0; cx < grid_width_; ++cx) {
      const int ci = cy * grid_width_ + cx;
      const int begin = cell_start_[ci], end = cell_start_[ci + 1];
      if (begin == end) continue;
      for (int a = begin; a < end; ++a) {
        for (int b = a + 1; b < end; ++b) VisitPair(cell_items_[a], cell_items_[b]);
      }
      for (const auto& [dx, dy] : forward_cells_) {
        const int x = cx + dx, y = cy + dy;
        if (x < 0 || x >= grid_width_ || y >= grid_height_) continue;
        const int cj = y * grid_width_ + x;
        for (int a = begin; a < end; ++a) {
          for (int b = cell_start_[cj]; b < cell_start_[cj + 1]; ++b) {
            VisitPair(cell_items_[a], cell_items_[b]);
          }
        }
      }
    }
  }
}

double World::RayReading(Vec2 p, double c, double s, int k, std::span<const int> wall_ids,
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
  for (int j : near) t = std::min(t, RayDisc(o, u, robots_[j].position, kRobotRadius));
  return t <= kProximityRange ? ProximityValue(t) : 0.0;
}

void World::SenseRobot(int id) {
  Robot& self = robots_[id];
  Readings& out = self.readings;
  const Vec2 p = self.position;
  const double c = self.cos_heading, s = self.sin_heading;
  const bool noise = settings_.noise;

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

void World::SetActuators(int id, const Actuators& actuators) {
  Robot& r = robots_[id];
  r.target_left = std::clamp(actuators.left_speed, -kMaxWheelSpeed, kMaxWheelSpeed);
  r.target_right = std::clamp(actuators.right_speed, -kMaxWheelSpeed, kMaxWheelSpeed);
  r.led = actuators.led;
}

void World::Advance() {
  started_ = true;
  Physics& ph = *physics_;
  const int substeps = settings_.physics_substeps;
  const double h = settings_.control_period / substeps;
  for (int i = 0; i < num_robots(); ++i) {
    Robot& r = robots_[i];
    double left = r.target_left, right = r.target_right;
    if (settings_.noise && (left != 0.0 || right != 0.0)) {
      // Both wheels' N(0, 1) factors from one Box-Muller pair (one log, one sqrt, one
      // sincos); wheels that stand draw nothing, since noise scales the target.
      const double radius = std::sqrt(-2.0 * std::log(1.0 - r.noise.Uniform()));
      const double angle = 2.0 * std::numbers::pi * r.noise.Uniform();
      left *= 1.0 + kWheelNoiseSd * radius * std::cos(angle);
      right *= 1.0 + kWheelNoiseSd * radius * std::sin(angle);
    }
    ph.speed[i] = 0.5 * (left + right);
    ph.turn_rate[i] = (right - left) / kWheelDistance;
    // Driving along the chord of each sub-step's arc (the heading half a turn ahead) makes
    // Box2D's straight-line position update land exactly on the differential-drive arc.
    const double half_turn = 0.5 * ph.turn_rate[i] * h;
    ph.half_cos[i] = 1.0;
    ph.half_sin[i] = 0.0;
    if (half_turn != 0.0) {
      ph.half_cos[i] = std::cos(half_turn);
      ph.half_sin[i] = std::sin(half_turn);
      ph.speed[i] *= ph.half_sin[i] / half_turn;  // chord / arc length
    }
  }
  for (int step = 0; step < substeps; ++step) {
    for (int i = 0; i < num_robots(); ++i) {
      b2Body* body = ph.bodies[i];
      if (ph.speed[i] == 0.0 && ph.turn_rate[i] == 0.0) {
        // A robot whose wheels stand holds its place; a sleeping one stays asleep.
        if (body->IsAwake()) {
          body->SetLinearVelocity(b2Vec2(0.0f, 0.0f));
          body->SetAngularVelocity(0.0f);
        }
        continue;
      }
      const b2Rot& q = body->GetTransform().q;
      const double dir_c = q.c * ph.half_cos[i] - q.s * ph.half_sin[i];
      const double dir_s = q.s * ph.half_cos[i] + q.c * ph.half_sin[i];
      const double v = ph.speed[i] * kUnitsPerMetre;
      body->SetLinearVelocity(b2Vec2(static_cast<float>(v * dir_c), static_cast<float>(v * dir_s)));
      body->SetAngularVelocity(static_cast<float>(ph.turn_rate[i]));
    }
    ph.world.Step(static_cast<float>(h), settings_.velocity_iterations,
                  settings_.position_iterations);
  }
  ReadPoses();
}

double World::MaxOverlap() const {
  double worst = 0.0;
  for (int i = 0; i < num_robots(); ++i) {
    const Vec2 p = robots_[i].position;
    for (const Wall& w : walls_) worst = std::max(worst, Dot(w.normal, p) + kRobotRadius - w.offset);
    for (int j = i + 1; j < num_robots(); ++j) {
      worst = std::max(worst, 2.0 * kRobotRadius - (robots_[j].position - p).Length());
    }
  }
  return worst;
}

bool Box2dTimerDisabled() {
  b2Timer timer;
  const auto start = std::chrono::steady_clock::now();
  while (std::chrono::steady_clock::now() - start < std::chrono::milliseconds(2)) {
  }
  return timer.GetMilliseconds() == 0.0f;
}

}  // namespace shepherd::sim

// Box2D 2.4.1 times every part of every b2World::Step for b2World::GetProfile(), which the
// simulator never reads: about 70 gettimeofday calls a Step at 15 robots, measured at 19% of
// an episode (+5% in b2Timer itself; docs/simulator.md). Debian ships Box2D as a shared
// library whose calls to b2Timer go through the PLT, so these definitions, linked into the
// executable, take their place (ELF symbol interposition, as malloc replacements work) and
// make the profiling timer free. They live in this file because it is always linked with the
// simulator. Box2dTimerDisabled() (world.h) lets a test check that the override is active;
// with a static Box2D the duplicate definitions would fail the link instead of silently
// doing nothing.
b2Timer::b2Timer() {}
void b2Timer::Reset() {}
float b2Timer::GetMilliseconds() const { return 0.0f; }
