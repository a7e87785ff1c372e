#include "core/sim/static_scene.hpp"

#include <algorithm>
#include <cmath>

#include "core/arena/arena_queries.hpp"

namespace sms::sim {

StaticScene::StaticScene(const Arena& arena) {
  for (const Wall& wall : walls(arena.shape)) boxes_.push_back({wall.footprint, wall.height, true});
  for (const Obstacle& o : arena.obstacles) boxes_.push_back({footprint(o), o.height, false});
  build_grid();
}

void StaticScene::build_grid() {
  Vec2 low{0, 0}, high{0, 0};
  bool first = true;
  for (const StaticBox& box : boxes_) {
    for (const Vec2& c : corners(box.footprint)) {
      low = first ? c : low.cwiseMin(c);
      high = first ? c : high.cwiseMax(c);
      first = false;
    }
  }
  origin_ = low - Vec2{cell_, cell_};
  columns_ = static_cast<int>(std::ceil((high.x() - origin_.x()) / cell_)) + 2;
  rows_ = static_cast<int>(std::ceil((high.y() - origin_.y()) / cell_)) + 2;
  cells_.assign(static_cast<std::size_t>(columns_) * static_cast<std::size_t>(rows_), {});
  // A box belongs to every cell that has a point within kNearReach of it: the distance from
  // the cell's centre to the box, less the cell's half diagonal, is a safe lower bound.
  const double half_diagonal = cell_ * std::sqrt(0.5);
  for (int row = 0; row < rows_; ++row) {
    for (int column = 0; column < columns_; ++column) {
      const Vec2 centre = origin_ + Vec2{(column + 0.5) * cell_, (row + 0.5) * cell_};
      Span& span = cells_[static_cast<std::size_t>(row * columns_ + column)];
      span.begin = static_cast<std::uint32_t>(cell_boxes_.size());
      for (std::uint32_t i = 0; i < boxes_.size(); ++i) {
        if (distance(boxes_[i].footprint, centre) <= kNearReach + half_diagonal) cell_boxes_.push_back(i);
      }
      span.end = static_cast<std::uint32_t>(cell_boxes_.size());
    }
  }
}

StaticScene::Span StaticScene::near_boxes(const Vec2& p) const {
  const int column = static_cast<int>(std::floor((p.x() - origin_.x()) / cell_));
  const int row = static_cast<int>(std::floor((p.y() - origin_.y()) / cell_));
  if (column < 0 || row < 0 || column >= columns_ || row >= rows_) return {};
  return cells_[static_cast<std::size_t>(row * columns_ + column)];
}

double StaticScene::first_hit_near(const Segment& s) const {
  double best = 2;
  const Span span = near_boxes(s.a);
  for (std::uint32_t k = span.begin; k < span.end; ++k) {
    if (const auto t = first_hit(s, boxes_[cell_boxes_[k]].footprint)) best = std::min(best, *t);
  }
  return best;
}

bool StaticScene::blocks(const Segment& s) const {
  return std::any_of(boxes_.begin(), boxes_.end(), [&](const StaticBox& box) { return clip(s, box.footprint).has_value(); });
}

bool StaticScene::blocks_ray_3d(const Vec2& a, double height_a, const Vec2& b, double height_b) const {
  const Segment s{a, b};
  for (const StaticBox& box : boxes_) {
    const auto span = clip(s, box.footprint);
    if (!span) continue;
    // The ray's height is linear along it, so its lowest point over the box is at an end.
    const double lowest = height_a + (height_b - height_a) * (height_b > height_a ? span->enter : span->leave);
    if (lowest < box.height) return true;
  }
  return false;
}

}  // namespace sms::sim
