#pragma once
// Where the robots start a run (missions.md section 2): hand-placed robots where the user put
// them, the others uniformly inside the union of the spawn areas (or within 1.2 m of the
// centre), with a uniform heading, clear of walls, obstacles and each other: one after another,
// or (mission.placement reference-grid) as the reference moves them off its creation grid.
#include <stdexcept>
#include <vector>

#include "core/arena/arena.hpp"
#include "core/random/rng.hpp"

namespace sms::sim {

struct Pose {
  Vec2 position{0, 0};
  double heading = 0;  // radians
};

// Thrown when the start region cannot hold the robots (1000 tries per robot, as the reference).
class PlacementError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

inline constexpr int kPlacementTries = 1000;

std::vector<Pose> place_robots(const Arena& arena, int count, Rng& rng);

}  // namespace sms::sim
