#include "core/control/pfsm_simplify.hpp"

#include "core/arena/arena_queries.hpp"
#include "core/control/fsm_config.hpp"
#include "core/control/pfsm.hpp"

namespace sms::control {

namespace {

bool is_probability(Condition c) { return !uses_neighbour_count(c); }

// Why the condition can never hold in an arena with this floor; empty when it may.
std::string never_holds(const TransitionDescription& t, const FloorColours& floor) {
  if (t.condition == Condition::BlackFloor && !floor.black) return "its condition is a black floor, and this arena's floor shows no black";
  if (t.condition == Condition::WhiteFloor && !floor.white) return "its condition is a white floor, and this arena's floor shows no white";
  if (t.condition == Condition::GreyFloor && !floor.grey) return "its condition is a grey floor, and patches cover all of this arena's floor";
  if (is_probability(t.condition) && t.p <= 0) return "its probability is 0";
  return "";
}

// The states a run can enter, from state 0 along the transitions kept.
std::vector<bool> reachable(const PfsmDescription& pfsm, const std::vector<std::vector<bool>>& kept) {
  std::vector<bool> seen(pfsm.states.size(), false);
  std::vector<int> todo{0};
  seen[0] = true;
  while (!todo.empty()) {
    const int from = todo.back();
    todo.pop_back();
    const auto& transitions = pfsm.states[static_cast<std::size_t>(from)].transitions;
    for (std::size_t k = 0; k < transitions.size(); ++k) {
      if (!kept[static_cast<std::size_t>(from)][k]) continue;
      const int to = destination_state(from, transitions[k].destination_index);
      if (to < 0 || to >= static_cast<int>(seen.size()) || seen[static_cast<std::size_t>(to)]) continue;
      seen[static_cast<std::size_t>(to)] = true;
      todo.push_back(to);
    }
  }
  return seen;
}

void remove_unreachable(const PfsmDescription& pfsm, const std::vector<std::vector<bool>>& kept, const char* why,
                        std::vector<bool>& alive, std::vector<PfsmRemoval>& removed) {
  const std::vector<bool> seen = reachable(pfsm, kept);
  for (std::size_t s = 0; s < alive.size(); ++s) {
    if (!alive[s] || seen[s]) continue;
    alive[s] = false;
    removed.push_back({static_cast<int>(s), -1, why});
  }
}

// The states left, renumbered in their order, with their transitions' destinations re-indexed.
PfsmDescription renumbered(const PfsmDescription& pfsm, const std::vector<bool>& alive, const std::vector<std::vector<bool>>& kept) {
  std::vector<int> number(pfsm.states.size(), -1);
  int next = 0;
  for (std::size_t s = 0; s < alive.size(); ++s)
    if (alive[s]) number[s] = next++;
  PfsmDescription out;
  for (std::size_t s = 0; s < pfsm.states.size(); ++s) {
    if (!alive[s]) continue;
    StateDescription state = pfsm.states[s];
    state.transitions.clear();
    const int from = number[s];
    for (std::size_t k = 0; k < pfsm.states[s].transitions.size(); ++k) {
      if (!kept[s][k]) continue;
      TransitionDescription t = pfsm.states[s].transitions[k];
      const int to = number[static_cast<std::size_t>(destination_state(static_cast<int>(s), t.destination_index))];
      t.destination_index = to < from ? to : to - 1;
      state.transitions.push_back(t);
    }
    out.states.push_back(std::move(state));
  }
  return out;
}

bool same_needs(const PfsmDescription& a, const PfsmDescription& b) {
  const SensorNeeds x = PfsmFactory(a).needs(), y = PfsmFactory(b).needs();
  return x.light == y.light && x.ground == y.ground && x.range_and_bearing == y.range_and_bearing;
}

}  // namespace

FloorColours floor_colours_of(const Arena& arena) {
  return {floor_may_show(arena, FloorColor::Black), floor_may_show(arena, FloorColor::Gray), floor_may_show(arena, FloorColor::White)};
}

SimplifiedPfsm simplify(const PfsmDescription& pfsm, const FloorColours& floor) {
  SimplifiedPfsm out;
  if (pfsm.states.empty()) {
    out.pfsm = pfsm;
    return out;
  }
  std::vector<bool> alive(pfsm.states.size(), true);
  std::vector<std::vector<bool>> kept;
  for (const StateDescription& s : pfsm.states) kept.emplace_back(s.transitions.size(), true);

  remove_unreachable(pfsm, kept, "no transition leads to it from the initial state", alive, out.removed);
  bool transition_removed = false;
  for (std::size_t s = 0; s < pfsm.states.size(); ++s) {
    if (!alive[s]) continue;
    for (std::size_t k = 0; k < pfsm.states[s].transitions.size(); ++k) {
      const std::string why = never_holds(pfsm.states[s].transitions[k], floor);
      if (why.empty()) continue;
      kept[s][k] = false;
      transition_removed = true;
      out.removed.push_back({static_cast<int>(s), static_cast<int>(k), why});
    }
  }
  remove_unreachable(pfsm, kept, "only transitions that cannot fire led to it", alive, out.removed);
  out.pfsm = renumbered(pfsm, alive, kept);
  for (std::size_t k = 0; k < alive.size(); ++k)
    if (alive[k]) out.original_states.push_back(static_cast<int>(k));
  out.same_random_draws = !transition_removed && same_needs(pfsm, out.pfsm);
  return out;
}

SimplifiedPfsm simplify(const PfsmDescription& pfsm, const Arena& arena) { return simplify(pfsm, floor_colours_of(arena)); }

std::optional<std::string> simplified_fsm_config(std::string_view fsm_config, const Arena& arena) {
  const FsmConfigParse parsed = parse_fsm_config(fsm_config);
  if (!parsed.pfsm) return std::nullopt;
  const SimplifiedPfsm simplified = simplify(*parsed.pfsm, arena);
  if (simplified.removed.empty()) return std::nullopt;
  return write_fsm_config(simplified.pfsm);
}

}  // namespace sms::control
