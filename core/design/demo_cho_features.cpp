// The features Demonstration-Cho compares (demo_cho_features.hpp).
#include "core/design/demo_cho_features.hpp"

#include <stdexcept>
#include <string>

namespace sms::design {

std::vector<Vec2> positions_of(const Demonstration& d) {
  std::vector<Vec2> p;
  for (const RobotPose& r : d.robots) p.push_back(r.position);
  return p;
}

std::vector<Eigen::VectorXd> demonstration_features(const FeatureMap& map, const Arena& arena) {
  std::vector<Eigen::VectorXd> demos;
  for (const auto& d : arena.demonstrations) demos.push_back(map.features(positions_of(d)));
  return demos;
}

FeatureMap feature_map(const Arena& arena, FeatureKind kind) {
  return FeatureMap(arena, kind, arena.demonstrations.empty() ? std::vector<Vec2>{} : positions_of(arena.demonstrations[0]));
}

MaxMargin margin_after(const Arena& arena, FeatureKind kind, const std::vector<DemoChoEvent>& events, std::size_t iteration) {
  if (arena.demonstrations.empty()) throw std::invalid_argument("the arena has no demonstration");
  if (iteration >= events.size())
    throw std::invalid_argument(events.empty() ? std::string("the design has no iteration yet")
                                               : "there is no iteration " + std::to_string(iteration) + ": the design's last is " +
                                                     std::to_string(events.size() - 1));
  const Eigen::VectorXd expert = mean_features(demonstration_features(feature_map(arena, kind), arena));
  std::vector<Eigen::VectorXd> generated;
  for (std::size_t k = 0; k <= iteration; ++k) {
    const auto& f = events[k].features;
    if (f.size() != static_cast<std::size_t>(expert.size()))
      throw std::invalid_argument("iteration " + std::to_string(k) + " records " + std::to_string(f.size()) + " features where this arena's demonstrations have " +
                                  std::to_string(expert.size()) + " (another arena, feature kind, or a file of an older studio)");
    generated.push_back(Eigen::Map<const Eigen::VectorXd>(f.data(), expert.size()));
  }
  return max_margin(expert, generated);
}

}  // namespace sms::design
