// The arena model: a regular polygon of walls (the paper's octagon by default) or any convex
// polygon around the centre, and its floor (a base colour with coloured discs, then coloured
// rectangles, painted on it). Plain values; no Box2D.
#pragma once

#include <vector>

#include "shepherd/control_interface/geometry.h"
#include "shepherd/control_interface/robot_io.h"
#include "shepherd/common/scenario.h"

namespace shepherd::sim {

struct FloorDisc {
  Vec2 centre{};
  double radius = 0.0;
  FloorColor color = FloorColor::kWhite;
};

// An axis-aligned rectangle of floor: min.x <= x <= max.x, min.y <= y <= max.y.
struct FloorRect {
  Vec2 min{}, max{};
  FloorColor color = FloorColor::kWhite;
};

// A straight wall; `normal` points out of the arena, and every point p of the arena has
// Dot(normal, p) <= offset.
struct Wall {
  Vec2 normal{};
  double offset = 0.0;
  Vec2 a{}, b{};  // end points (the polygon's corners)
};

struct ArenaModel {
  int sides = 8;
  double apothem = 0.905;            // m, centre to the middle of every wall (SPEC 2)
  double first_wall_angle = 0.0;     // rad, direction of wall 0's normal; wall k at + k 2pi/sides
  FloorColor base_floor = FloorColor::kGray;
  // A convex polygon instead (when not empty): its corners counter-clockwise around (0, 0);
  // `sides`, `apothem` and `first_wall_angle` are then unused.
  std::vector<Vec2> corners;
  std::vector<FloorDisc> discs;      // painted in order: a later disc covers an earlier one
  std::vector<FloorRect> rects;      // painted after the discs, in order

  // Walls in order k = 0..sides-1 (a convex polygon: wall k from corner k to corner k + 1).
  std::vector<Wall> Walls() const;
  // Floor colour under point p (the last rectangle, else the last disc, containing p, else the
  // base colour).
  FloorColor FloorAt(Vec2 p) const;
  // Distance from (0, 0) to the farthest corner.
  double CircumRadius() const;
  // Distance from (0, 0) to the nearest wall (the apothem of a regular polygon).
  double InRadius() const;
  // Area of the polygon (m^2).
  double Area() const;
  // The same arena with every wall moved out by `d` m (the floor unchanged).
  ArenaModel Grown(double d) const;
};

// Floor value a ground sensor reads for a colour (before noise): black 0, gray 127/255 (the
// reference's floor), white 1.
double FloorValue(FloorColor c);

// The paper's arena for a mission (SPEC 2), optionally scaled by `scale` in every length
// (walls, discs) to keep the robot density constant for larger swarms: use
// scale = sqrt(robots / 15).
ArenaModel MissionArena(Mission mission, double scale = 1.0);

}  // namespace shepherd::sim
