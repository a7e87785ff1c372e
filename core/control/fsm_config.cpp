#include "core/control/fsm_config.hpp"

#include <cctype>
#include <cmath>
#include <string>
#include <vector>

#include "core/formats/number_text.hpp"

namespace sms {

using control::Behaviour;
using control::Condition;
using control::PfsmDescription;
using control::StateDescription;
using control::TransitionDescription;

namespace {

// A key such as --n1x2 split into its name ("nx") and indices (1, 2).
struct Key {
  std::string name;
  int state = -1;
  int transition = -1;
};

std::optional<Key> split_key(std::string_view token) {
  if (token.size() < 3 || token.substr(0, 2) != "--") return std::nullopt;
  token.remove_prefix(2);
  if (token == "nstates") return Key{"nstates"};
  Key key;
  std::size_t i = 0;
  while (i < token.size() && std::isalpha(static_cast<unsigned char>(token[i]))) key.name += token[i++];
  auto read_index = [&](int& out) {
    const std::size_t start = i;
    while (i < token.size() && std::isdigit(static_cast<unsigned char>(token[i]))) ++i;
    if (i == start || i - start > 3) return false;
    out = std::stoi(std::string(token.substr(start, i - start)));
    return true;
  };
  if (!read_index(key.state)) return std::nullopt;
  if (i < token.size()) {
    if (token[i] != 'x') return std::nullopt;
    ++i;
    if (!read_index(key.transition) || i != token.size()) return std::nullopt;
    key.name += "x";
  }
  static const std::vector<std::string> known{"s", "rwm", "att", "rep", "n", "nx", "cx", "px", "wx"};
  for (const auto& k : known) {
    if (k == key.name) return key;
  }
  return std::nullopt;
}

std::vector<std::string_view> tokenize(std::string_view text) {
  std::vector<std::string_view> tokens;
  std::size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
    const std::size_t start = i;
    while (i < text.size() && !std::isspace(static_cast<unsigned char>(text[i]))) ++i;
    if (i > start) tokens.push_back(text.substr(start, i - start));
  }
  return tokens;
}

class Parser {
  static constexpr std::size_t kAbsent = static_cast<std::size_t>(-1);
  // Where each field of one transition was given (token index), to check and to point at.
  struct TransitionFields {
    std::size_t condition = kAbsent, p = kAbsent, w = kAbsent;
  };

 public:
  explicit Parser(std::string_view text) : tokens_(tokenize(text)) {}

  FsmConfigParse run() {
    FsmConfigParse result;
    if (parse()) result.pfsm = std::move(pfsm_);
    else result.error = std::move(error_);
    return result;
  }

 private:
  bool fail(std::size_t index, std::string message) {
    error_.token_index = index;
    error_.token = index < tokens_.size() ? std::string(tokens_[index]) : std::string();
    error_.message = std::move(message);
    return false;
  }

  bool number_value(std::size_t at, double low, double high, bool whole, double& out) {
    if (at >= tokens_.size() || tokens_[at].substr(0, 2) == "--")
      return fail(at - 1, "'" + std::string(tokens_[at - 1]) + "' needs a value");
    const auto v = parse_number(tokens_[at]);
    if (!v) return fail(at, "'" + std::string(tokens_[at]) + "' is not a number (value of " + std::string(tokens_[at - 1]) + ")");
    if (whole && *v != std::floor(*v))
      return fail(at, std::string(tokens_[at - 1]) + " takes a whole number, not " + std::string(tokens_[at]));
    if (*v < low || *v > high)
      return fail(at, std::string(tokens_[at - 1]) + " must be in [" + format_number(low) + ", " + format_number(high) + "], not " +
                          std::string(tokens_[at]));
    out = *v;
    return true;
  }

  bool parse() {
    if (tokens_.empty()) return fail(0, "the fsm-config is empty; it must start with --nstates");
    if (tokens_[0] != "--nstates") return fail(0, "the fsm-config must start with --nstates");
    double n = 0;
    if (!number_value(1, 1, control::kMaxStates, true, n)) return false;
    nstates_ = static_cast<int>(n);
    for (std::size_t i = 2; i < tokens_.size(); i += 2) {
      if (!token(i)) return false;
    }
    return finish();
  }

  StateDescription& state() { return pfsm_.states.back(); }

  bool token(std::size_t i) {
    const auto key = split_key(tokens_[i]);
    if (!key) return fail(i, "unknown token '" + std::string(tokens_[i]) + "'");
    if (key->name == "nstates") return fail(i, "--nstates may appear only once, at the start");
    const std::string tk(tokens_[i]);
    if (key->name == "s") {
      if (key->state != static_cast<int>(pfsm_.states.size()))
        return fail(i, tk + " is out of order: expected --s" + std::to_string(pfsm_.states.size()));
      if (key->state >= nstates_) return fail(i, tk + " describes a state beyond --nstates " + std::to_string(nstates_));
      double b = 0;
      if (!number_value(i + 1, 0, 5, true, b)) return false;
      pfsm_.states.push_back({static_cast<Behaviour>(static_cast<int>(b)), std::nullopt, {}});
      transitions_declared_.push_back(-1);
      fields_.emplace_back();
      return true;
    }
    if (pfsm_.states.empty() || key->state != static_cast<int>(pfsm_.states.size()) - 1) {
      const std::string where = pfsm_.states.empty() ? "before --s0" : "in the block of state " + std::to_string(pfsm_.states.size() - 1);
      return fail(i, tk + " is misplaced: it belongs to state " + std::to_string(key->state) + " but stands " + where);
    }
    if (key->name == "rwm" || key->name == "att" || key->name == "rep") return behaviour_parameter(i, *key);
    if (key->name == "n") return transition_count(i);
    return transition_field(i, *key);
  }

  bool behaviour_parameter(std::size_t i, const Key& key) {
    const std::string tk(tokens_[i]);
    const Behaviour b = state().behaviour;
    const bool fits = (key.name == "rwm" && b == Behaviour::Exploration) || (key.name == "att" && b == Behaviour::Attraction) ||
                      (key.name == "rep" && b == Behaviour::Repulsion);
    if (!fits) return fail(i, tk + " does not apply to behaviour " + std::to_string(static_cast<int>(b)) + " of state " + std::to_string(key.state));
    if (state().parameter) return fail(i, tk + " is given twice");
    double v = 0;
    if (key.name == "rwm" ? !number_value(i + 1, 1, 100, true, v) : !number_value(i + 1, 1, 5, false, v)) return false;
    state().parameter = v;
    return true;
  }

  bool transition_count(std::size_t i) {
    const std::string tk(tokens_[i]);
    if (nstates_ == 1) return fail(i, tk + ": a machine with one state has no transitions");
    if (transitions_declared_.back() >= 0) return fail(i, tk + " is given twice");
    if (!state().transitions.empty()) return fail(i, tk + " must come before the transitions of its state");
    double v = 0;
    if (!number_value(i + 1, 1, control::kMaxTransitions, true, v)) return false;
    transitions_declared_.back() = static_cast<int>(v);
    return true;
  }

  bool transition_field(std::size_t i, const Key& key) {
    const std::string tk(tokens_[i]);
    const int declared = transitions_declared_.back();
    if (declared < 0) return fail(i, tk + " comes before --n" + std::to_string(key.state) + " (the number of transitions)");
    if (key.transition >= declared)
      return fail(i, tk + " describes transition " + std::to_string(key.transition) + " but --n" + std::to_string(key.state) +
                         " declares " + std::to_string(declared));
    auto& transitions = state().transitions;
    auto& fields = fields_.back();
    if (key.name == "nx") {
      if (key.transition != static_cast<int>(transitions.size()))
        return fail(i, tk + " is out of order: expected --n" + std::to_string(key.state) + "x" + std::to_string(transitions.size()));
      double d = 0;
      if (!number_value(i + 1, 0, nstates_ - 2, true, d)) return false;
      transitions.push_back({static_cast<int>(d), Condition::FixedProbability, 0, std::nullopt});
      fields.push_back({});
      return true;
    }
    // A key with no transition number ("--wx0") reads as transition -1: it has no block either.
    if (transitions.empty() || key.transition != static_cast<int>(transitions.size()) - 1)
      return fail(i, tk + " is misplaced: it belongs to transition " + std::to_string(key.transition) +
                         " but stands in the block of transition " + std::to_string(static_cast<int>(transitions.size()) - 1));
    TransitionDescription& t = transitions.back();
    TransitionFields& seen = fields.back();
    std::size_t& slot = key.name == "cx" ? seen.condition : key.name == "px" ? seen.p : seen.w;
    if (slot != kAbsent) return fail(i, tk + " is given twice");
    slot = i;
    double v = 0;
    if (key.name == "cx") {
      if (!number_value(i + 1, 0, 5, true, v)) return false;
      t.condition = static_cast<Condition>(static_cast<int>(v));
    } else if (key.name == "px") {
      if (!number_value(i + 1, 0, 10, false, v)) return false;
      t.p = v;
    } else {
      if (!number_value(i + 1, 0, 20, false, v)) return false;
      t.w = v;
    }
    return check_condition_parameters(t, seen);
  }

  // Value rules that need both the condition and its parameters, checked once both are known.
  bool check_condition_parameters(const TransitionDescription& t, const TransitionFields& seen) {
    if (seen.condition == kAbsent) return true;
    const bool neighbours = control::uses_neighbour_count(t.condition);
    const std::string c = std::to_string(static_cast<int>(t.condition));
    if (seen.p != kAbsent) {
      if (neighbours && (t.p < 1 || t.p > 10 || t.p != std::floor(t.p)))
        return fail(seen.p + 1, "for condition " + c + " " + std::string(tokens_[seen.p]) + " is xi, a whole number in [1, 10], not " + format_number(t.p));
      if (!neighbours && t.p > 1)
        return fail(seen.p + 1, "for condition " + c + " " + std::string(tokens_[seen.p]) + " is a probability in [0, 1], not " + format_number(t.p));
    }
    if (seen.w != kAbsent && !neighbours)
      return fail(seen.w, std::string(tokens_[seen.w]) + " applies only to the neighbour-count conditions 3 and 4, not to condition " + c);
    return true;
  }

  bool finish() {
    const std::size_t end = tokens_.size();
    if (static_cast<int>(pfsm_.states.size()) != nstates_)
      return fail(end, "--nstates " + std::to_string(nstates_) + " but " + std::to_string(pfsm_.states.size()) + " states are described");
    for (std::size_t s = 0; s < pfsm_.states.size(); ++s) {
      const StateDescription& st = pfsm_.states[s];
      const Behaviour b = st.behaviour;
      const bool needs = b == Behaviour::Exploration || b == Behaviour::Attraction || b == Behaviour::Repulsion;
      if (needs && !st.parameter) {
        const char* name = b == Behaviour::Exploration ? "--rwm" : b == Behaviour::Attraction ? "--att" : "--rep";
        return fail(end, "state " + std::to_string(s) + " runs behaviour " + std::to_string(static_cast<int>(b)) + " and needs " + name + std::to_string(s));
      }
      const int declared = transitions_declared_[s];
      if (declared > 0 && static_cast<int>(st.transitions.size()) != declared)
        return fail(end, "--n" + std::to_string(s) + " declares " + std::to_string(declared) + " transitions but " +
                             std::to_string(st.transitions.size()) + " are described");
      for (std::size_t j = 0; j < st.transitions.size(); ++j) {
        const std::string t = std::to_string(s) + "x" + std::to_string(j);
        const TransitionFields& seen = fields_[s][j];
        if (seen.condition == kAbsent) return fail(end, "transition " + t + " needs --c" + t);
        if (seen.p == kAbsent) return fail(end, "transition " + t + " needs --p" + t);
        if (control::uses_neighbour_count(st.transitions[j].condition) && seen.w == kAbsent)
          return fail(end, "transition " + t + " needs --w" + t + " (eta)");
      }
    }
    return true;
  }

  std::vector<std::string_view> tokens_;
  PfsmDescription pfsm_;
  FsmConfigError error_;
  int nstates_ = 0;
  std::vector<int> transitions_declared_;         // per state; -1 until --nI
  std::vector<std::vector<TransitionFields>> fields_;  // per state, per transition
};

}  // namespace

std::string describe(const FsmConfigError& error) {
  std::string text = "token " + std::to_string(error.token_index + 1);
  text += error.token.empty() ? " (end of string)" : " '" + error.token + "'";
  return text + ": " + error.message;
}

FsmConfigParse parse_fsm_config(std::string_view text) { return Parser(text).run(); }

std::string write_fsm_config(const PfsmDescription& pfsm) {
  const int n = static_cast<int>(pfsm.states.size());
  std::string out = "--nstates " + std::to_string(n);
  for (int i = 0; i < n; ++i) {
    const StateDescription& s = pfsm.states[i];
    const std::string si = std::to_string(i);
    out += " --s" + si + " " + std::to_string(static_cast<int>(s.behaviour));
    if (s.parameter) {
      if (s.behaviour == Behaviour::Exploration) out += " --rwm" + si + " " + format_number(*s.parameter);
      else if (s.behaviour == Behaviour::Attraction) out += " --att" + si + " " + format_number(*s.parameter);
      else if (s.behaviour == Behaviour::Repulsion) out += " --rep" + si + " " + format_number(*s.parameter);
    }
    if (n > 1 && !s.transitions.empty()) {
      out += " --n" + si + " " + std::to_string(s.transitions.size());
      for (std::size_t j = 0; j < s.transitions.size(); ++j) {
        const TransitionDescription& t = s.transitions[j];
        const std::string ij = si + "x" + std::to_string(j);
        out += " --n" + ij + " " + std::to_string(t.destination_index);
        out += " --c" + ij + " " + std::to_string(static_cast<int>(t.condition));
        out += " --p" + ij + " " + format_number(t.p);
        if (t.w) out += " --w" + ij + " " + format_number(*t.w);
      }
    }
  }
  return out;
}

}  // namespace sms
