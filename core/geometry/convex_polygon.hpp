#pragma once
#include <vector>

#include "core/geometry/vec2.hpp"

namespace sms {

// A convex polygon with its vertices in counter-clockwise order.
struct ConvexPolygon {
  std::vector<Vec2> vertices;
};

bool contains(const ConvexPolygon& polygon, const Vec2& p);
// Distance from p to the polygon's boundary (whether p is inside or not).
double distance_to_boundary(const ConvexPolygon& polygon, const Vec2& p);
double area(const ConvexPolygon& polygon);

// Regular polygon with n sides whose edges lie at distance `apothem` from the centre, the
// first edge's outward normal pointing at angle `rotation` (radians).
ConvexPolygon regular_polygon(int sides, double apothem, double rotation);

}  // namespace sms
