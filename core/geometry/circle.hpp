#pragma once
#include "core/geometry/vec2.hpp"

namespace sms {

struct Circle {
  Vec2 center{0, 0};
  double radius = 0;
};

inline bool contains(const Circle& c, const Vec2& p) { return (p - c.center).squaredNorm() <= c.radius * c.radius; }

// Distance from p to the nearest point of the disc (0 inside).
inline double distance(const Circle& c, const Vec2& p) {
  const double d = (p - c.center).norm() - c.radius;
  return d > 0 ? d : 0;
}

// The point of the disc nearest to p (p itself when inside).
inline Vec2 closest_point(const Circle& c, const Vec2& p) {
  const Vec2 offset = p - c.center;
  const double n = offset.norm();
  if (n <= c.radius) return p;
  return c.center + offset * (c.radius / n);
}

inline double area(const Circle& c) { return kPi * c.radius * c.radius; }

}  // namespace sms
