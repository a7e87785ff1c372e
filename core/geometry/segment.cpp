#include "core/geometry/segment.hpp"

#include <algorithm>
#include <cmath>

namespace sms {

double distance(const Segment& s, const Vec2& p) {
  const Vec2 ab = s.b - s.a;
  const double len2 = ab.squaredNorm();
  if (len2 == 0) return (p - s.a).norm();
  const double t = std::clamp((p - s.a).dot(ab) / len2, 0.0, 1.0);
  return (s.a + t * ab - p).norm();
}

namespace {

int orientation_sign(const Vec2& a, const Vec2& b, const Vec2& c) {
  const double v = cross(b - a, c - a);
  return (v > 0) - (v < 0);
}

bool on_segment(const Vec2& a, const Vec2& b, const Vec2& p) {
  return std::min(a.x(), b.x()) <= p.x() && p.x() <= std::max(a.x(), b.x()) && std::min(a.y(), b.y()) <= p.y() &&
         p.y() <= std::max(a.y(), b.y());
}

}  // namespace

bool intersects(const Segment& s, const Segment& t) {
  const int o1 = orientation_sign(s.a, s.b, t.a), o2 = orientation_sign(s.a, s.b, t.b);
  const int o3 = orientation_sign(t.a, t.b, s.a), o4 = orientation_sign(t.a, t.b, s.b);
  if (o1 != o2 && o3 != o4) return true;
  if (o1 == 0 && on_segment(s.a, s.b, t.a)) return true;
  if (o2 == 0 && on_segment(s.a, s.b, t.b)) return true;
  if (o3 == 0 && on_segment(t.a, t.b, s.a)) return true;
  if (o4 == 0 && on_segment(t.a, t.b, s.b)) return true;
  return false;
}

std::optional<SegmentSpan> clip(const Segment& s, const OrientedRect& r) {
  // Slab clipping in the rectangle's frame (Liang-Barsky).
  const Vec2 a = to_local(r, s.a), b = to_local(r, s.b);
  const Vec2 d = b - a;
  double t0 = 0, t1 = 1;
  const double half[2] = {r.width / 2, r.height / 2};
  for (int axis = 0; axis < 2; ++axis) {
    if (d[axis] == 0) {
      if (std::abs(a[axis]) > half[axis]) return std::nullopt;
      continue;
    }
    double ta = (-half[axis] - a[axis]) / d[axis];
    double tb = (half[axis] - a[axis]) / d[axis];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return std::nullopt;
  }
  return SegmentSpan{t0, t1};
}

std::optional<double> first_hit(const Segment& s, const OrientedRect& r) {
  if (const auto span = clip(s, r)) return span->enter;
  return std::nullopt;
}

std::optional<double> first_hit(const Segment& s, const Circle& c) {
  const Vec2 d = s.b - s.a;
  const Vec2 f = s.a - c.center;
  const double a = d.squaredNorm();
  const double c0 = f.squaredNorm() - c.radius * c.radius;
  if (c0 <= 0) return 0.0;
  if (a == 0) return std::nullopt;
  const double b = f.dot(d);
  const double disc = b * b - a * c0;
  if (b >= 0 || disc < 0) return std::nullopt;
  const double t = (-b - std::sqrt(disc)) / a;
  if (t > 1) return std::nullopt;
  return t;
}

bool intersects(const Segment& s, const OrientedRect& r) { return first_hit(s, r).has_value(); }

}  // namespace sms
