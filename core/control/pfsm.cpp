#include "core/control/pfsm.hpp"

#include <numeric>

#include "core/control/conditions.hpp"

namespace sms::control {

Pfsm::Pfsm(const PfsmDescription& description) : description_(description) {
  for (const StateDescription& s : description_.states) behaviours_.emplace_back(s.behaviour, s.parameter.value_or(0));
}

WheelSpeeds Pfsm::step(const SensorReadings& readings, Rng& rng) {
  view_.update(readings);
  ran_ = current_;
  fired_ = -1;
  if (entering_) {
    behaviours_[static_cast<std::size_t>(current_)].reset();
    entering_ = false;
  } else if (const int fired = first_holding_transition(rng); fired >= 0) {
    // The state that was running drives this tick; the new one starts on the next.
    const WheelSpeeds last = behaviours_[static_cast<std::size_t>(current_)].step(view_, rng);
    fired_ = fired;
    current_ = destination_state(current_, description_.states[static_cast<std::size_t>(current_)].transitions[static_cast<std::size_t>(fired)].destination_index);
    entering_ = true;
    return last;
  }
  return behaviours_[static_cast<std::size_t>(current_)].step(view_, rng);
}

int Pfsm::first_holding_transition(Rng& rng) {
  const auto& transitions = description_.states[static_cast<std::size_t>(current_)].transitions;
  if (transitions.empty()) return -1;
  order_.resize(transitions.size());
  std::iota(order_.begin(), order_.end(), 0);
  for (std::size_t i = order_.size() - 1; i > 0; --i) std::swap(order_[i], order_[rng.below(i + 1)]);
  for (int index : order_) {
    const TransitionDescription& t = transitions[static_cast<std::size_t>(index)];
    if (condition_holds(t, view_, rng)) return index;
  }
  return -1;
}

PfsmFactory::PfsmFactory(PfsmDescription description) : description_(std::move(description)) {}

std::unique_ptr<Controller> PfsmFactory::make() const { return std::make_unique<Pfsm>(description_); }

SensorNeeds PfsmFactory::needs() const {
  SensorNeeds needs{false, false, false};
  for (const StateDescription& s : description_.states) {
    needs.light |= s.behaviour == Behaviour::Phototaxis || s.behaviour == Behaviour::AntiPhototaxis;
    needs.range_and_bearing |= s.behaviour == Behaviour::Attraction || s.behaviour == Behaviour::Repulsion;
    for (const TransitionDescription& t : s.transitions) {
      needs.ground |= t.condition == Condition::BlackFloor || t.condition == Condition::GreyFloor || t.condition == Condition::WhiteFloor;
      needs.range_and_bearing |= uses_neighbour_count(t.condition);
    }
  }
  return needs;
}

}  // namespace sms::control
