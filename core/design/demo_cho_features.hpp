#pragma once
// The features Demonstration-Cho compares: the demonstrations' feature vectors under a design's
// feature map, and the margin of an iteration worked out again from the features it recorded.
#include <cstddef>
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
// The feature vectors of the arena's demonstrations. A demonstration that says nothing of a part
// (a flow-only one of the positions, one without a route's flow of that route) takes that part
// from the demonstrations that do say it, so that their mean is each part's own mean.
std::vector<Eigen::VectorXd> demonstration_features(const FeatureMap& map, const Arena& arena);
// The feature map a design of this kind uses (the Hungarian kind assigns to the first
// demonstration that places robots).
FeatureMap feature_map(const Arena& arena, FeatureKind kind);

// A run's feature vector, laid out as demonstration_features': its positions' under `timing`
// (when the demonstrations place robots), then its trips on each demonstrated route.
class RunFeatures {
 public:
  RunFeatures(const Arena& arena, FeatureKind kind, FeatureTiming timing);
  Eigen::VectorXd operator()(const exec::Outcome& outcome) const;
  const FeatureMap& map() const { return map_; }

 private:
  FeatureMap map_;
  FlowFeatures flows_;
  bool positions_;
  FeatureTiming timing_;
};
// The margin (t_i, w_i) after iteration `iteration` of a design, worked out again from the
// features its events recorded: w_i is the reward iteration i + 1's irace ran on. Throws
// std::invalid_argument for an iteration the events do not have, or features of another size.
MaxMargin margin_after(const Arena& arena, FeatureKind kind, const std::vector<DemoChoEvent>& events, std::size_t iteration);

}  // namespace sms::design
