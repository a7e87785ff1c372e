#pragma once
// The features Demonstration-Cho compares: the demonstrations' feature vectors under a design's
// feature map, and the margin of an iteration worked out again from the features it recorded.
#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "core/arena/arena.hpp"
#include "core/design/demo_cho_result.hpp"
#include "core/design/features.hpp"
#include "core/design/min_norm_point.hpp"

namespace sms::design {

// The demonstration's robot positions; the feature vectors of the arena's demonstrations; the
// feature map a design of this kind uses (the Hungarian kind assigns to the first demonstration).
std::vector<Vec2> positions_of(const Demonstration& demonstration);
std::vector<Eigen::VectorXd> demonstration_features(const FeatureMap& map, const Arena& arena);
FeatureMap feature_map(const Arena& arena, FeatureKind kind);
// The margin (t_i, w_i) after iteration `iteration` of a design, worked out again from the
// features its events recorded: w_i is the reward iteration i + 1's irace ran on. Throws
// std::invalid_argument for an iteration the events do not have, or features of another size.
MaxMargin margin_after(const Arena& arena, FeatureKind kind, const std::vector<DemoChoEvent>& events, std::size_t iteration);

}  // namespace sms::design
