#include "core/sim/floor_map.hpp"

#include "core/arena/arena_queries.hpp"

namespace sms::sim {

FloorMap::FloorMap(const Arena& arena) {
  for (const FloorPatch& patch : arena.patches) {
    Patch p;
    p.color = patch.color;
    if (const auto* disk = std::get_if<Disk>(&patch.area)) {
      p.disk = to_circle(*disk);
    } else {
      p.is_disk = false;
      p.quad = to_rect(std::get<Quad>(patch.area));
    }
    patches_.push_back(p);
  }
}

FloorColor FloorMap::color_at(const Vec2& p) const {
  for (auto it = patches_.rbegin(); it != patches_.rend(); ++it) {
    if (it->is_disk ? contains(it->disk, p) : contains(it->quad, p)) return it->color;
  }
  return FloorColor::Gray;
}

}  // namespace sms::sim
