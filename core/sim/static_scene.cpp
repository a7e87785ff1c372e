#include "core/sim/static_scene.hpp"

#include <algorithm>
#include <cmath>

#include "core/arena/arena_queries.hpp"

namespace sms::sim {

namespace {

StaticBox make_box(const OrientedRect& r, double height, bool is_wall) {
  StaticBox box{r, height, is_wall};
  box.axis_x = unit_vector(r.angle);
  box.axis_y = {-box.axis_x.y(), box.axis_x.x()};
  box.half = {r.width / 2, r.height / 2};
  box.reach = box.half.norm();
  // Padded so that the cheap test against it can never reject a segment clip() would accept.
  const Vec2 pad{1e-9, 1e-9};
  const auto c = corners(r);
  box.low = c[0];
  box.high = c[0];
  for (const Vec2& corner : c) {
    box.low = box.low.cwiseMin(corner);
    box.high = box.high.cwiseMax(corner);
  }
  box.low -= pad;
  box.high += pad;
  return box;
}

// The four tests are joined by `&`: one branch, instead of four that are hard to predict.
bool bounds_overlap(const Segment& s, const StaticBox& box) {
  return (std::max(s.a.x(), s.b.x()) >= box.low.x()) & (std::min(s.a.x(), s.b.x()) <= box.high.x()) &
         (std::max(s.a.y(), s.b.y()) >= box.low.y()) & (std::min(s.a.y(), s.b.y()) <= box.high.y());
}

}  // namespace

std::optional<SegmentSpan> clip(const Segment& s, const StaticBox& box) {
  const Vec2 offset = s.a - box.footprint.center;
  const Vec2 delta = s.b - s.a;
  const double a[2] = {offset.dot(box.axis_x), offset.dot(box.axis_y)};
  const double d[2] = {delta.dot(box.axis_x), delta.dot(box.axis_y)};
  double t0 = 0, t1 = 1;
  for (int axis = 0; axis < 2; ++axis) {
    const double h = box.half[axis];
    if (d[axis] == 0) {
      if (std::abs(a[axis]) > h) return std::nullopt;
      continue;
    }
    const double inverse = 1 / d[axis];
    double ta = (-h - a[axis]) * inverse, tb = (h - a[axis]) * inverse;
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return std::nullopt;
  }
  return SegmentSpan{t0, t1};
}

StaticScene::StaticScene(const Arena& arena) {
  for (const Wall& wall : walls(arena.shape)) boxes_.push_back(make_box(wall.footprint, wall.height, true));
  for (const Obstacle& o : arena.obstacles) boxes_.push_back(make_box(footprint(o), o.height, false));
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

StaticScene::Nearby StaticScene::nearby(const Vec2& p) const {
  const Span span = near_boxes(p);
  Nearby n;
  n.scene_ = this;
  n.begin_ = span.begin;
  n.end_ = span.end;
  return n;
}

double StaticScene::Nearby::first_hit(const Segment& s) const {
  double best = 2;
  for (std::uint32_t k = begin_; k < end_; ++k) {
    const StaticBox& box = scene_->boxes_[scene_->cell_boxes_[k]];
    if (!bounds_overlap(s, box)) continue;
    if (const auto span = clip(s, box)) best = std::min(best, span->enter);
  }
  return best;
}

bool StaticScene::blocks(const Segment& s) const {
  return std::any_of(boxes_.begin(), boxes_.end(), [&](const StaticBox& box) { return bounds_overlap(s, box) && clip(s, box).has_value(); });
}

bool StaticScene::blocks_ray_3d(const Vec2& a, double height_a, const Vec2& b, double height_b) const {
  const Segment s{a, b};
  const double length = (b - a).norm();
  for (const StaticBox& box : boxes_) {
    if (!bounds_overlap(s, box)) continue;
    // A rising ray clears a box beyond the distance where it passes the box's top.
    if (height_b > height_a) {
      if (box.height <= height_a) continue;
      const double clears_at = (box.height - height_a) / (height_b - height_a) * length;
      if ((box.footprint.center - a).norm() - box.reach > clears_at) continue;
    }
    const auto span = clip(s, box);
    if (!span) continue;
    // The ray's height is linear along it, so its lowest point over the box is at an end.
    const double lowest = height_a + (height_b - height_a) * (height_b > height_a ? span->enter : span->leave);
    if (lowest < box.height) return true;
  }
  return false;
}

}  // namespace sms::sim
