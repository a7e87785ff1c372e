#include "core/arena/arena_shape.hpp"

#include <algorithm>
#include <cmath>

namespace sms {

ArenaShape standard_dodecagon() { return ArenaShape{}; }

bool ArenaShape::operator==(const ArenaShape& o) const {
  if (kind != o.kind || rotation_deg != o.rotation_deg || wall_thickness != o.wall_thickness ||
      wall_height != o.wall_height)
    return false;
  if (kind == ShapeKind::RegularPolygon) return sides == o.sides && side_length == o.side_length;
  return width == o.width && height == o.height;
}

double wall_centre_distance(const ArenaShape& shape) {
  if (shape.kind == ShapeKind::Rectangle) return std::min(shape.width, shape.height) / 2;
  if (shape.sides < 3) return 0;
  return shape.side_length / (2 * std::tan(kPi / shape.sides));
}

namespace {

Wall make_wall(double normal_angle, double centre_distance, double length, const ArenaShape& shape) {
  Wall wall;
  wall.normal_angle = normal_angle;
  wall.height = shape.wall_height;
  wall.footprint.center = centre_distance * unit_vector(normal_angle);
  wall.footprint.width = shape.wall_thickness;
  wall.footprint.height = length;
  wall.footprint.angle = normal_angle;
  return wall;
}

}  // namespace

std::vector<Wall> walls(const ArenaShape& shape) {
  std::vector<Wall> result;
  const double rotation = degrees_to_radians(shape.rotation_deg);
  if (shape.kind == ShapeKind::Rectangle) {
    const double hw = shape.width / 2, hh = shape.height / 2;
    result.push_back(make_wall(rotation, hw, shape.height, shape));
    result.push_back(make_wall(rotation + kPi / 2, hh, shape.width, shape));
    result.push_back(make_wall(rotation + kPi, hw, shape.height, shape));
    result.push_back(make_wall(rotation + 3 * kPi / 2, hh, shape.width, shape));
    return result;
  }
  if (shape.sides < 3) return result;
  const double apothem = wall_centre_distance(shape);
  for (int k = 0; k < shape.sides; ++k) {
    result.push_back(make_wall(rotation + 2 * kPi * k / shape.sides, apothem, shape.side_length, shape));
  }
  return result;
}

ConvexPolygon inner_floor(const ArenaShape& shape) {
  const double inset = shape.wall_thickness / 2;
  const double rotation = degrees_to_radians(shape.rotation_deg);
  if (shape.kind == ShapeKind::Rectangle) {
    const double hw = shape.width / 2 - inset, hh = shape.height / 2 - inset;
    if (hw <= 0 || hh <= 0) return {};
    return ConvexPolygon{{rotated({hw, -hh}, rotation), rotated({hw, hh}, rotation), rotated({-hw, hh}, rotation),
                          rotated({-hw, -hh}, rotation)}};
  }
  const double apothem = wall_centre_distance(shape) - inset;
  if (shape.sides < 3 || apothem <= 0) return {};
  return regular_polygon(shape.sides, apothem, rotation);
}

double inner_circle_diameter(const ArenaShape& shape) { return 2 * wall_centre_distance(shape); }

double outer_radius(const ArenaShape& shape) {
  double r = 0;
  for (const Wall& wall : walls(shape)) {
    for (const Vec2& c : corners(wall.footprint)) r = std::max(r, c.norm());
  }
  return r;
}

}  // namespace sms
