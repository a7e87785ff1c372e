#pragma once
// Which of a Demonstration-Cho design's PFSMs it returns (docs/design.md, "The best design").
// The thesis's loop returns the lowest-t design. The incremental protocol returns the design
// whose own features are closest to the demonstrations' when it is closer than the lowest-t one
// by more than epsilon, the demonstrations' own uncertainty, and the lowest-t one otherwise.
#include <vector>

namespace sms::design {

class BestDesignRule {
 public:
  BestDesignRule(bool incremental, double epsilon) : incremental_(incremental), epsilon_(epsilon) {}

  // Design i (they come in order, from 0) with its t and its own distance ||mu_E - mu_i||.
  // `cross_line`: it belongs to a new line of the search, which lowers an earlier line's t
  // only by more than epsilon (docs/design.md, "Restarts").
  void add(double t, double distance, bool cross_line);

  int lowest_t() const { return lowest_t_; }  // -1 before the first design
  int best() const;                           // -1 before the first design
  double t_of(int i) const { return ts_[static_cast<std::size_t>(i)]; }

 private:
  bool incremental_;
  double epsilon_;
  int lowest_t_ = -1;
  std::vector<double> ts_, distances_;
};

}  // namespace sms::design
