#include "core/design/flow_features.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace sms::design {

FlowFeatures::FlowFeatures(const Arena& arena)
    : routes_(demonstrated_routes(arena)), robots_(arena.mission.robots), length_s_(arena.mission.length_s) {
  for (const FlowRoute& r : routes_) distances_.push_back(region_distance(arena, r.from, r.to));
}

Eigen::VectorXd FlowFeatures::of_run(const std::vector<int>& trips) const {
  if (trips.size() != routes_.size())
    throw std::logic_error("the run counted trips on " + std::to_string(trips.size()) + " routes where the demonstrations have " +
                           std::to_string(routes_.size()));
  Eigen::VectorXd out(size());
  for (std::size_t k = 0; k < routes_.size(); ++k)
    out[static_cast<Eigen::Index>(k)] = flow_feature(trips[k], robots_, distances_[k], length_s_);
  return out;
}

std::vector<std::optional<double>> FlowFeatures::of_demonstration(const Demonstration& demonstration) const {
  std::vector<std::optional<double>> out(routes_.size());
  for (std::size_t k = 0; k < routes_.size(); ++k) {
    double sum = 0;
    int count = 0;
    for (const Flow& f : demonstration.flows)
      if (FlowRoute{f.from, f.to} == routes_[k]) sum += demonstrated_flow_feature(f.rate_per_minute, distances_[k]), ++count;
    if (count > 0) out[k] = sum / count;
  }
  return out;
}

}  // namespace sms::design
