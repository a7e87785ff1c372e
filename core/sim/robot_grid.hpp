#pragma once
// A uniform grid over robot positions, rebuilt every tick, so that sensing looks only at the
// robots near each one instead of at all pairs.
#include <cstdint>
#include <vector>

#include "core/geometry/vec2.hpp"

namespace sms::sim {

class RobotGrid {
 public:
  explicit RobotGrid(double cell_size) : cell_(cell_size) {}

  void rebuild(const std::vector<Vec2>& positions);
  // Indices of the robots whose centre lies within `radius` of p, into `out` (cleared
  // first). The order depends only on the positions, so every use is deterministic.
  void near(const std::vector<Vec2>& positions, const Vec2& p, double radius, std::vector<std::uint32_t>& out) const;
  // Every robot, in the order near() lists them: near(p, r) is this list filtered to the robots
  // within r of p. For radii that cover most of the swarm, filtering this is cheaper.
  const std::vector<std::uint32_t>& in_cell_order() const { return members_; }

 private:
  double cell_;
  Vec2 origin_{0, 0};
  int columns_ = 0, rows_ = 0;
  std::vector<std::uint32_t> cell_start_;  // columns_*rows_ + 1 offsets into members_
  std::vector<std::uint32_t> members_;  // robot indices by cell, increasing within a cell
  std::vector<std::uint32_t> cell_of_, fill_;  // rebuild's scratch, kept to spare allocations
};

}  // namespace sms::sim
