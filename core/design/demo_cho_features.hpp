#pragma once
// The features Demonstration-Cho compares: the demonstrations' feature vectors under a design's
// feature map, and the margin of an iteration worked out again from the features it recorded.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/arena/arena.hpp"
#include "core/design/demo_cho_result.hpp"
#include "core/design/features.hpp"
#include "core/design/flow_features.hpp"
#include "core/exec/experiment.hpp"
#include "core/design/min_norm_point.hpp"

namespace sms::design {

// The demonstration's robot positions.
std::vector<Vec2> positions_of(const Demonstration& demonstration);
// Whether any demonstration places robots: the features then start with the positions' (the
// feature map's), and end with one per demonstrated flow route (FlowFeatures) when there are flows.
bool demonstrates_positions(const Arena& arena);

// The demonstrations' configurations grouped by when they should hold (docs/design.md,
// "Demonstrations at moments"): those without a moment first (held as the design's
// FeatureTiming says), then one block per demonstrated moment, earliest first. The features of
// the blocks sit side by side; demonstrations of one block are alternatives.
struct PositionBlock {
  std::optional<Moment> moment;             // none: the block of the demonstrations without one
  std::vector<std::size_t> demonstrations;  // indices of the arena's demonstrations, each placing robots
};
std::vector<PositionBlock> position_blocks(const Arena& arena);
// "" for the block without a moment, else describe_moment's "at 120 s" or "0 - 60 s".
std::string block_label(const PositionBlock& block);

// The feature vectors of the arena's demonstrations. A demonstration that says nothing of a part
// (a flow-only one of the positions, one of another moment of this moment's, one without a
// route's flow of that route) takes that part from the demonstrations that do say it, so that
// their mean is each part's own mean.
std::vector<Eigen::VectorXd> demonstration_features(const Arena& arena, FeatureKind kind);
// The feature map of a block (the Hungarian kind assigns to its first demonstration).
FeatureMap block_feature_map(const Arena& arena, FeatureKind kind, const PositionBlock& block);
// The first block's feature map (an arena without demonstrations that place robots: a map
// without a reference).
FeatureMap feature_map(const Arena& arena, FeatureKind kind);

// A run's feature vector, laid out as demonstration_features': per block its positions' (those
// without a moment under `timing`, a moment's at its ticks, a window's the mean over them), then
// its trips on each demonstrated route.
class RunFeatures {
 public:
  RunFeatures(const Arena& arena, FeatureKind kind, FeatureTiming timing);
  Eigen::VectorXd operator()(const exec::Outcome& outcome) const;

 private:
  Eigen::VectorXd at_ticks(const FeatureMap& map, const std::vector<std::size_t>& ticks, const exec::Outcome& outcome) const;

  std::vector<FeatureMap> maps_;                     // per block
  std::vector<std::vector<std::size_t>> ticks_;      // per block: indices of its ticks among the run's moment ticks (none: untimed)
  std::size_t moment_ticks_;                         // the run's moment ticks
  FlowFeatures flows_;
  FeatureTiming timing_;
};
// The margin (t_i, w_i) after iteration `iteration` of a design, worked out again from the
// features its events recorded: w_i is the reward iteration i + 1's irace ran on. Throws
// std::invalid_argument for an iteration the events do not have, or features of another size.
MaxMargin margin_after(const Arena& arena, FeatureKind kind, const std::vector<DemoChoEvent>& events, std::size_t iteration);

}  // namespace sms::design
