#include "shepherd/sim/arena.h"

#include <cmath>
#include <numbers>

namespace shepherd::sim {

std::vector<Wall> ArenaModel::Walls() const {
  std::vector<Wall> walls;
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
  for (auto it = discs.rbegin(); it != discs.rend(); ++it) {
    if ((p - it->centre).SquaredLength() <= it->radius * it->radius) return it->color;
  }
  return base_floor;
}

double ArenaModel::CircumRadius() const { return apothem / std::cos(std::numbers::pi / sides); }

double ArenaModel::Area() const { return sides * apothem * apothem * std::tan(std::numbers::pi / sides); }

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
