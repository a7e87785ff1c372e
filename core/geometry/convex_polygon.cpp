#include "core/geometry/convex_polygon.hpp"

#include <algorithm>
#include <limits>

#include "core/geometry/segment.hpp"

namespace sms {

bool contains(const ConvexPolygon& polygon, const Vec2& p) {
  const auto& v = polygon.vertices;
  if (v.size() < 3) return false;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Vec2& a = v[i];
    const Vec2& b = v[(i + 1) % v.size()];
    if (cross(b - a, p - a) < 0) return false;
  }
  return true;
}

double distance_to_boundary(const ConvexPolygon& polygon, const Vec2& p) {
  const auto& v = polygon.vertices;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < v.size(); ++i) best = std::min(best, distance(Segment{v[i], v[(i + 1) % v.size()]}, p));
  return best;
}

double area(const ConvexPolygon& polygon) {
  const auto& v = polygon.vertices;
  double twice = 0;
  for (std::size_t i = 0; i < v.size(); ++i) twice += cross(v[i], v[(i + 1) % v.size()]);
  return twice / 2;
}

ConvexPolygon regular_polygon(int sides, double apothem, double rotation) {
  ConvexPolygon polygon;
  if (sides < 3) return polygon;
  const double half_angle = kPi / sides;
  const double circumradius = apothem / std::cos(half_angle);
  // Vertex k sits between the normals of edge k and edge k+1.
  for (int k = 0; k < sides; ++k) {
    polygon.vertices.push_back(circumradius * unit_vector(rotation + 2 * half_angle * k + half_angle));
  }
  return polygon;
}

}  // namespace sms
