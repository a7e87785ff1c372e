// The best-design rule of Demonstration-Cho (demo_cho_best.hpp).
#include "core/design/demo_cho_best.hpp"

namespace sms::design {

void BestDesignRule::add(double t, double distance, bool cross_line) {
  const bool lower = lowest_t_ < 0 || (t < ts_[static_cast<std::size_t>(lowest_t_)] &&
                                       (!cross_line || t < ts_[static_cast<std::size_t>(lowest_t_)] - epsilon_));
  ts_.push_back(t);
  distances_.push_back(distance);
  if (lower) lowest_t_ = static_cast<int>(ts_.size()) - 1;
}

int BestDesignRule::best() const {
  if (!incremental_ || lowest_t_ < 0) return lowest_t_;
  std::size_t closest = static_cast<std::size_t>(lowest_t_);
  for (std::size_t k = 0; k < distances_.size(); ++k)
    if (distances_[k] < distances_[closest]) closest = k;
  return distances_[closest] < distances_[static_cast<std::size_t>(lowest_t_)] - epsilon_ ? static_cast<int>(closest) : lowest_t_;
}

}  // namespace sms::design
