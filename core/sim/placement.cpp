#include "core/sim/placement.hpp"

#include <algorithm>
#include <numeric>
#include <optional>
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

// Where the reference's mission file creates robot i + 1 (epuck(i+1)): rows of ten, 10 cm apart.
Vec2 creation_spot(int i) { return {-0.45 + 0.1 * (i % 10), 0.1 * (i / 10)}; }

// Robots first .. count - 1 in the string order of their ids: epuck1, epuck10, ..., epuck2, ...
std::vector<int> id_string_order(int first, int count) {
  std::vector<int> order(static_cast<std::size_t>(std::max(0, count - first)));
  std::iota(order.begin(), order.end(), first);
  std::sort(order.begin(), order.end(), [](int a, int b) { return std::to_string(a + 1) < std::to_string(b + 1); });
  return order;
}

[[noreturn]] void cannot_place(int robot, int count) {
  throw PlacementError("could not place robot " + std::to_string(robot) + " of " + std::to_string(count) + " after " +
                       std::to_string(kPlacementTries) + " tries: the start region is too small or too crowded for the robots");
}

// Draws tries until one fits the arena and `clear(p)`; nullopt after kPlacementTries.
class Draw {
 public:
  Draw(const Arena& arena, Rng& rng) : arena_(arena), region_(arena), rng_(rng) {
    for (const SpawnArea& s : arena.spawns) spawn_area_ += area_of(s.area);
  }
  template <typename Clear>
  std::optional<Pose> pose(Clear clear) {
    for (int attempt = 0; attempt < kPlacementTries; ++attempt) {
      const Vec2 p = arena_.spawns.empty() ? uniform_in_disc({0, 0}, kDefaultStartRadius, rng_) : uniform_in_spawns(arena_.spawns, spawn_area_, rng_);
      const double heading = 2 * kPi * rng_.uniform();
      const bool fits = arena_.mission.obstacles_after_placement ? disc_inside_arena(arena_, p, epuck::kRadius) : region_.robot_fits(p, epuck::kRadius);
      if (fits && clear(p)) return Pose{p, heading};
    }
    return std::nullopt;
  }

 private:
  const Arena& arena_;
  const StartRegion region_;
  Rng& rng_;
  double spawn_area_ = 0;
};

// The reference's placement: the robots not placed by hand wait at their creation spots and
// move one at a time in the string order of their ids; a try is refused when it meets a robot
// placed before or still waiting at its spot.
std::vector<Pose> place_from_grid(const Arena& arena, std::vector<Pose> hand_placed, int count, Rng& rng) {
  const int first = static_cast<int>(hand_placed.size());
  std::vector<Pose> at(static_cast<std::size_t>(count));
  std::copy(hand_placed.begin(), hand_placed.end(), at.begin());
  for (int i = first; i < count; ++i) at[static_cast<std::size_t>(i)] = {creation_spot(i), 0};
  Draw draw(arena, rng);
  const double min_distance = 2 * epuck::kRadius;
  for (const int robot : id_string_order(first, count)) {
    const auto pose = draw.pose([&](const Vec2& p) {
      for (int other = 0; other < count; ++other)
        if (other != robot && (at[static_cast<std::size_t>(other)].position - p).squaredNorm() < min_distance * min_distance) return false;
      return true;
    });
    if (!pose) cannot_place(robot + 1, count);
    at[static_cast<std::size_t>(robot)] = *pose;
  }
  return at;
}

}  // namespace

std::vector<Pose> place_robots(const Arena& arena, int count, Rng& rng) {
  std::vector<Pose> placed;
  placed.reserve(static_cast<std::size_t>(count));
  for (const RobotPose& hand : arena.placed_robots) {
    if (static_cast<int>(placed.size()) == count) break;
    placed.push_back({hand.position, degrees_to_radians(hand.heading_deg)});
  }
  if (arena.mission.placement == Placement::ReferenceGrid) return place_from_grid(arena, std::move(placed), count, rng);
  Draw draw(arena, rng);
  while (static_cast<int>(placed.size()) < count) {
    const auto pose = draw.pose([&](const Vec2& p) { return clear_of(placed, p); });
    if (!pose) cannot_place(static_cast<int>(placed.size()) + 1, count);
    placed.push_back(*pose);
  }
  return placed;
}

}  // namespace sms::sim
