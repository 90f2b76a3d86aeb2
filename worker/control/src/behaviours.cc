#include "shepherd/control/behaviours.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace shepherd::control {
namespace {

constexpr double kTouchThreshold = 0.1;  // |P| from which an obstacle counts (SPEC 4)

// The angle of v, 0 for the zero vector (a colour seen only closer than 6 cm, or not at all).
double AngleOr0(sim::Vec2 v) { return (v.x == 0.0 && v.y == 0.0) ? 0.0 : v.Angle(); }

}  // namespace

void SteerTowards(sim::Vec2 r, sim::Actuators& out) {
  double alpha = AngleOr0(r);
  if (alpha < 0.0) alpha += 2.0 * std::numbers::pi;
  double left = 1.0, right = 1.0;
  if (alpha > 0.0 && alpha < std::numbers::pi) {
    left = std::cos(alpha);
  } else {
    right = std::cos(alpha);
  }
  // One wheel is always at 1, so the faster wheel already runs at full speed after scaling.
  out.left_speed = sim::kMaxWheelSpeed * left;
  out.right_speed = sim::kMaxWheelSpeed * right;
}

sim::Vec2 CirclingHeading(double angle_degrees) {
  return sim::Vec2::FromAngle(angle_degrees * std::numbers::pi / 180.0);
}

sim::Vec2 CirclingDirection(const sim::Readings& in, sim::Vec2 heading) {
  return heading - 5.0 * in.proximity_vector;
}

sim::Vec2 CirclingDirection(const sim::Readings& in, double angle_degrees) {
  return CirclingDirection(in, CirclingHeading(angle_degrees));
}

sim::Vec2 FollowingDirection(const sim::Readings& in, sim::CameraColor c) {
  const sim::ColorSignal& signal = in.color(c);
  const double angle = signal.seen ? AngleOr0(signal.vector) : 0.0;
  return sim::Vec2::FromAngle(angle) - 6.0 * in.proximity_vector;
}

sim::Vec2 ElusionDirection(const sim::Readings& in, sim::CameraColor c) {
  const sim::ColorSignal& signal = in.color(c);
  const sim::Vec2 away =
      signal.seen ? -sim::Vec2::FromAngle(AngleOr0(signal.vector)) : sim::Vec2{1.0, 0.0};
  return away - 5.0 * in.proximity_vector;
}

Exploration::Exploration(int tau) : tau_(std::clamp(tau, 1, 100)) {}

void Exploration::Reset() {
  turn_steps_left_ = 0;
  turn_direction_ = 0;
}

void Exploration::Step(const sim::Readings& in, Rng& rng, sim::Actuators& out) {
  if (turn_steps_left_ == 0) {
    const sim::Vec2 p = in.proximity_vector;
    if (p.Length() >= kTouchThreshold) {
      const double angle = p.Angle();
      if (angle >= -std::numbers::pi / 2 && angle <= std::numbers::pi / 2) {
        // Obstacle ahead: turn away from it, left when it is on the right.
        turn_direction_ = angle < 0.0 ? +1 : -1;
        turn_steps_left_ = static_cast<int>(rng.UniformInt(1, tau_));
      }
    }
  }
  if (turn_steps_left_ > 0) {
    // The step that detects the obstacle is the first turning step.
    --turn_steps_left_;
    out.left_speed = -turn_direction_ * sim::kMaxWheelSpeed;
    out.right_speed = turn_direction_ * sim::kMaxWheelSpeed;
    return;
  }
  out.left_speed = sim::kMaxWheelSpeed;
  out.right_speed = sim::kMaxWheelSpeed;
}

}  // namespace shepherd::control
