#include "core/design/chocolate_grammar.hpp"

#include <cmath>

#include "core/control/fsm_config.hpp"

namespace sms::design {

namespace {

using control::Behaviour;
using control::Condition;

constexpr int kStates = control::kMaxStates;
constexpr int kTransitions = control::kMaxTransitions;

// Where each parameter sits in a configuration.
struct Layout {
  int num_states = 0;
  int state[kStates]{}, rwm[kStates]{}, att[kStates]{}, rep[kStates]{}, connections[kStates]{};
  int destination[kStates][kTransitions]{}, condition[kStates][kTransitions]{}, p[kStates][kTransitions]{},
      b[kStates][kTransitions]{}, w[kStates][kTransitions]{}, bi[kStates][kTransitions]{}, wi[kStates][kTransitions]{};
};

Layout build(ParameterSpace& space) {
  Layout at;
  auto add = [&](Parameter p, std::string flag = {}, std::string condition = {}, std::string upper = {}) {
    p.flag = std::move(flag);
    p.condition_text = std::move(condition);
    p.upper_text = std::move(upper);
    space.parameters.push_back(std::move(p));
    return static_cast<int>(space.parameters.size() - 1);
  };
  auto value = [](const Configuration& c, int index) { return c[static_cast<std::size_t>(index)]; };
  at.num_states = add({"NumStates", ParameterType::Integer, 1, 4, 0, {}, {}}, "--nstates ");
  const int ns = at.num_states;
  for (int s = 0; s < kStates; ++s) {
    const std::string i = std::to_string(s);
    const auto state_exists = [=](const Configuration& c) { return value(c, ns) > s; };
    const std::string in_state = s == 0 ? "" : "NumStates > " + i;
    const std::string and_state = s == 0 ? "" : " && NumStates > " + i;
    at.state[s] = add({"S" + i, ParameterType::Categorical, 0, 5, 0, state_exists, {}}, "--s" + i + " ", in_state);
    const int st = at.state[s];
    const auto behaviour_is = [=](int b) {
      return [=](const Configuration& c) { return state_exists(c) && value(c, st) == b; };
    };
    at.rwm[s] = add({"RWM" + i, ParameterType::Integer, 1, 100, 0, behaviour_is(0), {}}, "--rwm" + i + " ", "S" + i + " == \"0\"");
    at.att[s] = add({"ATT" + i, ParameterType::Real, 1, 5, 2, behaviour_is(4), {}}, "--att" + i + " ", "S" + i + " == \"4\"");
    at.rep[s] = add({"REP" + i, ParameterType::Real, 1, 5, 2, behaviour_is(5), {}}, "--rep" + i + " ", "S" + i + " == \"5\"");
    at.connections[s] = add({"NumConnections" + i, ParameterType::Integer, 1, 4, 0,
                             [=](const Configuration& c) { return value(c, ns) > 1 && state_exists(c); }, {}},
                            "--n" + i + " ", "NumStates > 1" + and_state);
    const int nc = at.connections[s];
    for (int t = 0; t < kTransitions; ++t) {
      const std::string ij = i + "x" + std::to_string(t);
      const auto exists = [=](const Configuration& c) { return value(c, ns) > 1 && state_exists(c) && value(c, nc) > t; };
      const std::string exists_text = "NumConnections" + i + " > " + std::to_string(t);
      at.destination[s][t] = add({"N" + ij, ParameterType::Integer, 0, 2, 0, exists,
                                  [=](const Configuration& c) { return value(c, ns) - 2; }},
                                 "--n" + ij + " ", exists_text, "NumStates - 2");
      at.condition[s][t] = add({"C" + ij, ParameterType::Categorical, 0, 5, 0, exists, {}}, "--c" + ij + " ", exists_text);
      const int cd = at.condition[s][t];
      const auto condition_in = [=](std::initializer_list<int> ids) {
        const std::vector<int> list(ids);
        return [=](const Configuration& c) {
          if (!exists(c)) return false;
          for (int id : list)
            if (value(c, cd) == id) return true;
          return false;
        };
      };
      const std::string c_is = "C" + ij;
      at.p[s][t] = add({"P" + ij, ParameterType::Real, 0, 1, 2, condition_in({0, 1, 2, 5}), {}}, "--p" + ij + " ",
                       c_is + " %in% c(\"0\", \"1\", \"2\", \"5\")");
      at.b[s][t] = add({"B" + ij, ParameterType::Integer, 1, 10, 0, condition_in({3}), {}}, "--p" + ij + " ", c_is + " == \"3\"");
      at.w[s][t] = add({"W" + ij, ParameterType::Real, 0, 20, 2, condition_in({3}), {}}, "--w" + ij + " ", c_is + " == \"3\"");
      at.bi[s][t] = add({"BI" + ij, ParameterType::Integer, 1, 10, 0, condition_in({4}), {}}, "--p" + ij + " ", c_is + " == \"4\"");
      at.wi[s][t] = add({"WI" + ij, ParameterType::Real, 0, 20, 2, condition_in({4}), {}}, "--w" + ij + " ", c_is + " == \"4\"");
    }
  }
  return at;
}

struct Grammar {
  ParameterSpace space;
  Layout at;
  Grammar() : at(build(space)) {}
};

const Grammar& grammar() {
  static const Grammar g;
  return g;
}

double get(const Configuration& c, int index) { return c[static_cast<std::size_t>(index)]; }

}  // namespace

const ParameterSpace& chocolate_space() { return grammar().space; }

control::PfsmDescription to_pfsm(const Configuration& c) {
  const Layout& at = grammar().at;
  control::PfsmDescription pfsm;
  const int n = static_cast<int>(get(c, at.num_states));
  for (int s = 0; s < n; ++s) {
    control::StateDescription state;
    state.behaviour = static_cast<Behaviour>(static_cast<int>(get(c, at.state[s])));
    if (state.behaviour == Behaviour::Exploration) state.parameter = get(c, at.rwm[s]);
    if (state.behaviour == Behaviour::Attraction) state.parameter = get(c, at.att[s]);
    if (state.behaviour == Behaviour::Repulsion) state.parameter = get(c, at.rep[s]);
    const int connections = n > 1 ? static_cast<int>(get(c, at.connections[s])) : 0;
    for (int t = 0; t < connections; ++t) {
      control::TransitionDescription tr;
      tr.destination_index = static_cast<int>(get(c, at.destination[s][t]));
      tr.condition = static_cast<Condition>(static_cast<int>(get(c, at.condition[s][t])));
      if (tr.condition == Condition::NeighbourCount) {
        tr.p = get(c, at.b[s][t]);
        tr.w = get(c, at.w[s][t]);
      } else if (tr.condition == Condition::InvertedNeighbourCount) {
        tr.p = get(c, at.bi[s][t]);
        tr.w = get(c, at.wi[s][t]);
      } else {
        tr.p = get(c, at.p[s][t]);
      }
      state.transitions.push_back(tr);
    }
    pfsm.states.push_back(std::move(state));
  }
  return pfsm;
}

std::string to_fsm_config(const Configuration& c) { return write_fsm_config(to_pfsm(c)); }

std::optional<Configuration> from_pfsm(const control::PfsmDescription& pfsm) {
  const Grammar& g = grammar();
  const Layout& at = g.at;
  const int n = static_cast<int>(pfsm.states.size());
  if (n < 1 || n > kStates) return std::nullopt;
  Configuration c(g.space.size(), kInactive);
  auto set = [&](int index, double v) { c[static_cast<std::size_t>(index)] = v; };
  set(at.num_states, n);
  for (int s = 0; s < n; ++s) {
    const auto& state = pfsm.states[static_cast<std::size_t>(s)];
    set(at.state[s], static_cast<int>(state.behaviour));
    if (state.behaviour == Behaviour::Exploration) set(at.rwm[s], state.parameter.value_or(1));
    if (state.behaviour == Behaviour::Attraction) set(at.att[s], state.parameter.value_or(1));
    if (state.behaviour == Behaviour::Repulsion) set(at.rep[s], state.parameter.value_or(1));
    if (n == 1) {
      if (!state.transitions.empty()) return std::nullopt;
      continue;
    }
    const int connections = static_cast<int>(state.transitions.size());
    if (connections < 1 || connections > kTransitions) return std::nullopt;
    set(at.connections[s], connections);
    for (int t = 0; t < connections; ++t) {
      const auto& tr = state.transitions[static_cast<std::size_t>(t)];
      set(at.destination[s][t], tr.destination_index);
      set(at.condition[s][t], static_cast<int>(tr.condition));
      if (tr.condition == Condition::NeighbourCount) {
        set(at.b[s][t], tr.p);
        set(at.w[s][t], tr.w.value_or(0));
      } else if (tr.condition == Condition::InvertedNeighbourCount) {
        set(at.bi[s][t], tr.p);
        set(at.wi[s][t], tr.w.value_or(0));
      } else {
        set(at.p[s][t], tr.p);
      }
    }
  }
  // Out-of-domain values would be silently clamped by normalise: refuse them instead.
  Configuration check = c;
  normalise(g.space, check);
  if (!same_configuration(check, c)) return std::nullopt;
  return c;
}

}  // namespace sms::design
