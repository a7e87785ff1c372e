#include "core/arena/arena_queries.hpp"

namespace sms {

Circle to_circle(const Disk& disk) { return Circle{disk.center, disk.diameter / 2}; }

OrientedRect to_rect(const Quad& quad) {
  return OrientedRect{quad.center, quad.width, quad.height, degrees_to_radians(quad.orientation_deg)};
}

OrientedRect footprint(const Obstacle& obstacle) {
  return OrientedRect{obstacle.center, obstacle.length, obstacle.thickness, degrees_to_radians(obstacle.orientation_deg)};
}

namespace {

template <class OnDisk, class OnQuad>
auto visit_area(const Area& area, OnDisk on_disk, OnQuad on_quad) {
  if (const auto* disk = std::get_if<Disk>(&area)) return on_disk(to_circle(*disk));
  return on_quad(to_rect(std::get<Quad>(area)));
}

}  // namespace

bool contains(const Area& area, const Vec2& p) {
  return visit_area(area, [&](const Circle& c) { return contains(c, p); }, [&](const OrientedRect& r) { return contains(r, p); });
}

double distance(const Area& area, const Vec2& p) {
  return visit_area(area, [&](const Circle& c) { return distance(c, p); }, [&](const OrientedRect& r) { return distance(r, p); });
}

Vec2 closest_point(const Area& area, const Vec2& p) {
  return visit_area(
      area, [&](const Circle& c) { return closest_point(c, p); }, [&](const OrientedRect& r) { return closest_point(r, p); });
}

Vec2 center(const Area& area) {
  return visit_area(area, [](const Circle& c) { return c.center; }, [](const OrientedRect& r) { return r.center; });
}

double area_of(const Area& area) {
  return visit_area(area, [](const Circle& c) { return sms::area(c); }, [](const OrientedRect& r) { return sms::area(r); });
}

FloorColor floor_color_at(const Arena& arena, const Vec2& p) {
  for (auto it = arena.patches.rbegin(); it != arena.patches.rend(); ++it) {
    if (contains(it->area, p)) return it->color;
  }
  return FloorColor::Gray;
}

bool inside_arena(const Arena& arena, const Vec2& p) { return contains(inner_floor(arena.shape), p); }

bool disc_inside_arena(const Arena& arena, const Vec2& p, double radius) {
  const ConvexPolygon floor = inner_floor(arena.shape);
  return contains(floor, p) && distance_to_boundary(floor, p) >= radius;
}

bool blocked_by_obstacle_or_wall(const Arena& arena, const Segment& s) {
  for (const Obstacle& obstacle : arena.obstacles) {
    if (intersects(s, footprint(obstacle))) return true;
  }
  for (const Wall& wall : walls(arena.shape)) {
    if (intersects(s, wall.footprint)) return true;
  }
  return false;
}

bool floor_may_show(const Arena& arena, FloorColor color) {
  if (color == FloorColor::Gray) return true;
  for (const FloorPatch& patch : arena.patches)
    if (patch.color == color && area_of(patch.area) > 0) return true;
  return false;
}

}  // namespace sms
