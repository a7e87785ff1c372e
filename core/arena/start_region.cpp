#include "core/arena/start_region.hpp"

#include <algorithm>
#include <cmath>

#include "core/arena/arena_queries.hpp"
#include "core/arena/epuck.hpp"

namespace sms {

StartRegion::StartRegion(const Arena& arena) : arena_(arena) {
  const std::vector<Vec2> v = inner_floor(arena.shape).vertices;  // counter-clockwise
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Vec2 edge = v[(i + 1) % v.size()] - v[i];
    const double length = edge.norm();
    if (!(length > 0)) continue;
    const Vec2 normal{edge.y() / length, -edge.x() / length};
    walls_.push_back({normal, normal.dot(v[i])});
  }
}

bool StartRegion::inside_walls(const Vec2& p, double radius) const {
  if (walls_.size() < 3) return false;
  return std::all_of(walls_.begin(), walls_.end(), [&](const WallPlane& w) { return w.normal.dot(p) <= w.offset - radius; });
}

bool StartRegion::robot_fits(const Vec2& p, double radius) const {
  if (!inside_walls(p, radius)) return false;
  return std::none_of(arena_.obstacles.begin(), arena_.obstacles.end(),
                      [&](const Obstacle& o) { return distance(footprint(o), p) < radius; });
}

bool StartRegion::contains(const Vec2& p) const {
  const bool in_spawn = arena_.spawns.empty()
                            ? p.norm() <= kDefaultStartRadius
                            : std::any_of(arena_.spawns.begin(), arena_.spawns.end(),
                                          [&](const SpawnArea& s) { return sms::contains(s.area, p); });
  return in_spawn && robot_fits(p, epuck::kRadius);
}

double StartRegion::area(double cell) const {
  // Coarser cells for very large arenas, so that one call stays under a quarter of a million probes.
  const double extent = outer_radius(arena_.shape);
  if (!(extent > 0) || !std::isfinite(extent)) return 0;
  const double step = std::max(cell, 2 * extent / 500);
  const int cells = static_cast<int>(std::ceil(2 * extent / step));
  long inside = 0;
  for (int i = 0; i < cells; ++i) {
    const double x = -extent + (i + 0.5) * step;
    // With no spawn areas the region is the default disc: skip the columns outside it.
    if (arena_.spawns.empty() && std::abs(x) > kDefaultStartRadius) continue;
    for (int j = 0; j < cells; ++j) {
      if (contains(Vec2{x, -extent + (j + 0.5) * step})) ++inside;
    }
  }
  return inside * step * step;
}

int StartRegion::capacity(double cell) const {
  const double footprint = kPi * epuck::kRadius * epuck::kRadius;
  const double centres = area(cell);
  if (centres <= 0) return 0;
  const double dilated = centres + 2 * std::sqrt(kPi * centres) * epuck::kRadius + footprint;
  return static_cast<int>(0.5 * dilated / footprint);
}

}  // namespace sms
