#include "core/sim/robot_grid.hpp"

#include <algorithm>
#include <cmath>

namespace sms::sim {

void RobotGrid::rebuild(const std::vector<Vec2>& positions) {
  if (positions.empty()) {
    columns_ = rows_ = 0;
    cell_start_.assign(1, 0);
    members_.clear();
    return;
  }
  Vec2 low = positions[0], high = positions[0];
  for (const Vec2& p : positions) {
    low = low.cwiseMin(p);
    high = high.cwiseMax(p);
  }
  origin_ = low;
  columns_ = static_cast<int>((high.x() - low.x()) / cell_) + 1;
  rows_ = static_cast<int>((high.y() - low.y()) / cell_) + 1;
  const auto cells = static_cast<std::size_t>(columns_) * static_cast<std::size_t>(rows_);
  // Counting sort by cell keeps the indices within a cell in increasing order.
  cell_start_.assign(cells + 1, 0);
  cell_of_.resize(positions.size());
  for (std::size_t i = 0; i < positions.size(); ++i) {
    const int column = static_cast<int>((positions[i].x() - origin_.x()) / cell_);
    const int row = static_cast<int>((positions[i].y() - origin_.y()) / cell_);
    cell_of_[i] = static_cast<std::uint32_t>(row * columns_ + column);
    ++cell_start_[cell_of_[i] + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) cell_start_[c + 1] += cell_start_[c];
  members_.resize(positions.size());
  fill_.assign(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t i = 0; i < positions.size(); ++i) {
    members_[fill_[cell_of_[i]]++] = static_cast<std::uint32_t>(i);
  }
}

namespace {

// floor(x) where it matters: a negative x (a square reaching out of the grid) is clamped to
// the first cell by the caller either way, and truncation is much cheaper than std::floor
// on the baseline x86-64 instruction set.
int cell_index(double x) { return static_cast<int>(x); }

}  // namespace

void RobotGrid::near(const std::vector<Vec2>& positions, const Vec2& p, double radius, std::vector<std::uint32_t>& out) const {
  out.clear();
  if (columns_ == 0) return;
  const int c0 = std::max(0, cell_index((p.x() - radius - origin_.x()) / cell_));
  const int c1 = std::min(columns_ - 1, cell_index((p.x() + radius - origin_.x()) / cell_));
  const int r0 = std::max(0, cell_index((p.y() - radius - origin_.y()) / cell_));
  const int r1 = std::min(rows_ - 1, cell_index((p.y() + radius - origin_.y()) / cell_));
  const double r2 = radius * radius;
  for (int row = r0; row <= r1; ++row) {
    for (int column = c0; column <= c1; ++column) {
      const auto cell = static_cast<std::size_t>(row * columns_ + column);
      // Every member is stored and the count moves on for those within reach: whether one is
      // within reach is a coin toss for the branch predictor.
      std::size_t count = out.size();
      out.resize(count + (cell_start_[cell + 1] - cell_start_[cell]));
      for (std::uint32_t k = cell_start_[cell]; k < cell_start_[cell + 1]; ++k) {
        const std::uint32_t i = members_[k];
        out[count] = i;
        count += (positions[i] - p).squaredNorm() <= r2;
      }
      out.resize(count);
    }
  }
}

}  // namespace sms::sim
