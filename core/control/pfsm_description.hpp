#pragma once
// An AutoMoDe-Chocolate probabilistic finite state machine as plain data: what the
// --fsm-config string says, before it is built into a running controller.
#include <optional>
#include <vector>

namespace sms::control {

enum class Behaviour { Exploration = 0, Stop = 1, Phototaxis = 2, AntiPhototaxis = 3, Attraction = 4, Repulsion = 5 };
enum class Condition {
  BlackFloor = 0,
  GreyFloor = 1,
  WhiteFloor = 2,
  NeighbourCount = 3,
  InvertedNeighbourCount = 4,
  FixedProbability = 5
};

inline constexpr int kMaxStates = 4;
inline constexpr int kMaxTransitions = 4;

inline bool uses_neighbour_count(Condition c) {
  return c == Condition::NeighbourCount || c == Condition::InvertedNeighbourCount;
}

struct TransitionDescription {
  // Index into the list of the *other* states (0..N-2), as --nIxJ writes it.
  int destination_index = 0;
  Condition condition = Condition::FixedProbability;
  double p = 0;                // --pIxJ: probability, or xi for the neighbour-count conditions
  std::optional<double> w;     // --wIxJ: eta, only for the neighbour-count conditions
  bool operator==(const TransitionDescription&) const = default;
};

struct StateDescription {
  Behaviour behaviour = Behaviour::Stop;
  // rwm for Exploration, att for Attraction, rep for Repulsion; empty for the others.
  std::optional<double> parameter;
  std::vector<TransitionDescription> transitions;
  bool operator==(const StateDescription&) const = default;
};

struct PfsmDescription {
  std::vector<StateDescription> states;
  bool operator==(const PfsmDescription&) const = default;
};

// All the states' transitions.
inline int transition_count(const PfsmDescription& pfsm) {
  int n = 0;
  for (const StateDescription& s : pfsm.states) n += static_cast<int>(s.transitions.size());
  return n;
}

// The state a transition of state `from` leads to.
inline int destination_state(int from, int destination_index) {
  return destination_index < from ? destination_index : destination_index + 1;
}

}  // namespace sms::control
