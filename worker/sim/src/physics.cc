#include "physics.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "box2d/box2d.h"
#include "box2d_timer.h"
#include "drive.h"

namespace shepherd::sim {
namespace {

// Box2D is tuned for bodies of 0.1-10 units; its contact slop (b2_linearSlop, 5 mm in
// metres) would let e-pucks (3.5 cm) sink 5 mm into each other. Box2D therefore works in
// decimetres: 1 m = 10 units, so the slop is 0.5 mm. Only this file knows.
constexpr double kUnitsPerMetre = 10.0;

// How close (m, gap between surfaces at the end of a straight move) two bodies or a body and a
// wall may come in a period that takes one Box2D step: Box2D makes a circle contact only once
// the discs overlap, so any positive gap would do; 0.5 mm covers float rounding with room.
constexpr double kContactFreeMargin = 0.0005;

}  // namespace

Physics::Physics(const ArenaModel& arena, const SimulationSettings& settings)
    : settings_(settings),
      world_(std::make_unique<b2World>(b2Vec2(0.0f, 0.0f))),
      walls_(arena.Walls()),
      apothem_(arena.InRadius()) {
  KeepBox2dTimerOverride();
  b2World& w = *world_;
  w.SetContinuousPhysics(false);  // SPEC 9: costs 30%, no fewer overlaps
  w.SetAllowSleeping(settings_.sleeping);
  // No force or torque is ever applied (the drive sets velocities), so they stay zero from the
  // bodies' creation and Box2D's zeroing of every body after each step is work for nothing.
  w.SetAutoClearForces(false);

  // The walls: one chain loop. Box2D gives chain edges a skin of b2_polygonRadius, so the
  // loop is pushed out by the skin to put the contact surface on the real wall. Chain edges
  // collide on their right side only, so the loop runs clockwise (right = inwards).
  const double skin = b2_polygonRadius / kUnitsPerMetre;
  const std::vector<Wall> outer_walls = arena.Grown(skin).Walls();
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
  vx_.push_back(0.0f);
  vy_.push_back(0.0f);
  turn_rate_.push_back(0.0f);
  move_.push_back(0.0);
  drive_.emplace_back();  // an episode starts from rest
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

bool Physics::ContactFree(const std::vector<RobotState>& robots, const NearLists& near) const {
  const int n = static_cast<int>(robots.size());
  // A robot that stands and sleeps does not move and is not woken by this period's drive.
  auto frozen = [&](int i) {
    return vx_[i] == 0.0f && vy_[i] == 0.0f && turn_rate_[i] == 0.0f && !bodies_[i]->IsAwake();
  };
  auto move = [&](int i) { return move_[i]; };
  for (int i = 0; i < n; ++i) {
    if (frozen(i)) continue;
    const double m_i = move(i);
    // The near lists see every pair that can meet only if no robot moves farther than half
    // the free gap they cover.
    if (2.0 * m_i + kContactFreeMargin >= near.reach - 2.0 * kRobotRadius) return false;
    if (near.counts[i] >= near.stride) return false;
    const Vec2 p = robots[i].position;
    const double clear = kRobotRadius + m_i + kContactFreeMargin;
    if (p.Length() + clear >= apothem_) {
      for (const Wall& w : walls_) {
        if (Dot(w.normal, p) + clear >= w.offset) return false;
      }
    }
    const int* ids = near.ids + static_cast<std::ptrdiff_t>(i) * near.stride;
    for (int a = 0; a < near.counts[i]; ++a) {
      const int j = ids[a];
      if (!frozen(j) && j < i) continue;  // that pair was checked from j
      const double gap = 2.0 * kRobotRadius + m_i + move(j) + kContactFreeMargin;
      if ((robots[j].position - p).SquaredLength() <= gap * gap) return false;
    }
  }
  return true;
}

void Physics::Advance(std::vector<RobotState>& robots, const NearLists* near) {
  const int n = static_cast<int>(robots.size());
  int substeps = settings_.physics_substeps;
  const double period = settings_.control_period;
  for (int i = 0; i < n; ++i) {
    RobotState& r = robots[i];
    double left = r.target_left, right = r.target_right;
    if (settings_.noise && (left != 0.0 || right != 0.0)) {
      // Both wheels' N(0, 1) factors from one Box-Muller pair (one log, one sqrt, one
      // sincos); wheels that stand draw nothing, since noise scales the target.
      const double radius = std::sqrt(-2.0 * std::log(1.0 - r.noise.Uniform()));
      const double angle = 2.0 * std::numbers::pi * r.noise.Uniform();
      left *= 1.0 + settings_.wheel_noise * radius * std::cos(angle);
      right *= 1.0 + settings_.wheel_noise * radius * std::sin(angle);
    }
    // The period's motion as the reference's drive makes it (drive.h), flown by Box2D as one
    // straight line at constant velocity, so that the body lands on the drive's pose.
    const DriveMotion m =
        DrivePeriod(drive_[i], left, right, r.cos_heading, r.sin_heading, period);
    const double units = kUnitsPerMetre / period;
    vx_[i] = static_cast<float>(m.dx * units);
    vy_[i] = static_cast<float>(m.dy * units);
    turn_rate_[i] = static_cast<float>(m.turn / period);
    // How far it goes this period (m), with room for the float velocity's rounding.
    move_[i] = m.farthest * (1.0 + 1e-6);
  }
  if (substeps > 1 && settings_.substep_only_near_contact && near != nullptr &&
      ContactFree(robots, *near)) {
    substeps = 1;
    ++contact_free_periods_;
  }
  const double h = period / substeps;
  for (int step = 0; step < substeps; ++step) {
    for (int i = 0; i < n; ++i) {
      b2Body* body = bodies_[i];
      if (vx_[i] == 0.0f && vy_[i] == 0.0f && turn_rate_[i] == 0.0f) {
        // A robot whose wheels stand holds its place; a sleeping one stays asleep.
        if (body->IsAwake()) {
          body->SetLinearVelocity(b2Vec2(0.0f, 0.0f));
          body->SetAngularVelocity(0.0f);
        }
        continue;
      }
      // The same velocity at every sub-step: a contact's push in one sub-step does not carry
      // into the next (the drive is kinematic, SPEC 1).
      body->SetLinearVelocity(b2Vec2(vx_[i], vy_[i]));
      body->SetAngularVelocity(turn_rate_[i]);
    }
    world_->Step(static_cast<float>(h), settings_.velocity_iterations,
                 settings_.position_iterations);
  }
  ReadPoses(robots);
}

}  // namespace shepherd::sim
