// 2-D vectors for the simulator and the controllers. Plain values, no Box2D types.
#pragma once

#include <cmath>

namespace shepherd::sim {

struct Vec2 {
  double x = 0.0;
  double y = 0.0;

  friend constexpr Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
  friend constexpr Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
  friend constexpr Vec2 operator-(Vec2 a) { return {-a.x, -a.y}; }
  friend constexpr Vec2 operator*(double k, Vec2 a) { return {k * a.x, k * a.y}; }
  friend constexpr Vec2 operator*(Vec2 a, double k) { return {k * a.x, k * a.y}; }
  constexpr Vec2& operator+=(Vec2 b) {
    x += b.x;
    y += b.y;
    return *this;
  }
  friend constexpr bool operator==(Vec2 a, Vec2 b) = default;

  // sqrt rather than std::hypot: about 10x faster, and no overflow at a robot's scales.
  double Length() const { return std::sqrt(x * x + y * y); }
  constexpr double SquaredLength() const { return x * x + y * y; }
  // Angle in (-pi, pi]; 0 for the zero vector.
  double Angle() const { return std::atan2(y, x); }
  static Vec2 FromAngle(double radians) { return {std::cos(radians), std::sin(radians)}; }
};

constexpr double Dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
constexpr double Cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }

}  // namespace shepherd::sim
