// The features Demonstration-Cho compares (demo_cho_features.hpp).
#include "core/design/demo_cho_features.hpp"

#include <algorithm>
#include <optional>
#include <stdexcept>
#include <string>

namespace sms::design {

std::vector<Vec2> positions_of(const Demonstration& d) {
  std::vector<Vec2> p;
  for (const RobotPose& r : d.robots) p.push_back(r.position);
  return p;
}

bool demonstrates_positions(const Arena& arena) {
  return std::any_of(arena.demonstrations.begin(), arena.demonstrations.end(), [](const Demonstration& d) { return !d.robots.empty(); });
}

namespace {

// The mean of the values given, per part; parts no demonstration gives stay empty.
Eigen::VectorXd mean_of_given(const std::vector<std::optional<Eigen::VectorXd>>& parts) {
  std::vector<Eigen::VectorXd> given;
  for (const auto& p : parts)
    if (p) given.push_back(*p);
  return given.empty() ? Eigen::VectorXd() : mean_features(given);
}

}  // namespace

std::vector<Eigen::VectorXd> demonstration_features(const FeatureMap& map, const Arena& arena) {
  const bool positions = demonstrates_positions(arena);
  const FlowFeatures flows(arena);
  // Each demonstration's positions' features, and per route its flow's, where it gives them.
  std::vector<std::optional<Eigen::VectorXd>> placed;
  std::vector<std::vector<std::optional<Eigen::VectorXd>>> routes(static_cast<std::size_t>(flows.size()));
  for (const Demonstration& d : arena.demonstrations) {
    placed.push_back(positions && !d.robots.empty() ? std::optional<Eigen::VectorXd>(map.features(positions_of(d))) : std::nullopt);
    const auto asked = flows.of_demonstration(d);
    for (std::size_t k = 0; k < asked.size(); ++k)
      routes[k].push_back(asked[k] ? std::optional<Eigen::VectorXd>(Eigen::VectorXd::Constant(1, *asked[k])) : std::nullopt);
  }
  const Eigen::VectorXd placed_mean = mean_of_given(placed);
  std::vector<Eigen::VectorXd> route_means;
  for (const auto& r : routes) route_means.push_back(mean_of_given(r));
  std::vector<Eigen::VectorXd> demos;
  for (std::size_t i = 0; i < arena.demonstrations.size(); ++i) {
    std::vector<double> out;
    const Eigen::VectorXd& p = placed[i] ? *placed[i] : placed_mean;
    if (positions) out.insert(out.end(), p.data(), p.data() + p.size());
    for (std::size_t k = 0; k < routes.size(); ++k) out.push_back(routes[k][i] ? (*routes[k][i])[0] : route_means[k][0]);
    demos.push_back(Eigen::Map<Eigen::VectorXd>(out.data(), static_cast<Eigen::Index>(out.size())));
  }
  return demos;
}

FeatureMap feature_map(const Arena& arena, FeatureKind kind) {
  for (const Demonstration& d : arena.demonstrations)
    if (!d.robots.empty()) return FeatureMap(arena, kind, positions_of(d));
  return FeatureMap(arena, kind, {});
}

RunFeatures::RunFeatures(const Arena& arena, FeatureKind kind, FeatureTiming timing)
    : map_(feature_map(arena, kind)), flows_(arena), positions_(demonstrates_positions(arena)), timing_(timing) {}

Eigen::VectorXd RunFeatures::operator()(const exec::Outcome& o) const {
  const Eigen::VectorXd trips = flows_.of_run(o.trips);  // none without flows, as the run counted none
  if (!positions_) return trips;
  const Eigen::VectorXd placed = run_features(map_, timing_, o.final_positions, o.earlier_positions);
  if (trips.size() == 0) return placed;
  Eigen::VectorXd out(placed.size() + trips.size());
  out << placed, trips;
  return out;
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
