#pragma once
#include <array>

#include "core/geometry/vec2.hpp"

namespace sms {

// A rectangle of full width (local x) and height (local y), rotated by `angle` radians
// counter-clockwise about its centre.
struct OrientedRect {
  Vec2 center{0, 0};
  double width = 0;
  double height = 0;
  double angle = 0;
};

Vec2 to_local(const OrientedRect& r, const Vec2& p);
bool contains(const OrientedRect& r, const Vec2& p);
double distance(const OrientedRect& r, const Vec2& p);
Vec2 closest_point(const OrientedRect& r, const Vec2& p);
std::array<Vec2, 4> corners(const OrientedRect& r);
inline double area(const OrientedRect& r) { return r.width * r.height; }

}  // namespace sms
