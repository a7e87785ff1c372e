#pragma once
// Plain 2-D vector helpers on Eigen. Angles are radians.
#include <Eigen/Core>
#include <cmath>
#include <numbers>

namespace sms {

using Vec2 = Eigen::Vector2d;

inline constexpr double kPi = std::numbers::pi;

constexpr double degrees_to_radians(double degrees) { return degrees * kPi / 180.0; }
constexpr double radians_to_degrees(double radians) { return radians * 180.0 / kPi; }

inline Vec2 unit_vector(double angle) { return {std::cos(angle), std::sin(angle)}; }

inline Vec2 rotated(const Vec2& v, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

// z component of the 3-D cross product: > 0 when b is counter-clockwise from a.
inline double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

}  // namespace sms
