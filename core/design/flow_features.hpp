#pragma once
// The flow part of Demonstration-Cho's features (docs/design.md, "Flows"): one feature per
// demonstrated route, a run's trips normalised to [0, 1] by the most the e-puck's top speed
// allows, and the demonstrations' rates normalised the same way.
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "core/arena/flows.hpp"

namespace sms::design {

class FlowFeatures {
 public:
  explicit FlowFeatures(const Arena& arena);

  Eigen::Index size() const { return static_cast<Eigen::Index>(routes_.size()); }
  const std::vector<FlowRoute>& routes() const { return routes_; }
  // A run's trips (exec::Outcome::trips, one per route) as features. Throws std::logic_error
  // when the run counted other routes than the arena demonstrates.
  Eigen::VectorXd of_run(const std::vector<int>& trips) const;
  // Per route, what the demonstration asks of it (the mean when it gives a route twice), or
  // nothing where it demonstrates no flow on it.
  std::vector<std::optional<double>> of_demonstration(const Demonstration& demonstration) const;

 private:
  std::vector<FlowRoute> routes_;
  std::vector<double> distances_;
  int robots_ = 0;
  double length_s_ = 0;
};

}  // namespace sms::design
