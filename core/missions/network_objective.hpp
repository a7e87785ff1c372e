#pragma once
// LCN: the floor area within 0.25 m of the largest group of robots connected (directly or
// through others) at less than 0.35 m, at the end of the run.
#include "core/geometry/convex_polygon.hpp"
#include "core/missions/objective.hpp"

namespace sms::missions {

inline constexpr double kNetworkLink = 0.35;
inline constexpr double kNetworkCoverRadius = 0.25;

// Indices of the largest connected group (the lowest-index one among equals).
std::vector<std::size_t> largest_network(const std::vector<Vec2>& positions, double link);

class LargestCoveringNetwork final : public Objective {
 public:
  explicit LargestCoveringNetwork(ConvexPolygon floor) : floor_(std::move(floor)) {}
  ObjectiveScore finish(const std::vector<Vec2>& positions) override;

 private:
  ConvexPolygon floor_;
};

}  // namespace sms::missions
