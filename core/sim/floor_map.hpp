#pragma once
// The floor as the ground sensors and the objectives see it: patches flattened into circles
// and rectangles, last one on top, grey elsewhere.
#include <vector>

#include "core/arena/arena.hpp"
#include "core/geometry/circle.hpp"
#include "core/geometry/oriented_rect.hpp"

namespace sms::sim {

class FloorMap {
 public:
  explicit FloorMap(const Arena& arena);

  FloorColor color_at(const Vec2& p) const;
  double grey_level_at(const Vec2& p) const { return grey_level(color_at(p)); }

 private:
  struct Patch {
    bool is_disk = true;
    Circle disk;
    OrientedRect quad;
    FloorColor color = FloorColor::Gray;
  };
  std::vector<Patch> patches_;  // in drawing order
};

}  // namespace sms::sim
