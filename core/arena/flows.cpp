#include "core/arena/flows.hpp"

#include <algorithm>
#include <limits>

#include "core/arena/arena_queries.hpp"
#include "core/arena/epuck.hpp"
#include "core/arena/epuck_model.hpp"

namespace sms {

namespace {

template <typename Element>
std::optional<std::size_t> position_of(const std::vector<Element>& elements, ElementId id) {
  for (std::size_t k = 0; k < elements.size(); ++k)
    if (elements[k].id == id) return k;
  return std::nullopt;
}

// Two convex areas: a disc is its centre's distance less its radius; two quads are apart by the
// nearest corner of either to the other (a vertex attains the distance between convex
// polygons), or touch when either's centre is in the other.
double area_distance(const Area& a, const Area& b) {
  if (const auto* disk = std::get_if<Disk>(&a)) return std::max(0.0, distance(b, disk->center) - disk->diameter / 2);
  if (const auto* disk = std::get_if<Disk>(&b)) return std::max(0.0, distance(a, disk->center) - disk->diameter / 2);
  if (contains(a, center(b)) || contains(b, center(a))) return 0;
  double best = std::numeric_limits<double>::infinity();
  for (const Vec2& c : corners(to_rect(std::get<Quad>(a)))) best = std::min(best, distance(b, c));
  for (const Vec2& c : corners(to_rect(std::get<Quad>(b)))) best = std::min(best, distance(a, c));
  return best;
}

}  // namespace

std::vector<Area> region_areas(const Arena& arena, const FlowRegion& region) {
  std::vector<Area> out;
  switch (region.kind) {
    case FlowRegion::Kind::Patch:
      if (const auto k = position_of(arena.patches, region.element)) out.push_back(arena.patches[*k].area);
      break;
    case FlowRegion::Kind::Spawn:
      if (const auto k = position_of(arena.spawns, region.element)) out.push_back(arena.spawns[*k].area);
      break;
    case FlowRegion::Kind::Color:
      for (const FloorPatch& p : arena.patches)
        if (p.color == region.color) out.push_back(p.area);
      break;
  }
  return out;
}

std::optional<FlowRegion> region_at(const Arena& arena, const Vec2& p, bool by_colour) {
  for (auto s = arena.spawns.rbegin(); s != arena.spawns.rend(); ++s)
    if (contains(s->area, p)) return FlowRegion{FlowRegion::Kind::Spawn, s->id};
  for (auto patch = arena.patches.rbegin(); patch != arena.patches.rend(); ++patch)
    if (contains(patch->area, p))
      return by_colour ? FlowRegion{FlowRegion::Kind::Color, 0, patch->color} : FlowRegion{FlowRegion::Kind::Patch, patch->id};
  return std::nullopt;
}

std::vector<Segment> flow_segments(const Arena& arena, const Flow& flow) {
  const std::vector<Area> from = region_areas(arena, flow.from), to = region_areas(arena, flow.to);
  std::vector<Segment> out;
  for (const Area& a : from) {
    const Area* nearest = nullptr;
    double best = std::numeric_limits<double>::infinity();
    for (const Area& b : to)
      if (const double d = (center(b) - center(a)).norm(); d < best) best = d, nearest = &b;
    if (!nearest) continue;
    Vec2 p = closest_point(a, center(*nearest));
    Vec2 q = closest_point(*nearest, p);
    // Touching or overlapping areas: centre to centre instead, so the arrow still shows the way.
    if ((q - p).norm() < 0.05) p = center(a), q = center(*nearest);
    out.push_back({p, q});
  }
  return out;
}

std::string describe_region(const Arena& arena, const FlowRegion& region) {
  switch (region.kind) {
    case FlowRegion::Kind::Patch:
      if (const auto k = position_of(arena.patches, region.element)) return "patch " + std::to_string(*k + 1);
      return "patch (id " + std::to_string(region.element) + ", not in the arena)";
    case FlowRegion::Kind::Spawn:
      if (const auto k = position_of(arena.spawns, region.element)) return "spawn area " + std::to_string(*k + 1);
      return "spawn area (id " + std::to_string(region.element) + ", not in the arena)";
    case FlowRegion::Kind::Color: return "the " + std::string(to_string(region.color)) + " patches";
  }
  return "";
}

bool in_region(const std::vector<Area>& areas, const Vec2& p) {
  return std::any_of(areas.begin(), areas.end(), [&](const Area& a) { return contains(a, p); });
}

std::vector<FlowRoute> demonstrated_routes(const Arena& arena) {
  std::vector<FlowRoute> routes;
  for (const Demonstration& d : arena.demonstrations)
    for (const Flow& f : d.flows)
      if (std::find(routes.begin(), routes.end(), FlowRoute{f.from, f.to}) == routes.end()) routes.push_back({f.from, f.to});
  return routes;
}

double region_distance(const Arena& arena, const FlowRegion& a, const FlowRegion& b) {
  double best = std::numeric_limits<double>::infinity();
  for (const Area& x : region_areas(arena, a))
    for (const Area& y : region_areas(arena, b)) best = std::min(best, area_distance(x, y));
  return best;
}

double max_trips_per_robot(double distance, double length_s) {
  return length_s * epuck_model::kMaxWheelSpeed / (2 * std::max(distance, 2 * epuck::kRadius));
}

double max_rate_per_minute(double distance) { return max_trips_per_robot(distance, 60.0); }

double flow_feature(double trips, int robots, double distance, double length_s) {
  const double most = robots * max_trips_per_robot(distance, length_s);
  return most > 0 ? std::min(1.0, trips / most) : 0.0;
}

double demonstrated_flow_feature(const std::optional<double>& rate_per_minute, double distance) {
  return rate_per_minute ? std::min(1.0, *rate_per_minute / max_rate_per_minute(distance)) : 1.0;
}

}  // namespace sms
