#pragma once
// How a PFSM's states and transitions are used in runs (docs/design.md, "How the states are
// used"): robot-ticks per state and firings per transition, summed over robots and runs.
#include <cstdint>
#include <vector>

#include "core/control/pfsm_description.hpp"

namespace sms::control {

struct PfsmUsage {
  int runs = 0;
  std::int64_t robot_ticks = 0;
  std::vector<std::int64_t> ticks_in_state;              // per state
  std::vector<std::vector<std::int64_t>> firings;        // per state, per transition of it

  explicit PfsmUsage(const PfsmDescription& pfsm = {});
  // One robot's tick: the state that ran and the transition of it that fired (or -1).
  void add_tick(int state, int fired_transition);
  void add(const PfsmUsage& other);
  double share(int state) const;                              // of all robot-ticks
  double firings_per_run(int state, int transition) const;    // summed over the swarm
};

}  // namespace sms::control
