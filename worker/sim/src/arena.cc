#include "shepherd/sim/arena.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace shepherd::sim {

std::vector<Wall> ArenaModel::Walls() const {
  std::vector<Wall> walls;
  if (!corners.empty()) {
    const int n = static_cast<int>(corners.size());
    walls.reserve(n);
    for (int k = 0; k < n; ++k) {
      const Vec2 a = corners[k], b = corners[(k + 1) % n];
      const Vec2 edge = b - a;
      const Vec2 normal = (1.0 / edge.Length()) * Vec2{edge.y, -edge.x};
      walls.push_back(Wall{normal, Dot(normal, a), a, b});
    }
    return walls;
  }
  walls.reserve(sides);
  const double step = 2.0 * std::numbers::pi / sides;
  const double half_side = apothem * std::tan(step / 2.0);
  for (int k = 0; k < sides; ++k) {
    const Vec2 n = Vec2::FromAngle(first_wall_angle + k * step);
    const Vec2 t{-n.y, n.x};
    const Vec2 mid = apothem * n;
    walls.push_back(Wall{n, apothem, mid - half_side * t, mid + half_side * t});
  }
  return walls;
}

FloorColor ArenaModel::FloorAt(Vec2 p) const {
  for (auto it = rects.rbegin(); it != rects.rend(); ++it) {
    if (p.x >= it->min.x && p.x <= it->max.x && p.y >= it->min.y && p.y <= it->max.y) return it->color;
  }
  for (auto it = discs.rbegin(); it != discs.rend(); ++it) {
    if ((p - it->centre).SquaredLength() <= it->radius * it->radius) return it->color;
  }
  return base_floor;
}

double ArenaModel::CircumRadius() const {
  if (corners.empty()) return apothem / std::cos(std::numbers::pi / sides);
  double r = 0.0;
  for (Vec2 c : corners) r = std::max(r, c.Length());
  return r;
}

double ArenaModel::InRadius() const {
  if (corners.empty()) return apothem;
  double r = std::numeric_limits<double>::infinity();
  for (const Wall& w : Walls()) r = std::min(r, w.offset);
  return r;
}

double ArenaModel::Area() const {
  if (corners.empty()) return sides * apothem * apothem * std::tan(std::numbers::pi / sides);
  double twice = 0.0;
  for (std::size_t k = 0; k < corners.size(); ++k) {
    twice += Cross(corners[k], corners[(k + 1) % corners.size()]);
  }
  return 0.5 * twice;
}

ArenaModel ArenaModel::Grown(double d) const {
  ArenaModel out = *this;
  if (corners.empty()) {
    out.apothem += d;
    return out;
  }
  // Corner k is where walls k - 1 and k, each moved out by d, meet.
  const std::vector<Wall> walls = Walls();
  const int n = static_cast<int>(walls.size());
  for (int k = 0; k < n; ++k) {
    const Wall& w0 = walls[(k + n - 1) % n];
    const Wall& w1 = walls[k];
    const double o0 = w0.offset + d, o1 = w1.offset + d;
    const double det = Cross(w0.normal, w1.normal);
    out.corners[k] = {(o0 * w1.normal.y - o1 * w0.normal.y) / det,
                      (w0.normal.x * o1 - w1.normal.x * o0) / det};
  }
  return out;
}

double FloorValue(FloorColor c) {
  switch (c) {
    case FloorColor::kBlack: return 0.0;
    case FloorColor::kGray: return 127.0 / 255.0;
    case FloorColor::kWhite: return 1.0;
  }
  return 127.0 / 255.0;
}

ArenaModel MissionArena(Mission mission, double scale) {
  ArenaModel arena;
  arena.apothem *= scale;
  if (mission == Mission::kHerding) {
    // SPEC 2: 4 white discs of radius 0.30 m, centres 0.60 m out at 22.5 + k 90 degrees.
    for (int k = 0; k < 4; ++k) {
      const double angle = (22.5 + 90.0 * k) * std::numbers::pi / 180.0;
      arena.discs.push_back(
          FloorDisc{0.60 * scale * Vec2::FromAngle(angle), 0.30 * scale, FloorColor::kWhite});
    }
  }
  return arena;
}

}  // namespace shepherd::sim
