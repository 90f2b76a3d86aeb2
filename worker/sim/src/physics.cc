#include "physics.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "box2d/box2d.h"
#include "box2d_timer.h"

namespace shepherd::sim {
namespace {

// Box2D is tuned for bodies of 0.1-10 units; its contact slop (b2_linearSlop, 5 mm in
// metres) would let e-pucks (3.5 cm) sink 5 mm into each other. Box2D therefore works in
// decimetres: 1 m = 10 units, so the slop is 0.5 mm. Only this file knows.
constexpr double kUnitsPerMetre = 10.0;

}  // namespace

Physics::Physics(const ArenaModel& arena, const SimulationSettings& settings)
    : settings_(settings), world_(std::make_unique<b2World>(b2Vec2(0.0f, 0.0f))) {
  KeepBox2dTimerOverride();
  b2World& w = *world_;
  w.SetContinuousPhysics(false);  // SPEC 9: costs 30%, no fewer overlaps
  w.SetAllowSleeping(settings_.sleeping);

  // The walls: one chain loop. Box2D gives chain edges a skin of b2_polygonRadius, so the
  // loop is pushed out by the skin to put the contact surface on the real wall. Chain edges
  // collide on their right side only, so the loop runs clockwise (right = inwards).
  const double skin = b2_polygonRadius / kUnitsPerMetre;
  ArenaModel outer = arena;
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
}

Physics::~Physics() = default;

void Physics::AddBody(Vec2 position, double heading) {
  b2BodyDef def;
  def.type = b2_dynamicBody;
  def.position.Set(static_cast<float>(position.x * kUnitsPerMetre),
                   static_cast<float>(position.y * kUnitsPerMetre));
  def.angle = static_cast<float>(heading);
  def.allowSleep = settings_.sleeping;
  b2Body* body = world_->CreateBody(&def);
  b2CircleShape circle;
  circle.m_radius = static_cast<float>(kRobotRadius * kUnitsPerMetre);
  b2FixtureDef fixture;
  fixture.shape = &circle;
  fixture.density = static_cast<float>(
      kRobotMass / (std::numbers::pi * circle.m_radius * circle.m_radius));
  fixture.friction = 0.0f;
  fixture.restitution = 0.0f;
  body->CreateFixture(&fixture);
  bodies_.push_back(body);
  speed_.push_back(0.0);
  turn_rate_.push_back(0.0);
  half_cos_.push_back(1.0);
  half_sin_.push_back(0.0);
}

bool Physics::IsAsleep(int id) const { return !bodies_[id]->IsAwake(); }

void Physics::ReadPoses(std::vector<RobotState>& robots) const {
  const int n = static_cast<int>(robots.size());
  for (int i = 0; i < n; ++i) {
    const b2Transform& t = bodies_[i]->GetTransform();
    RobotState& r = robots[i];
    r.position = {t.p.x / kUnitsPerMetre, t.p.y / kUnitsPerMetre};
    // Box2D's own cos/sin of the body angle (float): no trigonometry per step here.
    r.cos_heading = t.q.c;
    r.sin_heading = t.q.s;
  }
}

void Physics::Advance(std::vector<RobotState>& robots) {
  const int n = static_cast<int>(robots.size());
  const int substeps = settings_.physics_substeps;
  const double h = settings_.control_period / substeps;
  for (int i = 0; i < n; ++i) {
    RobotState& r = robots[i];
    double left = r.target_left, right = r.target_right;
    if (settings_.noise && (left != 0.0 || right != 0.0)) {
      // Both wheels' N(0, 1) factors from one Box-Muller pair (one log, one sqrt, one
      // sincos); wheels that stand draw nothing, since noise scales the target.
      const double radius = std::sqrt(-2.0 * std::log(1.0 - r.noise.Uniform()));
      const double angle = 2.0 * std::numbers::pi * r.noise.Uniform();
      left *= 1.0 + kWheelNoiseSd * radius * std::cos(angle);
      right *= 1.0 + kWheelNoiseSd * radius * std::sin(angle);
    }
    speed_[i] = 0.5 * (left + right);
    turn_rate_[i] = (right - left) / kWheelDistance;
    // Driving along the chord of each sub-step's arc (the heading half a turn ahead) makes
    // Box2D's straight-line position update land exactly on the differential-drive arc.
    const double half_turn = 0.5 * turn_rate_[i] * h;
    half_cos_[i] = 1.0;
    half_sin_[i] = 0.0;
    if (half_turn != 0.0) {
      half_cos_[i] = std::cos(half_turn);
      half_sin_[i] = std::sin(half_turn);
      speed_[i] *= half_sin_[i] / half_turn;  // chord / arc length
    }
  }
  for (int step = 0; step < substeps; ++step) {
    for (int i = 0; i < n; ++i) {
      b2Body* body = bodies_[i];
      if (speed_[i] == 0.0 && turn_rate_[i] == 0.0) {
        // A robot whose wheels stand holds its place; a sleeping one stays asleep.
        if (body->IsAwake()) {
          body->SetLinearVelocity(b2Vec2(0.0f, 0.0f));
          body->SetAngularVelocity(0.0f);
        }
        continue;
      }
      const b2Rot& q = body->GetTransform().q;
      const double dir_c = q.c * half_cos_[i] - q.s * half_sin_[i];
      const double dir_s = q.s * half_cos_[i] + q.c * half_sin_[i];
      const double v = speed_[i] * kUnitsPerMetre;
      body->SetLinearVelocity(b2Vec2(static_cast<float>(v * dir_c), static_cast<float>(v * dir_s)));
      body->SetAngularVelocity(static_cast<float>(turn_rate_[i]));
    }
    world_->Step(static_cast<float>(h), settings_.velocity_iterations,
                 settings_.position_iterations);
  }
  ReadPoses(robots);
}

}  // namespace shepherd::sim
