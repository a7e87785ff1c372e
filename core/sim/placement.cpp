#include "core/sim/placement.hpp"

#include <string>

#include "core/arena/arena_queries.hpp"
#include "core/arena/epuck.hpp"
#include "core/arena/start_region.hpp"
#include "core/geometry/circle.hpp"

namespace sms::sim {

namespace {

Vec2 uniform_in_disc(const Vec2& centre, double radius, Rng& rng) {
  const double r = radius * std::sqrt(rng.uniform());
  const double a = 2 * kPi * rng.uniform();
  return centre + r * Vec2{std::cos(a), std::sin(a)};
}

Vec2 uniform_in(const Area& area, Rng& rng) {
  if (const auto* disk = std::get_if<Disk>(&area)) return uniform_in_disc(disk->center, disk->diameter / 2, rng);
  const Quad& q = std::get<Quad>(area);
  const Vec2 local{rng.uniform(-q.width / 2, q.width / 2), rng.uniform(-q.height / 2, q.height / 2)};
  return q.center + rotated(local, degrees_to_radians(q.orientation_deg));
}

// A point uniform over the union of the spawn areas: pick an area by its share of the summed
// areas, then keep the point with probability 1/(areas covering it), which removes the bias
// of overlaps.
Vec2 uniform_in_spawns(const std::vector<SpawnArea>& spawns, double total_area, Rng& rng) {
  for (;;) {
    double pick = rng.uniform() * total_area;
    std::size_t index = 0;
    while (index + 1 < spawns.size() && pick >= area_of(spawns[index].area)) pick -= area_of(spawns[index++].area);
    const Vec2 p = uniform_in(spawns[index].area, rng);
    int covering = 0;
    for (const SpawnArea& s : spawns) covering += contains(s.area, p) ? 1 : 0;
    if (covering <= 1 || rng.uniform() * covering < 1) return p;
  }
}

bool clear_of(const std::vector<Pose>& placed, const Vec2& p) {
  const double min_distance = 2 * epuck::kRadius;
  for (const Pose& other : placed) {
    if ((other.position - p).squaredNorm() < min_distance * min_distance) return false;
  }
  return true;
}

}  // namespace

std::vector<Pose> place_robots(const Arena& arena, int count, Rng& rng) {
  std::vector<Pose> placed;
  placed.reserve(static_cast<std::size_t>(count));
  for (const RobotPose& hand : arena.placed_robots) {
    if (static_cast<int>(placed.size()) == count) break;
    placed.push_back({hand.position, degrees_to_radians(hand.heading_deg)});
  }
  const StartRegion region(arena);
  double spawn_area = 0;
  for (const SpawnArea& s : arena.spawns) spawn_area += area_of(s.area);
  while (static_cast<int>(placed.size()) < count) {
    bool done = false;
    for (int attempt = 0; attempt < kPlacementTries && !done; ++attempt) {
      const Vec2 p = arena.spawns.empty() ? uniform_in_disc({0, 0}, kDefaultStartRadius, rng)
                                          : uniform_in_spawns(arena.spawns, spawn_area, rng);
      const double heading = 2 * kPi * rng.uniform();
      const bool fits = arena.mission.obstacles_after_placement ? disc_inside_arena(arena, p, epuck::kRadius)
                                                                 : region.robot_fits(p, epuck::kRadius);
      if (!fits || !clear_of(placed, p)) continue;
      placed.push_back({p, heading});
      done = true;
    }
    if (!done) {
      throw PlacementError("could not place robot " + std::to_string(placed.size() + 1) + " of " + std::to_string(count) +
                           " after " + std::to_string(kPlacementTries) +
                           " tries: the start region is too small or too crowded for the robots");
    }
  }
  return placed;
}

}  // namespace sms::sim
