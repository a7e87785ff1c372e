#pragma once
// The arena's fixed bodies (outer walls and obstacles) as boxes with a height, with a coarse
// grid so that a robot's short proximity rays only look at the boxes near it.
#include <cstdint>
#include <vector>

#include "core/arena/arena.hpp"
#include "core/geometry/segment.hpp"

namespace sms::sim {

struct StaticBox {
  OrientedRect footprint;
  double height = 0;
  bool is_wall = false;  // an outer wall rather than an obstacle
};

class StaticScene {
 public:
  explicit StaticScene(const Arena& arena);

  const std::vector<StaticBox>& boxes() const { return boxes_; }

  // Fraction along the segment of its first hit with a box, or a value > 1 for no hit.
  // Only boxes within `reach` of the segment's start are considered (reach <= kNearReach).
  double first_hit_near(const Segment& s) const;
  // True when some box cuts the segment (long segments: all boxes are tested).
  bool blocks(const Segment& s) const;
  // True when a box stands in the way of a 3-D ray from (a, height_a) to (b, height_b).
  bool blocks_ray_3d(const Vec2& a, double height_a, const Vec2& b, double height_b) const;
  // True when no box lies within kNearReach of p (most of the floor): proximity rays see none.
  bool clear_near(const Vec2& p) const { return near_boxes(p).empty(); }

  static constexpr double kNearReach = 0.09;

 private:
  struct Span {
    std::uint32_t begin = 0, end = 0;
    bool empty() const { return begin == end; }
  };
  Span near_boxes(const Vec2& p) const;
  void build_grid();

  std::vector<StaticBox> boxes_;
  Vec2 origin_{0, 0};
  double cell_ = 0.1;
  int columns_ = 0, rows_ = 0;
  std::vector<Span> cells_;
  std::vector<std::uint32_t> cell_boxes_;
};

}  // namespace sms::sim
