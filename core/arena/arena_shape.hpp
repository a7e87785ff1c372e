#pragma once
#include <vector>

#include "core/geometry/convex_polygon.hpp"
#include "core/geometry/oriented_rect.hpp"
#include "core/geometry/vec2.hpp"

namespace sms {

enum class ShapeKind { RegularPolygon, Rectangle };

// The outer boundary of the arena: a ring of walls around the centre (0, 0).
struct ArenaShape {
  ShapeKind kind = ShapeKind::RegularPolygon;
  int sides = 12;             // regular polygon
  double side_length = 0.66;  // regular polygon
  double width = 2.0;         // rectangle, along x before rotation
  double height = 2.0;        // rectangle, along y before rotation
  // Counter-clockwise rotation of the whole shape. For a polygon, 0 puts the first wall's
  // outward normal along +x (the reference dodecagon has walls at x = +-1.231).
  double rotation_deg = 0;
  double wall_thickness = 0.01;
  double wall_height = 0.08;
  // Compares what the kind uses: a polygon's unused width and height do not count.
  bool operator==(const ArenaShape& other) const;
};

// One wall as a solid box on the floor.
struct Wall {
  OrientedRect footprint;  // width = thickness (along the outward normal), height = length
  double normal_angle = 0; // radians, outward
  double height = 0;
};

ArenaShape standard_dodecagon();
// Distance from the centre to the middle of each wall (apothem), or half the smaller side.
double wall_centre_distance(const ArenaShape& shape);
std::vector<Wall> walls(const ArenaShape& shape);
// The floor inside the walls' inner faces.
ConvexPolygon inner_floor(const ArenaShape& shape);
// "d" of the feature formulas: the diameter of the arena's inner circle (2 x apothem of the
// wall centres; 2.462 m for the standard dodecagon).
double inner_circle_diameter(const ArenaShape& shape);
// Radius of the smallest centred circle holding every wall (for bounding boxes).
double outer_radius(const ArenaShape& shape);

}  // namespace sms
