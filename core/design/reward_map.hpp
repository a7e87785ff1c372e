#pragma once
// Where a learned reward wants one more robot: over a grid on the arena's
// floor, H(p) = mean over the demonstrations D and their robots k of R(D with robot k moved to
// p) - R(D), R = w . phi(positions) under the design's feature map. Positive where moving a
// demonstration's robot there raises the reward, negative where it lowers it.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/arena/arena.hpp"
#include "core/design/features.hpp"

namespace sms::design {

struct RewardMap {
  Vec2 first_cell;  // the centre of cell (0, 0), the lowest x and y
  double cell = 0.02;
  int columns = 0, rows = 0;
  std::vector<double> values;  // row after row (y rising); NaN off the floor
  double largest = 0;          // the largest |H| on the floor: 0 when w = 0
  double at(int column, int row) const { return values[static_cast<std::size_t>(row * columns + column)]; }
  Vec2 centre(int column, int row) const { return first_cell + Vec2(column * cell, row * cell); }
};

// Over the demonstrations of one position block (demo_cho_features.hpp: those without a moment,
// or those of one moment), under the block's own weights; the other blocks' and the flows' play
// no part. Throws std::invalid_argument when no demonstration places robots, for a block the
// arena does not have, a w of another size than the features, or a cell not in 0.005 .. 0.5 m.
RewardMap reward_map(const Arena& arena, FeatureKind kind, const Eigen::VectorXd& w, double cell = 0.02, std::size_t block = 0);

// The weights summed per group of features: each patch (its robots nearest first), and the
// neighbour distances (final), or the assigned distances (hungarian), per moment (its label
// prefixed, "at 120 s: patch 1 (black)", when there are several); then each demonstrated flow
// route's weight.
struct WeightGroup {
  std::string label;
  double sum = 0;
};
std::vector<WeightGroup> weight_groups(const Arena& arena, FeatureKind kind, const Eigen::VectorXd& w);
// The positions' groups alone, of their weights alone.
std::vector<WeightGroup> position_groups(const Arena& arena, FeatureKind kind, const Eigen::VectorXd& w);

}  // namespace sms::design
