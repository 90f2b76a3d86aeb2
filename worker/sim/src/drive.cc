#include "drive.h"

#include <algorithm>
#include <cmath>

#include "shepherd/sim/world.h"

namespace shepherd::sim {

DriveMotion DrivePeriod(DriveState& state, double left, double right, double cos_heading,
                        double sin_heading, double period) {
  if (left == 0.0 && right == 0.0) {
    state = DriveState{};
    return DriveMotion{};
  }
  constexpr int n = kDriveSubsteps;
  const double h = period / n;
  const double v = 0.5 * (left + right);
  const double w = (right - left) / kWheelDistance;
  const double tx = v * cos_heading, ty = v * sin_heading;  // the wheels' velocity
  const double gx = tx - state.vx, gy = ty - state.vy;       // what the body lacks of it
  const double reach = kWheelAcceleration * h;               // the most a sub-step changes
  DriveMotion m;
  const double gap2 = gx * gx + gy * gy;
  if (gap2 <= reach * reach) {
    // The first sub-step moves with the old velocity, the other n - 1 with the wheels'.
    m.dx = h * (state.vx + (n - 1) * tx);
    m.dy = h * (state.vy + (n - 1) * ty);
  } else {
    // The velocity closes the gap along its line by `reach` a sub-step: after k sub-steps it
    // is the old one plus min(k reach / gap, 1) of the gap.
    const double c = reach / std::sqrt(gap2);
    double closed = 0.0;  // the sum of those fractions over the sub-steps 1 .. n - 1
    for (int k = 1; k < n; ++k) closed += std::min(k * c, 1.0);
    m.dx = h * (n * state.vx + closed * gx);
    m.dy = h * (n * state.vy + closed * gy);
  }
  m.turn = h * (state.turn_rate + (n - 1) * w);
  // Every sub-step's velocity lies between the old one and the wheels'.
  const double speed = std::abs(v);
  m.farthest = std::max(state.speed, speed) * period;
  state = DriveState{tx, ty, w, speed};
  return m;
}

}  // namespace shepherd::sim
