#pragma once
// A PFSM made smaller for one arena without changing what it does (docs/design.md, "The pruned
// PFSM"): what `studio simplify` prints, and what the studio's pictures show of a design.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/arena/arena.hpp"
#include "core/control/pfsm_description.hpp"

namespace sms::control {

// The floor colours a ground sensor may read in an arena (arena_queries.hpp, floor_may_show).
struct FloorColours {
  bool black = true, grey = true, white = true;
};
FloorColours floor_colours_of(const Arena& arena);

struct PfsmRemoval {
  int state = 0;        // in the original's numbering
  int transition = -1;  // its index in that state's list; -1: the whole state
  std::string reason;
};

struct SimplifiedPfsm {
  PfsmDescription pfsm;              // states renumbered, initial state 0 first
  std::vector<int> original_states;  // each state's number in the original, so pictures name it as runs do
  std::vector<PfsmRemoval> removed;  // in the order the rules removed them
  // True when the simplified controller draws the same random numbers as the original, so its
  // runs are bit for bit the same: only states no run enters went, and the sensors it reads are
  // the same. False when a transition went (each tick a state shuffles its transitions, one
  // draw per transition) or a sensor is no longer read (its noise is no longer drawn): the runs
  // then differ seed by seed and match in distribution.
  bool same_random_draws = true;
};

// The rules, in order: states not reachable from state 0; transitions whose condition cannot
// hold (a floor colour the arena never shows, a probability of 0); then the states that became
// unreachable. Everything else is kept as it was.
SimplifiedPfsm simplify(const PfsmDescription& pfsm, const FloorColours& floor);
SimplifiedPfsm simplify(const PfsmDescription& pfsm, const Arena& arena);
// The --fsm-config text simplified for the arena, when the rules remove something from it;
// nullopt when nothing goes or the text is no PFSM (an EvoStick controller).
std::optional<std::string> simplified_fsm_config(std::string_view fsm_config, const Arena& arena);

}  // namespace sms::control
