#include "core/missions/patch_count_objectives.hpp"

#include <cmath>

#include "core/arena/arena_queries.hpp"

namespace sms::missions {

namespace {

bool strictly_inside(const Area& area, const Vec2& p) {
  if (const auto* disk = std::get_if<Disk>(&area)) return (p - disk->center).norm() < disk->diameter / 2;
  const Quad& q = std::get<Quad>(area);
  const Vec2 local = to_local(to_rect(q), p);
  return std::abs(local.x()) < q.width / 2 && std::abs(local.y()) < q.height / 2;
}

}  // namespace

int robots_inside(const Area& area, const std::vector<Vec2>& positions, bool strictly) {
  int count = 0;
  for (const Vec2& p : positions) count += (strictly ? strictly_inside(area, p) : contains(area, p)) ? 1 : 0;
  return count;
}

void PatchOccupancyOverTime::observe_tick(const std::vector<Vec2>& positions) { total_ += robots_inside(patch_, positions, strict_); }

void ShiftingOccupancy::observe_tick(const std::vector<Vec2>& positions) {
  ++ticks_;
  total_ += robots_inside(ticks_ <= half_ ? first_ : second_, positions, false);
}

ObjectiveScore PatchOccupancyAtEnd::finish(const std::vector<Vec2>& positions) {
  const int count = robots_inside(patch_, positions, false);
  const double fraction = positions.empty() ? 0.0 : static_cast<double>(count) / static_cast<double>(positions.size());
  return {static_cast<double>(count), {{"fraction", fraction}}};
}

}  // namespace sms::missions
