// Pistacchio's low-level behaviours (SPEC 4), shared by the shepherds' state machines and the
// sheep's fixed controllers. Each turns one step's readings into wheel targets; the LED is set
// by the caller (every behaviour shows the colour its state was given).
#pragma once

#include <cstdint>

#include "shepherd/common/rng.h"
#include "shepherd/control_interface/robot_io.h"

namespace shepherd::control {

// Direction r (robot frame) to wheel targets (SPEC 4): alpha = angle of r in [0, 2pi);
// (vL, vR) = (cos alpha, 1) if 0 < alpha < pi else (1, cos alpha); scaled so that the faster
// wheel runs at kMaxWheelSpeed. Writes only the wheel speeds.
void SteerTowards(sim::Vec2 r, sim::Actuators& out);

// Direction vectors of the vector-field behaviours (before SteerTowards).
sim::Vec2 CirclingDirection(const sim::Readings& in, double angle_degrees);   // (cos t, sin t) - 5P
// The same with (cos t, sin t) given (CirclingHeading(angle_degrees), computed once per state).
sim::Vec2 CirclingDirection(const sim::Readings& in, sim::Vec2 heading);
sim::Vec2 CirclingHeading(double angle_degrees);
sim::Vec2 FollowingDirection(const sim::Readings& in, sim::CameraColor c);    // V angle - 6P
sim::Vec2 ElusionDirection(const sim::Readings& in, sim::CameraColor c);      // -V angle - 5P

// Exploration: straight at full speed; when |P| >= 0.1 and angle(P) in [-pi/2, pi/2], turns on
// the spot away from the obstacle for a number of steps uniform in {1..tau}. Keeps its turning
// state between steps; Reset() when its state is (re-)entered.
class Exploration {
 public:
  explicit Exploration(int tau);  // tau in [1, 100]
  void Reset();
  void Step(const sim::Readings& in, Rng& rng, sim::Actuators& out);
  int tau() const { return tau_; }

 private:
  int tau_;
  int turn_steps_left_ = 0;
  int turn_direction_ = 0;  // +1 left (counter-clockwise), -1 right
};

}  // namespace shepherd::control
