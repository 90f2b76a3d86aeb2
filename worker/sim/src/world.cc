#include "shepherd/sim/world.h"

#include <algorithm>
#include <array>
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
const RayTable& Rays() {
  static const RayTable table;
  return table;
}

constexpr std::array<Vec2, kNumGround> kGroundSensors = {
    Vec2{0.03, -0.009}, Vec2{0.03, 0.0}, Vec2{0.03, 0.009}};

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

  // Grid of cells at least as large as the camera range, so a 3 x 3 block of cells holds
  // every robot a robot can see or touch.
  const double extent = arena_.CircumRadius() + kRobotRadius;
  grid_cell_ = std::max(settings_.camera_range, kProximityReach);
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
    // Box2D's own cos/sin of the body angle (float): no trigonometry per step here.
    const double norm = std::hypot(static_cast<double>(t.q.c), static_cast<double>(t.q.s));
    r.cos_heading = t.q.c / norm;
    r.sin_heading = t.q.s / norm;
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
  for (int i = 0; i < num_robots(); ++i) SenseRobot(i);
}

void World::SenseRobot(int id) {
  Robot& self = robots_[id];
  Readings& out = self.readings;
  const Vec2 p = self.position;
  const double c = self.cos_heading, s = self.sin_heading;
  const double range2 = settings_.camera_range * settings_.camera_range;
  const bool noise = settings_.noise;

  // Neighbours: the camera's blobs, and the robots close enough to cut a proximity ray.
  std::array<ColorSignal, kNumColors> camera{};
  constexpr int kMaxNear = 32;
  std::array<int, kMaxNear> near;
  int num_near = 0;
  const int cell = cell_of_robot_[id];
  const int cx = cell % grid_width_, cy = cell / grid_width_;
  for (int y = std::max(0, cy - 1); y <= std::min(grid_height_ - 1, cy + 1); ++y) {
    for (int x = std::max(0, cx - 1); x <= std::min(grid_width_ - 1, cx + 1); ++x) {
      const int ci = y * grid_width_ + x;
      for (int k = cell_start_[ci]; k < cell_start_[ci + 1]; ++k) {
        const int j = cell_items_[k];
        if (j == id) continue;
        const Robot& other = robots_[j];
        const Vec2 d = other.position - p;
        const double d2 = d.SquaredLength();
        if (d2 < kProximityReach * kProximityReach && num_near < kMaxNear) near[num_near++] = j;
        if (d2 > range2) continue;
        const int colour = CameraIndex(other.led);
        if (colour < 0) continue;
        ColorSignal& signal = camera[colour];
        signal.seen = true;
        const double dist = std::sqrt(d2);
        const double dist_cm = 100.0 * dist;
        if (dist_cm >= 6.0) {
          // (cos t, sin t) / (d_cm + 1), with the offset rotated into the robot's frame.
          const Vec2 local{c * d.x + s * d.y, -s * d.x + c * d.y};
          signal.vector += local * (1.0 / (dist * (dist_cm + 1.0)));
        }
      }
    }
  }
  // Sorting keeps the proximity result independent of the grid's cell order.
  std::sort(near.begin(), near.begin() + num_near);
  out.camera = camera;

  // Walls within reach of a ray.
  std::array<int, 8> wall_ids;
  int num_walls = 0;
  for (int w = 0; w < static_cast<int>(walls_.size()); ++w) {
    if (Dot(walls_[w].normal, p) > walls_[w].offset - (kRobotRadius + kProximityRange) &&
        num_walls < static_cast<int>(wall_ids.size())) {
      wall_ids[num_walls++] = w;
    }
  }

  const RayTable& rays = Rays();
  Vec2 sum{};
  for (int k = 0; k < kNumProximity; ++k) {
    const Vec2 u{c * rays.cos[k] - s * rays.sin[k], s * rays.cos[k] + c * rays.sin[k]};
    const Vec2 o = p + kRobotRadius * u;
    double t = std::numeric_limits<double>::infinity();
    for (int n = 0; n < num_walls; ++n) {
      const Wall& wall = walls_[wall_ids[n]];
      const double towards = Dot(wall.normal, u);
      if (towards <= 0.0) continue;
      t = std::min(t, std::max(0.0, (wall.offset - Dot(wall.normal, o)) / towards));
    }
    for (int n = 0; n < num_near; ++n) {
      t = std::min(t, RayDisc(o, u, robots_[near[n]].position, kRobotRadius));
    }
    double value = t <= kProximityRange ? ProximityValue(t) : 0.0;
    if (noise) {
      value = std::clamp(value + self.noise.Uniform(-kProximityNoise, kProximityNoise), 0.0, 1.0);
    }
    out.proximity[k] = value;
    sum += value * Vec2{rays.cos[k], rays.sin[k]};
  }
  const double length = sum.Length();
  out.proximity_vector = length > 1.0 ? sum * (1.0 / length) : sum;

  // Ground: this step's three samples into the 5-step history, then the majority filter.
  for (int g = 0; g < kNumGround; ++g) {
    const Vec2 local = kGroundSensors[g];
    const Vec2 at = p + Vec2{c * local.x - s * local.y, s * local.x + c * local.y};
    double value = FloorValue(arena_.FloorAt(at));
    if (noise) {
      value = std::clamp(value + self.noise.Uniform(-kGroundNoise, kGroundNoise), 0.0, 1.0);
    }
    out.ground_samples[g] = value;
    self.ground_history[self.ground_cursor] = value;
    self.ground_cursor = (self.ground_cursor + 1) % static_cast<int>(self.ground_history.size());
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
    if (settings_.noise) {
      left *= 1.0 + r.noise.Normal(0.0, kWheelNoiseSd);
      right *= 1.0 + r.noise.Normal(0.0, kWheelNoiseSd);
    }
    ph.speed[i] = 0.5 * (left + right);
    ph.turn_rate[i] = (right - left) / kWheelDistance;
    // Driving along the chord of each sub-step's arc (the heading half a turn ahead) makes
    // Box2D's straight-line position update land exactly on the differential-drive arc.
    const double half_turn = 0.5 * ph.turn_rate[i] * h;
    ph.half_cos[i] = std::cos(half_turn);
    ph.half_sin[i] = std::sin(half_turn);
    if (half_turn != 0.0) {
      const double chord = std::sin(half_turn) / half_turn;
      ph.speed[i] *= chord;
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

}  // namespace shepherd::sim
