#include "core/design/reward_map.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/arena/arena_queries.hpp"
#include "core/arena/arena_shape.hpp"
#include "core/design/demo_cho_features.hpp"
#include "core/design/demonstration_cho.hpp"

namespace sms::design {

namespace {

// The mean reward change of moving each demonstration robot in turn to p.
double one_more_robot(const FeatureMap& map, const Eigen::VectorXd& w, const std::vector<FeatureMap::Prepared>& demos,
                      const std::vector<double>& rewards, const Vec2& p) {
  double sum = 0;
  std::size_t moves = 0;
  for (std::size_t d = 0; d < demos.size(); ++d)
    for (std::size_t k = 0; k < demos[d].positions.size(); ++k, ++moves) sum += w.dot(map.features_moved(demos[d], k, p)) - rewards[d];
  return moves ? sum / static_cast<double>(moves) : 0;
}

}  // namespace

RewardMap reward_map(const Arena& arena, FeatureKind kind, const Eigen::VectorXd& w_all, double cell, std::size_t block) {
  if (!demonstrates_positions(arena))
    throw std::invalid_argument(arena.demonstrations.empty() ? "the arena has no demonstration: the map moves their robots"
                                                             : "the demonstrations place no robot (they demonstrate flows): the map moves their robots");
  if (!(cell >= 0.005 && cell <= 0.5)) throw std::invalid_argument("the map's cells must be 0.005 .. 0.5 m wide");
  const std::vector<PositionBlock> blocks = position_blocks(arena);
  if (block >= blocks.size()) throw std::invalid_argument("the demonstrations have " + std::to_string(blocks.size()) + " moment(s); there is no moment " + std::to_string(block + 1));
  // The blocks' weights come first, of equal size each; those of the flows follow (weight_groups names them).
  const Eigen::Index flows = FlowFeatures(arena).size();
  const auto count = static_cast<Eigen::Index>(blocks.size());
  if (w_all.size() < flows || (w_all.size() - flows) % count != 0)
    throw std::invalid_argument("the reward's " + std::to_string(w_all.size()) + " weights do not split into this arena's " + std::to_string(count) +
                                " moment(s) and " + std::to_string(flows) + " flow route(s)");
  const Eigen::Index size = (w_all.size() - flows) / count;
  const Eigen::VectorXd w = w_all.segment(static_cast<Eigen::Index>(block) * size, size);
  const FeatureMap map = block_feature_map(arena, kind, blocks[block]);
  std::vector<FeatureMap::Prepared> demos;
  std::vector<double> rewards;
  for (const std::size_t i : blocks[block].demonstrations) {
    demos.push_back(map.prepare(positions_of(arena.demonstrations[i])));
    const Eigen::VectorXd phi = map.features(demos.back().positions);
    if (phi.size() != w.size())
      throw std::invalid_argument("the reward has " + std::to_string(w.size()) + " weights and the features " + std::to_string(phi.size()) +
                                  " (another arena or feature kind)");
    rewards.push_back(w.dot(phi));
  }
  RewardMap out;
  out.cell = cell;
  const double radius = outer_radius(arena.shape);
  out.columns = out.rows = static_cast<int>(std::ceil(2 * radius / cell));
  const double half = out.columns * cell / 2;
  out.first_cell = Vec2(-half + cell / 2, -half + cell / 2);
  out.values.assign(static_cast<std::size_t>(out.columns * out.rows), std::numeric_limits<double>::quiet_NaN());
  for (int row = 0; row < out.rows; ++row)
    for (int column = 0; column < out.columns; ++column) {
      const Vec2 p = out.centre(column, row);
      if (!inside_arena(arena, p)) continue;
      const double h = one_more_robot(map, w, demos, rewards, p);
      out.values[static_cast<std::size_t>(row * out.columns + column)] = h;
      out.largest = std::max(out.largest, std::abs(h));
    }
  return out;
}

std::vector<WeightGroup> weight_groups(const Arena& arena, FeatureKind kind, const Eigen::VectorXd& w_all) {
  const FlowFeatures flows(arena);
  if (w_all.size() < flows.size())
    throw std::invalid_argument("the reward's " + std::to_string(w_all.size()) + " weights are fewer than the arena's flow routes");
  const Eigen::VectorXd w = w_all.head(w_all.size() - flows.size());
  std::vector<WeightGroup> groups;
  const std::vector<PositionBlock> blocks = position_blocks(arena);
  if (!blocks.empty()) {
    const auto count = static_cast<Eigen::Index>(blocks.size());
    if (w.size() % count != 0)
      throw std::invalid_argument("the reward's " + std::to_string(w.size()) + " weights of positions do not split into this arena's " +
                                  std::to_string(count) + " moments");
    const Eigen::Index size = w.size() / count;
    for (std::size_t b = 0; b < blocks.size(); ++b) {
      const std::string prefix = blocks.size() > 1 ? (blocks[b].moment ? block_label(blocks[b]) : std::string("held as the mission says")) + ": " : "";
      for (WeightGroup g : position_groups(arena, kind, w.segment(static_cast<Eigen::Index>(b) * size, size))) {
        g.label = prefix + g.label;
        groups.push_back(std::move(g));
      }
    }
  }
  for (std::size_t k = 0; k < flows.routes().size(); ++k) {
    const FlowRoute& r = flows.routes()[k];
    groups.push_back({"flow from " + describe_region(arena, r.from) + " to " + describe_region(arena, r.to), w_all[w.size() + static_cast<Eigen::Index>(k)]});
  }
  return groups;
}

std::vector<WeightGroup> position_groups(const Arena& arena, FeatureKind kind, const Eigen::VectorXd& w) {
  std::vector<WeightGroup> groups;
  const auto sum = [&](Eigen::Index from, Eigen::Index count) { return w.segment(from, count).sum(); };
  if (kind == FeatureKind::Hungarian) return {{"assigned distances", w.sum()}};
  const auto patches = static_cast<Eigen::Index>(arena.patches.size());
  const bool neighbours = kind == FeatureKind::PatchesObstaclesNeighbours;
  const Eigen::Index groups_count = patches + (neighbours ? 1 : 0);
  if (groups_count == 0 || w.size() % groups_count != 0)
    throw std::invalid_argument("the reward's " + std::to_string(w.size()) + " weights do not split into this arena's feature groups");
  const Eigen::Index n = w.size() / groups_count;
  const auto patch_name = [&](Eigen::Index k) {
    return "patch " + std::to_string(k + 1) + " (" + std::string(to_string(arena.patches[static_cast<std::size_t>(k)].color)) + ")";
  };
  for (Eigen::Index k = 0; k < patches; ++k) groups.push_back({patch_name(k), sum(k * n, n)});
  if (neighbours) groups.push_back({"neighbours", sum((groups_count - 1) * n, n)});
  return groups;
}

}  // namespace sms::design
