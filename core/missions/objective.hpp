#pragma once
// A mission objective measured on a run: per-tick objectives accumulate in observe_tick,
// end-time ones look at the final positions in finish. One instance serves one run at a
// time; reset() starts the next.
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/arena/arena.hpp"
#include "core/missions/catalog.hpp"

namespace sms::missions {

struct ObjectiveScore {
  double score = 0;
  // Named by-products worth reporting (Homing's fraction, CFA's expected distance, ...).
  std::vector<std::pair<std::string, double>> details;
};

class Objective {
 public:
  virtual ~Objective() = default;
  virtual void reset() {}
  virtual void observe_tick(const std::vector<Vec2>& positions) { (void)positions; }
  virtual ObjectiveScore finish(const std::vector<Vec2>& positions) = 0;
};

struct ObjectiveLookup {
  std::unique_ptr<Objective> objective;
  std::string error;  // why it could not be made: unknown name, a patch the mission needs is missing
};

// The objective of the catalogue called `name`, measured on this arena.
ObjectiveLookup make_objective(const std::string& name, const Arena& arena);

}  // namespace sms::missions
