#include "core/geometry/oriented_rect.hpp"

#include <algorithm>

namespace sms {

Vec2 to_local(const OrientedRect& r, const Vec2& p) { return rotated(p - r.center, -r.angle); }

bool contains(const OrientedRect& r, const Vec2& p) {
  const Vec2 q = to_local(r, p);
  return std::abs(q.x()) <= r.width / 2 && std::abs(q.y()) <= r.height / 2;
}

Vec2 closest_point(const OrientedRect& r, const Vec2& p) {
  const Vec2 q = to_local(r, p);
  const Vec2 clamped{std::clamp(q.x(), -r.width / 2, r.width / 2), std::clamp(q.y(), -r.height / 2, r.height / 2)};
  return r.center + rotated(clamped, r.angle);
}

double distance(const OrientedRect& r, const Vec2& p) { return (closest_point(r, p) - p).norm(); }

std::array<Vec2, 4> corners(const OrientedRect& r) {
  const double hw = r.width / 2, hh = r.height / 2;
  return {r.center + rotated({-hw, -hh}, r.angle), r.center + rotated({hw, -hh}, r.angle),
          r.center + rotated({hw, hh}, r.angle), r.center + rotated({-hw, hh}, r.angle)};
}

}  // namespace sms
