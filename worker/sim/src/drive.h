// The e-puck's differential drive as the reference simulator moves it (SPEC 1, docs/simulator.md
// "Wheels"): what one control period does to a robot that touches nothing. Private to
// shepherd_sim; physics.cc turns the result into the Box2D body's velocity for the period.
#pragma once

namespace shepherd::sim {

// What a robot's drive carries from one control period to the next: the body's velocity at
// the end of the last period (world frame), zero from rest.
struct DriveState {
  double vx = 0.0, vy = 0.0;  // m/s
  double turn_rate = 0.0;     // rad/s
  double speed = 0.0;         // m/s, the length of (vx, vy)
};

// One period's motion: the displacement (m, world frame) and the turn (rad).
struct DriveMotion {
  double dx = 0.0, dy = 0.0;
  double turn = 0.0;
  double farthest = 0.0;  // m, an upper bound of the displacement's length
};

// The period of `period` seconds with wheel speeds `left`, `right` (m/s, after noise), starting
// at heading (cos_heading, sin_heading). The period is kDriveSubsteps equal sub-steps; in each
// the body first moves with the velocity it has, then its velocity moves toward the wheels'
// (the forward speed (left + right) / 2 along the period's start heading, fixed for the whole
// period) by at most kWheelAcceleration x the sub-step, and its turn rate goes to the wheels'
// (right - left) / kWheelDistance at once. Both wheels at zero stop the body at once (before
// the first sub-step). Updates `state` to the velocity at the period's end.
DriveMotion DrivePeriod(DriveState& state, double left, double right, double cos_heading,
                        double sin_heading, double period);

}  // namespace shepherd::sim
