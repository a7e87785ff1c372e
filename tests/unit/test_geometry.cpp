#include <doctest/doctest.h>

#include "core/arena/arena_queries.hpp"
#include "core/arena/arena_shape.hpp"
#include "core/geometry/circle.hpp"
#include "core/geometry/convex_polygon.hpp"
#include "core/geometry/oriented_rect.hpp"
#include "core/geometry/segment.hpp"

using namespace sms;
using doctest::Approx;

TEST_CASE("circle: inside, distance and closest point") {
  const Circle c{{1, 1}, 0.5};
  CHECK(contains(c, {1.2, 1.2}));
  CHECK_FALSE(contains(c, {1.6, 1}));
  CHECK(distance(c, {1.2, 1}) == 0);
  CHECK(distance(c, {2, 1}) == Approx(0.5));
  CHECK(closest_point(c, {3, 1}).x() == Approx(1.5));
  CHECK(area(c) == Approx(kPi * 0.25));
}

TEST_CASE("oriented rectangle: rotation is honoured") {
  const OrientedRect r{{0, 0}, 1.0, 0.2, degrees_to_radians(90)};  // now 0.2 wide along x, 1 tall
  CHECK(contains(r, {0.05, 0.45}));
  CHECK_FALSE(contains(r, {0.45, 0.05}));
  CHECK(distance(r, {0.3, 0}) == Approx(0.2));
  CHECK(distance(r, {0, 0.7}) == Approx(0.2));
  const auto c = corners(r);
  CHECK(std::abs(c[0].x()) == Approx(0.1));
  CHECK(std::abs(c[0].y()) == Approx(0.5));
}

TEST_CASE("segments: crossing, touching, collinear and apart") {
  CHECK(intersects(Segment{{0, 0}, {1, 1}}, Segment{{0, 1}, {1, 0}}));
  CHECK(intersects(Segment{{0, 0}, {1, 0}}, Segment{{1, 0}, {2, 5}}));  // shared end point
  CHECK(intersects(Segment{{0, 0}, {2, 0}}, Segment{{1, 0}, {3, 0}}));  // collinear overlap
  CHECK_FALSE(intersects(Segment{{0, 0}, {1, 0}}, Segment{{2, 0}, {3, 0}}));
  CHECK_FALSE(intersects(Segment{{0, 0}, {1, 0}}, Segment{{0, 1}, {1, 1}}));
  CHECK(distance(Segment{{0, 0}, {2, 0}}, {1, 1}) == Approx(1));
  CHECK(distance(Segment{{0, 0}, {2, 0}}, {3, 0}) == Approx(1));
}

TEST_CASE("segment against a filled rectangle") {
  const OrientedRect r{{1, 0}, 0.2, 0.2, 0};
  const auto hit = first_hit(Segment{{0, 0}, {2, 0}}, r);
  REQUIRE(hit);
  CHECK(*hit == Approx(0.45));
  CHECK(*first_hit(Segment{{1, 0}, {3, 0}}, r) == 0);  // starts inside
  CHECK_FALSE(intersects(Segment{{0, 0.5}, {2, 0.5}}, r));
  CHECK_FALSE(intersects(Segment{{0, 0}, {0.85, 0}}, r));
  const OrientedRect tilted{{0, 0}, 1.0, 0.01, degrees_to_radians(45)};
  CHECK(intersects(Segment{{-0.5, 0.3}, {0.5, -0.3}}, tilted));
}

TEST_CASE("regular polygon: the standard dodecagon") {
  const ArenaShape shape = standard_dodecagon();
  CHECK(wall_centre_distance(shape) == Approx(1.2316).epsilon(1e-4));
  CHECK(inner_circle_diameter(shape) == Approx(2.463).epsilon(1e-3));
  const ConvexPolygon floor = inner_floor(shape);
  REQUIRE(floor.vertices.size() == 12);
  CHECK(area(floor) == Approx(4.86).epsilon(0.01));  // 4.88 m^2 to the wall centres, less the walls' inner half
  CHECK(contains(floor, {0, 0}));
  CHECK(contains(floor, {1.2, 0}));
  CHECK_FALSE(contains(floor, {1.23, 0}));
  CHECK(distance_to_boundary(floor, {0, 0}) == Approx(1.2266).epsilon(1e-3));
}

TEST_CASE("the dodecagon's walls sit at the reference positions") {
  // (x, y, yaw) of the reference experiment files, to the millimetre.
  const double reference[12][2] = {{-1.231, 0},     {1.231, 0},      {0, 1.231},      {0, -1.231},
                                   {-0.615, -1.066}, {-1.066, -0.615}, {0.615, 1.066},  {1.066, 0.615},
                                   {-0.615, 1.066}, {-1.066, 0.615}, {0.615, -1.066}, {1.066, -0.615}};
  const auto list = walls(standard_dodecagon());
  REQUIRE(list.size() == 12);
  for (const auto& ref : reference) {
    int matches = 0;
    for (const Wall& w : list) {
      if ((w.footprint.center - Vec2{ref[0], ref[1]}).norm() < 0.0015) ++matches;
    }
    CHECK_MESSAGE(matches == 1, "wall at " << ref[0] << ", " << ref[1]);
  }
  for (const Wall& w : list) {
    CHECK(w.footprint.height == Approx(0.66));
    CHECK(w.footprint.width == Approx(0.01));
  }
}

TEST_CASE("rectangle arena") {
  ArenaShape shape;
  shape.kind = ShapeKind::Rectangle;
  shape.width = 3;
  shape.height = 2;
  CHECK(inner_circle_diameter(shape) == Approx(2));
  const ConvexPolygon floor = inner_floor(shape);
  CHECK(area(floor) == Approx(2.99 * 1.99));
  CHECK(contains(floor, {1.4, 0.9}));
  CHECK_FALSE(contains(floor, {1.4, 1.0}));
  CHECK(walls(shape).size() == 4);
}

TEST_CASE("arena queries: floor colour, inside, occlusion") {
  Arena arena;
  add_patch(arena, FloorPatch{0, Disk{{0, 0.6}, 0.6}, FloorColor::Black});
  add_patch(arena, FloorPatch{0, Quad{{0, 0.6}, 0.2, 0.2, 45}, FloorColor::White});
  CHECK(floor_color_at(arena, {0, 0}) == FloorColor::Gray);
  CHECK(floor_color_at(arena, {0.2, 0.6}) == FloorColor::Black);
  CHECK(floor_color_at(arena, {0, 0.6}) == FloorColor::White);  // the later patch is on top
  CHECK(floor_color_at(arena, {0.0, 0.73}) == FloorColor::White);  // the quad is turned 45 degrees
  CHECK(inside_arena(arena, {0, 1.2}));
  CHECK_FALSE(inside_arena(arena, {0, 1.3}));
  CHECK(disc_inside_arena(arena, {0, 1.19}, 0.035));
  CHECK_FALSE(disc_inside_arena(arena, {0, 1.2}, 0.035));

  const Area quad = Quad{{1, 0}, 0.4, 0.2, 0};
  CHECK(distance(quad, {0, 0}) == Approx(0.8));
  CHECK(closest_point(quad, {0, 0}).x() == Approx(0.8));
  CHECK(area_of(quad) == Approx(0.08));

  add_obstacle(arena, Obstacle{0, {0, 0}, 0.5, 90, 0.01, 0.08});
  CHECK(blocked_by_obstacle_or_wall(arena, Segment{{-0.3, 0}, {0.3, 0}}));
  CHECK_FALSE(blocked_by_obstacle_or_wall(arena, Segment{{-0.3, 0.3}, {0.3, 0.3}}));
  CHECK(blocked_by_obstacle_or_wall(arena, Segment{{1.0, 0}, {1.5, 0}}));  // crosses the wall
}
