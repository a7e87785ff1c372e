#include "core/missions/foraging_objective.hpp"

#include <algorithm>

#include "core/arena/arena_queries.hpp"

namespace sms::missions {

// Robot by robot in the swarm's order, as the reference loop function goes through its map:
// on a source a robot takes an item (one at most); elsewhere, in the nest it leaves the one it has.
void ForagingObjective::observe_tick(const std::vector<Vec2>& positions) {
  carrying_.resize(positions.size(), 0);
  for (std::size_t i = 0; i < positions.size(); ++i) {
    if (std::any_of(sources_.begin(), sources_.end(), [&](const Area& s) { return contains(s, positions[i]); })) {
      carrying_[i] = 1;
    } else if (contains(nest_, positions[i])) {
      delivered_ += carrying_[i];
      carrying_[i] = 0;
    }
  }
}

}  // namespace sms::missions
