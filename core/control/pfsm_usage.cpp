#include "core/control/pfsm_usage.hpp"

namespace sms::control {

PfsmUsage::PfsmUsage(const PfsmDescription& pfsm) : ticks_in_state(pfsm.states.size(), 0) {
  for (const StateDescription& s : pfsm.states) firings.emplace_back(s.transitions.size(), 0);
}

void PfsmUsage::add_tick(int state, int fired_transition) {
  if (state < 0 || state >= static_cast<int>(ticks_in_state.size())) return;
  ++robot_ticks;
  ++ticks_in_state[static_cast<std::size_t>(state)];
  auto& fired = firings[static_cast<std::size_t>(state)];
  if (fired_transition >= 0 && fired_transition < static_cast<int>(fired.size())) ++fired[static_cast<std::size_t>(fired_transition)];
}

void PfsmUsage::add(const PfsmUsage& other) {
  runs += other.runs;
  robot_ticks += other.robot_ticks;
  for (std::size_t s = 0; s < ticks_in_state.size() && s < other.ticks_in_state.size(); ++s) {
    ticks_in_state[s] += other.ticks_in_state[s];
    for (std::size_t k = 0; k < firings[s].size() && k < other.firings[s].size(); ++k) firings[s][k] += other.firings[s][k];
  }
}

double PfsmUsage::share(int state) const {
  if (robot_ticks == 0 || state < 0 || state >= static_cast<int>(ticks_in_state.size())) return 0;
  return static_cast<double>(ticks_in_state[static_cast<std::size_t>(state)]) / static_cast<double>(robot_ticks);
}

double PfsmUsage::firings_per_run(int state, int transition) const {
  if (runs == 0) return 0;
  return static_cast<double>(firings.at(static_cast<std::size_t>(state)).at(static_cast<std::size_t>(transition))) / runs;
}

}  // namespace sms::control
