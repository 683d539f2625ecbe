#pragma once
// A 2D vector in metres: the only geometric primitive shared by every stage.
#include <cmath>

namespace lcmsph {

struct Vec2 {
  double x = 0.0;
  double y = 0.0;
};

constexpr Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
constexpr Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
constexpr Vec2 operator*(double s, Vec2 a) { return {s * a.x, s * a.y}; }
constexpr Vec2 operator*(Vec2 a, double s) { return {s * a.x, s * a.y}; }
constexpr double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
constexpr double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }
// sqrt, not std::hypot: 5-10x faster, and no coordinate or speed here is near overflow.
inline double norm(Vec2 a) { return std::sqrt(a.x * a.x + a.y * a.y); }

}  // namespace lcmsph
